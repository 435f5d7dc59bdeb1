"""Every script in examples/ runs headless and succeeds."""

from __future__ import annotations

import importlib.util
from pathlib import Path

import pytest

from budgets import UNTIMED

EXAMPLES = sorted((Path(__file__).parent.parent / "examples").glob("[0-9][0-9]_*.py"))


def test_there_are_examples():
    assert len(EXAMPLES) >= 2


@pytest.mark.parametrize("path", EXAMPLES, ids=[p.stem for p in EXAMPLES])
def test_example_runs(path: Path, capsys, tmp_path: Path):
    spec = importlib.util.spec_from_file_location(path.stem, path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    args = ["--headless"] + (["--n", "500"] if "batch" in path.stem else [])
    if "--png" in path.read_text():
        args += ["--png", str(tmp_path / "figure.png")]
    if '"--time"' in path.read_text():  # its plans end on the planner's own termination
        args += ["--time", str(UNTIMED)]
    assert module.main(args) == 0
    assert capsys.readouterr().out.strip()
    if "--png" in args:
        assert (tmp_path / "figure.png").stat().st_size > 10_000


def test_example_helpers_compute_the_right_thing():
    spec = importlib.util.spec_from_file_location("ex1", EXAMPLES[0])
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    out = module.fk_ik_round_trip(seed=3)
    assert out["robot"].fk(out["solution"]).isclose(out["pose"])


def test_cspace_example_draws_every_figure_scene(tmp_path: Path, capsys):
    spec = importlib.util.spec_from_file_location(
        "ex5", next(p for p in EXAMPLES if "05" in p.stem)
    )
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    assert module.main(["--all", str(tmp_path), "--resolution", "3"]) == 0
    names = {p.stem for p in tmp_path.glob("*.png")}
    assert names == {"point", "segment", "triangle", "rectangle", "nonconvex", "five_obstacles"}
    assert capsys.readouterr().out.count("IoU 1.0000") == 6
