"""Hostile and careless input, generated: the CLI's argument lists (in-process through
``armplan.cli.main``), scene documents mutated field by field, and the public API's
constructors. The property everywhere: a result, or an :class:`~armplan.ArmplanError` with a
one-line message; never another exception, a traceback, a RuntimeWarning, a signal or a
hang.

The deterministic profile (``make test``) tries a few hundred inputs per entry point in
seconds; ``make fuzz`` sets ``ARMPLAN_FUZZ_EXAMPLES`` for the long profile and prints how many
inputs each entry point tried and how they ended (``ARMPLAN_FUZZ_REPORT``, JSON).
"""

from __future__ import annotations

import copy
import json
import os
import shutil
import signal
from collections import Counter
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any
from xml.sax.saxutils import quoteattr

import numpy as np
import pytest
import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import armplan
from armplan import ArmplanError, Pose
from armplan.cli import INTERNAL_ERROR, build_parser, main
from armplan.collision.scene import parse_scene

ROOT = Path(__file__).resolve().parents[1]
EXAMPLES = int(os.environ.get("ARMPLAN_FUZZ_EXAMPLES", "0")) or None
TALLY: dict[str, Counter] = {}
SCENES = ("point.yaml", "five_obstacles.yaml", "irb120_pick.yaml")
HANG_S = 60  # [s] one input running longer than this is a hang


def _settings(default: int) -> Any:
    return settings(
        max_examples=EXAMPLES or default,
        deadline=None,
        derandomize=EXAMPLES is None,
        suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture],
    )


def _count(entry: str, outcome: str) -> None:
    TALLY.setdefault(entry, Counter())[outcome] += 1


@pytest.fixture(scope="module", autouse=True)
def _report() -> Iterator[None]:
    yield
    path = os.environ.get("ARMPLAN_FUZZ_REPORT")
    if path and TALLY:
        Path(path).write_text(json.dumps({k: dict(v) for k, v in TALLY.items()}, indent=2))
    if EXAMPLES:
        for entry, counts in TALLY.items():
            print(f"\nfuzz {entry}: {sum(counts.values())} inputs, {dict(counts)}")


class Hang(BaseException):
    """An input ran too long: a BaseException, so no ``except OSError`` or ``except
    Exception`` in the code under test can turn it into an ordinary error (TimeoutError is
    an OSError, which the CLI reports as exit 2)."""


@contextmanager
def _time_limit(seconds: int) -> Iterator[None]:
    def hang(*_: Any) -> None:
        raise Hang(f"an input ran longer than {seconds} s")

    old = signal.signal(signal.SIGALRM, hang)
    signal.alarm(seconds)
    try:
        yield
    finally:
        signal.alarm(0)
        signal.signal(signal.SIGALRM, old)


def _one_line(exc: BaseException) -> None:
    message = str(exc)
    assert message and "\n" not in message and "Traceback" not in message, repr(message)


# hostile values of every type, for scene fields and API arguments
HOSTILE = (
    st.sampled_from(
        [
            None,
            True,
            False,
            0,
            -1,
            -5,
            1.5,
            1e-300,
            1e300,
            float("nan"),
            float("inf"),
            -float("inf"),
            "",
            "a",
            "no",
            "0",
            "x" * 300,
            [],
            [1],
            [1, "a"],
            [1, 2],
            [0.1, 0.1, 0.1],
            [[1, 2]],
            [None],
            [float("nan")] * 3,
            {},
            {"a": 1},
            {"position": [0, 0, 0]},
        ]
    )
    | st.floats(allow_nan=True, allow_infinity=True)
    | st.integers(-(10**20), 10**20)
)


def _paths(node: Any, prefix: tuple = ()) -> list[tuple]:
    """Every path into a parsed document (keys and list indices)."""
    out = [prefix]
    if isinstance(node, dict):
        for key, value in node.items():
            out += _paths(value, (*prefix, key))
    elif isinstance(node, list):
        for i, value in enumerate(node):
            out += _paths(value, (*prefix, i))
    return out


def _mutate(doc: Any, path: tuple, kind: str, value: Any) -> Any:
    doc = copy.deepcopy(doc)
    if not path:
        return value if kind == "replace" else doc
    parent = doc
    for key in path[:-1]:
        parent = parent[key]
    last = path[-1]
    if kind == "replace":
        parent[last] = value
    elif kind == "delete":
        del parent[last]
    elif kind == "unknown" and isinstance(parent, dict):
        parent[f"{last}_typo"] = value
    return doc


@pytest.mark.filterwarnings("error::RuntimeWarning")
@pytest.mark.parametrize("name", SCENES)
def test_mutated_scenes_load_or_fail_in_one_line(name):
    """Each example scene with one field replaced (by a value of any type), deleted, or
    joined by a misspelt key: parse_scene gives a scene or a one-line ArmplanError."""
    base = yaml.safe_load((ROOT / "examples" / "scenes" / name).read_text())
    paths = _paths(base)

    @_settings(120)
    @given(
        path=st.sampled_from(paths),
        kind=st.sampled_from(["replace", "delete", "unknown"]),
        value=HOSTILE,
    )
    def check(path: tuple, kind: str, value: Any) -> None:
        doc = _mutate(base, path, kind, value)
        try:
            with _time_limit(HANG_S):
                parse_scene(doc, name, ROOT / "examples" / "scenes")
            _count("scene", "loaded")
        except ArmplanError as exc:
            _one_line(exc)
            _count("scene", type(exc).__name__)

    check()


# a URDF with a mimic joint, its master, multiplier and offset hostile
MIMIC_URDF = """<robot name="m"><link name="a"/><link name="b"/><link name="c"/>
  <joint name="j1" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/>
    <limit lower="-2" upper="2" effort="1" velocity="1"/></joint>
  <joint name="j2" type="revolute"><parent link="b"/><child link="c"/><axis xyz="0 1 0"/>
    <origin xyz="0.3 0 0"/><limit lower="-1" upper="1" effort="1" velocity="1"/>
    <mimic joint={master} multiplier={multiplier} offset={offset}/></joint>
</robot>"""


def _mimic_robot(a: Any, b: Any) -> None:
    """Load MIMIC_URDF with ``a`` as the master (a string) or the offset (else), ``b`` as
    the multiplier, and use it."""
    master, offset = (a, 0) if isinstance(a, str) else ("j1", a)
    xml = MIMIC_URDF.format(
        master=quoteattr(str(master)), multiplier=quoteattr(str(b)), offset=quoteattr(str(offset))
    )
    robot = armplan.load_robot(xml)
    q = robot.random_configuration(0)
    robot.fk(q)
    robot.jacobian(q)
    robot.fk_batch(q[None])


# the public API's constructors and entry points, each given hostile arguments
def _api_calls() -> dict[str, Any]:
    from armplan.collision import obstacles as ob
    from armplan.cspace.grid import CGrid

    robot = armplan.load_robot("irb120")
    home = robot.fk(np.zeros(6))
    return {
        "Box": lambda a, b: ob.Box(size=a, name=b).parts(),
        "Sphere": lambda a, b: ob.Sphere(radius=a, name=b).parts(),
        "Cylinder": lambda a, b: ob.Cylinder(radius=a, length=b).parts(),
        "Capsule": lambda a, b: ob.Capsule(radius=a, length=b).parts(),
        "Point": lambda a, b: ob.Point(position=a, name=b).parts(),
        "Segment": lambda a, b: ob.Segment(points=a, name=b).parts(),
        "Polygon": lambda a, b: ob.Polygon(vertices=a, height=b).parts(),
        "ConvexMesh": lambda a, b: ob.ConvexMesh(vertices=a, name=b).parts(),
        "CGrid": lambda a, b: CGrid(resolution_deg=1.0, lower=a, upper=b),
        "load_robot": lambda a, b: armplan.load_robot(a),
        "mimic joint": _mimic_robot,
        "Pose.from_quaternion": lambda a, b: Pose.from_quaternion(a, b),
        "Pose.from_matrix": lambda a, b: Pose.from_matrix(a),
        "Pose.from_rpy": lambda a, b: Pose.from_rpy(a, b),
        "fk": lambda a, b: robot.fk(a),
        "ik.solve": lambda a, b: armplan.ik.solve(robot, Pose.identity(), "opw", q_current=a),
        "ik.solve seed": lambda a, b: armplan.ik.solve(robot, home, "opw", seed=a),
        "ik.solve option": lambda a, b: armplan.ik.solve(robot, home, "clik", max_iterations=a),
        "nearest": lambda a, b: armplan.ik.solve(robot, robot.fk(np.zeros(6)), "opw").nearest(
            np.zeros(6), max_jump=a
        ),
    }


@pytest.mark.filterwarnings("error::RuntimeWarning")
def test_api_constructors_give_a_result_or_an_armplan_error():
    calls = _api_calls()

    @_settings(400)
    @given(name=st.sampled_from(sorted(calls)), a=HOSTILE, b=HOSTILE)
    def check(name: str, a: Any, b: Any) -> None:
        try:
            with _time_limit(HANG_S):
                calls[name](a, b)
            _count("api", "result")
        except ArmplanError as exc:
            _one_line(exc)
            _count("api", type(exc).__name__)

    check()


# the CLI: argument lists built from each command's own options, their values hostile
FAST_COMMANDS = ("robots", "fk", "ik", "cspace", "plan", "plan-pose")
TOKENS = [
    "0",
    "1",
    "-1",
    "2",
    "0.5",
    "45",
    "1e-300",
    "1e300",
    "nan",
    "inf",
    "-inf",
    "abc",
    "",
    "--",
    "x" * 200,
    "irb120",
    "planar2r",
    "ur5",
    "tool0",
    "sir",
    "opw",
    "clik",
    "astar",
    "RRTConnect",
    "LOS",
    "point.yaml",
    "irb120_pick.yaml",
    "q1",
    "pick",
    "out.json",
    "out.png",
    "folder",
    "missing/x.json",
    "position",
    "xy",
    "range=0.5",
    "kappa=abc",
]
# values that would run for as long as asked: a user's choice, not a hang to find here
LONG = {"--time": ["0.2", "0", "-1", "nan", "abc"], "--resolution": ["5", "10", "0", "-1", "abc"]}


def _options() -> dict[str, list[tuple[str, int]]]:
    """Each fast command's options and how many values each takes (nargs or 1; 0 for flags)."""
    parser = build_parser()
    sub = next(a for a in parser._actions if a.__class__.__name__ == "_SubParsersAction")
    out: dict[str, list[tuple[str, int]]] = {}
    for command in FAST_COMMANDS:
        options = []
        for action in sub.choices[command]._actions:
            if not action.option_strings or action.dest == "help":
                continue
            n = action.nargs
            count = 0 if n == 0 else (n if isinstance(n, int) else 1)
            options.append((action.option_strings[-1], count))
        out[command] = options
    return out


# one valid command line per command, mutated: values replaced by hostile tokens, options
# dropped or added (so most inputs get past argparse into the command itself)
TEMPLATES = {
    "robots": ["robots"],
    "fk": ["fk", "--q", "0", "0.1", "0", "0", "0", "0"],
    "ik": ["ik", "--position", "0.3", "0", "0.5", "--rpy", "0", "90", "0", "--degrees"],
    "cspace": ["cspace", "--scene", "point.yaml", "--resolution", "5"],
    "plan": [
        "plan",
        "--scene",
        "point.yaml",
        "--query",
        "q1",
        "--planner",
        "astar",
        "--time",
        "0.2",
    ],
    "plan-pose": (
        [
            "plan-pose",
            "--scene",
            "point.yaml",
            "--goal-position",
            "1.2",
            "0.5",
            "--planner",
            "astar",
            "--time",
            "0.2",
        ]
    ),
}


@st.composite
def _argv(draw: Any, options: dict[str, list[tuple[str, int]]]) -> list[str]:
    command = draw(st.sampled_from(FAST_COMMANDS))
    argv = list(TEMPLATES[command])
    values = [i for i, token in enumerate(argv) if i > 0 and not token.startswith("--")]
    replaced = st.lists(st.sampled_from(values), max_size=2, unique=True) if values else st.just([])
    for i in draw(replaced):
        option = next(t for t in reversed(argv[:i]) if t.startswith("--"))
        argv[i] = draw(st.sampled_from(LONG.get(option, TOKENS)))
    flags = [i for i, token in enumerate(argv) if token.startswith("--")]
    if flags and draw(st.booleans()):  # drop one option with its values
        i = draw(st.sampled_from(flags))
        j = next((k for k in range(i + 1, len(argv)) if argv[k].startswith("--")), len(argv))
        del argv[i:j]
    for option, count in draw(st.lists(st.sampled_from(options[command]), max_size=3)):
        argv.append(option)
        k = draw(st.sampled_from([count, count, max(count - 1, 0), count + 1]))
        argv += [draw(st.sampled_from(LONG.get(option, TOKENS))) for _ in range(k)]
    return argv


@pytest.mark.filterwarnings("error::RuntimeWarning")
def test_cli_argument_lists_end_in_a_result_or_one_line(tmp_path, monkeypatch, capsys):
    """Commands with their own options in random order and number, the values hostile, run in
    a scratch folder: exit 0/1 (done, not solved) or 2 with one ``armplan: error:`` line;
    never the internal-error status 3, another exception, or a hang."""
    for name in ("point.yaml", "irb120_pick.yaml"):
        shutil.copy(ROOT / "examples" / "scenes" / name, tmp_path / name)
    (tmp_path / "folder").mkdir()
    monkeypatch.chdir(tmp_path)
    options = _options()

    @_settings(300)
    @given(argv=_argv(options))
    def check(argv: list[str]) -> None:
        try:
            with _time_limit(HANG_S):
                code = main(argv)
        except SystemExit as exc:  # argparse: usage errors (2) and --help (0)
            code = exc.code
        captured = capsys.readouterr()
        assert code != INTERNAL_ERROR, (argv, captured.err)
        assert code in (0, 1, 2), (argv, code, captured.err)
        if code == 2:
            lines = [line for line in captured.err.splitlines() if line.strip()]
            assert len(lines) == 1 and lines[0].startswith("armplan: error:"), (argv, lines)
        _count("cli", f"exit {code}")

    check()
