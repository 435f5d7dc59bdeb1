"""armplan installed from its wheel (not ``-e``) and run from a folder outside the checkout:
the demo and every command's smallest form find what they need (the shipped scenes, URDFs,
the planners and the viewer are package data or packages of the wheel).

The wheel goes into a scratch ``--target`` folder first on ``PYTHONPATH``; the checkout's
editable finder comes after the path finder, so the wheel's copy is the one imported (a test
checks ``armplan.__file__``). The dependencies are the test environment's own."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

from budgets import UNTIMED as UNTIMED_S

# one pytest-xdist worker runs them all (``make test``: --dist loadgroup): one wheel built and
# its kernels compiled once
pytestmark = pytest.mark.xdist_group("wheel")

ROOT = Path(__file__).resolve().parents[1]
PACKAGES = (
    "armplan",
    "armplan.viz",
    "armplan.scenes",
    "armplan.planners",
    "armplan.urdf",
    "armplan.pipeline",
    "armplan.plots",
    "armplan.bench",
)


@pytest.fixture(scope="module")
def installed(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, dict[str, str], Path]:
    root = tmp_path_factory.mktemp("installed")
    pip = [sys.executable, "-m", "pip", "--disable-pip-version-check", "-q"]
    build = [*pip, "wheel", "--no-deps", "-w", str(root / "wheels")]
    subprocess.run([*build, str(ROOT)], check=True, cwd=root, capture_output=True)
    wheel = next((root / "wheels").glob("armplan-*.whl"))
    site = root / "site"
    subprocess.run(
        [*pip, "install", "--no-deps", "--target", str(site), str(wheel)],
        check=True,
        capture_output=True,
    )
    env = {**os.environ, "PYTHONPATH": str(site)}
    work = root / "work"
    work.mkdir()
    return site, env, work


def _run(installed: tuple[Path, dict[str, str], Path], *args: str) -> subprocess.CompletedProcess:
    _, env, work = installed
    return subprocess.run(
        [sys.executable, "-m", "armplan.cli", *args],
        cwd=work,
        env=env,
        capture_output=True,
        text=True,
        timeout=900,
    )


def test_the_wheel_is_what_runs(installed):
    site, env, work = installed
    code = f"import {', '.join(PACKAGES)}; print(armplan.__file__)"
    done = subprocess.run(
        [sys.executable, "-c", code], cwd=work, env=env, capture_output=True, text=True
    )
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip().startswith(str(site)), done.stdout
    assert not (work / "examples").exists()


# a plan must succeed for its command to exit 0: these end on the planner's own termination
UNTIMED = ["--time", str(UNTIMED_S)]
COMMANDS = [
    ["demo", "--out", "demo", *UNTIMED],
    ["robots"],
    ["fk", "--q", "0", "0", "0", "0", "0", "0"],
    ["ik", "--position", "0.3", "0", "0.5", "--rpy", "0", "90", "0", "--degrees"],
    ["cspace", "--scene", "point.yaml", "--resolution", "5"],
    [
        "plan",
        "--scene",
        "examples/scenes/point.yaml",
        "--query",
        "q1",
        "--planner",
        "astar",
        *UNTIMED,
    ],
    ["plan-pose", "--scene", "irb120_pick", "--query", "pick", "--planner", "RRTConnect", *UNTIMED],
    [
        "plan",
        "--scene",
        "examples/scenes/families/irb120/box_00.yaml",
        "--query",
        "box_00",
        *UNTIMED,
    ],
    ["families", "--robot", "irb120", "--family", "box", "--n", "1", "--out", "families"],
    ["view", "--scene", "irb120_pick.yaml", "--query", "pick", "--html", "pick.html", *UNTIMED],
    ["bench", "fk", "--n", "10", "--quiet"],
    ["bench", "ik", "--n", "2", "--solver", "opw", "--quiet"],
    ["bench", "cspace", "--repeats", "1", "--resolutions", "5", "--quiet"],
    [
        "bench",
        "collision",
        "--scenes",
        "irb120_boxes",
        "--n",
        "20",
        "--self-rate-n",
        "20",
        "--repeats",
        "1",
        "--quiet",
    ],
    [
        "bench",
        "plan",
        "--suite",
        "examples/scenes/point.yaml",
        "--planners",
        "astar",
        "--runs",
        "1",
        "--time",
        "1",
        "--out",
        "plan",
        "--quiet",
    ],
    ["bench", "pipeline", "--n", "2", "--seeds", "1", "--quiet"],
]


@pytest.mark.parametrize("args", COMMANDS, ids=lambda a: " ".join(a[:2]))
def test_each_command_runs_from_the_installed_wheel(installed, args):
    done = _run(installed, *args)
    assert done.returncode == 0, (args, done.stderr[-2000:])


def test_the_wheels_first_run_left_its_kernels_cached(installed):
    """The demo (the first command above) compiled the wheel's kernels in processes of their
    own (armplan._compile), into the cache the next process loads."""
    done = _run(installed, "demo", "--out", "demo", *UNTIMED)  # a first run if it is alone
    assert done.returncode == 0, done.stderr[-2000:]
    _, env, work = installed
    ask = "from armplan import _compile; print(_compile.cached())"
    out = subprocess.run(
        [sys.executable, "-c", ask], cwd=work, env=env, capture_output=True, text=True
    )
    assert out.stdout.strip() == "True", out.stderr[-2000:]
