"""The IK interface: the result type, the solver registry and :func:`solve`.

A solver is a function ``(problem, options) -> IKResult`` registered under a name with its
options dataclass; :func:`solve` validates the inputs, builds the options from keyword
arguments (unknown names are an error listing the valid ones) and times the call.
"""

from __future__ import annotations

import dataclasses
import time
import typing
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from types import UnionType
from typing import Any, Final

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .._checks import as_array, frozen, numeric
from ..errors import InvalidArgumentError, UnknownSolverError
from ..pose import Pose
from ..robot.model import Robot
from .mask import mask_name, task_mask

__all__ = [
    "IKProblem",
    "IKResult",
    "IKStats",
    "IKStatus",
    "SolutionFamily",
    "available_solvers",
    "register_solver",
    "solve",
    "solve_many",
]


class IKStatus:
    """Values of :attr:`IKResult.status`."""

    SOLVED: Final = "solved"  # at least one solution within tolerance and limits
    APPROXIMATE: Final = "approximate"  # unrefined candidates (SIR with refine=False)
    UNREACHABLE: Final = "unreachable"  # proved (or judged) to have no solution in the limits
    MAX_ITERATIONS: Final = "max_iterations"  # budget spent without a solution


@dataclass(frozen=True)
class IKStats:
    """Work done by a solve."""

    iterations: int = 0
    fk_evaluations: int = 0
    restarts: int = 0
    time_s: float = 0.0


@dataclass(frozen=True)
class SolutionFamily:
    """A continuous set of solutions at a singular pose: of the form ``θ_i - s·θ_j = value``
    with every other joint fixed (collinear axes i and j, e.g. the IRB 120's θ4 + θ6 at
    θ5 = 0, where ``s = -1``), or one joint free with others following it (the wrist centre on
    axis 1: θ1 free, θ4–θ6 change with it; ``joints == (0,)``, ``sign == 0``, ``value`` NaN).

    Attributes:
        joints: the joint indices (0-based) moving along the family: two, or the free one.
        sign: ``s`` in the fixed combination ``θ_i - s·θ_j`` (0 for one free joint).
        value: the fixed value of that combination [rad] (NaN for one free joint).
        description: the combination in words, e.g. ``"θ4 + θ6 = 1.234 rad"``.
        members: (m, dof) representatives spread along the family inside the limits.
    """

    joints: tuple[int, ...]
    sign: int
    value: float
    description: str
    members: NDArray[np.float64]


@dataclass(frozen=True)
class IKProblem:
    """What a registered solver receives: the robot, the target of ``frame`` (base frame),
    an optional current configuration, a seeded generator and the task mask (which pose
    components count, :mod:`armplan.ik.mask`)."""

    robot: Robot
    target: Pose
    frame: str
    q_current: NDArray[np.float64] | None
    rng: np.random.Generator
    mask: NDArray[np.bool_] = field(default_factory=lambda: np.ones(6, dtype=bool))


@dataclass(frozen=True, eq=False)
class IKResult:
    """Outcome of an IK solve.

    Attributes:
        status: one of :class:`IKStatus`.
        solutions: (k, dof) configurations [rad] inside the joint limits, k >= 0.
        position_errors: (k,) [m], ``|p_fk - p_target|`` of each solution.
        rotation_errors: (k,) [rad], angle of ``R_fk^T R_target``.
        target: the target pose of ``frame`` in the base frame.
        best_q: when no solution was found, the configuration with the smallest residual.
        best_position_error, best_rotation_error: that residual [m], [rad].
        labels: per-solution branch names (e.g. ``"front/up/noflip"``) where the geometry
            allows, else empty.
        families: continuous solution sets at singular poses (their members are also rows of
            ``solutions``).
        levels: per-level statistics of a filtering solver (SIR).
        mask: the task mask's name (:mod:`armplan.ik.mask`): with ``"position"`` or ``"xy"``
            the errors are those of the constrained components (rotation error 0).
    """

    status: str
    solutions: NDArray[np.float64]
    position_errors: NDArray[np.float64]
    rotation_errors: NDArray[np.float64]
    target: Pose
    solver: str
    frame: str
    stats: IKStats = field(default_factory=IKStats)
    best_q: NDArray[np.float64] | None = None
    best_position_error: float = float("inf")
    best_rotation_error: float = float("inf")
    labels: tuple[str, ...] = ()
    families: tuple[SolutionFamily, ...] = ()
    levels: tuple[Any, ...] = ()
    mask: str = "pose"

    def __post_init__(self) -> None:
        sols = np.asarray(self.solutions, dtype=np.float64)
        if sols.ndim != 2:
            raise InvalidArgumentError(f"solutions must be (k, dof), got shape {sols.shape}")
        k = sols.shape[0]
        for name in ("position_errors", "rotation_errors"):
            arr = np.asarray(getattr(self, name), dtype=np.float64).reshape(-1)
            if arr.shape != (k,):
                raise InvalidArgumentError(f"{name} must have shape ({k},), got {arr.shape}")
            object.__setattr__(self, name, frozen(arr))
        object.__setattr__(self, "solutions", frozen(sols))
        if self.best_q is not None:
            object.__setattr__(self, "best_q", frozen(np.asarray(self.best_q)))
        if k and not np.isfinite(self.best_position_error):
            i = int(np.argmin(self.position_errors + self.rotation_errors))
            object.__setattr__(self, "best_q", self.solutions[i])
            object.__setattr__(self, "best_position_error", float(self.position_errors[i]))
            object.__setattr__(self, "best_rotation_error", float(self.rotation_errors[i]))

    @property
    def success(self) -> bool:
        """True when the status is "solved"."""
        return self.status == IKStatus.SOLVED

    def __len__(self) -> int:
        return int(self.solutions.shape[0])

    @property
    def singular(self) -> bool:
        """True when the solution set holds a continuous family (a singular pose)."""
        return bool(self.families)

    def sorted_by_distance(self, q: ArrayLike, weights: ArrayLike | None = None) -> IKResult:
        """A copy with the solutions (and their errors and labels) ordered nearest first."""
        order = np.argsort(self.distances(q, weights), kind="stable")
        labels = tuple(self.labels[i] for i in order) if self.labels else ()
        return dataclasses.replace(
            self,
            solutions=self.solutions[order],
            position_errors=self.position_errors[order],
            rotation_errors=self.rotation_errors[order],
            labels=labels,
        )

    def distances(self, q: ArrayLike, weights: ArrayLike | None = None) -> NDArray[np.float64]:
        """Weighted joint distance ``sqrt(sum w_i (s_i - q_i)^2)`` of every solution to ``q``."""
        dof = self.solutions.shape[1]
        q = as_array(q, (dof,), "q")
        w = np.ones(dof) if weights is None else as_array(weights, (dof,), "weights")
        if np.any(w < 0):
            raise InvalidArgumentError(f"weights must be >= 0, got {w.tolist()}")
        return np.sqrt(((self.solutions - q) ** 2 * w).sum(axis=1))

    def nearest(
        self,
        q: ArrayLike,
        weights: ArrayLike | None = None,
        max_jump: float | ArrayLike | None = None,
    ) -> NDArray[np.float64] | None:
        """The solution closest to ``q`` in weighted joint distance, or None if there is none.

        ``max_jump`` [rad], a scalar or (dof,), excludes solutions with any joint moving more.
        """
        if len(self) == 0:
            return None
        d = self.distances(q, weights)
        if max_jump is not None:
            dof = self.solutions.shape[1]
            raw = numeric(max_jump, "max_jump")
            if raw.shape not in ((), (dof,)) or np.any(np.isnan(raw)) or np.any(raw < 0):
                raise InvalidArgumentError(
                    f"max_jump must be one value or {dof} values >= 0 [rad], got {raw.tolist()}"
                )
            jump = np.broadcast_to(raw, (dof,))
            ok = np.all(np.abs(self.solutions - np.asarray(q)) <= jump, axis=1)
            d = np.where(ok, d, np.inf)
            if not np.any(ok):
                return None
        return self.solutions[int(np.argmin(d))].copy()


SolverFn = Callable[[IKProblem, Any], IKResult]
BatchFn = Callable[[list[IKProblem], Any], list[IKResult]]


@dataclass(frozen=True)
class _Entry:
    fn: SolverFn
    options: type
    many: BatchFn | None = None


_REGISTRY: dict[str, _Entry] = {}


def register_solver(
    name: str, options: type, many: BatchFn | None = None
) -> Callable[[SolverFn], SolverFn]:
    """Decorator registering ``fn(problem, options) -> IKResult`` under ``name``.

    ``options`` is a dataclass whose fields are the solver's keyword options; ``many``, when
    given, solves a list of problems (one robot, frame and mask) at once for
    :func:`solve_many`, with the results ``fn`` would give one by one.
    """
    if not dataclasses.is_dataclass(options):
        raise InvalidArgumentError(f"options of solver {name!r} must be a dataclass type")

    def decorator(fn: SolverFn) -> SolverFn:
        _REGISTRY[name] = _Entry(fn, options, many)
        return fn

    return decorator


def available_solvers() -> tuple[str, ...]:
    """Names of the registered IK solvers."""
    return tuple(sorted(_REGISTRY))


def solve(
    robot: Robot,
    target: Pose | ArrayLike,
    solver: str = "clik",
    q_current: ArrayLike | None = None,
    seed: int | np.random.Generator | None = None,
    frame: str | None = None,
    mask: str | Sequence[bool] | None = None,
    **options: Any,
) -> IKResult:
    """Solve IK for the pose ``target`` of ``frame`` (default: the robot's end effector).

    Args:
        target: a :class:`Pose` or a 4×4 homogeneous matrix, in the base frame.
        mask: which components count (:mod:`armplan.ik.mask`): ``"pose"`` (default),
            ``"position"`` (the point, any orientation), ``"xy"`` (a planar arm), or six
            booleans (x, y, z, rotation ×3).
        solver: a registered name (see :func:`available_solvers`).
        q_current: the robot's configuration (dof,) [rad], inside the limits; solvers start
            from it or rank solutions by it.
        seed: seed or generator for the solver's random choices (restarts, sampling).
        **options: fields of the solver's options dataclass.

    Raises:
        UnknownSolverError, InvalidArgumentError (bad option), ShapeError, JointLimitError.
    """
    if solver not in _REGISTRY:
        raise UnknownSolverError(
            f"unknown IK solver {solver!r}; registered: {', '.join(available_solvers())}"
        )
    entry = _REGISTRY[solver]
    frame_name = robot.ee_frame if frame is None else frame
    robot.frame_id(frame_name)
    q0 = None if q_current is None else robot.require_within_limits(q_current, "q_current")
    opts = _build_options(solver, entry.options, options)
    task = task_mask(mask)
    problem = IKProblem(robot, _pose(target), frame_name, q0, _generator(seed), task)
    start = time.perf_counter()
    result = entry.fn(problem, opts)
    return _completed(result, time.perf_counter() - start, task)


TARGET_LIMIT = 1e6  # [m] a target farther from the base is a unit mistake, not a pose


def _pose(target: Pose | ArrayLike) -> Pose:
    """The target as a Pose, refused beyond :data:`TARGET_LIMIT` (1e300 m overflowed the
    solvers' distances)."""
    pose = target if isinstance(target, Pose) else Pose.from_matrix(target)
    if float(np.max(np.abs(pose.position))) > TARGET_LIMIT:
        raise InvalidArgumentError(
            f"target position {pose.position.tolist()} is beyond ±{TARGET_LIMIT:g} m of the base "
            "(metres expected)"
        )
    return pose


def _completed(result: IKResult, elapsed: float, task: NDArray[np.bool_]) -> IKResult:
    """The solver's result with its time and mask. The result is the solver's own fresh
    object: completed in place, not copied and checked again (dataclasses.replace re-ran
    __post_init__: a third of an OPW solve's time)."""
    object.__setattr__(result, "stats", dataclasses.replace(result.stats, time_s=elapsed))
    object.__setattr__(result, "mask", mask_name(task))
    return result


def solve_many(
    robot: Robot,
    targets: Sequence[Pose | ArrayLike],
    solver: str = "sir",
    seed: int | None = None,
    frame: str | None = None,
    mask: str | Sequence[bool] | None = None,
    **options: Any,
) -> list[IKResult]:
    """Solve every pose of ``targets`` (same solver and options); pose ``i`` gets the
    generator ``default_rng([seed, i])``, so results do not depend on the batch's order or
    size. Options are validated once, before the first pose.

    A solver registered with a batch function (``"sir"``: its compiled kernel over all poses
    at once, spread over the cores) solves them in one call, with the results one by one
    would give; each result's ``stats.time_s`` is then its share of the batch's time."""
    if solver not in _REGISTRY:
        raise UnknownSolverError(
            f"unknown IK solver {solver!r}; registered: {', '.join(available_solvers())}"
        )
    entry = _REGISTRY[solver]
    opts = _build_options(solver, entry.options, options)
    task = task_mask(mask)
    if isinstance(seed, np.random.Generator):
        raise InvalidArgumentError(
            "solve_many takes a whole number seed (pose i gets default_rng([seed, i])), "
            "not a Generator"
        )
    if seed is not None:
        _generator(seed)  # the same check as solve's
    frame_name = robot.ee_frame if frame is None else frame
    robot.frame_id(frame_name)
    base = 0 if seed is None else seed
    problems = [
        IKProblem(robot, _pose(t), frame_name, None, np.random.default_rng([base, i]), task)
        for i, t in enumerate(targets)
    ]
    if entry.many is None or not problems:
        results = []
        for problem in problems:
            start = time.perf_counter()
            result = entry.fn(problem, opts)
            results.append(_completed(result, time.perf_counter() - start, task))
        return results
    start = time.perf_counter()
    batch = entry.many(problems, opts)
    share = (time.perf_counter() - start) / len(problems)
    return [_completed(result, share, task) for result in batch]


def _generator(seed: int | np.random.Generator | None) -> np.random.Generator:
    """numpy's generator of ``seed``: None, a whole number >= 0, or a Generator."""
    if seed is None or isinstance(seed, np.random.Generator):
        return np.random.default_rng(seed)
    if isinstance(seed, bool) or not isinstance(seed, int | np.integer) or seed < 0:
        raise InvalidArgumentError(
            f"seed must be None, a whole number >= 0 or a numpy Generator, got {seed!r}"
        )
    return np.random.default_rng(int(seed))


_OPTIONS: dict[tuple, Any] = {}  # built options by (solver, options): frozen, so shared


def _build_options(solver: str, options_type: type, options: dict[str, Any]) -> Any:
    try:
        # with each value's type: True == 1 == 1.0 would share one cached (checked) result
        items = tuple(sorted((k, type(v).__name__, v) for k, v in options.items()))
        key: tuple | None = (solver, options_type, items)
        hash(key)
    except TypeError:  # an unhashable value (a list): built each time
        key = None
    if key is not None and key in _OPTIONS:
        return _OPTIONS[key]
    built = _new_options(solver, options_type, options)
    if key is not None and len(_OPTIONS) < 256:
        _OPTIONS[key] = built
    return built


def _new_options(solver: str, options_type: type, options: dict[str, Any]) -> Any:
    valid = [f.name for f in dataclasses.fields(options_type)]
    unknown = sorted(set(options) - set(valid))
    if unknown:
        raise InvalidArgumentError(
            f"solver {solver!r} has no option(s) {', '.join(unknown)}; valid: {', '.join(valid)}"
        )
    try:
        hints = typing.get_type_hints(options_type)
    except (NameError, TypeError):  # a registered class whose annotations do not resolve
        return options_type(**options)
    checked = {
        name: _typed(solver, name, value, hints.get(name, Any)) for name, value in options.items()
    }
    return options_type(**checked)


def _typed(solver: str, name: str, value: Any, hint: Any) -> Any:
    """``value`` as option ``name``'s declared type (bool, int, float, str, a tuple of ints,
    or None where the type allows it; other annotations are left to the options' own
    checks, which also test every range). A string "no" for a bool, 2.5 for an int or "abc"
    for a float is an error naming the type; 0 and 1 count as booleans."""
    allowed = (
        typing.get_args(hint) if typing.get_origin(hint) in (typing.Union, UnionType) else (hint,)
    )
    if value is None and type(None) in allowed:
        return None
    kinds = [a for a in allowed if a is not type(None)]
    known = (bool, int, float, str)
    if any(k not in known and typing.get_origin(k) is not tuple for k in kinds):
        return value  # an annotation this check does not know
    for kind in kinds:
        boolean = isinstance(value, bool | np.bool_) or (type(value) is int and value in (0, 1))
        if kind is bool and boolean:
            return bool(value)
        if kind is int and isinstance(value, int | np.integer) and not isinstance(value, bool):
            return int(value)
        if (
            kind is float
            and isinstance(value, int | float | np.number)
            and not isinstance(value, bool | np.bool_)
        ):
            try:
                return float(value)
            except OverflowError:  # an int beyond float range
                break
        if kind is str and isinstance(value, str):
            return value
        if typing.get_origin(kind) is tuple and isinstance(value, tuple | list):
            return value  # its elements are the options' own check
    names = {bool: "true or false", int: "a whole number", float: "a number", str: "a string"}
    wanted = " or ".join(names.get(k, "a tuple of ints") for k in kinds)
    if type(None) in allowed:
        wanted += " or None"
    raise InvalidArgumentError(
        f"option {name!r} of solver {solver!r} must be {wanted}, got {value!r}"
    )
