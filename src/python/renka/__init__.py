"""Renka's two simple methods for improving a triangle mesh surface, on NumPy arrays.

    import numpy as np, renka
    v, f, report = renka.smooth(vertices, faces)       # float64 (n, 3), int (m, 3)
    print(report["input"]["alpha_min"], "->", report["output"]["alpha_min"])

Every function takes the vertices as an (n, 3) array of float64 (or float32) and
the faces as an (m, 3) array of integers (0-based, counter-clockwise seen from
outside), and returns new arrays: the inputs are never changed. Bad arrays or
options raise ValueError; a bad mesh (non-manifold, NaN, a repeated vertex, an
index out of range) raises renka.InvalidInput, a ValueError that names the fault.
The work runs without the GIL. The signatures and their defaults are in
renka/__init__.pyi and doc/python.md.
"""
from ._renka import (InvalidInput, __version__, categorize, curvature_density, feature_size_density, hausdorff,
                     quality, smooth)

__all__ = ["InvalidInput", "__version__", "categorize", "curvature_density", "feature_size_density", "hausdorff",
           "quality", "smooth"]
