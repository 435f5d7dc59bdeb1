"""Figures (matplotlib, imported lazily: ``pip install armplan[plot]``)."""

from .cspace import save_cspace_figure
from .ik import plot_ghost_arms, plot_uncertainty, save_ik_figure
from .planning import save_plan_figure

__all__ = [
    "plot_ghost_arms",
    "plot_uncertainty",
    "save_cspace_figure",
    "save_ik_figure",
    "save_plan_figure",
]
