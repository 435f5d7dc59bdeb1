"""Regression tests for the defects of the new-user trial of 2026-12
(``shared/reports/new-user-trial-2026-12.md``), one or more per defect, named by its number."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import pytest

from armplan.cli import main
from armplan.collision import load_scene, parse_scene
from armplan.collision.scene import MAX_SCENE_VALUES, SceneError, expanded_size
from budgets import UNTIMED

P = "type: point, position: [1.4, 0.3]"


def _scene(tmp_path, text: str, name: str = "s.yaml"):
    path = tmp_path / name
    path.write_text(textwrap.dedent(text))
    return path


def _bomb(levels: int) -> str:
    rows = ["&l0 [lol, lol, lol, lol, lol, lol, lol, lol, lol, lol]"]
    rows += [f"&l{i} [{', '.join([f'*l{i - 1}'] * 10)}]" for i in range(1, levels)]
    return "[" + ", ".join(rows) + "]"


@pytest.mark.parametrize("field", ["name", "vertices"])
def test_d1_a_yaml_alias_bomb_is_refused_before_it_is_expanded(tmp_path, field):
    kind = "box, size: [0.1, 0.1, 0.1]" if field == "name" else "polygon"
    path = _scene(
        tmp_path,
        f"robot: {{name: planar2r}}\nobstacles:\n  - {{type: {kind}, {field}: {_bomb(9)}}}\n",
    )
    with pytest.raises(SceneError, match="expands to more than"):
        load_scene(path)


def test_d1_the_expanded_size_counts_shared_parts_each_time():
    shared = list(range(10))
    assert expanded_size([shared, shared]) == 1 + 2 * 11
    assert expanded_size({"a": [1, 2]}) == 1 + 1 + 3
    deep: list = []
    for _ in range(7):
        deep = [deep] * 10
    assert expanded_size(deep) > MAX_SCENE_VALUES
    cycle: list = []
    cycle.append(cycle)
    assert expanded_size(cycle) > MAX_SCENE_VALUES


@pytest.mark.parametrize(
    "lengths", ["abc", "5", "[null, 1]", "[1, 2, 3]", "[1, .inf]", "[true, 1]"]
)
def test_d7_planar_lengths_that_are_not_numbers_are_a_scene_error(tmp_path, lengths):
    path = _scene(tmp_path, f"robot: {{name: planar2r, lengths: {lengths}}}\nobstacles: []\n")
    with pytest.raises(SceneError, match=r"robot.lengths: needs 2 finite numbers"):
        load_scene(path)
    assert main(["plan", "--scene", str(path), "--start", "0", "0", "--goal", "1", "1"]) == 2


def test_d12_position_beside_matrix_is_refused(tmp_path):
    path = _scene(
        tmp_path,
        """\
        robot: {name: irb120}
        obstacles:
          - {type: box, name: b, size: [0.1, 0.1, 0.1], pose: {position: [5, 5, 5],
             matrix: [[1,0,0,0.4],[0,1,0,0],[0,0,1,0.3],[0,0,0,1]]}}
        """,
    )
    with pytest.raises(SceneError, match="give position or matrix, not both"):
        load_scene(path)


def test_d13_a_duplicated_key_is_named(tmp_path):
    top = _scene(
        tmp_path,
        """\
        robot: {name: planar2r}
        obstacles: [{type: point, position: [1.45, 0.35]}]
        obstacles: []
        """,
    )
    with pytest.raises(SceneError, match="duplicated key 'obstacles'"):
        load_scene(top)
    inner = _scene(
        tmp_path,
        f"robot: {{name: planar2r}}\nobstacles: [{{{P}, position: [9, 9]}}]\n",
        "inner.yaml",
    )
    with pytest.raises(SceneError, match="duplicated key 'position'"):
        load_scene(inner)
    as_json = tmp_path / "s.json"
    as_json.write_text('{"robot": {"name": "planar2r"}, "obstacles": [], "obstacles": []}')
    with pytest.raises(SceneError, match="duplicated key 'obstacles'"):
        load_scene(as_json)
    # a merge key is not a duplicate: the explicit name overrides the merged one
    merged = _scene(
        tmp_path,
        """\
        robot: {name: planar2r}
        obstacles: [&b {type: point, position: [1.4, 0.3], name: a}, {<<: *b, name: p}]
        """,
        "merged.yaml",
    )
    assert [o.name for o in load_scene(merged).obstacles] == ["a", "p"]


@pytest.mark.parametrize(
    "obstacle, message",
    [
        ("{type: box, size: [true, 0.2, 0.5]}", r"size: must be numbers"),
        ("{type: box, size: ['0.3', 0.2, 0.5]}", r"size: must be numbers"),
        (f"{{{P}, name: [1, 2]}}", r"name: must be a non-empty string"),
        (f"{{{P}, pose: {{rpy: [0, 0, 1e300]}}}}", r"rpy: needs 3 angles"),
        (f"{{{P}, pose: {{quaternion_wxyz: [1, 0, 0, 0], degrees: true}}}}", "rpy angles only"),
        (f"{{{P}, pose: {{position: null}}}}", r"position: must be numbers"),
    ],
)
def test_d20_d25_lenient_or_cryptic_scene_values_are_named(tmp_path, obstacle, message):
    path = _scene(tmp_path, f"robot: {{name: planar2r}}\nobstacles:\n  - {obstacle}\n")
    with pytest.raises(SceneError, match=message):
        load_scene(path)


def test_d20_duplicate_obstacle_names_are_refused():
    data = {
        "robot": {"name": "planar2r"},
        "obstacles": [
            {"type": "point", "position": [1.4, 0.3], "name": "p"},
            {"type": "point", "position": [1.5, 0.3], "name": "p"},
        ],
    }
    with pytest.raises(
        SceneError, match=r"obstacles\[1\].name: 'p' is also the name of obstacles\[0\]"
    ):
        parse_scene(data)


def test_every_shipped_scene_still_loads():
    from armplan.collision.scene import shipped_scenes

    for name in shipped_scenes():
        assert load_scene(name).robot is not None


def _suite(tmp_path, queries: str) -> Path:
    path = tmp_path / "s.yaml"
    path.write_text(f"robot: {{name: planar2r}}\nobstacles: []\nqueries: {queries}\n")
    return path


def test_d2_a_query_name_cannot_write_outside_out(tmp_path):
    suite = _suite(
        tmp_path,
        "[{name: '../../../../escaped', start: [0, 0], goal: [1, 1]},"
        " {name: 'a b/c', start: [0, 0], goal: [1, 1]}]",
    )
    out = tmp_path / "o"
    code = main(
        ["bench", "plan", "--suite", str(suite), "--planners", "RRTConnect", "--runs", "1",
         "--time", "0.5", "--out", str(out), "--quiet"]
    )  # fmt: skip
    assert code == 0
    written = sorted(p for p in tmp_path.rglob("*") if p.is_file())
    outside = [p for p in written if out not in p.parents and p != suite]
    assert outside == []
    logs = sorted(p.name for p in (out / "logs").iterdir())
    assert len(logs) == 2 and all("/" not in n and not n.startswith(".") for n in logs)
    assert [p for p in (out / "logs").iterdir() if p.is_dir()] == []


def test_d11_d21_a_second_benchmark_into_a_busy_out_is_refused_and_stale_logs_go(tmp_path, capsys):
    from armplan.bench.plan import LOCK_FILE

    suite = _suite(tmp_path, "[{name: q, start: [0, 0], goal: [1, 1]}]")
    out = tmp_path / "o"
    out.mkdir()
    (out / "logs").mkdir()
    (out / "logs" / "old__run.log").write_text("from an earlier run")
    args = ["bench", "plan", "--suite", str(suite), "--planners", "RRTConnect", "--runs", "1",
            "--time", "0.5", "--out", str(out), "--quiet"]  # fmt: skip
    (out / LOCK_FILE).write_text(str(os.getppid()))  # a live process holds it
    assert main(args) == 2
    assert "is in use by another benchmark" in capsys.readouterr().err
    (out / LOCK_FILE).write_text("999999999")  # a process that is gone: taken over
    assert main(args) == 0
    assert not (out / LOCK_FILE).exists()
    assert [p.name for p in (out / "logs").iterdir()] == ["s__q.log"]


@pytest.mark.parametrize("signum, status", [(signal.SIGTERM, 143), (signal.SIGHUP, 129)])
def test_d10_sigterm_and_sighup_keep_the_finished_problems_like_ctrl_c(tmp_path, signum, status):
    """A benchmark stopped by SIGTERM (timeout, CI) or SIGHUP (the terminal closed) reports
    what had finished and writes its summary, as Ctrl-C does, with 128 + the signal."""
    suite = tmp_path / "suite"
    suite.mkdir()
    robot = "robot: {name: point2d, bounds: [[0, 10], [0, 6]]}\n"
    query = "queries: [{name: q, start: [1, 1], goal: [8, 3]}]\n"
    (suite / "s0.yaml").write_text(robot + query)  # solved at once
    # the goal walled in: RRTConnect searches until the untimed limit, so only the signal
    # ends the benchmark (at any load)
    walls = [
        [[7, 2], [9, 2], [9, 2.2], [7, 2.2]],
        [[7, 3.8], [9, 3.8], [9, 4], [7, 4]],
        [[7, 2], [7.2, 2], [7.2, 4], [7, 4]],
        [[8.8, 2], [9, 2], [9, 4], [8.8, 4]],
    ]
    obstacles = ", ".join(f"{{type: polygon, vertices: {w}}}" for w in walls)
    (suite / "s1.yaml").write_text(robot + f"obstacles: [{obstacles}]\n" + query)
    out = tmp_path / "o"
    script = Path(sys.executable).with_name("armplan")
    err = tmp_path / "err"
    with err.open("w") as sink:
        proc = subprocess.Popen(
            [str(script), "bench", "plan", "--suite", str(suite), "--planners", "RRTConnect",
             "--runs", "1", "--time", str(UNTIMED), "--out", str(out)],
            stdout=subprocess.PIPE, stderr=sink, text=True,
        )  # fmt: skip
        while "1/2" not in err.read_text():  # the progress line: one problem kept
            assert proc.poll() is None, err.read_text()
            time.sleep(0.05)
        proc.send_signal(signum)
        try:
            stdout, _ = proc.communicate(timeout=600)
        finally:  # the walled-in search ends only on a signal
            proc.kill()
    stderr = err.read_text()
    assert proc.returncode == status, stderr
    record = json.loads((out / "summary.json").read_text())
    assert record["interrupted"] is True and record["rows"]
    assert "interrupted" in stderr and "Traceback" not in stderr
    assert "Planning benchmark" in stdout  # the finished problems' table


def test_d3_a_planar_goal_point_on_a_spatial_arm_is_refused(capsys):
    from armplan import InvalidArgumentError
    from armplan.pipeline import plan_to_pose

    scene = load_scene("examples/scenes/irb120_pick.yaml")
    with pytest.raises(InvalidArgumentError, match=r"\(x, y\) is for planar arms"):
        plan_to_pose(scene, (0.5, 0.1))
    code = main(
        ["plan-pose", "--scene", "examples/scenes/irb120_pick.yaml", "--goal-position", "0.5",
         "0.1", "--start", "0", "-20", "30", "0", "60", "0", "--degrees"]
    )  # fmt: skip
    assert code == 2 and "give (x, y, z)" in capsys.readouterr().err


def _plan_args(*more: str) -> list[str]:
    # a time limit no run reaches: the plan ends on the planner's own termination
    return ["plan", "--scene", "examples/scenes/five_obstacles.yaml", "--start", "10", "-20",
            "--goal", "120", "30", "--degrees", "--time", "10000", *more]  # fmt: skip


def test_d6_the_json_file_is_written_when_stdout_closes_early(tmp_path):
    script = Path(sys.executable).with_name("armplan")
    target = tmp_path / "a.json"
    proc = subprocess.run(
        f"'{script}' {' '.join(_plan_args('--json', str(target)))} | true",
        shell=True, capture_output=True, text=True, cwd=Path(__file__).parents[1],
    )  # fmt: skip
    assert proc.returncode == 0
    assert json.loads(target.read_text())["solved"] is True


def test_d8_json_to_dev_stdout_through_a_pipe_and_a_redirect(tmp_path):
    script = Path(sys.executable).with_name("armplan")
    args = " ".join(_plan_args("--json", "/dev/stdout"))
    root = Path(__file__).parents[1]
    piped = subprocess.run(
        f"'{script}' {args} | cat", shell=True, capture_output=True, text=True, cwd=root
    )
    assert piped.returncode == 0, piped.stderr
    assert " deg" in piped.stdout and '"solved": true' in piped.stdout
    out = tmp_path / "out.txt"
    redirected = subprocess.run(f"'{script}' {args} > '{out}'", shell=True, cwd=root)
    assert redirected.returncode == 0
    text = out.read_text()
    assert " deg" in text and '"solved": true' in text  # the text kept, the record after it


def test_d17_a_trajectory_of_too_many_samples_is_refused_by_dt():
    import numpy as np

    from armplan import InvalidArgumentError
    from armplan.pipeline import plan_to_pose

    scene = load_scene("examples/scenes/irb120_pick.yaml")
    goal = scene.robot.fk(np.radians([152.19, -86.61, -67.44, -42.37, -27.68, 82.95]))
    with pytest.raises(InvalidArgumentError, match=r"dt=1e-09 s samples .* at most 1,000,000"):
        plan_to_pose(scene, goal, start=np.radians([0, -20, 30, 0, 60, 0]), dt=1e-9)


def test_d18_plan_reports_solve_and_simplify_apart(capsys):
    assert main(_plan_args("--planner", "astar", "--simplify", "--json")) == 0
    record = json.loads(capsys.readouterr().out)
    parts = record["solve_time_s"] + record["simplify_time_s"] + record["revalidate_time_s"]
    assert record["simplify_time_s"] > 0 and parts <= record["time_s"]
    assert main(_plan_args("--planner", "astar", "--simplify")) == 0
    assert "simplify" in capsys.readouterr().out.splitlines()[0]


def test_d18_simplification_ends_on_its_budget_the_same_way_twice(monkeypatch):
    import importlib

    planning = importlib.import_module("armplan.planning.plan")

    scene = load_scene("examples/scenes/five_obstacles.yaml")
    query = scene.queries[0]
    args = {"planner": "astar", "simplify": True, "time_limit": 1e4}  # the budget binds
    full = planning.plan(scene.world, query.start, query.goal, **args)
    monkeypatch.setattr(planning, "SIMPLIFY_CHECKS", 20)
    cut = [planning.plan(scene.world, query.start, query.goal, **args) for _ in range(2)]
    assert cut[0].solved and cut[0].configurations_checked < full.configurations_checked
    assert cut[0].path.tolist() == cut[1].path.tolist()


def test_d14_resolution_sets_the_grid_planners_grid_or_is_refused(capsys):
    counts = []
    for r in ("2", "5"):
        assert main(_plan_args("--planner", "astar", "--resolution", r, "--json")) == 0
        counts.append(len(json.loads(capsys.readouterr().out)["path"]))
    assert counts[0] > counts[1]  # a finer grid, more states
    assert main(_plan_args("--planner", "astar", "--resolution", "360")) == 2
    assert "--resolution (resolution_deg) must be in (0, 90]" in capsys.readouterr().err
    assert main(_plan_args("--resolution", "3")) == 2
    assert "--validity world has none" in capsys.readouterr().err
    assert main(_plan_args("--planner", "astar", "--resolution", "3", "--param",
                           "resolution_deg=2")) == 2  # fmt: skip
    assert "not both" in capsys.readouterr().err


def test_d15_a_figure_is_written_in_the_format_its_extension_names(tmp_path, capsys):
    svg = tmp_path / "a.svg"
    assert main(_plan_args("--png", str(svg))) == 0
    assert svg.read_text().lstrip().startswith(("<?xml", "<svg"))
    assert main(_plan_args("--png", str(tmp_path / "a.jpg"))) == 2
    assert "must end in .png, .svg" in capsys.readouterr().err
    assert not (tmp_path / "a.jpg").exists()


def test_d16_a_start_that_is_a_goal_is_returned_without_motion():
    from armplan.planning import plan

    scene = load_scene("examples/scenes/irb120_pick.yaml")
    q = scene.queries[0].goal
    for planner in ("RRTConnect", "RRTC", "LOS+RRTConnect", "PRM"):
        result = plan(scene.world, q, q, planner=planner)
        assert result.solved and result.length == 0.0, planner


def test_d22_a_los_step_longer_than_the_space_is_refused(capsys):
    assert main(_plan_args("--planner", "LOS", "--param", "step=1e9")) == 2
    assert "longer than the whole space" in capsys.readouterr().err


def test_d23_d29_a_failed_plan_pose_says_how_its_goals_were_tried():
    from armplan.pipeline import plan_to_pose

    scene = load_scene("examples/scenes/irb120_pick.yaml")
    result = plan_to_pose(scene, scene.robot.fk(scene.queries[0].goal), time_limit=1e-6)
    assert result.status == "no_path"
    tried = result.plan.goals_tried
    assert f"{tried} of" in result.message and "s each" in result.message


def test_d24_plan_names_its_options_not_the_apis_arguments(capsys):
    assert main(_plan_args("--time", "1e300")) == 2
    err = capsys.readouterr().err
    assert "--time must be in" in err and "time_limit" not in err


def test_d26_an_output_that_cannot_be_made_says_why(capsys):
    assert main(_plan_args("--json", "/proc/version")) == 2
    assert "no new file can be made in '/proc'" in capsys.readouterr().err


def test_d27_bench_plan_caps_the_time_limit_as_plan_does(tmp_path, capsys):
    suite = _suite(tmp_path, "[{name: q, start: [0, 0], goal: [1, 1]}]")
    assert main(["bench", "plan", "--suite", str(suite), "--time", "1e9", "--out",
                 str(tmp_path / "o")]) == 2  # fmt: skip
    assert "(0, 1e+06] s" in capsys.readouterr().err


def test_d28_an_interrupted_pipeline_benchmark_says_so_in_its_table():
    from armplan.bench.pipeline import (
        PipelineBenchConfig,
        format_pipeline_report,
        run_pipeline_benchmark,
    )

    config = PipelineBenchConfig("examples/scenes/irb120_pick.yaml", n=2, seeds=1, time_limit=1)
    record = run_pipeline_benchmark(config)
    assert "interrupted" not in format_pipeline_report(record).splitlines()[0]
    record["interrupted"] = True  # as a Ctrl-C after the first pose leaves it
    assert "goal poses of 2 (interrupted)" in format_pipeline_report(record).splitlines()[0]


def test_d31_help_lists_our_planners_and_counts_read_right(tmp_path, capsys):
    with pytest.raises(SystemExit):
        main(["plan", "--help"])
    text = capsys.readouterr().out
    assert "LOS+RRTConnect" in text and "RRTC" in text
    suite = _suite(tmp_path, "[{name: q, start: [0, 0], goal: [1, 1]}]")
    assert main(["bench", "plan", "--suite", str(suite), "--planners", "RRTConnect", "--runs",
                 "1", "--time", "0.5", "--out", str(tmp_path / "o"), "--quiet"]) == 0  # fmt: skip
    assert "1 problem," in capsys.readouterr().out


def _listening_addresses(port: int) -> set[str]:
    """The local addresses (hex, as /proc/net/tcp writes them) listening on ``port``."""
    found = set()
    for line in Path("/proc/net/tcp").read_text().splitlines()[1:]:
        local, state = line.split()[1], line.split()[3]
        address, hex_port = local.split(":")
        if state == "0A" and int(hex_port, 16) == port:
            found.add(address)
    return found


@pytest.mark.skipif(not Path("/proc/net/tcp").exists(), reason="needs Linux's /proc/net/tcp")
def test_d9_the_viewer_listens_on_localhost_and_its_server_ends_on_sighup():
    script = Path(sys.executable).with_name("armplan")
    proc = subprocess.Popen(
        [str(script), "view", "--scene", "examples/scenes/five_obstacles.yaml"],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
        cwd=Path(__file__).parents[1],
    )  # fmt: skip
    assert proc.stdout is not None
    line = proc.stdout.readline()  # "meshcat viewer: http://127.0.0.1:PORT/static/ ..."
    assert "http://127.0.0.1:" in line, (line, proc.stderr.read() if proc.poll() else "")
    port = int(line.split("http://127.0.0.1:")[1].split("/")[0])
    assert _listening_addresses(port) == {"0100007F"}  # 127.0.0.1, not 0.0.0.0
    proc.send_signal(signal.SIGHUP)
    assert proc.wait(timeout=60) == 129
    deadline = time.monotonic() + 30
    while _listening_addresses(port) and time.monotonic() < deadline:
        time.sleep(0.1)
    assert not _listening_addresses(port)  # the server went with it


def test_d4_huge_bounds_end_on_the_algorithms_own_terms():
    """A point robot in a 1e6 m square: the first motion is one certified step, not 2.8e8
    states (the trial's run did not end in 90 s)."""
    from armplan.planning import plan
    from budgets import NO_CLOCK

    scene = parse_scene(
        {
            "robot": {"name": "point2d", "bounds": [[0, 1e6], [0, 1e6]]},
            "obstacles": [{"type": "point", "position": [500000, 500001]}],
        }
    )
    result = plan(scene.world, [1.0, 1.0], [999999.0, 999999.0], **NO_CLOCK)
    assert result.solved and result.configurations_checked < 1000


def test_d19_careless_api_calls_raise_armplan_errors():
    from armplan import InvalidArgumentError
    from armplan.pipeline import plan_to_pose
    from armplan.planning import plan
    from armplan.viz import view_result

    scene = load_scene("examples/scenes/five_obstacles.yaml")
    q = scene.queries[0]
    w, a, b = scene.world, q.start, q.goal
    bad = [
        (lambda: plan(w, a, b, time_limit="1"), "time_limit must be a number"),
        (lambda: plan(w, a, b, params=[("range", 1)]), "params must be a mapping"),
        (lambda: plan(None, a, b), "world must be a CollisionWorld"),
        (lambda: plan(w, a, b, simplify="no"), "simplify must be True or False"),
        (lambda: plan(w, a, b, params={"range": True}), "got a boolean"),
        (lambda: plan_to_pose(scene, "pick"), "got the string 'pick'"),
        (lambda: view_result(scene, plan(scene.world, q.start, q.goal)), "PipelineResult"),
    ]  # fmt: skip
    for call, message in bad:
        with pytest.raises(InvalidArgumentError, match=message):
            call()


def test_d21_a_json_scene_that_differs_from_its_yaml_namesake_is_benchmarked(tmp_path):
    from armplan.bench.plan import skipped_files, suite_problems

    suite = tmp_path / "suite"
    suite.mkdir()
    (suite / "s.yaml").write_text(
        "robot: {name: planar2r}\nobstacles: []\n"
        "queries: [{name: q, start: [0, 0], goal: [1, 1]}]\n"
    )
    (suite / "s.json").write_text(
        '{"robot": {"name": "planar2r"}, "obstacles": [{"type": "point", "position": [1.4, 0.5]}],'
        ' "queries": [{"name": "q", "start": [0, 0], "goal": [2, 2]}]}'
    )
    names = [p.name for p in suite_problems(str(suite))]
    assert names == ["s.json:q", "s.yaml:q"] and skipped_files(str(suite)) == {}
    (suite / "s.json").write_text(
        '{"robot": {"name": "planar2r"}, "obstacles": [],'
        ' "queries": [{"name": "q", "start": [0, 0], "goal": [1, 1]}]}'
    )  # the same scene: a twin, skipped
    assert [p.name for p in suite_problems(str(suite))] == ["s:q"]
    assert skipped_files(str(suite))["s.json"] == "a twin of s.yaml"


def test_a_first_run_compiles_the_kernels_in_processes_of_their_own_and_says_so_once(
    tmp_path, monkeypatch
):
    """Issue 22 part 3: numba's own cache says whether the kernels are compiled (an empty
    cache folder: not); compile_kernels compiles every group in a process of its own, after
    which each is cached and the next process loads them; prepare compiles only when needed
    and says so once, on a terminal."""
    from armplan import _compile

    empty = {**os.environ, "NUMBA_CACHE_DIR": str(tmp_path / "numba")}
    ask = [sys.executable, "-c", "from armplan import _compile; print(_compile.cached())"]
    done = subprocess.run(ask, env=empty, capture_output=True, text=True, check=True)
    assert done.stdout.strip() == "False"
    took = _compile.compile_kernels()
    assert set(took) == set(_compile.GROUPS)
    assert all(seconds is not None for seconds in took.values()), took
    assert _compile.cached()
    calls = []
    monkeypatch.setattr(_compile, "compile_kernels", lambda progress: calls.append(progress))
    monkeypatch.setattr(_compile, "_DONE", [])
    _compile.prepare()  # cached: nothing to do
    assert calls == []
    monkeypatch.setattr(_compile, "cached", lambda: False)
    monkeypatch.setattr(_compile, "_terminal", lambda: True)
    _compile.prepare()
    _compile.prepare()
    assert calls == [True]


def test_the_first_run_progress_line_names_the_compile(monkeypatch, capsys):
    """The line a terminal shows while the kernels compile (here already cached: seconds)."""
    from armplan import _compile

    _compile.compile_kernels(progress=True)
    err = capsys.readouterr().err
    assert err.count("compiling its kernels, once for this install") == 1
    assert f"of {len(_compile.GROUPS)} done" in err and "compiled in" in err


def test_d20_prm_without_neighbours_is_refused():
    from armplan import InvalidArgumentError
    from armplan.planning import plan

    scene = load_scene("examples/scenes/five_obstacles.yaml")
    q = scene.queries[0]
    with pytest.raises(InvalidArgumentError, match="max_nearest_neighbors=0: must be >= 1"):
        plan(scene.world, q.start, q.goal, planner="PRM", params={"max_nearest_neighbors": 0})


KERNEL_MODULES = (
    "armplan.collision.clearance_kernel",
    "armplan.collision.gjk_kernel",
    "armplan.ik.arm_kernel",
    "armplan.ik.chain_kernel",
    "armplan.ik.opw_kernel",
    "armplan.ik.sir_kernel",
    "armplan.ik.solutions_kernel",
    "armplan.planning.grid_checks",
    "armplan.planners.grid_search",
    "armplan.planners.los_kernel",
    "armplan.planners.rrtc_kernel",
)


def test_every_kernel_is_keyed_by_the_sources_of_the_kernels_it_calls():
    """A stale caller of a changed callee crashed (RRTC after an edit of the clearance
    kernel): every cached kernel is keyed by its module's source and the stamps of the kernel
    modules it uses, so a change of the clearance kernel re-keys RRTC's search."""
    import hashlib
    import importlib

    from armplan import _kernel_cache

    modules = {name: importlib.import_module(name) for name in KERNEL_MODULES}
    for name, module in modules.items():
        source = Path(module.__file__).read_text(encoding="utf-8")
        kernels = [
            v for v in vars(module).values()
            if getattr(getattr(v, "py_func", None), "__module__", None) == name
            and getattr(v, "_cache", None) is not None
        ]  # fmt: skip
        cached = "cache=True" in source or "@leaf(" in source  # leaves are cached (_leaf)
        assert cached == bool(kernels), name
        assert all(k._cache._cache_file._source_stamp == ("armplan", _kernel_cache.STAMPS[name])
                   for k in kernels), name  # fmt: skip
    rrtc = modules["armplan.planners.rrtc_kernel"]
    clearance = "armplan.collision.clearance_kernel"
    expected = hashlib.sha256(Path(rrtc.__file__).read_bytes())
    for used in ("armplan._leaf", clearance):  # the leaves' compile options, its callee
        expected.update(f"{used}:{_kernel_cache.STAMPS[used]}".encode())
    assert _kernel_cache.STAMPS[rrtc.__name__] == expected.hexdigest()
    sir = "armplan.ik.sir_kernel"
    assert (
        _kernel_cache.STAMPS[sir]
        != hashlib.sha256(Path(modules[sir].__file__).read_bytes()).hexdigest()
    )  # it uses the chain kernels: their stamps are in its own
