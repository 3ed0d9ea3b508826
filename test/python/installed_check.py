"""Run by test/examples.cmake with PYTHONPATH the installed folder: renka comes from there and works."""
import sys

import numpy as np

import renka

assert renka.__file__.startswith(sys.argv[1]), renka.__file__
v = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1.0]])
f = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])
out_v, out_f, report = renka.smooth(v, f)
assert np.array_equal(out_v, v)  # a tetrahedron is left alone
print("installed renka %s from %s: tetrahedron alpha_min %.1f" % (renka.__version__, renka.__file__,
                                                                   report["output"]["alpha_min"]))
