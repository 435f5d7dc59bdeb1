"""armplan's own motion planners (installed as ``armplan.planners``).

The planners themselves (Line-Of-Sight, grid A*) arrive with the planning issue; the package
exists now so the layout and the install mapping are fixed from the start.
"""

__all__: list[str] = []
