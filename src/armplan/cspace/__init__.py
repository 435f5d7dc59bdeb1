"""Configuration spaces: the explicit (analytic) C-space of a planar 2R arm, the sampled one,
and the grid they share."""

from .analytic import AnalyticCSpace, analytic_cspace, build_analytic, point_curve, segment_boundary
from .grid import CGrid
from .morphology import close, dilate, erode, label
from .sampled import sampled_cspace
from .scene_cspace import CSpaceResult, build_cspace, planar_lengths

__all__ = [
    "AnalyticCSpace",
    "CGrid",
    "CSpaceResult",
    "analytic_cspace",
    "build_analytic",
    "build_cspace",
    "close",
    "dilate",
    "erode",
    "label",
    "planar_lengths",
    "point_curve",
    "sampled_cspace",
    "segment_boundary",
]
