"""Scene files: YAML and JSON agree, frames are applied, every malformed entry is named."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

import armplan
from armplan.collision import SceneError, load_scene, parse_scene

SCENES = Path(__file__).parent.parent / "examples" / "scenes"


def test_yaml_and_json_describe_the_same_scene():
    a = load_scene(SCENES / "five_obstacles.yaml")
    b = load_scene(SCENES / "five_obstacles.json")
    assert [o.name for o in a.obstacles] == ["pin", "rail", "triangle", "ell", "crate"]
    Q = a.robot.random_configurations(400, seed=1)
    np.testing.assert_array_equal(a.world.in_collision_batch(Q), b.world.in_collision_batch(Q))
    assert a.link_radius == 0.0 and a.robot.dof == 2
    assert [q.name for q in a.queries] == [q.name for q in b.queries] == ["q1", "q2", "q3"]
    np.testing.assert_array_equal(a.query("q3").goal, b.query("q3").goal)


def test_camera_frame_is_base_from_camera():
    scene = load_scene(SCENES / "five_obstacles.yaml")
    crate = scene.world.geometry.geometryObjects[-1]
    # camera at (0, 2, 1.5) looking down (rpy 180, 0, -90 deg): (0.4, 1.0, 1.5) -> (-1.0, 1.6, 0)
    np.testing.assert_allclose(crate.placement.translation, [-1.0, 1.6, 0.0], atol=1e-12)


def test_planar_lengths_and_radius():
    scene = parse_scene(
        {
            "robot": {"name": "planar2r", "lengths": [0.7, 0.5], "link_radius": 0.05},
            "obstacles": [{"type": "point", "position": [1.0, 0.0]}],
        }
    )
    np.testing.assert_allclose(scene.robot.fk([0, 0]).position, [1.2, 0, 0])
    assert scene.world.distance([0.0, 0.0]).distance == pytest.approx(-0.05)


def _scene(obstacle):
    return {
        "robot": {"name": "planar2r"},
        "obstacles": [{"type": "point", "position": [1, 1]}, obstacle],
    }


@pytest.mark.parametrize(
    ("obstacle", "words"),
    [
        ({"type": "blob"}, r"obstacles\[1\]\.type: unknown obstacle type 'blob'; valid: point"),
        ({"type": "polygon", "vertices": [[0, 0], [1, 0]]}, r"obstacles\[1\]\.vertices: .*>= 3"),
        (
            {"type": "polygon", "vertices": [[0, 0], [1, 1], [1, 0], [0, 1]]},
            r"obstacles\[1\]\.vertices: .*self-intersecting",
        ),
        ({"type": "point", "position": [float("nan"), 0]}, r"obstacles\[1\]\.position: .*finite"),
        ({"type": "segment"}, r"obstacles\[1\]: a segment needs field\(s\) \['points'\]"),
        (
            {"type": "box", "size": [1, 1, 1], "frame": "camera"},
            r"obstacles\[1\]\.frame: unknown frame 'camera'; frames: base",
        ),
        ({"type": "box", "size": [1, 1, 1], "colour": "red"}, r"unknown field\(s\) \['colour'\]"),
        (
            {
                "type": "box",
                "size": [1, 1, 1],
                "pose": {"position": [0, 0, 0], "rpy": [0, 0, 0], "matrix": np.eye(4).tolist()},
            },
            r"obstacles\[1\]\.pose: give one orientation",
        ),
        ({"type": "sphere", "radius": -1}, r"obstacles\[1\]\.radius: .*>= 0"),
    ],
)
def test_malformed_entries_are_named(obstacle, words):
    with pytest.raises(SceneError, match=words):
        parse_scene(_scene(obstacle), "scene.yaml")


def test_malformed_files(tmp_path: Path):
    bad_yaml = tmp_path / "bad.yaml"
    bad_yaml.write_text("robot: {name: planar2r\nobstacles: [")
    with pytest.raises(SceneError, match=r"bad\.yaml: not valid YAML"):
        load_scene(bad_yaml)
    bad_json = tmp_path / "bad.json"
    bad_json.write_text(json.dumps({"robot": {"name": "kuka"}, "obstacles": []}))
    with pytest.raises(SceneError, match=r"bad\.json: robot: unknown robot 'kuka'"):
        load_scene(bad_json)
    with pytest.raises(SceneError, match="cannot read scene file"):
        load_scene(tmp_path / "missing.yaml")
    with pytest.raises(SceneError, match=r"top level: unknown key\(s\) \['obstacle'\]"):
        parse_scene({"robot": {"name": "planar2r"}, "obstacle": []}, "s.yaml")
    with pytest.raises(SceneError, match=r"robot\.l1: must be a finite number"):
        parse_scene({"robot": {"name": "planar2r", "l1": "long"}}, "s.yaml")


def test_urdf_and_srdf_beside_the_scene_and_allowed_collisions(tmp_path: Path):
    """Relative robot files are read beside the scene; allowed_collisions reach the world."""
    from armplan.robot.loaders import builtin_urdf_dir

    for name in ("irb120.urdf", "irb120.srdf"):
        (tmp_path / name).write_text((builtin_urdf_dir() / name).read_text())
    scene_file = tmp_path / "cell.yaml"
    scene_file.write_text(
        "robot: {urdf: irb120.urdf, srdf: irb120.srdf}\n"
        "obstacles:\n"
        "  - {type: box, name: table, size: [1, 1, 0.1], pose: {position: [0, 0, 0.0]}}\n"
        "allowed_collisions: [[base_link, table]]\n"
    )
    scene = load_scene(scene_file)
    assert scene.robot.srdf_path == tmp_path / "irb120.srdf"
    assert scene.world.allowed == (("base_link", "table"),)
    assert scene.world.fixed_pairs == ()  # base_link's two boxes against the table: allowed
    scene_file.write_text(
        scene_file.read_text().replace("allowed_collisions: [[base_link, table]]\n", "")
    )
    with pytest.raises(
        SceneError,
        match=r"obstacles\[0\]: .table. overlaps .base_link.*allowed_collisions: "
        r"\[\[base_link, table\]\]",
    ):
        load_scene(scene_file)


@pytest.mark.parametrize(
    ("allowed", "words"),
    [
        ("base_link", r"allowed_collisions: must be a list of \[name, name\] pairs"),
        ([["base_link"]], r"allowed_collisions: must be a list"),
        ([["base_link", "tabel"]], r"allowed_collisions: .*nothing named 'tabel'"),
    ],
)
def test_bad_allowed_collisions(allowed, words):
    data = {"robot": {"name": "irb120"}, "obstacles": [], "allowed_collisions": allowed}
    with pytest.raises(SceneError, match=words):
        parse_scene(data, "s.yaml")


def test_panda_scene_file_loads_with_its_fixed_pairs_decided():
    scene = load_scene(Path(__file__).parents[1] / "examples/scenes/panda_pyroboplan.yaml")
    assert scene.world.broadphase
    assert len(scene.world.fixed_pairs) == 5  # panda_link0 against each obstacle, once
    ready = [0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785]  # the Panda's usual ready pose
    assert scene.world.in_collision(scene.robot.neutral())  # upright, through sphere_1
    assert not scene.world.in_collision(ready)


def test_queries_and_the_point_robot():
    data = {
        "robot": {"name": "point2d", "bounds": [[0, 10], [0, 5]], "radius": 0.1},
        "obstacles": [{"type": "polygon", "vertices": [[4, 0], [5, 0], [5, 4], [4, 4]]}],
        "queries": [
            {"name": "across", "start": [1, 1], "goal": [9, 1]},
            {"name": "up", "start": [1, 1], "goal": [1, 4.5], "degrees": True},
        ],
    }
    scene = parse_scene(data, "map.yaml")
    assert scene.robot.dof == 2 and scene.link_radius == 0.1
    assert scene.world.in_collision([4.5, 1.0]) and scene.world.in_collision([3.95, 1.0])
    assert not scene.world.in_collision([3.85, 1.0])  # radius 0.1 from the wall's face at 4
    np.testing.assert_array_equal(scene.query("up").goal, [1, 4.5])  # prismatic: no degrees
    with pytest.raises(SceneError, match="no query 'down'; queries: across, up"):
        scene.query("down")
    arm = parse_scene(
        {
            "robot": {"name": "planar2r"},
            "queries": [{"name": "q", "start": [90, 0], "goal": [0, 45], "degrees": True}],
        },
        "arm.yaml",
    )
    np.testing.assert_allclose(arm.query("q").start, [np.pi / 2, 0])


@pytest.mark.parametrize(
    ("queries", "words"),
    [
        ({"name": "a"}, r"queries: must be a list"),
        ([{"name": "a", "start": [0, 0]}], r"queries\[0\]: a query needs field\(s\) \['goal'\]"),
        ([{"name": "a", "start": [0], "goal": [0, 0]}], r"queries\[0\]\.start: needs 2 finite"),
        ([{"name": "a", "start": [0, 0], "goal": [0, "x"]}], r"queries\[0\]\.goal: needs 2"),
        ([{"name": "a", "start": [0, 0], "goal": [0, 9]}], r"queries\[0\]\.goal: goal\[1\]"),
        ([{"name": "a", "start": [0, 0], "goal": [0, 0], "degree": True}], r"\['degree'\]"),
        ([{"name": "a", "start": [0, 0], "goal": [0, 0], "degrees": "no"}], "true or false"),
        ([{"name": "a", "start": [0, 0], "goal": [0, 0]}] * 2, "used by an earlier query"),
    ],
)
def test_bad_queries_are_named(queries, words):
    with pytest.raises(SceneError, match=words):
        parse_scene({"robot": {"name": "planar2r"}, "queries": queries}, "s.yaml")


@pytest.mark.parametrize(
    ("robot", "words"),
    [
        ({"name": "point2d"}, "point2d needs 'bounds"),
        ({"name": "point2d", "bounds": [[0, 1]]}, r"robot\.bounds: bounds must be two"),
        ({"name": "point2d", "bounds": [[0, 1], [0, 1]], "size": 1}, r"unknown field\(s\)"),
        ({"name": "point2d", "bounds": [[0, 1], [0, 1]], "radius": -1}, r"radius: must be >= 0"),
    ],
)
def test_bad_point_robots(robot, words):
    with pytest.raises(SceneError, match=words):
        parse_scene({"robot": robot}, "s.yaml")


@pytest.mark.parametrize(
    ("robot", "message"),
    [
        ({"name": "planar2r", "lenghts": [1, 1]}, r"unknown field\(s\) \['lenghts'\] for planar2r"),
        ({"name": "planar2r", "link_raduis": 0.1}, r"\['link_raduis'\]"),
        ({"name": "planar2r", "degree": True, "limits": [[-90, 90]] * 2}, r"\['degree'\]"),
        ({"name": "planar2r", "degrees": "no", "limits": [[-1, 1]] * 2}, "must be true or false"),
        ({"name": "irb120", "limits": [[0, 1]] * 6}, r"\['limits'\] for irb120; valid: name"),
    ],
)
def test_misspelt_or_misplaced_robot_fields_are_errors(robot, message):
    """A key that would be ignored (and a limit then read in the wrong unit) is an error
    naming the valid ones."""
    with pytest.raises(SceneError, match=message):
        parse_scene({"robot": robot})


def test_degrees_must_be_a_boolean_in_poses():
    spec = {
        "robot": {"name": "irb120"},
        "obstacles": [
            {
                "type": "box",
                "size": [0.1] * 3,
                "pose": {"position": [1, 1, 1], "rpy": [0, 0, 90], "degrees": "yes"},
            }
        ],
    }
    with pytest.raises(SceneError, match=r"obstacles\[0\].pose.degrees: must be true or false"):
        parse_scene(spec)


def test_a_urdf_robot_with_package_dirs_and_locked_joints_needs_no_python(tmp_path):
    """The Panda from its URDF file in example-robot-data, meshes through package_dirs,
    fingers locked, in a scene file alone: the same robot as load_robot('panda')."""
    from armplan.robot.loaders import erd_share_dir

    share = erd_share_dir()
    assert share is not None
    urdf = share / "example-robot-data" / "robots" / "panda_description" / "urdf" / "panda.urdf"
    scene_file = tmp_path / "panda.yaml"
    scene_file.write_text(
        "robot:\n"
        f"  urdf: {urdf}\n"
        f"  package_dirs: [{share}]\n"
        "  locked_joints: [panda_finger_joint1, panda_finger_joint2]\n"
        "  ee_frame: panda_hand_tcp\n"
        "obstacles:\n"
        "  - {type: box, name: ground, size: [2, 2, 0.3], pose: {position: [0, 0, -0.151]}}\n"
    )
    scene = load_scene(scene_file)
    named = armplan.load_robot("panda")
    assert scene.robot.dof == named.dof == 7
    assert scene.robot.ee_frame == "panda_hand_tcp"
    q = named.random_configuration(3)
    np.testing.assert_allclose(
        scene.robot.fk(q, "panda_hand").position, named.fk(q, "panda_hand").position, atol=1e-14
    )
    assert scene.robot.collision_model.ngeoms == named.collision_model.ngeoms
    for bad, message in (
        ("  locked_joints: panda_finger_joint1\n", "robot.locked_joints: must be a list"),
        ("  package_dirs: [1]\n", "robot.package_dirs: must be a list"),
        ("  ee_frame: [a]\n", "robot.ee_frame: must be a frame name"),
    ):
        scene_file.write_text(f"robot:\n  urdf: {urdf}\n{bad}obstacles: []\n")
        with pytest.raises(armplan.ArmplanError, match=message):
            load_scene(scene_file)
