"""Tests of the Python module renka (run by CTest: PYTHONPATH holds build/python).

RENKA_SOURCE_DIR names the source tree, RENKA_SMOOTH the tool (for the tests
that compare with it), RENKA_DATA_DIR CGAL's meshes (for those that need them).
"""
import ast
import json
import os
import re
import subprocess
import sys
import tempfile
import threading
import time

import numpy as np
import pytest

import renka

SOURCE = os.environ.get("RENKA_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
SPHERE = os.path.join(SOURCE, "test", "data", "sphere162.off")
TOOL = os.environ.get("RENKA_SMOOTH", "")
DATA = os.environ.get("RENKA_DATA_DIR", "")
sys.path.insert(0, os.path.join(SOURCE, "benchmarks"))
from python_overhead import torus  # noqa: E402  (a jittered torus: bad triangles, no border)


def read_off(path):
    tokens = []
    with open(path) as f:
        for line in f:
            tokens += line.split("#")[0].split()
    assert tokens[0] == "OFF"
    nv, nf = int(tokens[1]), int(tokens[2])
    v = np.array([float(t) for t in tokens[4:4 + 3 * nv]]).reshape(nv, 3)
    rest = [int(t) for t in tokens[4 + 3 * nv:]]
    f = np.array(rest).reshape(nf, 4)
    assert (f[:, 0] == 3).all()
    return v, f[:, 1:]


def write_off(path, v, f):
    with open(path, "w") as out:
        out.write("OFF\n%d %d 0\n" % (len(v), len(f)))
        for p in v:
            out.write("%r %r %r\n" % tuple(float(x) for x in p))
        for t in f:
            out.write("3 %d %d %d\n" % tuple(int(x) for x in t))


def undirected_edges(f):
    e = np.concatenate([f[:, [0, 1]], f[:, [1, 2]], f[:, [2, 0]]])
    return set(map(tuple, np.sort(e, axis=1)))


def normalised_faces(f):
    """Each face from its smallest index, so that two writers' rotations compare."""
    k = np.argmin(f, axis=1)
    return sorted(tuple(int(t[(k[i] + s) % 3]) for s in range(3)) for i, t in enumerate(f))


def test_smooth_round_trip():
    v0, f0 = read_off(SPHERE)
    v_in, f_in = v0.copy(), f0.copy()
    v, f, report = renka.smooth(v_in, f_in)
    # the input arrays are not changed
    assert np.array_equal(v_in, v0) and np.array_equal(f_in, f0)
    assert v.dtype == np.float64 and v.shape == v0.shape
    assert f.dtype == np.int64 and f.shape == f0.shape
    assert np.isfinite(v).all()
    # the same closed surface: every edge in two faces, as many edges as before
    edges = undirected_edges(f)
    assert len(edges) == len(undirected_edges(f0)) == 3 * len(f) // 2
    # no triangle turned over: on this sphere about the origin every normal points out
    n = np.cross(v[f[:, 1]] - v[f[:, 0]], v[f[:, 2]] - v[f[:, 0]])
    assert (np.einsum("ij,ij->i", n, v[f].mean(axis=1)) > 0).all()
    assert report["output"]["alpha_min"] > report["input"]["alpha_min"] + 5
    assert renka.quality(v, f)["alpha_min"] == pytest.approx(report["output"]["alpha_min"], abs=1e-12)
    assert report["output"]["hausdorff_percent"] is None
    assert 0 < renka.hausdorff(v0, f0, v, f) < 1


@pytest.mark.skipif(not TOOL, reason="RENKA_SMOOTH not set")
@pytest.mark.parametrize("options", [[], ["--method", "area", "--iterations", "4"], ["--seed-settings"],
                                     ["--method", "curvature", "--no-flips"]])
def test_same_result_and_report_as_the_tool(options):
    v0, f0 = read_off(SPHERE)
    with tempfile.TemporaryDirectory() as tmp:
        out, rep = os.path.join(tmp, "out.off"), os.path.join(tmp, "r.json")
        subprocess.run([TOOL, SPHERE, out, "--quiet", "--report", rep] + options, check=True)
        tv, tf = read_off(out)
        with open(rep) as f:
            tool_report = json.load(f)
    kwargs = {"hausdorff": True}
    k = 0
    while k < len(options):
        o = options[k]
        if o == "--method":
            kwargs["method"] = options[k + 1]; k += 1
        elif o == "--iterations":
            kwargs["iterations"] = int(options[k + 1]); k += 1
        elif o == "--seed-settings":
            kwargs["seed_settings"] = True
        elif o == "--no-flips":
            kwargs["use_delaunay_flips"] = False
        k += 1
    v, f, report = renka.smooth(v0, f0, **kwargs)
    assert np.array_equal(v, tv)  # to the bit: the tool writes 17 digits
    assert normalised_faces(f) == normalised_faces(tf)

    def same_keys(a, b, where):
        assert type(a) == type(b) or (a is None) or (b is None), where
        if isinstance(a, dict):
            assert sorted(a) == sorted(b), where
            for key in a:
                same_keys(a[key], b[key], where + "." + key)
    # the tool's own steps (reading, the figures, h, writing) are timed in the tool's report only
    tool_steps = tool_report.pop("tool_seconds")
    assert sorted(tool_steps) == ["hausdorff", "quality", "read", "write"]
    assert all(t >= 0 for t in tool_steps.values())
    same_keys(report, tool_report, "report")
    for key in ("seconds", "input_file", "output_file"):
        report.pop(key), tool_report.pop(key)
    assert report == tool_report


def test_int_keywords_are_checked_by_name():
    # a bool, a float or a str is a TypeError, an int beyond C's int a
    # ValueError, each naming the keyword (pybind's own conversion took True
    # for 1 and answered 2**31 with the whole signature and both arrays)
    v, f = read_off(SPHERE)
    for key in ("iterations", "angle_iterations", "lift_iterations", "stall_iterations",
                "sweeps_per_iteration", "threads"):
        for bad in (True, 1.5, "3"):
            with pytest.raises(TypeError, match="^" + key + " must be an int"):
                renka.smooth(v, f, **{key: bad})
        with pytest.raises(ValueError, match="^" + key + " = 2147483648 is beyond"):
            renka.smooth(v, f, **{key: 2**31})
    a, _, _ = renka.smooth(v, f, iterations=np.int64(2), angle_iterations=0, lift_iterations=0)
    b, _, _ = renka.smooth(v, f, iterations=2, angle_iterations=0, lift_iterations=0)
    assert np.array_equal(a, b)


def test_bad_arrays_raise_value_error():
    v, f = read_off(SPHERE)
    cases = [
        (v[:, :2], f, "vertices must be an \\(n, 3\\) array"),
        (v.ravel(), f, "got shape \\(486,\\)"),
        (v, f[:, :2], "faces must be an \\(m, 3\\) array"),
        (v.astype(np.int64), f, "float64"),
        (v.astype(np.complex128), f, "float64"),
        (v, f.astype(np.float64), "integers"),
        (v, np.array([["a", "b", "c"]]), "integers"),
    ]
    for vertices, faces, message in cases:
        with pytest.raises(ValueError, match=message):
            renka.smooth(vertices, faces)
    negative = f.copy()
    negative[5, 1] = -1
    with pytest.raises(ValueError, match="negative"):
        renka.smooth(v, negative)
    with pytest.raises(ValueError, match="unknown method"):
        renka.smooth(v, f, method="nope")
    with pytest.raises(ValueError, match="max_step"):
        renka.smooth(v, f, max_step=0)
    with pytest.raises(ValueError, match="unknown feature_detection"):
        renka.smooth(v, f, feature_detection="edges")
    with pytest.raises(ValueError, match="density_bounds"):
        renka.curvature_density(v, f, density_bounds=(2.0, 1.0))
    with pytest.raises(ValueError, match="min finite"):
        renka.curvature_density(v, f, density_bounds=(float("inf"), float("inf")))
    with pytest.raises(TypeError):
        renka.smooth(v, f, 5)  # options are keywords only


def test_bad_meshes_raise_invalid_input():
    v, f = read_off(SPHERE)
    out_of_range = f.copy()
    out_of_range[7, 2] = len(v)
    nan = v.copy()
    nan[3, 1] = np.nan
    repeated = f.copy()
    repeated[0, 1] = repeated[0, 0]
    duplicate = np.concatenate([f, f[:1]])
    cases = [(v, out_of_range, "face 7 refers to vertex 162 of 162"), (nan, f, "vertex 3 has a coordinate"),
             (v, repeated, "repeats a vertex"), (v, duplicate, "same direction"),
             (v, np.zeros((0, 3), dtype=np.int64), "no faces")]
    for vertices, faces, message in cases:
        for call in (lambda: renka.smooth(vertices, faces), lambda: renka.quality(vertices, faces)):
            with pytest.raises(renka.InvalidInput, match=message):
                call()
    assert issubclass(renka.InvalidInput, ValueError)


def test_any_layout_and_float32_read_as_they_are():
    v, f = read_off(SPHERE)
    v_ref, f_ref, _ = renka.smooth(v, f)
    wide = np.zeros((len(v), 6))
    wide[:, ::2] = v
    for vertices, faces in [(np.asfortranarray(v), np.asfortranarray(f)), (wide[:, ::2], f),
                            (v, f.astype(np.int32)), (v, f.astype(np.uint16))]:
        assert not vertices.flags.c_contiguous or faces.dtype != np.int64
        out_v, out_f, _ = renka.smooth(vertices, faces)
        assert np.array_equal(out_v, v_ref) and np.array_equal(out_f, f_ref)
    v32 = v.astype(np.float32)
    out_v, _, _ = renka.smooth(v32, f)
    ref32, _, _ = renka.smooth(v32.astype(np.float64), f)
    assert np.array_equal(out_v, ref32)


def test_constraints():
    v, f = read_off(SPHERE)
    fixed = np.array([0, 5, 17, 100])
    out_v, _, _ = renka.smooth(v, f, constrained_vertices=fixed)
    assert np.array_equal(out_v[fixed], v[fixed])
    assert not np.array_equal(out_v, v)
    mask = np.zeros(len(v), dtype=bool)
    mask[fixed] = True
    mask_v, _, _ = renka.smooth(v, f, constrained_vertices=mask)
    assert np.array_equal(mask_v, out_v)
    assert (renka.categorize(v, f, constrained_vertices=fixed)[fixed] == 3).all()
    with pytest.raises(ValueError, match="names vertex 162"):
        renka.smooth(v, f, constrained_vertices=[162])
    with pytest.raises(ValueError, match="one entry per vertex"):
        renka.smooth(v, f, constrained_vertices=np.zeros(3, dtype=bool))
    # empty lists (floats of shape (0,) to numpy) constrain nothing
    free_v, free_f, _ = renka.smooth(v, f)
    for none in ({"constrained_vertices": []}, {"constrained_edges": []}, {"constrained_edges": np.zeros((0, 2), int)}):
        got_v, got_f, _ = renka.smooth(v, f, **none)
        assert np.array_equal(got_v, free_v) and np.array_equal(got_f, free_f), none
    assert np.array_equal(renka.categorize(v, f, constrained_vertices=[]), renka.categorize(v, f))
    # constrained edges never flip: those a free run flips away are kept
    tv, tf = torus(30, 15, 0.8)
    _, free_f, _ = renka.smooth(tv, tf)
    flipped = sorted(undirected_edges(tf) - undirected_edges(free_f))
    assert len(flipped) > 20
    edges = np.array(flipped[:20])
    _, out_f, report = renka.smooth(tv, tf, constrained_edges=edges)
    assert report["flips"] > 0
    assert set(map(tuple, edges)) <= undirected_edges(out_f)
    with pytest.raises(ValueError, match="is not an edge"):
        renka.smooth(v, f, constrained_edges=[[0, 0]])


def test_given_densities_are_the_ones_used():
    v, f = torus(30, 15, 0.8)
    one = {"method": "curvature", "iterations": 1, "angle_iterations": 0, "lift_iterations": 0}
    # one iteration of the curvature method weighs by the input's curvature densities
    # (computed in the run's unit frame: the same to rounding)
    own_v, _, _ = renka.smooth(v, f, **one)
    given_v, _, _ = renka.smooth(v, f, vertex_density=renka.curvature_density(v, f), **one)
    assert np.abs(given_v - own_v).max() < 1e-12
    other_v, _, _ = renka.smooth(v, f, vertex_density=np.exp(2 * v[:, 0]), **one)
    assert np.abs(other_v - own_v).max() > 1e-4
    for bad in (v[:-1, 0] + 2, -np.ones(len(v)), np.full(len(v), np.nan), np.ones((len(v), 1))):
        with pytest.raises(ValueError, match="vertex_density"):
            renka.smooth(v, f, vertex_density=bad)
    # densities of another float type are converted, and read from the
    # converted array while it lives (once read from freed memory: refused)
    wide = np.exp(v[:, 0])
    for dtype in (np.float32, ">f8", np.float16):
        got, _, _ = renka.smooth(v, f, vertex_density=wide.astype(dtype), **one)
        same, _, _ = renka.smooth(v, f, vertex_density=wide.astype(dtype).astype(np.float64), **one)
        assert np.array_equal(got, same)


def test_sigma_is_weighted_by_the_densities_used():
    # uniform given densities make the curvature method uniform area: the
    # same result, and the output's sigma the plain one
    v, f = torus(20, 10, 0.8)
    opts = {"iterations": 5, "angle_iterations": 0, "lift_iterations": 0}
    a, b, r1 = renka.smooth(v, f, method="curvature", vertex_density=np.ones(len(v)), **opts)
    c, d, r2 = renka.smooth(v, f, method="area", **opts)
    assert np.array_equal(a, c) and np.array_equal(b, d)
    assert r1["output"]["sigma"] == pytest.approx(renka.quality(a, b)["sigma"], rel=1e-12)
    assert r1["output"]["sigma"] == pytest.approx(r2["output"]["sigma"], rel=1e-12)


def test_ctrl_c_stops_a_long_run():
    # a SIGINT a moment into a run of thousands of iterations: KeyboardInterrupt
    # at the end of the iteration, not when the work is done
    import signal
    v, f = torus(60, 30, 0.8)
    timer = threading.Timer(0.5, lambda: os.kill(os.getpid(), signal.SIGINT))
    start = time.perf_counter()
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        renka.smooth(v, f, method="area", iterations=100000, convergence_tolerance=0, stall_iterations=10**6,
                     angle_iterations=0, lift_iterations=0)
    timer.join()
    assert time.perf_counter() - start < 20


def test_float32_vertices_too_many_to_widen_raise_memory_error():
    # a view of 10^11 float32 rows takes no memory; its float64 copy cannot be
    # made (the failed copy was dereferenced: a segfault)
    f = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])
    v = np.broadcast_to(np.zeros(3, np.float32), (10**11, 3))
    with pytest.raises(MemoryError):
        renka.quality(v, f)


def test_uint64_indices_beyond_int64_are_named():
    # they were cast to negative numbers, and named as such
    v = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], float)
    f = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 2**64 - 1]], np.uint64)
    with pytest.raises(ValueError, match="18446744073709551615, beyond the range of int64"):
        renka.quality(v, f)


def test_switches_take_true_or_false_only():
    # None once meant False for do_project, whose default is True
    v = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], float)
    f = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])
    for bad in (None, 0.5, 2):
        with pytest.raises(TypeError):
            renka.smooth(v, f, do_project=bad, iterations=1)
    for good in (True, np.bool_(False)):
        renka.smooth(v, f, do_project=good, hausdorff=good, iterations=1)


def test_hausdorff_to_a_point_is_infinite():
    v = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], float)
    f = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])
    assert renka.hausdorff(v, f, np.zeros((4, 3)), f) == float("inf")
    assert renka.hausdorff(np.zeros((4, 3)), f, np.zeros((4, 3)), f) == 0.0


def test_categories_and_densities():
    v, f = read_off(SPHERE)
    assert (renka.categorize(v, f) == 0).all()
    radius = np.linalg.norm(v, axis=1).mean()
    k = renka.curvature_density(v, f)
    assert k.shape == (len(v),) and np.isfinite(k).all() and (k > 0).all()
    assert np.median(k) == pytest.approx(1 / radius, rel=0.5)  # a coarse sphere: the estimate runs high
    lfs = renka.feature_size_density(v, f)
    assert lfs.shape == (len(v),) and np.isfinite(lfs).all() and (lfs > 0).all()
    assert renka.curvature_density(v, f, density_bounds=(2.0, 3.0)).min() >= 2.0
    # a box: its 8 corners
    cube_v = np.array([[x, y, z] for x in (0, 1) for y in (0, 1) for z in (0, 1)], dtype=float)
    cube_f = np.array([[0, 2, 6], [0, 6, 4], [1, 5, 7], [1, 7, 3], [0, 1, 3], [0, 3, 2],
                       [4, 6, 7], [4, 7, 5], [0, 4, 5], [0, 5, 1], [2, 3, 7], [2, 7, 6]])
    assert (renka.categorize(cube_v, cube_f) == 2).all()
    out_v, _, _ = renka.smooth(cube_v, cube_f)
    assert np.array_equal(out_v, cube_v)


def test_gil_is_released_during_the_work():
    v, f = torus(300, 100, 0.8)
    ticks = [0]
    running = threading.Event()
    done = threading.Event()

    def count():
        running.set()
        while not done.is_set():
            ticks[0] += 1
            time.sleep(0.001)

    thread = threading.Thread(target=count)
    thread.start()
    running.wait()
    start_ticks, start = ticks[0], time.perf_counter()
    renka.smooth(v, f, iterations=6)
    elapsed, counted = time.perf_counter() - start, ticks[0] - start_ticks
    done.set()
    thread.join()
    assert elapsed > 0.2, elapsed  # long enough to tell
    # with the GIL held the thread could not run at all during the call
    assert counted > 0.2 * elapsed / 0.001, (counted, elapsed)


def test_stub_matches_the_module():
    path = os.path.join(os.path.dirname(renka.__file__), "__init__.pyi")
    with open(path) as f:
        stub = ast.parse(f.read())
    stubbed = {d.name: d for d in stub.body if isinstance(d, ast.FunctionDef)}
    public = {n for n in renka.__all__ if callable(getattr(renka, n)) and not isinstance(getattr(renka, n), type)}
    assert set(stubbed) == public
    for name, d in stubbed.items():
        # pybind11's signature line, e.g. "smooth(vertices: numpy.ndarray, *, method: str = 'hybrid', ...) -> tuple"
        line = getattr(renka, name).__doc__.splitlines()[0]
        line = re.sub(r"numpy\.ndarray\[[^\]]*\]", "numpy.ndarray", line)
        line = line.replace("object", "typing.Any")
        real = ast.parse("def " + line + ": pass").body[0]

        def params(fn):
            a = fn.args
            positional = [(p.arg, None) for p in a.args]
            keywords = [(p.arg, ast.literal_eval(dflt) if dflt is not None else None)
                        for p, dflt in zip(a.kwonlyargs, a.kw_defaults)]
            return positional, keywords
        assert params(d) == params(real), name


def test_documented_example_runs():
    with open(os.path.join(SOURCE, "doc", "python.md")) as f:
        text = f.read()
    blocks = re.findall(r"```python\n(.*?)```", text, re.S)
    assert blocks
    cwd = os.getcwd()
    with tempfile.TemporaryDirectory() as tmp:
        os.chdir(tmp)
        try:
            namespace = {"__name__": "example", "SPHERE": SPHERE}
            exec(compile(blocks[0], "doc/python.md", "exec"), namespace)
        finally:
            os.chdir(cwd)
    assert namespace["report"]["output"]["alpha_min"] > namespace["report"]["input"]["alpha_min"]


@pytest.mark.skipif(not DATA or not os.path.exists(os.path.join(DATA, "fandisk.off")), reason="no CGAL meshes")
def test_cad_part_keeps_its_sharp_edges():
    v, f = read_off(os.path.join(DATA, "fandisk.off"))
    out_v, out_f, report = renka.smooth(v, f, hausdorff=True)
    assert report["output"]["hausdorff_percent"] < 0.5
    assert report["output"]["alpha_min"] >= report["input"]["alpha_min"]
    assert report["corners"] + report["creases"] > 500
