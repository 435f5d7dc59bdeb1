"""All IK solutions of one IRB 120 pose with the SIR filter, checked against the OPW oracle.

Run:  python examples/03_sir_all_solutions.py [--headless] [--png out/sir.png]

Writes a figure: every solution as a ghost arm, and the filter's uncertainty (fraction of the
joint-space volume still alive) after each level, on a log scale.
"""

from __future__ import annotations

import argparse

import numpy as np

import armplan
from armplan.plots import save_ik_figure


def all_solutions(seed: int = 0) -> dict[str, object]:
    """SIR and OPW solutions of a fixed reachable pose."""
    robot = armplan.load_robot("irb120")
    target = robot.fk(np.deg2rad([60.0, 80.0, -70.0, 120.0, 90.0, -20.0]))
    sir = armplan.ik.solve(robot, target, solver="sir", seed=seed)
    opw = armplan.ik.solve(robot, target, solver="opw")
    return {"robot": robot, "target": target, "sir": sir, "opw": opw}


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--headless", action="store_true", help="no windows (figure to file)")
    parser.add_argument("--png", default="out/03_sir_all_solutions.png")
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args(argv)
    out = all_solutions(args.seed)
    robot, sir, opw = out["robot"], out["sir"], out["opw"]
    print(
        f"SIR: {sir.status}, {len(sir)} solutions in {1e3 * sir.stats.time_s:.1f} ms "
        f"({sir.stats.fk_evaluations} FK evaluations); OPW oracle: {len(opw)} solutions"
    )
    for q, label, pe, re in zip(
        sir.solutions, sir.labels, sir.position_errors, sir.rotation_errors, strict=True
    ):
        deg = ", ".join(f"{v:8.3f}" for v in np.rad2deg(q))
        print(f"  [{deg}] deg  {label:18s} |dp| {pe:.1e} m |dR| {re:.1e} rad")
    for level in sir.levels:
        print(
            f"  level {level.level}: {level.particles:5d} particles, {level.cells_alive:4d} "
            f"cells alive, volume fraction {level.volume_fraction:.2e}"
        )
    missing = [o for o in opw.solutions if np.min(np.abs(sir.solutions - o).max(axis=1)) > 1e-5]
    print(f"oracle solutions missed by SIR: {len(missing)}")
    print(f"figure: {save_ik_figure(robot, sir, args.png)}")
    return 0 if not missing and sir.success else 1


if __name__ == "__main__":
    raise SystemExit(main())
