"""Type hints and documentation of the module renka (doc/python.md has an example)."""
from typing import Any, Literal, Optional, Tuple

import numpy as np
import numpy.typing as npt

__version__: str

Method = Literal["laplacian", "sodt", "angle", "area", "hybrid", "curvature", "feature-size"]
FeatureDetection = Literal["sharp_edges", "shape_weighted", "structure_tensor"]
FlipGuard = Literal["dihedral", "seed"]

class InvalidInput(ValueError):
    """A mesh the library cannot smooth: non-manifold, a face repeating a vertex, an index
    out of range, a coordinate that is not finite, no faces. The message names the fault."""

def smooth(
    vertices: npt.ArrayLike,
    faces: npt.ArrayLike,
    *,
    method: Method = "hybrid",
    iterations: Optional[int] = None,
    angle_iterations: Optional[int] = None,
    lift_iterations: Optional[int] = None,
    stall_iterations: int = 8,
    sweeps_per_iteration: int = 2,
    max_step: float = 0.05,
    convergence_tolerance: float = 0.005,
    feature_epsilon: float = 2.0,
    feature_eta: float = 2.0,
    feature_detection: FeatureDetection = "sharp_edges",
    sharp_angle: float = 60.0,
    do_project: bool = True,
    preserve_volume: bool = False,
    use_delaunay_flips: bool = True,
    protect_smallest_angle: bool = True,
    local_step_cap: bool = True,
    use_safety_constraints: bool = True,
    flip_guard: FlipGuard = "dihedral",
    flip_dihedral_bound: float = 28.0,
    density_bounds: Optional[Tuple[float, float]] = None,
    seed_settings: bool = False,
    constrained_vertices: Optional[npt.ArrayLike] = None,
    constrained_edges: Optional[npt.ArrayLike] = None,
    vertex_density: Optional[npt.ArrayLike] = None,
    threads: int = 1,
    hausdorff: bool = False,
) -> Tuple[npt.NDArray[np.float64], npt.NDArray[np.int64], dict[str, Any]]:
    """Improves the triangles of the mesh without changing its shape (Renka::smooth_mesh).

    Returns (vertices, faces, report): the new float64 (n, 3) positions, in the input's
    vertex order; the int64 (m, 3) faces after the edge flips, in the input's face order;
    and the report, a dict with the keys of ``renka-smooth --report`` (``input_file`` and
    ``output_file`` are None; ``output["hausdorff_percent"]`` and
    ``output["hausdorff_input_percent"]`` are None unless ``hausdorff=True``, which
    measures them). The int keywords take ints (a numpy integer too): a bool, float or
    str raises TypeError, an int beyond C's int ValueError, naming the keyword.

    The options are the library's named parameters, with its defaults (README, "Named
    parameters"): ``method`` as ``renka-smooth --method``; ``iterations`` bounds the outer
    iterations of the main phase (None: 30; 0: nothing is done); ``angle_iterations`` and
    ``lift_iterations`` default by method (None); ``density_bounds`` clamps the densities of
    ``curvature`` and ``feature-size``; ``seed_settings`` gives the seed paper's exact rules.
    ``constrained_vertices`` (indices, or a boolean mask of one entry per vertex) stay put;
    ``constrained_edges`` ((k, 2) vertex index pairs, each an edge of the mesh) are features:
    they never flip, a vertex on two of them slides along their polyline, one on one or on
    three or more stays. ``vertex_density`` (one positive float per vertex) gives fixed
    densities for the density methods (``curvature``, ``feature-size``), which then grade the
    mesh by them instead of their own: a triangle's weight is the mean of its vertices'. ``threads``: 1 sweeps in storage order, N > 1 or 0 (all
    cores) runs multicolour sweeps, and measures h's two directions at once.
    """

def quality(vertices: npt.ArrayLike, faces: npt.ArrayLike) -> dict[str, Any]:
    """The seed's measures of the mesh: q_min, q_mean (radius ratios), alpha_min and gamma_max
    (degrees), sigma (area spread, percent), triangles, degenerate."""

def hausdorff(vertices1: npt.ArrayLike, faces1: npt.ArrayLike, vertices2: npt.ArrayLike,
              faces2: npt.ArrayLike) -> float:
    """Symmetric Hausdorff distance between the two surfaces, in percent of the bounding-box
    diagonal of the second (the report's h): deterministic, to within about 1/1000 of it."""

def curvature_density(vertices: npt.ArrayLike, faces: npt.ArrayLike, *,
                      density_bounds: Optional[Tuple[float, float]] = None) -> npt.NDArray[np.float64]:
    """The largest normal curvature at each vertex (seed 2.4), clamped to density_bounds
    (default: 1e-5 over the bounding-box diagonal, no upper bound)."""

def feature_size_density(vertices: npt.ArrayLike, faces: npt.ArrayLike, *,
                         density_bounds: Optional[Tuple[float, float]] = None) -> npt.NDArray[np.float64]:
    """1 / LFS^2 at each vertex, LFS the distance to the nearer pole of CGAL's 3D Delaunay
    triangulation of the vertices, clamped to density_bounds (default: 1 over the squared
    bounding-box diagonal, no upper bound)."""

def categorize(vertices: npt.ArrayLike, faces: npt.ArrayLike, *,
               feature_detection: FeatureDetection = "sharp_edges", sharp_angle: float = 60.0,
               feature_epsilon: float = 2.0, feature_eta: float = 2.0,
               constrained_vertices: Optional[npt.ArrayLike] = None,
               constrained_edges: Optional[npt.ArrayLike] = None) -> npt.NDArray[np.uint8]:
    """Each vertex's category as smooth() sees it before any move: 0 smooth, 1 crease,
    2 corner, 3 fixed (border, isolated or constrained)."""
