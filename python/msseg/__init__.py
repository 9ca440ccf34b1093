"""Feature-sensitive mesh segmentation with mean shift (Yamauchi et al., SMI 2005) over NumPy
arrays: the C++ library msseg through its extension msseg._msseg (doc/manual.md, section
Python). Every function has one return type; a dict passed as ``statistics=`` is filled with
the run's statistics."""
from ._msseg import (
    __version__,
    atlas,
    atlas_metrics,
    evaluate,
    mean_shift_face_normals,
    read_mesh,
    segment_mesh,
    smooth_mesh,
)

__all__ = [
    "__version__",
    "atlas",
    "atlas_metrics",
    "evaluate",
    "mean_shift_face_normals",
    "read_mesh",
    "segment_mesh",
    "smooth_mesh",
]
