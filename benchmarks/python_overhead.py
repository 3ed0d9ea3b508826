"""The cost of the Python module's call around the library's own work.

    PYTHONPATH=build/python /usr/bin/python3 benchmarks/python_overhead.py [vertices] [repeats]

Smooths a jittered torus (default 100 000 vertices, 3 repeats) with the
defaults, and prints, for each run, the wall time of renka.smooth, the
library's time for the same run (the report's seconds.total) and the rest as a
percentage of it: reading and checking the arrays, building the Surface_mesh,
the quality before and after, and the arrays and dict returned. Both figures
come from the same call, so a noisy machine moves them together.
"""
import statistics
import sys
import time

import numpy as np

import renka


def torus(n, m, jitter, seed=1):
    rng = np.random.default_rng(seed)
    i, j = np.meshgrid(np.arange(n), np.arange(m), indexing="ij")
    u = 2 * np.pi * (i + jitter * rng.uniform(-0.5, 0.5, i.shape)) / n
    w = 2 * np.pi * (j + jitter * rng.uniform(-0.5, 0.5, j.shape)) / m
    r = 1 + 0.4 * np.cos(w)
    v = np.stack([r * np.cos(u), r * np.sin(u), 0.4 * np.sin(w)], axis=-1).reshape(-1, 3)
    a, b = (i * m + j).ravel(), (((i + 1) % n) * m + j).ravel()
    c, d = (((i + 1) % n) * m + (j + 1) % m).ravel(), (i * m + (j + 1) % m).ravel()
    return v, np.concatenate([np.stack([a, b, c], 1), np.stack([a, c, d], 1)])


def main():
    target = int(sys.argv[1]) if len(sys.argv) > 1 else 100000
    repeats = int(sys.argv[2]) if len(sys.argv) > 2 else 3
    m = max(3, int(round((target / 2.5) ** 0.5)))
    v, f = torus(int(round(target / m)), m, 0.8)
    print("torus of %d vertices, %d triangles; renka %s" % (len(v), len(f), renka.__version__))
    overheads = []
    for k in range(repeats):
        start = time.perf_counter()
        _, _, report = renka.smooth(v, f)
        wall = time.perf_counter() - start
        lib = report["seconds"]["total"]
        overheads.append(100 * (wall - lib) / lib)
        print("run %d: renka.smooth %.3f s, the library %.3f s, overhead %.1f%% (%d iterations)"
              % (k + 1, wall, lib, overheads[-1], report["iterations"]))
    print("median overhead %.1f%% of the library's time" % statistics.median(overheads))


if __name__ == "__main__":
    main()
