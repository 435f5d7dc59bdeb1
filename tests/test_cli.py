"""The armplan command: outputs in SI units, JSON keys, one-line errors, benchmarks."""

from __future__ import annotations

import json
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import armplan
from armplan.cli import main
from budgets import UNTIMED as UNTIMED_S

UNTIMED = ["--time", str(UNTIMED_S)]  # planning ends on the planner's own termination


def nums(values) -> list[str]:
    return [repr(float(v)) for v in values]


def run(capsys, *args: str) -> tuple[int, str, str]:
    try:
        code = main(list(args))
    except SystemExit as exc:  # argparse errors
        code = exc.code
    out = capsys.readouterr()
    return code, out.out, out.err


def test_robots(capsys):
    code, out, _ = run(capsys, "robots", "--json")
    assert code == 0 and {"irb120", "ur5", "panda"} <= set(json.loads(out))


def test_spheres_lists_the_cover_of_every_geometry(capsys):
    """armplan spheres: one row per collision geometry, the balls the cover has, and a
    cover/solid volume of at least 1 (the union contains the solid); a bad robot is one line."""
    from armplan.collision.spheres import cover

    robot = armplan.load_robot("irb120")
    code, out, _ = run(capsys, "spheres", "--robot", "irb120", "--json")
    assert code == 0
    record = json.loads(out)
    shapes = {o.name: o.geometry for o in robot.collision_model.geometryObjects}
    assert [r["geometry"] for r in record["geometries"]] == list(shapes)
    for row in record["geometries"]:
        assert row["balls"] == len(cover(shapes[row["geometry"]]))
        assert row["volume_ratio"] >= 0.98  # Monte Carlo: the union holds the whole solid
    assert record["balls"] == sum(r["balls"] for r in record["geometries"])
    code, _, err = run(capsys, "spheres", "--robot", "no_such_robot")
    assert code == 2 and err.count("\n") == 1 and "no_such_robot" in err


def test_fk_json_in_si_units(capsys, irb120):
    code, out, _ = run(
        capsys, "fk", "--robot", "irb120", "--q", "0", "0", "0", "0", "0", "0", "--json"
    )
    data = json.loads(out)
    assert code == 0 and set(data) == {"position", "quaternion_wxyz", "matrix"}
    np.testing.assert_allclose(data["position"], [0.374, 0, 0.63], atol=1e-12)
    np.testing.assert_allclose(data["quaternion_wxyz"], [math.sqrt(0.5), 0, math.sqrt(0.5), 0])
    code, out, _ = run(
        capsys, "fk", "--q", "10", "20", "30", "40", "50", "60", "--degrees", "--json"
    )
    q = np.deg2rad([10, 20, 30, 40, 50, 60])
    np.testing.assert_allclose(json.loads(out)["matrix"], irb120.fk(q).matrix, atol=1e-15)
    code, out, _ = run(capsys, "fk", "--q", "0", "0", "0", "0", "0", "0")
    assert code == 0 and "quaternion (w, x, y, z)" in out


def test_ik_json_reproduces_the_target(capsys, irb120):
    q = np.array([0.3, -0.2, 0.4, 0.5, -0.6, 0.7])
    pose = irb120.fk(q)
    args = [
        "ik",
        "--robot",
        "irb120",
        "--solver",
        "clik",
        "--position",
        *nums(pose.position),
        "--quaternion",
        *nums(pose.quaternion_wxyz),
        "--json",
    ]
    code, out, _ = run(capsys, *args)
    data = json.loads(out)
    assert code == 0 and data["status"] == "solved"
    assert set(data) >= {"status", "solutions", "position_errors", "rotation_errors", "time_s"}
    for sol in data["solutions"]:
        assert irb120.fk(sol).isclose(pose)
    code, out, _ = run(capsys, *args[:-1], "--degrees")  # text output
    assert code == 0 and "deg" in out


def test_ik_with_rpy_in_degrees(capsys, irb120):
    pose = irb120.fk(np.deg2rad([10, 10, 10, 10, 10, 10]))
    rpy = np.rad2deg(pose.rpy)
    code, out, _ = run(
        capsys, "ik", "--position", *nums(pose.position), "--rpy", *nums(rpy), "--degrees", "--json"
    )
    assert code == 0
    assert irb120.fk(json.loads(out)["solutions"][0]).isclose(pose)


@pytest.mark.parametrize(
    ("args", "words"),
    [
        (["fk", "--robot", "kuka", "--q", "0"], "unknown robot 'kuka'"),
        (["fk", "--q", "0", "0"], "shape (6,), got (2,)"),
        (["ik", "--position", "0.3", "0", "0.5", "--quaternion", "1", "1", "0", "0"], "norm"),
        (["ik", "--position", "0.3", "0", "0.5"], "orientation is required"),
        (
            [
                "ik",
                "--position",
                "0.3",
                "0",
                "0.5",
                "--rpy",
                "0",
                "0",
                "0",
                "--quaternion",
                "1",
                "0",
                "0",
                "0",
            ],
            "give one orientation",
        ),
        (
            [
                "ik",
                "--position",
                "0.3",
                "0",
                "0.5",
                "--rpy",
                "0",
                "0",
                "0",
                "--q-current",
                "0",
                "0",
                "3",
                "0",
                "0",
                "0",
            ],
            "outside its limits",
        ),
        (["ik", "--solver", "magic", "--position", "0", "0", "0"], "invalid choice"),
        (["bench", "ik", "--n", "0"], "must be >= 1"),
    ],
)
def test_bad_input_is_one_line_and_non_zero(capsys, args, words):
    code, _, err = run(capsys, *args)
    assert code == 2
    assert err.count("\n") == 1 and err.startswith("armplan: error: ")
    assert words in err


def test_unreached_ik_exits_one(capsys):
    code, out, _ = run(capsys, "ik", "--position", "3", "0", "0", "--rpy", "0", "0", "0")
    assert code == 1 and "max_iterations" in out and "best residual" in out


def test_bench_ik_small_writes_json(capsys, tmp_path):
    path = tmp_path / "out" / "ik.json"
    code, out, _ = run(
        capsys,
        "bench",
        "ik",
        "--robot",
        "irb120",
        "--n",
        "20",
        "--seed",
        "0",
        "--json",
        str(path),
        "--quiet",
    )
    assert code == 0 and "success" in out and "median ms" in out
    record = json.loads(path.read_text())
    f = record["figures"]
    assert record["inputs"]["robot"] == "irb120" and record["inputs"]["solvers"] == ["clik"]
    assert record["inputs"]["n"] == 20 and record["inputs"]["seed"] == 0
    assert f["success_rate"] >= 0.9 and f["verified_rate"] == f["success_rate"]
    assert f["max_position_error_m"] <= 1e-9 and f["time_p95_s"] >= f["time_median_s"] > 0
    assert record["versions"]["pin"].startswith("4.") and record["machine"]["cpu_count"] >= 1
    assert [p.name for p in path.parent.iterdir()] == ["ik.json"]  # no temporary left


def test_bench_fk_small(capsys, tmp_path):
    path = tmp_path / "fk.json"
    code, out, _ = run(
        capsys, "bench", "fk", "--robot", "ur5", "--n", "300", "--repeats", "2", "--json", str(path)
    )
    record = json.loads(path.read_text())
    assert code == 0 and "ratio to baseline" in out
    assert record["figures"]["fk_batch_max_position_diff_m"] < 1e-12
    assert record["figures"]["fk_batch_per_config_s"] > 0


def _ctrl_c_at_solve(monkeypatch, n: int) -> None:
    """The benchmarks' IK solve raises KeyboardInterrupt at its ``n``-th call."""
    from armplan.bench import ik as bench_ik

    calls = {"n": 0}
    real = bench_ik.ik.solve

    def flaky(*args, **kwargs):
        calls["n"] += 1
        if calls["n"] == n:
            raise KeyboardInterrupt
        return real(*args, **kwargs)

    monkeypatch.setattr(bench_ik.ik, "solve", flaky)


def test_bench_interrupt_keeps_finished_results(monkeypatch, irb120):
    from armplan.bench import ik as bench_ik

    _ctrl_c_at_solve(monkeypatch, 6)
    record = bench_ik.run_ik_benchmark(irb120, bench_ik.IKBenchConfig("irb120", n=50))
    assert record["interrupted"] and record["poses_done"] == 4  # after one untimed warm-up
    assert record["figures"]["success_rate"] == 1.0


def test_an_interrupted_benchmark_says_so_on_stderr(monkeypatch, capsys, irb120):
    _ctrl_c_at_solve(monkeypatch, 4)
    code = main(["bench", "ik", "--n", "20", "--quiet"])
    out, err = capsys.readouterr()
    assert code == 130 and "clik" in out
    assert err.strip() == "armplan: interrupted; what had finished is reported above"


def test_demo_and_console_script(tmp_path):
    """The demo plans both scenes, and every file its summary names exists; the goal pose it
    prints, typed back (quaternion rounded to four decimals), plans too."""
    done = subprocess.run(
        [sys.executable, "-m", "armplan.cli", "demo", "--out", str(tmp_path / "demo"), *UNTIMED],
        capture_output=True,
        text=True,
        check=True,
    )
    out = done.stdout
    assert out.count(" solved ") == 2 and "14 collide" in out, out
    files = [line.strip() for line in out.splitlines() if line.startswith(f"  {tmp_path}")]
    assert len(files) == 4 and all(Path(f).stat().st_size > 1000 for f in files)
    command = next(line for line in out.splitlines() if "armplan plan-pose" in line)
    args = command.split("armplan ", 1)[1].split()
    again = subprocess.run(
        [sys.executable, "-m", "armplan.cli", *args, *UNTIMED],
        capture_output=True,
        text=True,
        cwd=Path(__file__).resolve().parents[1],
    )
    assert again.returncode == 0 and again.stdout.startswith("solved"), again.stderr
    assert armplan.__version__


def test_the_demo_scene_is_the_shipped_scene_file():
    """``examples/scenes/irb120_pick.yaml`` and the demo's built-in scene cannot drift."""
    import yaml

    from armplan.demo import IRB120_PICK

    path = Path(__file__).resolve().parents[1] / "examples" / "scenes" / "irb120_pick.yaml"
    assert yaml.safe_load(path.read_text()) == IRB120_PICK


def test_ik_sir_png_and_labels(capsys, tmp_path, irb120):
    pose = irb120.fk(np.deg2rad([60, 80, -70, 120, 90, -20]))
    png = tmp_path / "ik.png"
    code, out, _ = run(
        capsys,
        "ik",
        "--solver",
        "sir",
        "--position",
        *nums(pose.position),
        "--quaternion",
        *nums(pose.quaternion_wxyz),
        "--json",
        "--png",
        str(png),
    )
    data = json.loads(out)
    assert code == 0 and len(data["solutions"]) == 20 and len(data["labels"]) == 20
    assert png.stat().st_size > 10_000


def test_bench_ik_all_small(capsys, tmp_path):
    path = tmp_path / "all.json"
    code, out, _ = run(
        capsys,
        "bench",
        "ik",
        "--robot",
        "irb120",
        "--solver",
        "all",
        "--n",
        "4",
        "--unreachable-n",
        "4",
        "--baseline-n",
        "2",
        "--quiet",
        "--json",
        str(path),
    )
    record = json.loads(path.read_text())
    assert code == 0 and "CLIK recall" in out and "Attempt 1" in out
    assert record["results"]["sir"]["recall"] == 1.0
    assert record["results"]["sir"]["precision"] == 1.0
    assert record["results"]["opw"]["recall"] == 1.0
    assert record["unreachable"]["false_solutions"] == 0
    assert set(record["clik_seeds_recall"]) == {"1", "8", "32"}
    assert record["baseline"]["grid"]["recall"] == 1.0
    batch = record["batch"]  # solve_many against one by one and the numpy path
    assert "solve_many" in out and batch["poses"] == 4 and batch["identical_to_one_by_one"]
    assert batch["solutions_batch"] == batch["solutions_numpy_path"] > 0
    assert batch["numpy_path_over_batch"] > 0


def test_cspace_command(capsys, tmp_path):
    npy, png = tmp_path / "c.npy", tmp_path / "c.png"
    code, out, _ = run(
        capsys,
        "cspace",
        "--scene",
        "examples/scenes/segment.yaml",
        "--resolution",
        "2",
        "--compare",
        "--json",
        "--npy",
        str(npy),
        "--png",
        str(png),
    )
    data = json.loads(out)
    assert code == 0 and data["shape"] == [180, 180] and data["iou"] == 1.0
    grid = np.load(npy)
    assert grid.shape == (180, 180) and grid.dtype == bool
    assert abs(grid.mean() - data["occupied_fraction"]) < 1e-12
    assert png.stat().st_size > 10_000
    # thick links: the analytic C-space of the grown obstacles against coal's capsules
    code, out, _ = run(
        capsys,
        "cspace",
        "--scene",
        "examples/scenes/segment.yaml",
        "--link-radius",
        "0.05",
        "--resolution",
        "2",
        "--compare",
        "--json",
    )
    thick = json.loads(out)
    assert code == 0 and thick["iou"] >= 0.99
    assert thick["occupied_fraction"] > data["occupied_fraction"]
    code, _, err = run(capsys, "cspace", "--scene", "nowhere.yaml")
    assert code == 2 and "cannot read scene file" in err


def _small_cspace_bench(scene: str, res: float, radius: float) -> dict:
    from armplan.bench.cspace import CSpaceBenchConfig, run_cspace_benchmark

    return run_cspace_benchmark(
        CSpaceBenchConfig(
            scenes=(scene,),
            resolutions=(res,),
            repeats=1,
            sampled_repeats=1,
            radii=(radius,),
            thick_resolution=res,
        )
    )


def test_bench_cspace_small():
    record = _small_cspace_bench("segment", 3.0, 0.05)
    row = record["scenes"][0]
    assert row["iou"] == 1.0 and row["analytic_checks"] < row["sampled_checks"]
    thick = record["thick_links"][0]
    assert thick["k_cells"] >= 1 and 0 <= thick["wasted_free_fraction"] < 1


def test_bench_cspace_reports_the_minkowski_method():
    from armplan.bench.cspace import format_cspace_report

    record = _small_cspace_bench("triangle", 4.0, 0.1)
    thick = record["thick_links"][0]
    assert thick["iou_minkowski_vs_coal"] >= 0.99 and thick["minkowski_misses"] == 0
    assert "(b) IoU" in format_cspace_report(record)


def test_bench_cspace_keeps_finished_rows_on_ctrl_c(monkeypatch):
    import armplan.bench.cspace as bench

    def interrupt(*args, **kwargs):
        raise KeyboardInterrupt

    monkeypatch.setattr(bench, "_thick_row", interrupt)
    record = _small_cspace_bench("segment", 6.0, 0.05)
    assert record["interrupted"] and len(record["scenes"]) == 1 and record["thick_links"] == []
    assert "interrupted" in bench.format_cspace_report(record)


def test_bench_collision_small(tmp_path):
    out = tmp_path / "collision.json"
    code = main(
        [
            "bench",
            "collision",
            "--n",
            "60",
            "--self-rate-n",
            "300",
            "--repeats",
            "1",
            "--quiet",
            "--json",
            str(out),
        ]
    )
    assert code == 0
    record = json.loads(out.read_text())
    irb, panda = record["scenes"]
    for row in (irb, panda):
        methods = {m["method"]: m for m in row["methods"]}
        assert methods["pinocchio, changeable pairs"]["ratio_to_baseline"] == 1.0
        assert all(m["mismatches"] == 0 for m in row["methods"] if "pinocchio" not in m["method"])
        assert row["pairs_decided_at_construction"] > 0
    assert irb["joint5_sweep_collisions"] == 0 and 0 < irb["self_collision_rate"] < 0.2
    assert record["versions"]["coal"]


def test_srdf_option_reaches_the_robot(tmp_path, capsys):
    srdf = tmp_path / "bad.srdf"
    srdf.write_text('<robot><disable_collisions link1="link_1" link2="gripper"/></robot>')
    code = main(["fk", "--q", "0", "0", "0", "0", "0", "0", "--srdf", str(srdf)])
    assert code == 2
    assert "'gripper' is not a link of the robot" in capsys.readouterr().err


def test_plan_command(capsys, tmp_path):
    query = (
        "plan --scene examples/scenes/five_obstacles.yaml --start 10 -20 --goal 120 30 --degrees"
        f" --time {UNTIMED_S}"
    )
    code = main([*query.split(), "--json", "--param", "range=0.5"])
    out = json.loads(capsys.readouterr().out)
    assert code == 0 and out["solved"] and out["status"] == "solved"
    path = np.array(out["path"])
    np.testing.assert_allclose(np.rad2deg(path[[0, -1]]), [[10, -20], [120, 30]], atol=1e-9)
    assert out["collision_checks"]["motions"] > 0 and out["length"] > 0
    scene = "examples/scenes/five_obstacles.yaml"
    code = main(["plan", "--scene", scene, "--start", "0", "0", "--goal", "1", "1"])
    assert code == 2 and "goal is in collision: link_2 against" in capsys.readouterr().err
    code = main(["plan", "--scene", scene, "--start", "0", "--goal", "1", "1"])
    assert code == 2 and "--start must have shape (2,)" in capsys.readouterr().err
    code = main([*query.split()[:-3], "--goal", "200", "30", "--degrees"])
    err = capsys.readouterr().err
    assert (
        code == 2 and "--goal[0] (joint_1) = 200 deg is outside its limits [-180, 180] deg" in err
    )
    png = tmp_path / "plan.png"
    assert main([*query.split(), "--png", str(png), "--planner", "astar"]) == 0
    assert png.stat().st_size > 10_000
    code = main([*query.split(), "--planner", "A*"])
    assert code == 2 and "unknown planner 'A*'; planners: astar" in capsys.readouterr().err


def test_plan_by_query_with_a_grid_planner(tmp_path, capsys):
    scene = tmp_path / "map.yaml"
    scene.write_text(
        "robot: {name: point2d, bounds: [[0, 10], [0, 6]]}\n"
        "obstacles: [{type: polygon, vertices: [[4, 0], [5, 0], [5, 5], [4, 5]]}]\n"
        "queries: [{name: over, start: [1, 1], goal: [9, 1]}]\n"
    )
    code = main(["plan", "--scene", str(scene), "--query", "over", "--planner", "astar", "--json",
                 *UNTIMED])  # fmt: skip
    out = json.loads(capsys.readouterr().out)
    assert code == 0 and out["solved"] and out["explored"] > 0
    assert max(y for _, y in out["path"]) > 5  # over the wall
    code = main(["plan", "--scene", str(scene), "--query", "over", "--start", "1", "1"])
    assert code == 2 and "not both" in capsys.readouterr().err
    code = main(["plan", "--scene", str(scene), "--goal", "1", "1"])
    assert code == 2 and "--query NAME" in capsys.readouterr().err


@pytest.fixture
def small_suite(tmp_path):
    suite = tmp_path / "suite"
    suite.mkdir()
    for name in ("segment.yaml", "map_walls.yaml"):
        (suite / name).write_text((Path("examples/scenes") / name).read_text())
    return suite


def test_bench_plan_writes_logs_a_planner_arena_database_and_a_summary(small_suite, tmp_path):
    import sqlite3

    out = tmp_path / "out"
    argv = (
        f"bench plan --suite {small_suite} --planners RRTConnect,astar --runs 2 --time {UNTIMED_S}"
    )
    assert main([*argv.split(), "--out", str(out), "--quiet"]) == 0
    record = json.loads((out / "summary.json").read_text())
    assert len(record["inputs"]["problems"]) == 4 and len(record["logs"]) == 4
    con = sqlite3.connect(out / "plan.db")
    planners = {r[0] for r in con.execute("SELECT name FROM plannerConfigs")}
    assert planners == {"geometric_RRTConnect", "geometric_astar"}
    rows = con.execute(
        "SELECT solved, configurations_checked, motions_checked, explored_states, revalidated "
        "FROM runs"
    ).fetchall()
    con.close()
    assert len(rows) == 4 * 2 * 2
    assert all(solved == 1 and revalidated == 1 for solved, *_, revalidated in rows)
    assert all(c > 0 and m > 0 and e > 0 for _, c, m, e, _ in rows)
    assert {r["planner"] for r in record["rows"]} == {"RRTConnect", "astar"}
    assert all(r["success"] == 1.0 and r["revalidated"] == r["solved"] for r in record["rows"])


def _rows(db, skip=("time", "memory", "simplification_time")):
    """Every run of a database as comparable tuples (ordered by experiment and planner name),
    without the columns that measure time or memory."""
    import sqlite3

    con = sqlite3.connect(db)
    try:
        names = [r[1] for r in con.execute("PRAGMA table_info(runs)")]
        keep = [n for n in names if n not in (*skip, "id", "experimentid", "plannerid")]
        cols = ", ".join(f"r.{n}" for n in keep)
        return keep, con.execute(
            f"SELECT e.name, p.name, {cols} FROM runs r JOIN experiments e ON "
            "r.experimentid = e.id JOIN plannerConfigs p ON r.plannerid = p.id "
            "ORDER BY e.name, p.name, r.id"
        ).fetchall()
    finally:
        con.close()


def test_bench_plan_runs_the_los_family_with_its_columns_in_parallel_and_on_dask(
    small_suite, tmp_path
):
    """LOS and LOS+RRTConnect sit next to RRTConnect in the database, armplan's columns all
    filled (the LOS ones on LOS rows); --workers 2 and a dask LocalCluster give the serial
    run's rows (no run nears the time limit, which would make rows depend on the load)."""
    from distributed import LocalCluster

    import armplan.bench.plan as bench

    def run(out, **kw):
        config = bench.PlanBenchConfig(
            str(small_suite), ("LOS", "LOS+RRTConnect", "RRTConnect"), runs=2, time_limit=UNTIMED_S,
            out=str(tmp_path / out), **kw,
        )  # fmt: skip
        return bench.run_plan_benchmark(config)

    serial = run("serial")
    columns, rows = _rows(serial["database"])
    planners = {r[1] for r in rows}
    assert planners == {"geometric_LOS", "geometric_LOS+RRTConnect", "geometric_RRTConnect"}
    at = {c: k + 2 for k, c in enumerate(columns)}
    for row in rows:
        for c in ("configurations_checked", "motions_checked", "explored_states", "revalidated"):
            assert row[at[c]] is not None, (row[1], c)
        los = row[1] != "geometric_RRTConnect"
        assert (row[at["los_stop"]] is not None) == los
        assert (row[at["los_steps"]] is not None) == los
    assert {r[at["los_stop"]] for r in rows if r[1] == "geometric_LOS"} >= {"solved"}
    hybrid = [r for r in serial["rows"] if r["planner"] == "LOS+RRTConnect"]
    assert all(r["success"] == 1.0 and r["revalidated"] == r["solved"] for r in hybrid)
    report = bench.format_plan_report(serial)
    assert "LOS walks that did not reach the goal" in report
    assert "LOS planners against RRTConnect and A*" in report
    ours = [r for r in serial["rows"] if r["planner"] == "LOS"]
    base = {r["problem"]: r for r in serial["rows"] if r["planner"] == "RRTConnect"}
    for r in ours:
        expected = r["time_median_s"] / base[r["problem"]]["time_median_s"]
        assert r["time_over_RRTConnect"] == pytest.approx(expected)
    parallel = run("parallel", workers=2)
    assert _rows(parallel["database"]) == (columns, rows)
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True) as cluster:
        on_dask = run("dask", dask=cluster.scheduler_address)
    assert _rows(on_dask["database"]) == (columns, rows)
    with pytest.raises(armplan.InvalidArgumentError, match="not benchmarked"):
        run("bad", params={"PRM": {"max_nearest_neighbors": 5}})
    assert serial["inputs"]["params"] == {}


def test_bench_plan_refuses_unclear_planner_lists_and_modes(small_suite, tmp_path, capsys):
    base = ["bench", "plan", "--suite", str(small_suite), "--out", str(tmp_path / "o")]
    assert main([*base, "--planners", "LOS,LOS"]) == 2
    assert "planner(s) ['LOS'] given more than once" in capsys.readouterr().err
    assert main([*base, "--planners", ","]) == 2
    assert "no planner given; planners: astar" in capsys.readouterr().err
    assert main([*base, "--workers", "2", "--dask", "tcp://127.0.0.1:1"]) == 2
    assert "not both" in capsys.readouterr().err
    assert main([*base, "--planners", "LOS", "--dask", "not-an-address"]) == 2
    assert "cannot reach the dask scheduler at 'not-an-address'" in capsys.readouterr().err
    assert not (tmp_path / "o" / "plan.db").exists()


def test_plan_says_why_a_los_walk_ended(capsys):
    argv = [
        "plan",
        "--scene",
        "examples/scenes/map_trap.yaml",
        "--query",
        "zigzag",
        "--planner",
        "LOS",
        *UNTIMED,
    ]
    assert main([*argv, "--json"]) == 1
    out = json.loads(capsys.readouterr().out)
    assert out["status"] == "approximate" and out["los"]["stop"] == "cycle"
    assert main(argv) == 1
    assert "LOS walk: cycle (it came back" in capsys.readouterr().out


def test_bench_plan_plain_baseline_gives_the_ratio(small_suite, tmp_path):
    import armplan.bench.plan as bench

    record = bench.run_plan_benchmark(
        bench.PlanBenchConfig(
            str(small_suite / "segment.yaml"),
            ("RRTConnect",),
            runs=2,
            out=str(tmp_path / "o"),
            plain_baseline=True,
        )
    )
    rows = {(r["problem"], r["planner"]): r for r in record["rows"]}
    ours, plain = rows[("segment:q1", "RRTConnect")], rows[("segment:q1", "RRTConnect_plain")]
    assert plain["time_over_plain"] == 1.0 and plain["configurations_checked_median"] > 0
    assert ours["time_over_plain"] == pytest.approx(ours["time_median_s"] / plain["time_median_s"])
    assert "time / plain" in bench.format_plan_report(record)


def test_bench_plan_keeps_finished_problems_on_ctrl_c(small_suite, tmp_path, monkeypatch):
    import armplan.bench.plan as bench

    real = bench._run_problem
    calls = []

    def once_then_interrupt(*args, **kwargs):
        calls.append(1)
        if len(calls) > 1:
            raise KeyboardInterrupt
        return real(*args, **kwargs)

    monkeypatch.setattr(bench, "_run_problem", once_then_interrupt)
    record = bench.run_plan_benchmark(
        bench.PlanBenchConfig(str(small_suite), ("RRTConnect",), runs=1, out=str(tmp_path / "o"))
    )
    assert record["interrupted"] and len(record["logs"]) == 1 and len(record["rows"]) == 1
    assert Path(record["database"]).is_file()


def test_bench_plan_skips_what_cannot_run_and_names_why(tmp_path, capsys):
    suite = tmp_path / "mixed"
    suite.mkdir()
    for name in ("five_obstacles.yaml", "five_obstacles.json", "irb120_table.yaml"):
        (suite / name).write_text((Path("examples/scenes") / name).read_text())
    (suite / "irb120_boxes.yaml").write_text(Path("examples/scenes/irb120_boxes.yaml").read_text())
    out = tmp_path / "o"
    argv = f"bench plan --suite {suite} --planners astar,KPIECE1 --runs 1 --time 0.5 --quiet"
    assert main([*argv.split(), "--out", str(out)]) == 0
    text = capsys.readouterr().out
    assert "skipped astar: grid planners need a robot of 2 or 3 joints; 'irb120' has 6" in text
    assert "skipped KPIECE1: KPIECE1 needs a projection" in text
    assert "five_obstacles.json (a twin of five_obstacles.yaml)" in text
    assert "irb120_boxes.yaml (no queries)" in text
    record = json.loads((out / "summary.json").read_text())
    assert {r["planner"] for r in record["rows"]} == {"astar", "KPIECE1"}


def test_bench_plan_bad_input(small_suite, tmp_path, capsys):
    code = main(["bench", "plan", "--suite", str(small_suite), "--planners", "RRTx"])
    assert code == 2 and "unknown planner(s) ['RRTx']" in capsys.readouterr().err
    code = main(["bench", "plan", "--suite", str(tmp_path / "nothing")])
    assert code == 2 and "neither a folder nor a scene file" in capsys.readouterr().err


def test_bench_plan_grid_validity_names_what_each_problem_used(tmp_path, capsys):
    """--validity grid looks up the 2R problems on the grid and says why the IRB 120 ones
    use the world; the grid rows' checks are cell lookups, not collision calls."""
    suite = tmp_path / "suite"
    suite.mkdir()
    for name in ("segment.yaml", "irb120_table.yaml"):
        (suite / name).write_text((Path("examples/scenes") / name).read_text())
    out = tmp_path / "o"
    argv = (
        f"bench plan --suite {suite} --planners LOS+RRTConnect --runs 1 --time {UNTIMED_S} --quiet"
    )
    assert main([*argv.split(), "--validity", "grid", "--out", str(out)]) == 0
    record = json.loads((out / "summary.json").read_text())
    assert record["validity"]["segment:q1"].startswith("grid (0.0175/0.0175 [rad, m] cells)")
    assert record["validity"]["irb120_table:left_to_right"] == (
        "world (grid lookups need 2 or 3 joints; 6 here)"
    )
    assert "checked by lookup on the C-space grid: segment:q1, segment:q2" in (
        capsys.readouterr().out
    )
    assert all(r["revalidated"] == r["solved"] == 1 for r in record["rows"])


def test_bench_plan_param_syntax_and_png_robots_are_checked(small_suite, tmp_path, capsys):
    base = ["bench", "plan", "--suite", str(small_suite), "--out", str(tmp_path / "o")]
    with pytest.raises(SystemExit):
        main([*base, "--param", "range=0.5"])
    assert "expected PLANNER:NAME=VALUE, got 'range=0.5'" in capsys.readouterr().err
    scene = "examples/scenes/irb120_table.yaml"
    code = main(["plan", "--scene", scene, "--query", "left_to_right", "--png", "x.png"])
    assert code == 2
    err = capsys.readouterr().err
    assert "--png: planning figures draw a point robot's map or a planar 2R arm's" in err
    assert not Path("x.png").exists()


def test_bench_ik_against_tracik_pose_by_pose(capsys, tmp_path):
    """``bench ik --vs tracik``: both times per pose in one run, their ratio, recall against
    OPW (SIR's 100 %), a table and the JSON record."""
    pytest.importorskip("pytracik")
    out_file = tmp_path / "vs.json"
    code, out, _ = run(
        capsys,
        "bench",
        "ik",
        "--vs",
        "tracik",
        "--n",
        "4",
        "--seeds",
        "3",
        "--quiet",
        "--json",
        str(out_file),
    )
    assert code == 0 and "SIR / TRAC-IK" in out and "recall mod 2π" in out
    record = json.loads(out_file.read_text())
    figures = record["results"]
    assert record["poses_done"] == 4 and figures["sir_recall"] == 1.0
    assert 0 < figures["tracik_recall"] <= figures["tracik_recall_mod_2pi"] <= 1
    assert figures["ratio_of_medians"] == pytest.approx(
        figures["sir_time_median_s"] / figures["tracik_time_median_s"]
    )


def test_bench_ik_against_tracik_refuses_what_it_would_ignore(capsys, monkeypatch):
    """``--vs tracik`` times SIR with its defaults: --option or --solver is an error naming
    them; a bad size and a missing pytracik get their own messages."""
    from armplan.bench.ik_vs import VsConfig, run_vs_tracik

    code, _, err = run(capsys, "bench", "ik", "--vs", "tracik", "--option", "kappa=0.3")
    assert code == 2 and "drop --solver and --option" in err
    code, _, err = run(capsys, "bench", "ik", "--vs", "tracik", "--solver", "sir")
    assert code == 2 and "drop --solver and --option" in err
    with pytest.raises(armplan.InvalidArgumentError, match="n and seeds must be >= 1"):
        VsConfig("irb120", n=0)
    monkeypatch.setitem(sys.modules, "pytracik", None)  # import now raises ImportError
    with pytest.raises(armplan.errors.MissingDependencyError, match=r"armplan\[bench\]"):
        run_vs_tracik(armplan.load_robot("irb120"), VsConfig("irb120", n=1))


def test_bench_pipeline_runs_small_and_writes_json(capsys, tmp_path):
    scene = Path(__file__).resolve().parents[1] / "examples" / "scenes" / "irb120_pick.yaml"
    out = tmp_path / "pipeline.json"
    code, text, _ = run(
        capsys,
        "bench",
        "pipeline",
        "--scene",
        str(scene),
        "--n",
        "3",
        "--seeds",
        "1",
        "--planner",
        "RRTConnect",
        "--json",
        str(out),
        "--quiet",
        *UNTIMED,
    )
    assert code == 0 and "goal set (all free IK solutions)" in text
    record = json.loads(out.read_text())
    f = record["figures"]
    assert record["poses_done"] == 3 and f["all_success_rate"] >= f["nearest_success_rate"]
    assert f["query_seeds"] == 1 and f["query_median_plan_s"] > 0


def test_view_and_demo_take_the_plans_time_limit(capsys, tmp_path, monkeypatch):
    """``view`` and ``demo`` hand ``--time`` to their plans; ``view`` without a goal plans
    nothing, so a time there is refused rather than ignored; the CLI's copies of the
    pipeline's defaults are the pipeline's."""
    import inspect

    import armplan.demo
    import armplan.pipeline
    from armplan.cli_pipeline import MAX_TIME_S, PLAN_TIME_S
    from armplan.planning import plan as plan_function

    planning = sys.modules[plan_function.__module__]
    assert MAX_TIME_S == planning.MAX_TIME_S
    for fn in (armplan.pipeline.plan_to_pose, armplan.demo.run_demo):
        assert inspect.signature(fn).parameters["time_limit"].default == PLAN_TIME_S
    code, _, err = run(capsys, "view", "--scene", "irb120_pick", "--time", "5")
    assert code == 2 and "--time limits the plan to a goal, and none was given" in err
    asked = []
    real = armplan.pipeline.plan_to_pose

    def spy(*args, **kwargs):  # records the limit asked for, plans without the clock
        asked.append(kwargs["time_limit"])
        return real(*args, **{**kwargs, "time_limit": UNTIMED_S})

    monkeypatch.setattr(armplan.pipeline, "plan_to_pose", spy)
    html = str(tmp_path / "v.html")
    for more in ([], ["--time", "123"]):
        code, out, _ = run(capsys, "view", "--scene", "five_obstacles", "--goal-position",
                           "0.9", "0.9", "--html", html, *more)  # fmt: skip
        assert code == 0 and out.startswith("solved"), out
    assert asked == [PLAN_TIME_S, 123.0]
    monkeypatch.setattr(armplan.demo, "run_demo", lambda **kw: f"demo {kw}")
    code, out, _ = run(capsys, "demo", "--time", "7", "--out", str(tmp_path / "d"))
    assert code == 0 and "'time_limit': 7.0" in out
    for bad in ("0", "2e6", "abc"):
        code, _, err = run(capsys, "demo", "--time", bad)
        assert code == 2 and "--time" in err and "Traceback" not in err, (bad, err)


def test_plan_pose_arguments(capsys):
    """The CLI's --choose values are the pipeline's; contradictory goals are refused in one
    line with exit 2."""
    from armplan.cli_pipeline import CHOICES
    from armplan.pipeline import CHOICES as PIPELINE_CHOICES

    assert CHOICES == PIPELINE_CHOICES
    scene = str(Path(__file__).resolve().parents[1] / "examples" / "scenes" / "irb120_pick.yaml")
    cases = [
        (["--query", "pick", "--goal-rpy", "0", "0", "0"], "give --query NAME or the goal"),
        (["--goal-quaternion", "1", "0", "0", "0"], "an orientation needs --goal-position"),
        (["--goal-position", "0.3"], "takes X Y (planar arms) or X Y Z"),
        ([], "give the goal"),
    ]
    for extra, message in cases:
        code, _, err = run(capsys, "plan-pose", "--scene", scene, *extra)
        assert code == 2 and message in err and "Traceback" not in err, (extra, err)


def test_unwritable_outputs_are_refused_before_planning(capsys, tmp_path):
    scene = str(Path(__file__).resolve().parents[1] / "examples" / "scenes" / "irb120_pick.yaml")
    for flag, target in (("--html", "/proc/x.html"), ("--png", str(tmp_path))):
        code, out, err = run(capsys, "plan-pose", "--scene", scene, "--query", "pick", flag, target)
        assert code == 2 and f"{flag} " in err and "Traceback" not in err, err
        assert "solved" not in out  # refused before any work
    code, _, err = run(capsys, "bench", "pipeline", "--json", "/proc/x.json", "--n", "1")
    assert code == 2 and "--json '/proc/x.json' cannot be written" in err


def test_a_closed_pipe_ends_the_command_quietly():
    """``armplan ik ... | head -1``: no BrokenPipeError traceback."""
    done = subprocess.run(
        f"{sys.executable} -m armplan.cli ik --robot irb120 --solver sir --position 0.3 0.1 0.4 "
        "--mask position | head -1",
        shell=True,
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert done.stdout.startswith("irb120: IK (sir) solved")
    assert "Traceback" not in done.stderr and "BrokenPipe" not in done.stderr, done.stderr


@pytest.mark.parametrize(
    "argv",
    [
        ["ik", "--position", "0.3", "0", "0.5", "--rpy", "0", "0", "0", "--seed", "-1"],
        ["bench", "ik", "--n", "2", "--seed", "-1"],
        ["demo", "--seed", "abc"],
        ["bench", "pipeline", "--n", "1", "--seed", "2147483648"],
    ],
)
def test_bad_seeds_are_one_line_errors(capsys, argv):
    with pytest.raises(SystemExit) as stop:
        main(argv)
    assert stop.value.code == 2
    err = capsys.readouterr().err
    assert "argument --seed: must be" in err and "Traceback" not in err
