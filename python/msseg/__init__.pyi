# Type stubs of the package msseg (the extension msseg._msseg); doc/manual.md, section Python.
# Each function has one return type; a dict given as `statistics` is filled in place.
from typing import Any, Literal, Optional, Sequence, Union

import numpy as np
import numpy.typing as npt

__version__: str

ChartCost = Literal["crease-concavity", "feature", "crease", "mcgim", "auto"]
Seeding = Literal["features", "paper"]
Labels = Union[npt.ArrayLike, Sequence[int]]

def segment_mesh(
    V: npt.ArrayLike,
    F: npt.ArrayLike,
    charts: int = 20,
    *,
    geometric_bandwidth: Optional[float] = None,
    normal_bandwidth: Optional[float] = None,
    chart_cost: Optional[ChartCost] = None,
    random_seed: int = 0,
    literal: bool = False,
    use_mean_shift: bool = True,
    maximum_growth_iterations: int = 100,
    settled_area_share: Optional[float] = None,
    number_of_iterations: int = 50,
    convergence_tolerance: float = 1e-3,
    mode_merge_tolerance: float = 0.5,
    automatic_number_of_charts: bool = False,
    minimum_patch_share: float = 0.1,
    seeding: Optional[Seeding] = None,
    threads: int = 0,
    statistics: Optional[dict[str, Any]] = None,
) -> npt.NDArray[np.int32]:
    """one int32 chart id per row of F."""

def mean_shift_face_normals(
    V: npt.ArrayLike,
    F: npt.ArrayLike,
    *,
    geometric_bandwidth: Optional[float] = None,
    normal_bandwidth: Optional[float] = None,
    number_of_iterations: int = 50,
    convergence_tolerance: float = 1e-3,
    mode_merge_tolerance: float = 0.5,
    literal: bool = False,
    threads: int = 0,
    statistics: Optional[dict[str, Any]] = None,
) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.int32]]:
    """(normals, modes): m x 3 unit filtered normals and an int32 mode id per row of F."""

def smooth_mesh(
    V: npt.ArrayLike,
    F: npt.ArrayLike,
    *,
    geometric_bandwidth: Optional[float] = None,
    normal_bandwidth: Optional[float] = None,
    number_of_iterations: int = 50,
    number_of_fitting_iterations: int = 20,
    convergence_tolerance: float = 1e-3,
    mode_merge_tolerance: float = 0.5,
    literal: bool = False,
    threads: int = 0,
    statistics: Optional[dict[str, Any]] = None,
) -> npt.NDArray[np.float64]:
    """n x 3 new positions, one per row of V."""

def read_mesh(
    path: str,
) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.int64], dict[str, Any]]:
    """(V, F, report) of a repaired OFF, OBJ, PLY or STL file."""

def evaluate(
    V: npt.ArrayLike,
    F: npt.ArrayLike,
    labels: Labels,
    references: Union[Labels, Sequence[Labels]],
) -> dict[str, Any]:
    """the PSB metrics of labels against one or several references."""

def atlas(
    V: npt.ArrayLike,
    F: npt.ArrayLike,
    charts: int = 20,
    *,
    automatic_number_of_charts: bool = False,
    method: Literal["lscm", "arap"] = "lscm",
    maximum_stretch: Optional[float] = None,
    resolution: int = 1024,
    gutter: int = 2,
    random_seed: int = 0,
    threads: int = 0,
    statistics: Optional[dict[str, Any]] = None,
) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.int64], npt.NDArray[np.int32]]:
    """(uv, uv_index, charts): (3 m) x 2 corner UVs, m x 3 OBJ vt numbers, a chart per row."""

def atlas_metrics(
    V: npt.ArrayLike,
    F: npt.ArrayLike,
    uv: npt.ArrayLike,
    charts: Labels,
    *,
    crease_angle: float = 30.0,
) -> dict[str, Any]:
    """the metrics of `msseg atlas --stats` for per-corner UVs."""
