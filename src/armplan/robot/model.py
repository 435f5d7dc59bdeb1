"""The robot model: a Pinocchio model plus the facts armplan needs (limits, tool frame, chain).

Configurations ``q`` are (dof,) arrays in armplan coordinates: one angle [rad] per revolute
joint, one displacement [m] per prismatic joint, in the order of :attr:`Robot.joint_names`.
All poses are of a frame in the robot's base (world) frame.
"""

from __future__ import annotations

import functools
import re
import threading
from collections.abc import Sequence
from pathlib import Path
from types import MappingProxyType
from typing import Literal

import numpy as np
import pinocchio as pin
from numpy.typing import ArrayLike, NDArray

from .._checks import as_array, frozen
from ..errors import InvalidArgumentError, JointLimitError, UnknownFrameError
from ..pose import Pose
from .chain import Chain, FKBatch
from .joints import Mimic
from .limits import joint_limits
from .opw import OPWParameters

__all__ = ["JacobianReference", "Robot"]

JacobianReference = Literal["world", "local", "local_world_aligned"]
_REFERENCES: dict[str, pin.ReferenceFrame] = {
    "world": pin.ReferenceFrame.WORLD,
    "local": pin.ReferenceFrame.LOCAL,
    "local_world_aligned": pin.ReferenceFrame.LOCAL_WORLD_ALIGNED,
}
# Default end effector: the deepest frame named like one of these (whole name or one of its
# "_"/"-"/"." separated words), in this order of preference; else the tip of the longest chain.
EE_FRAME_PREFERENCE = ("tool0", "tcp", "ee", "eef", "end_effector", "flange", "hand", "tool")


class Robot:
    """A serial robot loaded into Pinocchio. Build one with :func:`armplan.load_robot`,
    :meth:`Robot.from_dh` or :meth:`Robot.planar`.

    Attributes:
        name: the robot's name (built-in name, example-robot-data name or URDF robot name).
        model: the Pinocchio model (locked joints already removed).
        urdf_xml: the URDF text the model was built from.
        urdf_path: the file, when loaded from one.
        srdf_path: SRDF with the disabled self-collision pairs, if known.
        package_dirs: folders that ``package://`` mesh paths resolve against.
        opw: OPW parameters of the chain base → ``tool0`` when known (analytic IK oracle).
        ee_frame: the end-effector frame; ee_frame_reason says how it was chosen ("given",
            "named like 'tcp'", "tip of the longest chain").
        mimic: the URDF's mimic joints by name (:class:`~armplan.robot.chain.Mimic`): they
            follow their master and are not in ``q`` (:attr:`joint_names` lists the DOFs).
            A master's limits (and velocity limit) are narrowed to keep each follower inside
            its own.
        revolute: (dof,) True for revolute joints [rad], False for prismatic ones [m].
        cyclic: (dof,) True where ``q_j`` and ``q_j + 2π`` are the same robot: revolute, and
            every mimic joint it drives revolute with a whole multiplier.
    """

    def __init__(
        self,
        model: pin.Model,
        *,
        name: str,
        urdf_xml: str,
        urdf_path: Path | None = None,
        srdf_path: Path | None = None,
        package_dirs: Sequence[str] = (),
        ee_frame: str | None = None,
        full_model: pin.Model | None = None,
        locked_joints: Sequence[str] = (),
        mimic: dict[str, Mimic] | None = None,
        full_mimic: dict[str, Mimic] | None = None,
    ) -> None:
        self.name = name
        self.model = model
        self.urdf_xml = urdf_xml
        self.urdf_path = urdf_path
        self.srdf_path = srdf_path
        self.package_dirs = tuple(package_dirs)
        self.locked_joints = tuple(locked_joints)
        self._full_model = full_model if full_model is not None else model
        self._local = threading.local()  # Pinocchio Data per thread: see _data
        self.chain = Chain(model, mimic)
        self.mimic = MappingProxyType(dict(mimic or {}))
        self._full_mimic = MappingProxyType(
            dict(full_mimic if full_mimic is not None else self.mimic)
        )
        self.frame_names = tuple(f.name for f in model.frames)
        self.joint_names = tuple(j.name for j in self.chain.joints)
        self.dof = self.chain.dof
        lower, upper, velocity = joint_limits(model, self.chain)
        self.lower = frozen(lower)
        self.upper = frozen(upper)
        self.velocity_limits = frozen(velocity)
        revolute = np.array([j.kind == "revolute" for j in self.chain.joints], dtype=bool)
        revolute.setflags(write=False)
        self.revolute = revolute  # (dof,) True for revolute joints [rad], False prismatic [m]
        cyclic = revolute.copy()
        for follower in self.chain.mimic_joints:  # a turn of 2π must turn them by whole turns
            whole = follower.multiplier == round(follower.multiplier)
            cyclic[follower.idx_v] &= follower.kind == "revolute" and whole
        cyclic.setflags(write=False)
        self.cyclic = cyclic  # (dof,) True where q_j and q_j + 2π are the same robot
        self.opw: OPWParameters | None = None  # set by the loader for robots that have them
        if ee_frame is None:
            self.ee_frame, self.ee_frame_reason = self._default_ee_frame()
        else:
            self.ee_frame, self.ee_frame_reason = ee_frame, "given"
        self.ee_frame_id = self.frame_id(self.ee_frame)

    # construction helpers -------------------------------------------------------------------
    @classmethod
    def from_dh(
        cls,
        d: ArrayLike,
        a: ArrayLike,
        alpha: ArrayLike,
        theta_offset: ArrayLike | None = None,
        *,
        lower: ArrayLike | None = None,
        upper: ArrayLike | None = None,
        velocity: ArrayLike | None = None,
        tool: Pose | None = None,
        name: str = "dh_robot",
    ) -> Robot:
        """A revolute chain from a standard DH table (see :mod:`armplan.robot.dh`)."""
        from .dh import dh_urdf
        from .loaders import robot_from_xml

        xml = dh_urdf(d, a, alpha, theta_offset, lower, upper, velocity, tool, name)
        return robot_from_xml(xml, name=name)

    @classmethod
    def planar(
        cls,
        link_lengths: Sequence[float] = (1.0, 0.8),
        link_radius: float = 0.0,
        name: str | None = None,
        limits: Sequence[tuple[float, float]] | None = None,
    ) -> Robot:
        """A planar arm (see :mod:`armplan.robot.planar`); tool frame ``tool0`` at the tip;
        joint ``limits`` (lower, upper) [rad] per joint, ±π by default."""
        from .loaders import robot_from_xml
        from .planar import planar_arm_urdf

        xml = planar_arm_urdf(link_lengths, link_radius, name, limits=limits)
        return robot_from_xml(xml, name=name or f"planar{len(link_lengths)}r")

    @classmethod
    def point2d(
        cls, bounds: Sequence[Sequence[float]], radius: float = 0.0, name: str = "point2d"
    ) -> Robot:
        """A point (disk of ``radius`` [m]) in the map ``[[xmin, xmax], [ymin, ymax]]`` [m]:
        two prismatic joints (see :mod:`armplan.robot.point2d`); its collision world takes
        ``link_radius=radius``."""
        from .loaders import robot_from_xml
        from .point2d import point_robot_urdf

        return robot_from_xml(point_robot_urdf(bounds, radius, name), name=name, ee_frame="tool0")

    def _default_ee_frame(self) -> tuple[str, str]:
        """(frame, why): the deepest frame named like :data:`EE_FRAME_PREFERENCE`, else the tip
        of the longest chain (most joints from the base, then most frames)."""
        frames = list(self.model.frames)

        def depth(fid: int) -> tuple[int, int]:
            joint, joints = frames[fid].parentJoint, 0
            while joint > 0:
                joint, joints = self.model.parents[joint], joints + 1
            hops = 0
            while frames[fid].parentFrame != fid and hops < len(frames):
                fid, hops = frames[fid].parentFrame, hops + 1
            return joints, hops

        moving = [k for k, f in enumerate(frames) if f.parentJoint > 0]
        for pattern in EE_FRAME_PREFERENCE:
            named = [
                k
                for k in moving
                if frames[k].name.lower() == pattern
                or pattern in re.split(r"[_\-.]+", frames[k].name.lower())
            ]
            if named:
                return frames[max(named, key=depth)].name, f"named like {pattern!r}"
        candidates = moving or list(range(len(frames)))
        return frames[max(candidates, key=depth)].name, "tip of the longest chain"

    # checks ---------------------------------------------------------------------------------
    def frame_id(self, frame: str) -> int:
        """Pinocchio id of ``frame``. Raises UnknownFrameError listing the frames."""
        if not isinstance(frame, str) or not self.model.existFrame(frame):
            raise UnknownFrameError(
                f"robot {self.name!r} has no frame {frame!r}; frames: {', '.join(self.frame_names)}"
            )
        return int(self.model.getFrameId(frame))

    def check_q(self, q: ArrayLike, name: str = "q") -> NDArray[np.float64]:
        """``q`` as a (dof,) float array; ShapeError / NonFiniteError otherwise."""
        return as_array(q, (self.dof,), name)

    def check_batch(self, Q: ArrayLike, name: str = "Q") -> NDArray[np.float64]:
        """``Q`` as a (N, dof) float array; ShapeError / NonFiniteError otherwise."""
        return as_array(Q, (None, self.dof), name)

    def within_limits(self, q: ArrayLike, tol: float = 0.0) -> bool | NDArray[np.bool_]:
        """Whether ``q`` (dof,) — or each row of (N, dof) — lies inside the position limits."""
        arr = np.asarray(q, dtype=np.float64)
        if arr.ndim == 1:
            arr = self.check_q(arr)
            return bool(np.all((arr >= self.lower - tol) & (arr <= self.upper + tol)))
        arr = self.check_batch(arr)
        return np.all((arr >= self.lower - tol) & (arr <= self.upper + tol), axis=1)

    def require_within_limits(
        self, q: ArrayLike, name: str = "q", tol: float = 1e-9, degrees: bool = False
    ) -> NDArray[np.float64]:
        """``q`` checked like :meth:`check_q` and inside the limits; JointLimitError names the
        first joint outside, its value and its range, in rad (or degrees, with ``degrees``)
        for revolute joints and m for prismatic ones."""
        arr = self.check_q(q, name)
        bad = np.flatnonzero((arr < self.lower - tol) | (arr > self.upper + tol))
        if bad.size:
            i = int(bad[0])
            scale, unit = (
                (1.0, "m")
                if not self.revolute[i]
                else ((180 / np.pi, "deg") if degrees else (1.0, "rad"))
            )
            hint = ""
            if self.revolute[i] and not degrees and abs(arr[i]) > 2 * np.pi:
                hint = " (in degrees? it is read in radians)"
            raise JointLimitError(
                f"{name}[{i}] ({self.joint_names[i]}) = {arr[i] * scale:.6g} {unit} is outside "
                f"its limits [{self.lower[i] * scale:.6g}, {self.upper[i] * scale:.6g}] {unit}"
                + hint
            )
        return arr

    def clamp(self, q: ArrayLike) -> NDArray[np.float64]:
        """``q`` clipped into the position limits."""
        return np.clip(np.asarray(q, dtype=np.float64), self.lower, self.upper)

    # sampling -------------------------------------------------------------------------------
    @property
    def sampling_bounds(self) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """Limits with unbounded joints replaced by [-π, π]."""
        lo = np.where(np.isfinite(self.lower), self.lower, -np.pi)
        hi = np.where(np.isfinite(self.upper), self.upper, np.pi)
        return lo, hi

    def random_configurations(
        self, n: int, seed: int | np.random.Generator | None = None
    ) -> NDArray[np.float64]:
        """``n`` configurations (n, dof) uniform inside the limits, from a seeded generator."""
        if n < 0:
            raise InvalidArgumentError(f"n must be >= 0, got {n}")
        rng = np.random.default_rng(seed)
        lo, hi = self.sampling_bounds
        return lo + (hi - lo) * rng.random((n, self.dof))

    def random_configuration(
        self, seed: int | np.random.Generator | None = None
    ) -> NDArray[np.float64]:
        """One configuration (dof,) uniform inside the limits."""
        return self.random_configurations(1, seed)[0]

    def neutral(self) -> NDArray[np.float64]:
        """The zero configuration clipped into the limits."""
        return self.clamp(np.zeros(self.dof))

    # kinematics -----------------------------------------------------------------------------
    def to_pinocchio(self, q: ArrayLike) -> NDArray[np.float64]:
        """Pinocchio's q (nq,) for armplan's ``q`` (dof,)."""
        return self.chain.to_pinocchio(self.check_q(q))

    def _frame_or_ee(self, frame: str | None) -> int:
        return self.ee_frame_id if frame is None else self.frame_id(frame)

    @property
    def _data(self) -> pin.Data:
        """This thread's Pinocchio Data: one shared Data let a second thread's FK overwrite
        the first's between its two Pinocchio calls (four threads, 8,000 calls: 9 wrong
        poses), so each thread computes in its own."""
        data = getattr(self._local, "data", None)
        if data is None:
            data = self._local.data = self.model.createData()
        return data

    def fk(self, q: ArrayLike, frame: str | None = None) -> Pose:
        """Pose of ``frame`` (default: the end-effector frame) in the base frame."""
        fid = self._frame_or_ee(frame)
        pin.forwardKinematics(self.model, self._data, self.to_pinocchio(q))
        M = pin.updateFramePlacement(self.model, self._data, fid)
        return Pose._trusted(M.translation, M.rotation)

    def fk_frames(self, q: ArrayLike) -> dict[str, Pose]:
        """Poses of every frame of the model in the base frame, by frame name."""
        pin.framesForwardKinematics(self.model, self._data, self.to_pinocchio(q))
        return {
            f.name: Pose._trusted(M.translation, M.rotation)
            for f, M in zip(self.model.frames, self._data.oMf, strict=True)
        }

    def fk_batch(self, Q: ArrayLike, frame: str | None = None) -> FKBatch:
        """Positions (N, 3) [m] and rotations (N, 3, 3) of ``frame`` for configurations (N, dof).

        Vectorised numpy over the chain (see :class:`armplan.robot.chain.Chain`).
        """
        return self.chain.frame_batch(self.check_batch(Q), self._frame_or_ee(frame))

    def jacobian_batch(
        self, Q: ArrayLike, frame: str | None = None
    ) -> tuple[FKBatch, NDArray[np.float64]]:
        """Poses of ``frame`` and its Jacobians (N, 6, dof) for configurations (N, dof).

        Rows ``[linear; angular]`` in base axes (the ``"local_world_aligned"`` convention),
        vectorised in numpy like :meth:`fk_batch`.
        """
        return self.chain.jacobian_batch(self.check_batch(Q), self._frame_or_ee(frame))

    def jacobian(
        self,
        q: ArrayLike,
        frame: str | None = None,
        reference: JacobianReference = "local_world_aligned",
    ) -> NDArray[np.float64]:
        """Frame Jacobian (6, dof): rows ``[linear; angular]``.

        ``reference``: ``"local_world_aligned"`` — velocity of the frame origin and angular
        velocity, both in base axes; ``"local"`` — the body twist in the frame's own axes;
        ``"world"`` — the spatial twist (velocity of the point at the base origin).
        """
        if reference not in _REFERENCES:
            raise InvalidArgumentError(
                f"reference {reference!r} is not one of {sorted(_REFERENCES)}"
            )
        fid = self._frame_or_ee(frame)
        J = pin.computeFrameJacobian(
            self.model, self._data, self.to_pinocchio(q), fid, _REFERENCES[reference]
        )
        return np.array(self.chain.from_pinocchio_jacobian(np.asarray(J)))

    # geometry -------------------------------------------------------------------------------
    @functools.cached_property
    def collision_model(self) -> pin.GeometryModel:
        """Pinocchio collision GeometryModel (coal shapes), loaded on first use."""
        return self._geometry(pin.GeometryType.COLLISION)

    @functools.cached_property
    def visual_model(self) -> pin.GeometryModel:
        """Pinocchio visual GeometryModel, loaded on first use."""
        return self._geometry(pin.GeometryType.VISUAL)

    def _geometry(self, kind: pin.GeometryType) -> pin.GeometryModel:
        from .loaders import build_geometry

        return build_geometry(self, kind)

    def __repr__(self) -> str:
        return (
            f"Robot({self.name!r}, dof={self.dof}, ee_frame={self.ee_frame!r} "
            f"[{self.ee_frame_reason}])"
        )
