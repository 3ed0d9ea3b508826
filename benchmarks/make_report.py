#!/usr/bin/env python3
"""Turns the harness's runs.jsonl into doc/results.md and the plots of
doc/figures/ (SVG drawn here, PNG through rsvg-convert). Standard library only.

    make_report.py RESULTS_DIR DOC_DIR
"""
import json
import os
import subprocess
import sys

# The seed's published figures (Renka 2015, Tables 1, 2, 4, 5): nit, q, alpha, gamma, sigma, h.
SEED = {
    "square": {"None": (0, 0.001, 0.8, 177.6, 82.3, None), "Laplacian": (18, 0.23, 10.2, 140.0, 53.0, None),
               "S-ODT": (27, 0.56, 27.2, 111.3, 17.3, None), "Angle-based": (17, 0.38, 25.0, 126.3, 29.8, None),
               "Uniform area": (30, 0.66, 29.8, 102.7, 4.2, None), "Hybrid": (1, 0.77, 36.1, 94.4, 9.1, None)},
    "sphere": {"None": (0, 0.30, 10.1, 104.0, 40.1, 0.45), "Laplacian": (22, 0.74, 32.6, 97.3, 43.6, 0.43),
               "S-ODT": (21, 0.79, 31.5, 90.1, 10.9, 0.49), "Angle-based": (22, 0.77, 34.9, 94.8, 21.1, 0.53),
               "Uniform area": (58, 0.79, 32.5, 91.7, 2.3, 0.55), "Hybrid": (10, 0.83, 41.3, 89.7, 13.3, 0.49)},
    "elephant-1336": {"None": (0, 0.01, 2.2, 173.7, 99.2, 0.22), "Laplacian": (6, 0.15, 15.3, 148.3, 78.0, 1.52),
                      "S-ODT": (5, 0.02, 4.6, 167.4, 60.3, 1.43), "Angle-based": (4, 0.30, 18.9, 132.5, 70.4, 1.70),
                      "Uniform area": (19, 0.38, 16.6, 125.9, 37.6, 1.48), "Hybrid": (1, 0.26, 18.8, 136.6, 39.2, 1.65)},
    "fandisk-3049": {"None": (0, 0.00, 0.0, 180.0, 217.4, 0.11), "Laplacian": (20, 0.23, 14.3, 138.5, 167.3, 1.66),
                     "S-ODT": (93, 0.60, 22.0, 107.5, 19.8, 1.56), "Angle-based": (92, 0.54, 24.3, 113.2, 50.5, 1.46),
                     "Uniform area": (100, 0.61, 21.5, 103.7, 6.4, 1.69), "Hybrid": (32, 0.70, 32.2, 101.4, 16.7, 1.72),
                     "Var. density": (94, 0.56, 26.1, 112.5, 156.9, 1.45)},
}
SEED_TABLE = {"square": 1, "sphere": 2, "elephant-1336": 4, "fandisk-3049": 5}
# seed Table 8 (fandisk, 30 iterations, Matlab profiler seconds): edge flips, smoothing, total
SEED_PROFILE = {"Laplacian": (25.3, 87.0, 119.1), "S-ODT": (25.9, 153.5, 186.5), "Angle-based": (25.8, 128.6, 161.4),
                "Uniform area": (27.5, 121.5, 156.3), "Var. density": (28.6, 122.6, 186.9)}
SEED_TIMING = {"sphere-25K": 8.7, "sphere-50K": 17.2, "sphere-100K": 33.6, "sphere-200K": 68.3}  # s per iteration

OURS = ["None", "Laplacian", "S-ODT", "Angle-based", "Uniform area", "Hybrid", "Curvature density", "Feature-size density",
        "Var. density"]
PEERS = ["CGAL angle smoothing", "CGAL angle and area smoothing", "CGAL tangential relaxation",
         "CGAL isotropic remeshing (L = 0)"]


def f(x, nd=1):
    return "" if x is None else (f"{x:.{nd}f}" if isinstance(x, float) else str(x))


def load(results):
    runs = []
    with open(os.path.join(results, "runs.jsonl")) as fh:
        for line in fh:
            if line.strip():
                runs.append(json.loads(line))
    return runs


def pick(runs, **kw):
    return [r for r in runs if all(r.get(k) == v for k, v in kw.items())]


def one(runs, **kw):
    got = pick(runs, **kw)
    return got[0] if got else None


def svg_plot(series, title, ylabel, path):
    """series: list of (label, colour, dash, [y...]) drawn against the iteration count."""
    W, H, L, R, T, B = 820, 420, 60, 270, 40, 45
    ys = [y for _, _, _, v in series for y in v]
    if not ys:
        return
    lo, hi = min(ys), max(ys)
    if hi - lo < 1e-9:
        hi = lo + 1
    pad = 0.05 * (hi - lo)
    lo, hi = lo - pad, hi + pad
    n = max(len(v) for _, _, _, v in series)
    X = lambda i: L + (W - L - R) * (i / max(1, n - 1))
    Y = lambda y: T + (H - T - B) * (1 - (y - lo) / (hi - lo))
    out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{W}" height="{H}">',
           '<rect width="100%" height="100%" fill="white"/>',
           f'<text x="{(W - R + L) / 2}" y="24" font-family="sans-serif" font-size="15" text-anchor="middle">{title}</text>',
           f'<line x1="{L}" y1="{H - B}" x2="{W - R}" y2="{H - B}" stroke="black"/>',
           f'<line x1="{L}" y1="{T}" x2="{L}" y2="{H - B}" stroke="black"/>',
           f'<text x="{(W - R + L) / 2}" y="{H - 10}" font-family="sans-serif" font-size="12" text-anchor="middle">iteration</text>',
           f'<text x="14" y="{(H - B + T) / 2}" font-family="sans-serif" font-size="12" text-anchor="middle" '
           f'transform="rotate(-90 14 {(H - B + T) / 2})">{ylabel}</text>']
    for k in range(5):
        y = lo + (hi - lo) * k / 4
        out.append(f'<text x="{L - 6}" y="{Y(y) + 4:.1f}" font-family="sans-serif" font-size="11" text-anchor="end">{y:.1f}</text>')
        out.append(f'<line x1="{L}" y1="{Y(y):.1f}" x2="{W - R}" y2="{Y(y):.1f}" stroke="#e0e0e0"/>')
    for k in range(0, n, max(1, n // 6)):
        out.append(f'<text x="{X(k):.1f}" y="{H - B + 15}" font-family="sans-serif" font-size="11" text-anchor="middle">{k + 1}</text>')
    for idx, (label, colour, dash, v) in enumerate(series):
        pts = " ".join(f"{X(i):.1f},{Y(y):.1f}" for i, y in enumerate(v))
        out.append(f'<polyline points="{pts}" fill="none" stroke="{colour}" stroke-width="2" stroke-dasharray="{dash}"/>')
        ly = T + 10 + 18 * idx
        out.append(f'<line x1="{W - R + 10}" y1="{ly}" x2="{W - R + 34}" y2="{ly}" stroke="{colour}" stroke-width="2" stroke-dasharray="{dash}"/>')
        out.append(f'<text x="{W - R + 40}" y="{ly + 4}" font-family="sans-serif" font-size="11">{label}</text>')
    out.append("</svg>")
    tmp = path + ".svg"
    with open(tmp, "w") as fh:
        fh.write("\n".join(out))
    subprocess.run(["rsvg-convert", "-o", path, tmp], check=True)
    os.remove(tmp)


def contact_sheets(render_dir, figs):
    """One PNG per mesh with every render of that mesh in a grid (images embedded)."""
    import base64
    if not os.path.isdir(render_dir):
        return []
    by_mesh = {}
    for x in sorted(os.listdir(render_dir)):
        if x.endswith(".png"):
            by_mesh.setdefault(x.split("__")[0], []).append(x)
    made = []
    for mesh, files in by_mesh.items():
        files.sort(key=lambda x: (0 if "__input" in x else 1 if "__seed" in x else 2 if "__defaults" in x else 3, x))
        cols, cell = 5, 200  # under 1 MiB a sheet
        rows = (len(files) + cols - 1) // cols
        parts = [f'<svg xmlns="http://www.w3.org/2000/svg" xmlns:xlink="http://www.w3.org/1999/xlink" '
                 f'width="{cols * cell}" height="{rows * cell}"><rect width="100%" height="100%" fill="white"/>']
        for i, x in enumerate(files):
            with open(os.path.join(render_dir, x), "rb") as fh:
                data = base64.b64encode(fh.read()).decode()
            parts.append(f'<image x="{(i % cols) * cell}" y="{(i // cols) * cell}" width="{cell}" height="{cell}" '
                         f'preserveAspectRatio="xMidYMid meet" xlink:href="data:image/png;base64,{data}"/>')
        parts.append("</svg>")
        out = os.path.join(figs, f"sheet-{mesh}.png")
        with open(out + ".svg", "w") as fh:
            fh.write("".join(parts))
        subprocess.run(["rsvg-convert", "-o", out, out + ".svg"], check=True)
        os.remove(out + ".svg")
        made.append(os.path.basename(out))
    return made


SHAPE_MESHES = [("fandisk", "CAD"), ("anchor", "CAD"), ("mech-holes-shark", "CAD"), ("joint", "CAD"), ("rotor", "CAD"),
                ("part", "CAD"), ("couplingdown", "CAD"), ("elephant", "scan"), ("cow", "scan"), ("bones", "scan"),
                ("femur", "scan"), ("hand", "scan"), ("camel", "scan")]
CAD_RENDERS = ["fandisk", "anchor", "joint", "rotor", "part", "mech-holes-shark"]


def shape_table(runs):
    """Issue table of the shape: alpha, triangles under 30 degrees, h and the feature distance, ours and CGAL's."""
    md = ["## Shape and angles: CAD parts and scans of libcgal-demo", "",
          "alpha smallest angle; f30 the fraction of triangles with a smallest angle under 30 degrees; h and",
          "feat in percent of the diagonal: the Hausdorff distance and the feature distance (the sharp edges at",
          "60 degrees of each mesh sampled, the largest distance to the other's, both ways; on scans those",
          "edges are noise, and the figure says little). Ours: hybrid with the defaults (the iterate it returns),",
          "and without the worst-triangle stage. CGAL: the best of its four smoothers by alpha (sharp edges",
          "constrained, up to 30 iterations each), and the one with the smallest h. folds: the edges whose",
          "faces' normals differ by more than 120 degrees (the surface turned back on itself), in the input,",
          "ours, CGAL's best by alpha and CGAL's smallest h.", "",
          "| mesh | kind | input alpha / f30 | ours alpha / f30 / h / feat | ours without lift: alpha | "
          "CGAL's best alpha: alpha / f30 / h / feat (smoother) | CGAL's smallest h: alpha / h (smoother) | folds |",
          "|---|---|---|---|---|---|---|---|"]
    cad_in = cad_out = cad_cgal = 0.0
    for name, kind in SHAPE_MESHES:
        inp = one(runs, input=name, method="None", settings="input", count="chosen")
        ours = one(runs, input=name, method="Hybrid", settings="defaults", count="chosen")
        nolift = one(runs, input=name, method="Hybrid without lift", settings="defaults", count="chosen")
        peers = [r for r in runs if r["input"] == name and r["settings"] == "CGAL" and r["count"] == "chosen"]
        if not (inp and ours and peers):
            continue
        best = max(peers, key=lambda r: r["alpha"])
        closest = min(peers, key=lambda r: r["h"])
        short = lambda r: r["method"].replace("CGAL ", "")
        md.append(f"| {name} | {kind} | {inp['alpha']:.1f} / {inp['f30']:.2f} | {ours['alpha']:.1f} / {ours['f30']:.2f} / "
                  f"{ours['h']:.2f} / {ours['feature']:.2f} | {nolift['alpha']:.1f} | {best['alpha']:.1f} / "
                  f"{best['f30']:.2f} / {best['h']:.2f} / {best['feature']:.2f} ({short(best)}) | "
                  f"{closest['alpha']:.1f} / {closest['h']:.2f} ({short(closest)}) | "
                  f"{inp['folds']} / {ours['folds']} / {best['folds']} / {closest['folds']} |")
        if kind == "CAD":
            n = inp["triangles"]
            cad_in += inp["f30"] * n
            cad_out += ours["f30"] * n
            cad_cgal += best["f30"] * n
    md += ["", f"Across these CAD parts the triangles under 30 degrees number {cad_in:.0f} in the input, {cad_out:.0f} "
           f"after ours and {cad_cgal:.0f} after CGAL's best by alpha.", ""]
    md += ["### CAD parts before and after", "",
           "Input, ours with the defaults, CGAL's angle smoothing with sharp edges constrained.", ""]
    for name in CAD_RENDERS:
        md.append(" ".join(f"![{name} {k}](figures/cad-{name}-{i}-{k}.png)"
                           for i, k in ((0, "input"), (1, "hybrid"), (2, "cgal-angle"))))
        md.append("")
    return md


def main():
    results, doc = sys.argv[1], sys.argv[2]
    figs = os.path.join(doc, "figures")
    os.makedirs(figs, exist_ok=True)
    runs = load(results)
    md = ["# Results", "",
          "Generated by `benchmarks/run` (which builds the project, runs `build/renka-harness`, renders the meshes",
          "with `build/renka-render` and calls `benchmarks/make_report.py`); every number below comes from that",
          "one run on this machine (2 cores). Measures as in the seed's section 3: nit iterations, q smallest",
          "radius ratio, alpha smallest and gamma largest angle (degrees), sigma the relative standard deviation",
          "of area times density (percent), h the Hausdorff distance to the input in percent of the bounding-box",
          "diagonal (CGAL's sampled approximation), dV the relative volume change. *seed settings*: the seed's",
          "exact rules (plain structure tensor, no guards, the seed's flip bypass, global step cap); *defaults*: the",
          "project's, which keep the input's shape: features held, vertices on the input surface (see README). Peers: CGAL 5.5's smoothers with sharp edges from `detect_sharp_edges` at 60",
          "degrees. *chosen*: the iteration count, up to the data set's bound, with the best alpha, as the seed",
          "chooses it (the defaults choose it themselves: they return the best iterate); *fixed*: 30 iterations.",
          "The meshes elephant-1336 and fandisk-3049 are CGAL's elephant.off and fandisk.off decimated to the seed's",
          "vertex counts with `Surface_mesh_simplification` (the seed's own files are AIM@SHAPE's; they differ, so",
          "its columns are for orientation only).", ""]

    def row(r):
        dv = r.get("volume_change")
        return (f"| {r['method']} | {r['settings']} | {r['nit']} | {f(r['q'], 2)} | {f(r['alpha'])} | {f(r['gamma'])} "
                f"| {f(r['sigma'])} | {f(r['h'], 2)} | {'' if dv is None else f'{dv:.1e}'} | {f(r['seconds'], 3)} |")

    for name, table in SEED_TABLE.items():
        md += [f"## {name} (seed Table {table})", "",
               "| method | settings | nit | q | alpha | gamma | sigma | h | dV | s |", "|---|---|---|---|---|---|---|---|---|---|"]
        inp = one(runs, input=name, method="Laplacian", settings="seed", count="fixed")
        for method in OURS:
            for settings in ("input", "seed", "defaults"):
                r = one(runs, input=name, method=method, settings=settings, count="chosen")
                if r:
                    md.append(row(r))
        for method in PEERS:
            r = one(runs, input=name, method=method, count="chosen")
            if r:
                md.append(row(r))
        md += ["", "The seed's figures for its own data set:", "", "| method | nit | q | alpha | gamma | sigma | h |",
               "|---|---|---|---|---|---|---|"]
        for method, v in SEED[name].items():
            md.append(f"| {method} | " + " | ".join(f(x, 2) if isinstance(x, float) else f(x) for x in v) + " |")
        md.append("")

    md += shape_table(runs)
    others = sorted({r["input"] for r in runs if r["count"] != "timing" and
                     one(runs, input=r["input"], method="Laplacian", settings="defaults", count="chosen")} - set(SEED_TABLE))
    md += ["## More meshes: smallest angle / h, chosen iteration count", "",
           "| method | settings | " + " | ".join(others) + " |", "|---|---|" + "---|" * len(others)]
    for method in OURS + PEERS:
        for settings in ("input", "seed", "defaults", "CGAL"):
            cells = []
            for name in others:
                r = one(runs, input=name, method=method, settings=settings, count="chosen")
                cells.append(f"{r['alpha']:.1f} / {r['h']:.2f}" if r else "")
            if any(cells):
                md.append(f"| {method} | {settings} | " + " | ".join(cells) + " |")
    md.append("")
    md += ["## Fixed count (30 iterations; hybrid 30 + 5): smallest angle", "",
           "| method | settings | " + " | ".join(list(SEED_TABLE) + others) + " |",
           "|---|---|" + "---|" * (len(SEED_TABLE) + len(others))]
    for method in OURS + PEERS:
        for settings in ("input", "seed", "defaults", "CGAL"):
            cells = []
            for name in list(SEED_TABLE) + others:
                r = one(runs, input=name, method=method, settings=settings, count="fixed")
                cells.append(f"{r['alpha']:.1f}" if r else "")
            if any(cells):
                md.append(f"| {method} | {settings} | " + " | ".join(cells) + " |")
    md.append("")

    # seed Tables 6-7: per iteration on the elephant
    for method, table in (("Uniform area", 6), ("Angle-based", 7)):
        r = one(runs, input="elephant-1336", method=method, settings="seed", count="fixed")
        if not r:
            continue
        md += [f"## {method} on elephant-1336, per iteration, seed settings (seed Table {table})", "",
               "| nit | alpha | gamma | sigma | corners | creases | flips |", "|---|---|---|---|---|---|---|"]
        for k, h in enumerate(r["history"][:20]):
            md.append(f"| {k + 1} | {h['alpha']:.2f} | {h['gamma']:.2f} | {h['sigma']:.2f} | {h['corners']} | "
                      f"{h['creases']} | {h['flips']} |")
        md.append("")

    md += ["## Time profile: fandisk-3049, 30 iterations, seed settings (seed Table 8)", "",
           "| method | density s | flips s | smoothing s | total s | seed: flips / smoothing / total (Matlab s) |",
           "|---|---|---|---|---|---|"]
    for method in OURS[1:]:
        r = one(runs, input="fandisk-3049", method=method, settings="seed", count="fixed")
        if r:
            p = r["profile"]
            sp = SEED_PROFILE.get(method)
            md.append(f"| {method} | {p['density']:.3f} | {p['flips']:.3f} | {p['smoothing']:.3f} | {p['total']:.3f} | "
                      + (" / ".join(str(x) for x in sp) if sp else "") + " |")
    md += ["", "## Large random spheres: uniform area, seconds per iteration (seed: section 3, timing paragraph)", "",
           "| mesh | seed settings | defaults | seed (Matlab, 3.7 GHz) |", "|---|---|---|---|"]
    for name, seed_s in SEED_TIMING.items():
        a = one(runs, input=name, settings="seed", count="timing")
        b = one(runs, input=name, settings="defaults", count="timing")
        if a and b:
            md.append(f"| {name} | {a['seconds'] / a['nit']:.3f} | {b['seconds'] / b['nit']:.3f} | {seed_s} |")
    md += ["", "At 100K and 1M vertices, on one and two threads, beside CGAL's `tangential_relaxation`:",
           "[scale.md](scale.md) (`SCALE_DOC=doc/scale.md bash benchmarks/scale.sh`).", "",
           "Reading and writing the 1M sphere's files: [io.md](io.md) (`IO_DOC=doc/io.md bash benchmarks/io.sh`).", ""]

    # convergence plots on the elephant (seed Figures 8-9), ours and the peers
    colours = ["#d62728", "#1f77b4", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b", "#17becf", "#7f7f7f"]
    for key, label, fig in (("alpha", "smallest angle (degrees)", "convergence-alpha.png"),
                            ("gamma", "largest angle (degrees)", "convergence-gamma.png"),
                            ("sigma", "sigma (percent)", "convergence-sigma.png")):
        series = []
        for i, (method, settings) in enumerate([("Uniform area", "seed"), ("Angle-based", "seed"),
                                                ("Uniform area", "defaults"), ("Angle-based", "defaults")]):
            r = one(runs, input="elephant-1336", method=method, settings=settings, count="fixed")
            if r:
                series.append((f"{method} ({settings})", colours[i], "" if settings == "seed" else "6,3",
                               [h[key] for h in r["history"]]))
        for j, method in enumerate(PEERS):
            r = one(runs, input="elephant-1336", method=method, count="fixed")
            if r:
                series.append((method.replace("CGAL ", "CGAL: "), colours[4 + j], "2,2", [h[key] for h in r["history"]]))
        svg_plot(series, f"elephant-1336: {label}", label, os.path.join(figs, fig))

    md += ["## Convergence (seed Figures 8-9)", "",
           "Per-iteration quality on elephant-1336: ours with the seed's settings (solid) and the defaults (dashed;",
           "the history shows every iterate, the returned mesh is the best one), CGAL's smoothers dotted.", "",
           "![smallest angle](figures/convergence-alpha.png)", "", "![largest angle](figures/convergence-gamma.png)", "",
           "![sigma](figures/convergence-sigma.png)", ""]

    sheets = contact_sheets(os.path.join(results, "renders"), figs)
    if sheets:
        md += ["## Every method on the seed's data sets", "",
               "Contact sheets of `build/renka-render` images: the input, each of our methods with the seed's settings",
               "and with the defaults (chosen iteration counts, as in the tables), and CGAL's smoothers.", ""]
        for x in sheets:
            md += [f"![{x[6:-4]}](figures/{x})", ""]

    renders = sorted(x for x in os.listdir(figs) if x.startswith("render-"))
    if renders:
        md += ["## Meshes before and after (seed Figures 1-7)", "",
               "Flat-shaded renders by `build/renka-render` (no display needed), one fixed view per mesh; corners red",
               "and creases green as in the seed's Figure 7; *quality* colours each triangle by its smallest angle",
               "(red 0, yellow 30, green 60 degrees).", ""]
        for x in renders:
            md += [f"![{x[7:-4]}](figures/{x})", ""]
    with open(os.path.join(doc, "results.md"), "w") as fh:
        fh.write("\n".join(md) + "\n")


if __name__ == "__main__":
    main()
