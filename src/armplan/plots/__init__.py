"""Figures (matplotlib, imported lazily: ``pip install armplan[plot]``)."""

from .ik import plot_ghost_arms, plot_uncertainty, save_ik_figure

__all__ = ["plot_ghost_arms", "plot_uncertainty", "save_ik_figure"]
