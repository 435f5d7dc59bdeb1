"""A scene in the browser with meshcat: the robot, the obstacles, every IK solution of a goal
as a translucent ghost arm (red where it collides), the tool path as a line and the
trajectory as a meshcat animation. Offline: meshcat's viewer (three.js) ships inside the
package and is served by the local server :class:`meshcat.Visualizer` starts
(``http://127.0.0.1:7000/static/`` by default); :meth:`SceneView.save_html` writes a
self-contained page.

The shapes drawn are the collision world's own (:attr:`CollisionWorld.geometry`): what the
planner checked is what is seen. Robot links and obstacles are coal shapes (box, sphere,
cylinder, capsule, convex) or meshes from file; zero-thickness ones (a planar arm's segment
links, point obstacles) are drawn :data:`VISIBLE_RADIUS` × the robot's reach thick. Planar
scenes are seen from above, others from the front right. meshcat is imported when a
view is made, not with :mod:`armplan`.
"""

from __future__ import annotations

import contextlib
import io
import math
import os
import subprocess
from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
import pinocchio as pin
from numpy.typing import NDArray

from .._files import atomic_write_text
from ..collision.scene import PLANAR
from ..errors import InvalidArgumentError, MissingDependencyError, ViewerError
from ..robot.sweep import sweep_radii
from .screenshot import chromium, screenshot

if TYPE_CHECKING:
    from ..collision.scene import Scene
    from ..pipeline import GoalSolution, PipelineResult

__all__ = ["COLOURS", "VISIBLE_RADIUS", "SceneView", "chromium", "screenshot", "view_result"]

VISIBLE_RADIUS = 0.012  # × the robot's reach: drawn radius of zero-thickness links and points
COLOURS = {
    "robot": (0xE0, 0x70, 0x20, 1.0),  # orange
    "obstacle": (0x70, 0x80, 0x90, 0.9),
    "free": (0x30, 0xB0, 0x50, 0.35),  # ghost of a free IK solution
    "blocked": (0xE0, 0x20, 0x20, 0.35),  # ghost of one in collision or too close
    "path": (0xC0, 0x20, 0xC0, 1.0),
}


def _meshcat() -> Any:
    import warnings

    try:
        with warnings.catch_warnings():  # meshcat 0.3.2 imports pyzmq's deprecated ioloop
            warnings.simplefilter("ignore", DeprecationWarning)
            import meshcat
            import meshcat.animation
            import meshcat.geometry
            import meshcat.servers.zmqserver
            import meshcat.transformations
    except ImportError as exc:  # a required dependency: only a broken install lacks it
        raise MissingDependencyError(f"the viewer needs meshcat ({exc})") from None
    return meshcat


def _start_server() -> tuple[subprocess.Popen[bytes], str]:
    """meshcat's server as :mod:`armplan.viz._server` runs it, and its ZeroMQ address."""
    import sys

    process = subprocess.Popen(
        [sys.executable, "-u", "-m", "armplan.viz._server", str(os.getpid())],
        stdout=subprocess.PIPE,
        stderr=subprocess.DEVNULL,
        start_new_session=True,  # Ctrl-C in the terminal reaches armplan, which stops it
    )
    assert process.stdout is not None
    for raw in process.stdout:
        line = raw.decode("utf-8", "replace").strip()
        if line.startswith("zmq_url="):
            process.stdout.readline()  # web_url=...: the viewer asks the server for it
            return process, line.removeprefix("zmq_url=")
    process.wait()
    raise ViewerError(f"the meshcat server ended at start (status {process.returncode})")


class SceneView:
    """A meshcat view of ``scene`` (see the module doc); ``zmq_url`` joins a running meshcat
    server instead of starting one. Use as a context manager, or :meth:`close` it: the
    server is a subprocess."""

    def __init__(self, scene: Scene, zmq_url: str | None = None) -> None:
        mc = _meshcat()
        self._mc = mc
        self.scene = scene
        self.robot = scene.robot
        self.world = scene.world
        self._server: subprocess.Popen[bytes] | None = None
        if zmq_url is None:  # ours: on 127.0.0.1, ended with this process (viz._server)
            self._server, zmq_url = _start_server()
        try:
            with contextlib.redirect_stdout(io.StringIO()):  # meshcat prints its URL: .url
                self.viewer = mc.Visualizer(zmq_url=zmq_url)
        except BaseException:
            self._stop_server()
            raise
        try:
            self._build()
        except BaseException:
            self.close()  # the server subprocess must not outlive a failed view
            raise

    def _build(self) -> None:
        self.viewer.delete()
        geometry = self.world.geometry
        self._reach = float(np.max(sweep_radii(self.robot))) or 1.0
        self._thin = VISIBLE_RADIUS * self._reach
        self._data = self.robot.model.createData()
        self._gdata = pin.GeometryData(geometry)
        self._links = [
            i for i, o in enumerate(geometry.geometryObjects) if not o.name.startswith("obstacle:")
        ]
        for i, o in enumerate(geometry.geometryObjects):
            if i not in self._links:
                self._add(f"obstacles/{_node(o.name)}", o, COLOURS["obstacle"], o.placement)
        for i in self._links:
            o = geometry.geometryObjects[i]
            self._add(f"robot/{_node(o.name)}", o, COLOURS["robot"], None)
        self.show(self.robot.neutral())
        self._frame_camera()

    # the scene ------------------------------------------------------------------------------

    @property
    def url(self) -> str:
        """The page of the live viewer."""
        return str(self.viewer.url())

    def show(self, q: Sequence[float] | NDArray[np.float64]) -> None:
        """Put the robot at configuration ``q``."""
        for name, T in self._placements(q):
            self.viewer[f"robot/{name}"].set_transform(T)

    def add_ghosts(self, solutions: Sequence[GoalSolution]) -> None:
        """Every IK solution as a translucent arm: green where free, red where blocked (those
        outside the joint limits are not drawn)."""
        geometry = self.world.geometry
        for k, s in enumerate(solutions):
            if s.status == "outside_limits":
                continue
            colour = COLOURS["free"] if s.status == "free" else COLOURS["blocked"]
            for i in self._links:
                o = geometry.geometryObjects[i]
                self._add(f"ghosts/{k}/{_node(o.name)}", o, colour, None)
            for name, T in self._placements(s.q):
                self.viewer[f"ghosts/{k}/{name}"].set_transform(T)

    def add_path(self, points: NDArray[np.float64], name: str = "tool_path") -> None:
        """A polyline through ``points`` (n, 3) [m]."""
        mc = self._mc
        pts = np.asarray(points, dtype=np.float32).T
        material = mc.geometry.LineBasicMaterial(color=_hex(COLOURS["path"]), linewidth=3)
        self.viewer[name].set_object(mc.geometry.Line(mc.geometry.PointsGeometry(pts), material))

    def animate(
        self, times: NDArray[np.float64], positions: NDArray[np.float64], fps: float = 30.0
    ) -> None:
        """The trajectory (times (n,) [s], positions (n, dof)) as a meshcat animation,
        resampled at ``fps``; the robot rests at its last configuration."""
        mc = self._mc
        animation = mc.animation.Animation(default_framerate=fps)
        duration = float(times[-1]) if len(times) else 0.0
        frames = max(1, math.ceil(duration * fps))
        for f in range(frames + 1):
            i = min(int(np.searchsorted(times, f / fps)), len(times) - 1)
            with animation.at_frame(self.viewer, f) as frame:
                for name, T in self._placements(positions[i]):
                    frame[f"robot/{name}"].set_transform(T)
        self.viewer.set_animation(animation, play=True, repetitions=1)
        self.show(positions[-1])

    def html(self) -> str:
        """The current scene as a self-contained HTML page (no network needed)."""
        return str(self.viewer.static_html())

    def save_html(self, path: str | Path) -> Path:
        """Write :meth:`html` to ``path`` atomically."""
        return atomic_write_text(path, self.html())

    def close(self) -> None:
        """Stop the meshcat server this view started."""
        self._stop_server()

    def _stop_server(self) -> None:
        process = self._server
        if process is not None and process.poll() is None:
            process.terminate()
            try:
                process.wait(timeout=5)
            except subprocess.TimeoutExpired:
                process.kill()
                process.wait(timeout=5)

    def __enter__(self) -> SceneView:
        return self

    def __exit__(self, *_exc: object) -> None:
        self.close()

    # drawing --------------------------------------------------------------------------------

    def _frame_camera(self) -> None:
        """Put the camera where the robot's reach fills the view (meshcat's camera node is
        y-up: (x, z, -y) of the base frame), looking at the base."""
        reach = self._reach
        if self.robot.name in PLANAR:  # a planar arm: from above
            x, y, z = 0.05 * reach, -0.35 * reach, 2.6 * reach
        else:
            x, y, z = 1.6 * reach, -1.4 * reach, 1.1 * reach
        camera = self.viewer["/Cameras/default/rotated/<object>"]
        camera.set_property("position", [x, z, -y])

    def _placements(self, q: Sequence[float] | NDArray[np.float64]) -> list[tuple[str, NDArray]]:
        """(node name, 4×4 placement) of every robot link's shape at ``q``."""
        geometry = self.world.geometry
        qp = self.robot.to_pinocchio(np.asarray(q, dtype=np.float64))
        pin.framesForwardKinematics(self.robot.model, self._data, qp)
        pin.updateGeometryPlacements(self.robot.model, self._data, geometry, self._gdata)
        return [
            (_node(geometry.geometryObjects[i].name), self._gdata.oMg[i].homogeneous)
            for i in self._links
        ]

    def _add(self, node: str, obj: Any, colour: tuple, placement: pin.SE3 | None) -> None:
        shape, offset = _shape(self._mc, obj, self._thin)
        if shape is None:
            return
        r, g, b, alpha = colour
        material = self._mc.geometry.MeshLambertMaterial(
            color=(r << 16) + (g << 8) + b, opacity=alpha, transparent=alpha < 1.0
        )
        self.viewer[node]["shape"].set_object(shape, material)
        self.viewer[node]["shape"].set_transform(offset)
        if placement is not None:
            self.viewer[node].set_transform(placement.homogeneous)


def _node(name: str) -> str:
    return name.replace("/", "_").replace(":", "_").replace("#", "_")


def _hex(colour: tuple) -> int:
    r, g, b, _ = colour
    return (r << 16) + (g << 8) + b


def _shape(mc: Any, obj: Any, thin: float) -> tuple[Any, NDArray[np.float64]]:
    """meshcat geometry of a geometry object's shape and the 4×4 offset it needs (meshcat's
    cylinders run along y, coal's along z)."""
    import coal

    g, eye = obj.geometry, np.eye(4)
    along_z = mc.transformations.rotation_matrix(math.pi / 2, [1, 0, 0])
    if isinstance(g, coal.Box):
        return mc.geometry.Box((2 * np.asarray(g.halfSide)).tolist()), eye
    if isinstance(g, coal.Sphere):
        return mc.geometry.Sphere(max(g.radius, thin)), eye
    if isinstance(g, coal.Cylinder):
        return mc.geometry.Cylinder(2 * g.halfLength, g.radius), along_z
    if isinstance(g, coal.Capsule):  # a cylinder between hemispheres, as a convex mesh
        return _capsule(mc, max(g.radius, thin), g.halfLength), eye
    if isinstance(g, coal.ConvexBase):
        return _convex(mc, np.array(g.points())), eye
    path = getattr(obj, "meshPath", "")
    suffix = Path(path).suffix.lower()
    loaders = {
        ".stl": mc.geometry.StlMeshGeometry,
        ".obj": mc.geometry.ObjMeshGeometry,
        ".dae": mc.geometry.DaeMeshGeometry,
    }
    if suffix in loaders and Path(path).is_file():
        scale = np.diag([*np.asarray(obj.meshScale, dtype=float), 1.0])
        return loaders[suffix].from_file(path), scale
    return None, eye


def _convex(mc: Any, points: NDArray[np.float64]) -> Any:
    from scipy.spatial import ConvexHull

    hull = ConvexHull(points)
    return mc.geometry.TriangularMeshGeometry(points, hull.simplices)


def _capsule(mc: Any, radius: float, half_length: float) -> Any:
    """A capsule along z as the convex hull of two rings of spheres' points."""
    ring = np.linspace(0, 2 * math.pi, 16, endpoint=False)
    lat = np.linspace(0, math.pi / 2, 5)
    pts = []
    for sign in (-1.0, 1.0):
        for a in lat:
            for b in ring:
                pts.append(
                    [
                        radius * math.cos(a) * math.cos(b),
                        radius * math.cos(a) * math.sin(b),
                        sign * (half_length + radius * math.sin(a)),
                    ]
                )
    return _convex(mc, np.array(pts))


def view_result(scene: Scene, result: PipelineResult, zmq_url: str | None = None) -> SceneView:
    """A view of a pipeline result: the scene, the goal's IK solutions as ghosts, the tool
    path and the trajectory's animation (or the robot at the start when nothing was
    planned)."""
    if not hasattr(result, "solutions") or not hasattr(result, "trajectory"):
        raise InvalidArgumentError(
            f"view_result shows a PipelineResult (plan_to_pose's), got "
            f"{type(result).__name__}; a PlanResult's path: SceneView(scene).animate(times, "
            "result.path)"
        )
    view = SceneView(scene, zmq_url)
    try:
        view.add_ghosts(result.solutions)
        view.show(result.start)
        if result.trajectory is not None:
            view.add_path(result.tool_path)
            view.animate(result.trajectory.times, result.trajectory.positions)
    except BaseException:
        view.close()
        raise
    return view
