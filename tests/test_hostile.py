"""Issue 13's hostile inputs, each by its exact input: one-line errors of armplan's own, no
traceback, no hang, nothing half-written (the generated ones are in ``test_fuzz.py``)."""

from __future__ import annotations

import json
import os
import select
import signal
import threading
import time
from pathlib import Path

import numpy as np
import pytest

import armplan
from armplan import ik
from armplan.cli import INTERNAL_ERROR, main
from armplan.collision.scene import SceneError, load_scene, parse_scene


def run(capsys, *args: str) -> tuple[int, str, str]:
    try:
        code = main(list(args))
    except SystemExit as exc:
        code = exc.code
    out = capsys.readouterr()
    return code, out.out, out.err


def _one_error_line(err: str) -> str:
    lines = [line for line in err.splitlines() if line.strip()]
    assert len(lines) == 1 and lines[0].startswith("armplan: error:"), lines
    return lines[0]


@pytest.mark.parametrize(
    ("option", "message"),
    [
        ("kappa=abc", "must be a number"),
        ("max_iterations=2.5", "must be a whole number"),
        ("refine='no'", "must be true or false"),
    ],
)
def test_solver_options_of_the_wrong_type(capsys, option, message):
    solver = "clik" if option.startswith("max_iterations") else "sir"
    code, _, err = run(
        capsys, "bench", "ik", "--n", "1", "--solver", solver, "--option", option, "--quiet"
    )
    assert code == 2 and message in _one_error_line(err)


def test_option_types_in_the_api(irb120):
    target = irb120.fk(np.zeros(6))
    with pytest.raises(armplan.InvalidArgumentError, match="whole number"):
        ik.solve(irb120, target, "clik", max_iterations=None)
    assert ik.solve(irb120, target, "sir", kernel=0).success  # 0 and 1 count as booleans


@pytest.mark.parametrize(("resolution", "size"), [("0.001", "121 GiB"), ("1e-300", "inf")])
def test_grids_too_large_are_refused_before_allocation(capsys, resolution, size):
    code, _, err = run(
        capsys, "cspace", "--scene", "examples/scenes/point.yaml", "--resolution", resolution
    )
    line = _one_error_line(err)
    assert code == 2 and size in line and "cells" in line


def test_bench_fk_refuses_a_billion_configurations(capsys):
    code, _, err = run(capsys, "bench", "fk", "--n", "1000000000")
    line = _one_error_line(err)
    assert code == 2 and "GiB" in line and "10,000,000" in line


def test_bench_fk_keeps_finished_timings_on_ctrl_c(monkeypatch, irb120):
    from armplan.bench import fk

    calls = {"n": 0}
    real = fk._median_time

    def stopped(run, repeats):
        calls["n"] += 1
        if calls["n"] == 2:
            raise KeyboardInterrupt
        return real(run, repeats)

    monkeypatch.setattr(fk, "_median_time", stopped)
    record = fk.run_fk_benchmark(irb120, fk.FKBenchConfig("irb120", n=20, repeats=1))
    assert record["interrupted"]
    assert record["figures"]["pinocchio_per_call_s"] > 0
    assert record["figures"]["fk_per_call_s"] is None
    assert "interrupted" in fk.format_fk_report(record)


def test_a_second_ctrl_c_is_ignored_while_a_benchmark_finishes():
    from armplan.bench.report import interrupt_once

    # what the process had before (Python's default handler; SIG_IGN where it was started
    # with SIGINT ignored, as a non-interactive shell's background job is)
    before = signal.getsignal(signal.SIGINT)
    with interrupt_once():
        with pytest.raises(KeyboardInterrupt):
            os.kill(os.getpid(), signal.SIGINT)
            time.sleep(1)
        os.kill(os.getpid(), signal.SIGINT)  # ignored: the record is being written
        time.sleep(0.05)
    assert signal.getsignal(signal.SIGINT) is before


def test_an_unexpected_exception_is_one_line_with_status_3(capsys, monkeypatch):
    import armplan.cli as cli

    def broken(_args):
        raise ZeroDivisionError("float division by zero")

    monkeypatch.setattr(cli, "cmd_robots", broken)
    code, _, err = run(capsys, "robots")
    assert code == INTERNAL_ERROR
    assert err.strip().splitlines() == [
        "armplan: internal error: ZeroDivisionError: float division by zero (a bug; rerun "
        "with --debug for the traceback)"
    ]
    with pytest.raises(ZeroDivisionError):
        main(["--debug", "robots"])


@pytest.mark.skipif(not hasattr(os, "mkfifo"), reason="no FIFOs here")
def test_a_scene_on_a_fifo_or_a_device_is_refused_not_read(tmp_path):
    fifo = tmp_path / "scene.yaml"
    os.mkfifo(fifo)
    done: list[BaseException] = []

    def load() -> None:
        try:
            load_scene(fifo)
        except SceneError as exc:
            done.append(exc)

    reader = threading.Thread(target=load, daemon=True)
    reader.start()
    reader.join(5)
    assert done and "not a regular file" in str(done[0])  # a hang fails here
    with pytest.raises(SceneError, match="not a regular file"):
        load_scene("/dev/zero")
    with pytest.raises(SceneError, match="a folder"):
        load_scene(tmp_path)


def test_scene_fields_found_by_the_fuzz_suite(tmp_path):
    base = {"robot": {"name": "planar2r", "l1": 1.0, "l2": 0.8}}
    bad = [
        ({**base, "obstacles": [{"type": ["point"], "position": [1, 1]}]}, "obstacle type"),
        ({**base, "frames": {"base": {"position": [0, 0, 1]}}}, "reserved"),
        ({"robot": {"name": "planar2r", "l1": 1e300, "l2": 0.8}}, r"\(0, 1000\] m"),
        ({"robot": {"name": "planar2r", "link_radius": 1e-300}}, r"0 or in \[1e-09, 1000\] m"),
        ({**base, "obstacles": [{"type": "point", "position": [1e300, 0]}]}, "±1e\\+06 m"),
        ({**base, "obstacles": [{"type": "point", "position": "a"}]}, "must be numbers"),
    ]
    for doc, message in bad:
        with pytest.raises(SceneError, match=message):
            parse_scene(doc, "s.yaml")


def test_targets_and_arguments_found_by_the_fuzz_suite(irb120):
    from armplan.collision.obstacles import Point, Segment
    from armplan.cspace.grid import CGrid

    far = armplan.Pose.from_rpy([1e300, 0, 0], [0, 0, 0])
    with pytest.raises(armplan.InvalidArgumentError, match="metres expected"):
        ik.solve(irb120, far, "sir")
    with pytest.raises(armplan.ShapeError, match="numbers"):
        Point(position={})
    with pytest.raises(armplan.ShapeError, match="numbers"):
        Segment(points="ab")
    with pytest.raises(armplan.ShapeError, match="lower"):
        CGrid(lower=True, upper=True)
    with pytest.raises(armplan.ShapeError, match="numbers"):
        ik.solve(irb120, irb120.fk(np.zeros(6)), "opw").nearest(np.zeros(6), max_jump="a")


def test_shipped_scenes_are_found_by_name(capsys, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    for name in ("point", "point.yaml", "examples/scenes/point.yaml"):
        code, out, _ = run(capsys, "cspace", "--scene", name, "--resolution", "10")
        assert code == 0 and "C-space" in out
    code, _, err = run(capsys, "cspace", "--scene", "nowhere.yaml")
    assert code == 2 and "nowhere.yaml" in _one_error_line(err)


@pytest.mark.skipif(not hasattr(os, "mkfifo"), reason="no FIFOs here")
def test_outputs_onto_a_fifo_are_written_through_not_replaced(capsys, tmp_path):
    """``--json`` onto a FIFO (or /dev/stdout, /dev/null) writes through it: the rename of an
    atomic write used to put a regular file in place of /dev/null when run as root."""
    fifo = tmp_path / "out.json"
    os.mkfifo(fifo)
    reader = _fifo_reader(fifo)  # open before the command: no race with a reader thread
    try:
        code, _, err = run(capsys, "bench", "fk", "--n", "5", "--repeats", "1", "--json", str(fifo))
        got = _drain(reader)
    finally:
        os.close(reader)
    assert code == 0, err
    assert fifo.is_fifo() and b'"benchmark": "fk"' in got


def _fifo_reader(fifo: Path) -> int:
    """The FIFO's read end, opened without waiting for a writer: a writer's open then
    succeeds at once, and what it writes (less than the pipe's 64 KiB) waits in the pipe."""
    return os.open(fifo, os.O_RDONLY | os.O_NONBLOCK)


def _drain(fd: int) -> bytes:
    """Everything in the pipe, up to its end (every writer gone). BlockingIOError if a writer
    still holds it open with nothing more written."""
    chunks = []
    while chunk := os.read(fd, 65536):
        chunks.append(chunk)
    return b"".join(chunks)


@pytest.mark.skipif(not Path("/dev/full").exists(), reason="no /dev/full here")
def test_a_full_disk_and_a_folder_as_the_output_file(capsys, tmp_path):
    code, _, err = run(capsys, "bench", "fk", "--n", "5", "--repeats", "1", "--json", "/dev/full")
    assert code == 2 and "No space left" in _one_error_line(err)
    assert Path("/dev/full").is_char_device()
    code, _, err = run(capsys, "bench", "fk", "--n", "5", "--json", str(tmp_path))
    assert code == 2 and "is a folder" in _one_error_line(err)


def test_messages_name_what_was_meant(capsys, tmp_path):
    code, _, err = run(capsys, "fk", "--robot", str(tmp_path), "--q", "0")
    assert code == 2 and "is a folder" in _one_error_line(err)
    code, _, err = run(capsys, "fk", "--q", "90", "0", "0", "0", "0", "0")  # degrees, unsaid
    assert code == 0 and "note:" in err and "in degrees?" in err
    code, _, err = run(
        capsys, "plan", "--scene", "examples/scenes/point.yaml", "--start", "100", "20",
        "--goal", "0", "0",
    )  # fmt: skip
    assert code == 2 and "in degrees?" in _one_error_line(err)


def test_a_urdf_whose_mesh_file_is_not_a_mesh(tmp_path):
    from armplan.collision import CollisionWorld

    (tmp_path / "notamesh.stl").write_text("hello, not a mesh")
    (tmp_path / "m.urdf").write_text(
        '<robot name="m"><link name="base"/><link name="l1"><collision><geometry>'
        '<mesh filename="notamesh.stl"/></geometry></collision></link>'
        '<joint name="j1" type="revolute"><parent link="base"/><child link="l1"/>'
        '<axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>'
        "</robot>"
    )
    robot = armplan.load_robot(str(tmp_path / "m.urdf"))
    with pytest.raises(armplan.URDFError, match="cannot be loaded") as caught:
        CollisionWorld(robot, [])
    assert "\n" not in str(caught.value)


def test_ctrl_c_while_the_command_starts_is_quiet():
    """Ctrl-C during the imports (numpy, Pinocchio, numba: the first half second) printed a
    traceback from inside an import; the entry point (armplan._entry) ends it quietly."""
    import subprocess
    import sys

    script = Path(sys.executable).parent / "armplan"
    if not script.exists():
        pytest.skip("the console script is not installed beside this interpreter")
    proc = subprocess.Popen(
        [str(script), "bench", "fk", "--n", "100000", "--quiet"],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    # inside the imports, after the entry point's handler: numpy's core is mapped (the
    # package itself imports no numpy). A fixed sleep landed before the handler on a slow start.
    maps = Path(f"/proc/{proc.pid}/maps")
    if not maps.exists():
        proc.kill()
        pytest.skip("no /proc to see the imports progress")
    deadline = time.monotonic() + 120
    while "_multiarray_umath" not in maps.read_text() and time.monotonic() < deadline:
        time.sleep(0.002)
    proc.send_signal(signal.SIGINT)
    _, err = proc.communicate(timeout=60)
    assert proc.returncode == 130 and "Traceback" not in err, err


def test_import_armplan_is_light():
    """``import armplan`` loads no numpy, Pinocchio or numba until they are used (PEP 562),
    so the command's Ctrl-C handling is in place before the heavy imports."""
    import subprocess
    import sys

    code = "import sys, armplan; print('numpy' in sys.modules, 'pinocchio' in sys.modules)"
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert done.stdout.split() == ["False", "False"], done.stderr
    assert armplan.Pose.identity().position.tolist() == [0, 0, 0]  # loaded on first use
    assert "load_robot" in dir(armplan)


def test_one_json_option_everywhere(capsys, tmp_path):
    """``--json`` alone prints the record and nothing else; ``--json FILE`` writes it and
    prints the usual text, in the commands (a flag before) and the benchmarks (FILE only)."""
    import json

    fk = ["fk", "--q", "0", "0", "0", "0", "0", "0"]
    code, out, _ = run(capsys, *fk, "--json")
    assert code == 0 and set(json.loads(out)) >= {"position", "quaternion_wxyz"}
    code, out, _ = run(capsys, *fk, "--json", str(tmp_path / "fk.json"))
    assert code == 0 and "position [m]" in out and "wrote" in out
    assert "matrix" in json.loads((tmp_path / "fk.json").read_text())
    bench = ["bench", "fk", "--n", "5", "--repeats", "1"]
    code, out, _ = run(capsys, *bench, "--json")
    assert code == 0 and json.loads(out)["benchmark"] == "fk"
    code, out, _ = run(capsys, *bench, "--json", str(tmp_path / "b.json"))
    assert code == 0 and "ratio to baseline" in out
    assert json.loads((tmp_path / "b.json").read_text())["benchmark"] == "fk"


def test_an_output_through_a_symlink_keeps_the_link(capsys, tmp_path):
    """``--json link`` writes the link's target (as root, ``--json /dev/stdout`` with stdout
    in a file replaced the link /dev/stdout by a regular file)."""
    real = tmp_path / "real.json"
    real.write_text("{}")
    link = tmp_path / "link.json"
    link.symlink_to(real.name)
    code, _, _ = run(capsys, "fk", "--q", "0", "0", "0", "0", "0", "0", "--json", str(link))
    assert code == 0 and link.is_symlink() and '"position"' in real.read_text()


def test_sizes_and_limits_found_by_a_new_user(capsys, monkeypatch):
    import armplan.cli as cli

    plan = ["plan", "--scene", "five_obstacles", "--start", "10", "-20", "--goal", "120", "30"]
    code, _, err = run(capsys, *plan, "--degrees", "--time", "1e10")  # OMPL: a past deadline
    assert code == 2 and "--time must be in" in _one_error_line(err)

    def huge(_args):
        raise MemoryError("Unable to allocate 43.7 TiB")

    monkeypatch.setattr(cli, "cmd_robots", huge)
    code, _, err = run(capsys, "robots")
    assert code == 2 and "not enough memory" in _one_error_line(err)


def test_yaml_numbers_without_a_dot_and_the_radius_field_named(tmp_path):
    """PyYAML (YAML 1.1) read ``link_radius: 1e-12`` as the string '1e-12'; and a radius out
    of range was reported under ``allowed_collisions``."""
    scene = tmp_path / "s.yaml"
    scene.write_text(
        "robot: {name: planar2r, l1: 1.0, l2: 0.8, link_radius: 2e-3}\n"
        "obstacles: [{type: point, position: [1.3, 5e-1], name: p}]\n"
    )
    loaded = load_scene(scene)
    assert loaded.link_radius == 0.002 and loaded.obstacles[0].position[1] == 0.5
    scene.write_text("robot: {name: planar2r, link_radius: 1e-12}\n")
    with pytest.raises(SceneError, match=r"robot\.link_radius: link_radius must be 0 or in"):
        load_scene(scene)


def test_a_fifo_nobody_reads_is_an_error_not_a_hang(capsys, tmp_path):
    """Opening a FIFO to write waits for a reader: with none, ``--json FIFO`` hung."""
    fifo = tmp_path / "out.json"
    os.mkfifo(fifo)
    code, _, err = run(capsys, "fk", "--q", "0", "0", "0", "0", "0", "0", "--json", str(fifo))
    assert code == 2 and "a FIFO that no process reads" in _one_error_line(err)
    assert fifo.is_fifo()


def test_json_dash_is_stdout(capsys, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    code, out, _ = run(capsys, "fk", "--q", "0", "0", "0", "0", "0", "0", "--json", "-")
    assert code == 0 and out.startswith('{"position"') and not (tmp_path / "-").exists()


@pytest.mark.parametrize(
    ("options", "message"),
    [
        (["schedule=1000000,"], "makes up to 1e+12 particles at level 0 of a filter over 2"),
        (["generic_schedule=40,", "structure='generic'"], "over 6 joints"),
        (["schedule=12,1000", "draws=64,8"], "6.4e+07 particles at level 1"),
        (["mode='uniform'", "particles=1000000000"], "is more than 10,000,000"),
        (["draws=100000000,"], "makes up to 1e+08 draws at level 0"),
    ],
)
def test_ik_filters_too_large_are_refused_before_allocation(capsys, options, message):
    """``schedule=(1000000,)`` asked numpy for 14 GB before failing."""
    args = ["ik", "--solver", "sir", "--position", "0.4", "0", "0.5", "--rpy", "0", "3", "0"]
    code, _, err = run(capsys, *args, *[a for o in options for a in ("--option", o)])
    assert code == 2 and message in _one_error_line(err)


def test_ik_takes_solver_options_and_reports_the_best_residual(capsys):
    args = ["ik", "--solver", "sir", "--position", "0.4", "0", "0.5", "--rpy", "0", "3", "0"]
    code, out, _ = run(capsys, *args, "--option", "kappa=0.5")
    assert code == 0 and "1 iteration," not in out and "1 iteration" in out
    code, _, err = run(capsys, *args, "--option", "kapa=0.5")
    assert code == 2 and "has no option(s) kapa; valid: schedule" in _one_error_line(err)
    code, out, _ = run(capsys, "ik", "--solver", "sir", "--position", "4", "0", "0.5",
                       "--mask", "position", "--json")  # fmt: skip
    record = json.loads(out)
    assert code == 1 and record["status"] == "unreachable"
    assert record["best_position_error"] == pytest.approx(3.44, abs=0.01)


def test_an_output_check_leaves_no_folder_behind(capsys, tmp_path):
    """The up-front check used to make the output's missing folders, left there when the
    command then refused its input."""
    out = tmp_path / "new" / "deep" / "x.json"
    code, _, err = run(capsys, "fk", "--q", "0", "0", "--json", str(out))
    assert code == 2 and "must have shape (6,)" in _one_error_line(err)
    assert not (tmp_path / "new").exists()
    code, _, err = run(capsys, "fk", "--q", *["0"] * 6, "--json", str(out))
    assert code == 0 and out.is_file()


def test_bench_plan_checks_its_output_folder_first(capsys, tmp_path):
    blocker = tmp_path / "plan"
    blocker.write_text("not a folder")
    code, _, err = run(capsys, "bench", "plan", "--out", str(blocker))
    assert code == 2 and "is a file; give a folder" in _one_error_line(err)


def test_a_urdf_path_on_a_fifo_is_refused_as_such(tmp_path):
    fifo = tmp_path / "robot.urdf"
    os.mkfifo(fifo)
    with pytest.raises(armplan.URDFError, match="is not a regular file"):
        armplan.load_robot(str(fifo))


def test_a_fifo_nobody_reads_is_refused_before_the_work(capsys, tmp_path, monkeypatch):
    import armplan.bench.ik as bench_ik

    def never(*_a, **_k):
        raise AssertionError("the benchmark ran")

    monkeypatch.setattr(bench_ik, "run_ik_benchmark", never)
    fifo = tmp_path / "out.json"
    os.mkfifo(fifo)
    code, _, err = run(capsys, "bench", "ik", "--n", "20", "--json", str(fifo))
    assert code == 2 and "a FIFO that no process reads" in _one_error_line(err)


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["--png", "a.png", "--json", "a.png"], "--png and --json are the same file 'a.png'"),
        (["--json", ""], "--json is empty; give a file name"),
    ],
)
def test_outputs_that_clash_or_are_empty_are_refused(capsys, tmp_path, monkeypatch, args, message):
    monkeypatch.chdir(tmp_path)
    pose = ["--position", "0.3", "0.1", "0.4", "--rpy", "180", "0", "90", "--degrees"]
    code, _, err = run(capsys, "ik", "--solver", "sir", *pose, *args)
    assert code == 2 and message in _one_error_line(err)
    assert not list(tmp_path.iterdir())


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["--out", "bp", "--json", "bp/plan.db"], "is inside --out 'bp', which the command fills"),
        (["--out", "bp", "--json", "bp/logs/a.log"], "is inside --out 'bp'"),
        (["--out", ""], "--out is empty; give a folder"),
    ],
)
def test_bench_plan_outputs_inside_its_folder_are_refused(capsys, tmp_path, monkeypatch, args,
                                                          message):  # fmt: skip
    """``--json bp/plan.db`` used to overwrite the Planner Arena database with the JSON."""
    monkeypatch.chdir(tmp_path)
    code, _, err = run(capsys, "bench", "plan", "--runs", "1", *args)
    assert code == 2 and message in _one_error_line(err)
    assert not list(tmp_path.iterdir())


def test_a_fifo_checked_is_let_go_when_the_command_fails(capsys, tmp_path):
    """The write end held for a FIFO checked up front is closed when the command then fails:
    its reader sees the end of the data instead of waiting."""
    fifo = tmp_path / "out.json"
    os.mkfifo(fifo)
    reader = _fifo_reader(fifo)
    try:
        code, _, err = run(capsys, "fk", "--q", "0", "0", "--json", str(fifo))
        got = _drain(reader)  # BlockingIOError if the command still held the write end
        hung_up = _writer_came_and_went(reader)
    finally:
        os.close(reader)
    assert code == 2 and "must have shape (6,)" in _one_error_line(err)
    assert got == b"" and hung_up


def _writer_came_and_went(fd: int) -> bool:
    """Whether a writer opened the FIFO and closed it again: Linux reports POLLHUP on its
    read end only then (never for a FIFO no writer has opened; checked)."""
    poller = select.poll()
    poller.register(fd, select.POLLIN | select.POLLHUP)
    return any(event & select.POLLHUP for _, event in poller.poll(0))


@pytest.mark.skipif(not Path("/dev/null").is_char_device(), reason="no /dev/null here")
def test_two_outputs_on_a_device_are_not_a_clash(capsys):
    pose = ["--position", "0.3", "0.1", "0.4", "--rpy", "180", "0", "90", "--degrees"]
    code, _, err = run(capsys, "ik", "--solver", "sir", *pose, "--png", "/dev/null",
                       "--json", "/dev/null")  # fmt: skip
    assert code == 0, err
    assert Path("/dev/null").is_char_device()


def test_a_note_never_comes_with_an_error(capsys):
    """Found by the fuzz suite: ``fk --q 45 ... --frame 0`` printed the out-of-limits note,
    then the unknown-frame error: two lines for an error."""
    code, _, err = run(capsys, "fk", "--q", "45", "0.1", "0", "0", "0", "0", "--frame", "0")
    assert code == 2 and "has no frame '0'" in _one_error_line(err)
    code, _, err = run(capsys, "fk", "--q", "45", "0.1", "0", "0", "0", "0")
    assert code == 0 and err.startswith("armplan: note: --q[0] (joint_1) = 45 rad is outside")
