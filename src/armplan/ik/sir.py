"""SIR inverse kinematics: every solution of a pose, with no initial guess.

IK as a filtering problem over joint space (see :mod:`armplan.ik.grid_filter`): a grid of
particles is weighted by the pose error and resampled level after level, so the cells that
hold solutions survive and shrink. Arms with a spherical wrist (detected from the model)
split in two: joints 1–3 place the wrist centre — the filter searches joints 2–3 on the
wrist centre's height along axis 1 and distance from it (which θ1 does not change), θ1
follows in closed form and Newton refines the three (:mod:`armplan.ik.sir_search`) — then
joints 4–6 are solved in closed form for each arm
solution (:mod:`armplan.ik.wrist`: exact at every distance from the wrist's singular set,
where a filter cannot tell the two branches apart within a cell and Newton stalls in the
flat valley); any other chain is searched over all joints at once and refined by batched
Levenberg–Marquardt (:mod:`armplan.ik.refine`) to 1e-10 m / 1e-10 rad. Attempt 1 of the
method, uniform random particles over the whole joint space, is kept as ``mode="uniform"``
for comparison.

A candidate becomes a solution only if FK reproduces the target within ``verify_tol`` inside
the joint limits (Pinocchio's on the numpy path, the same chain compiled on the kernel's);
duplicates are merged (angles compared modulo 2π on joints whose range exceeds 2π), then
every in-limit 2π copy is listed. With no admissible
candidate the status is ``"unreachable"`` with the best residual. Singular poses whose
solution set is a continuous family are reported in ``families`` (:mod:`armplan.ik.families`);
for a spherical wrist the closed form's rule decides which (δ <= 1e-10 rad).
"""

from __future__ import annotations

import weakref
from dataclasses import dataclass

import numpy as np

from ..errors import InvalidArgumentError
from ..robot.model import Robot
from .arm_kernel import ROUNDING
from .base import IKProblem, IKResult, IKStats, IKStatus, register_solver
from .branches import LABELS, branch_labels
from .families import find_families, shoulder_families
from .grid_filter import RESAMPLING_SCHEMES, LevelStats, check_size
from .mask import mask_name
from .refine import RefineResult, pose_errors_batch, refine_batch
from .sir_kernel import DECLINED, WristModel, WristSolve, solve_wrist_many, wrist_model
from .sir_search import Candidates, generic_search, uniform_search, wrist_search
from .solutions import canonical, expand_periodic, merge_duplicates
from .structure import SphericalWrist, detect_spherical_wrist
from .wrist import FAMILY_TOL, singular_distance

__all__ = ["SIROptions", "solve_sir", "solve_sir_many"]

MODES = ("grid", "uniform")
BATCH = 2048  # poses per kernel call in solve_many (~4.6 kB of output arrays each)
APPROXIMATE_MERGE_RAD = 0.15  # unrefined estimates closer than this are one (about a cell)
STRUCTURES = ("auto", "wrist", "generic")
_WRISTS: weakref.WeakKeyDictionary[Robot, dict[str, SphericalWrist | None]] = (
    weakref.WeakKeyDictionary()
)


@dataclass(frozen=True)
class SIROptions:
    """Options of the ``"sir"`` solver.

    Attributes:
        schedule: divisions per side at each level of the wrist-partitioned arm's filter over
            (θ2, θ3). Default (12,): one level, whose grid is cached per robot (and which the
            compiled kernel takes); (10,) also finds every solution, (8,) does not (the
            measurements are in the CHANGELOG).
        draws: resampling draws at each level of that filter (how many cells may survive);
            (64,) with (12,), twice what was needed.
        generic_schedule, generic_draws: the same for the all-joint filter (UR5, Panda, ...);
            default (6, 2, 2) / (256, 8, 4) up to 6 joints, (4, 2) / (1024, 4) beyond (a
            redundant arm has a continuum of solutions: many cells are kept so that the
            refined solutions spread along it).
        kappa: spread of the weights in normalised error (error / its in-cell bound); 0.4:
            on the wrist path 0.3 loses solutions and 0.5–1.0 find them all, slower (see the
            CHANGELOG).
        resampling: "systematic" or "multinomial".
        mode: "grid" (the method) or "uniform" (attempt 1: random particles).
        particles, rounds: budget of the uniform mode.
        structure: "auto" (detect a spherical wrist), "wrist" or "generic".
        refine: refine candidates to the tolerances; off returns the filter's own estimates
            (weighted cell centres, θ1 in closed form on a wrist-partitioned arm; merged
            within 0.15 rad) with status "approximate".
        position_tol [m], rotation_tol [rad]: refinement tolerances.
        verify_tol: admissibility bound on the FK residual [m and rad].
        duplicate_tol: two solutions closer than this in every joint [rad] are one (the
            lower-residual one is kept). Near an elbow singularity the tolerance ball of a
            solution is ~1e-5 rad wide (the residual grows quadratically there), so a tighter
            value would report near-copies; distinct IRB 120 solutions were never found
            closer than 2.7e-4 rad on 1,000 poses.
        min_separation: keep solutions at least this far apart (largest joint difference,
            rad); default 0 where the solutions are isolated, 0.1 rad where they form
            families (more joints than the task's independent components: the Panda's pose,
            a planar 3R arm's point), which SIR then samples.
        max_candidates: most candidates refined (best-weighted first).
        family_members: representatives returned per singular family.
        kernel: the wrist-partitioned solve's common case in one numba kernel
            (:mod:`armplan.ik.sir_kernel`, with the arm's Newton of
            :mod:`armplan.ik.arm_kernel`); False runs the numpy path it is measured and
            tested against.
    """

    schedule: tuple[int, ...] = (12,)
    draws: tuple[int, ...] = (64,)
    generic_schedule: tuple[int, ...] | None = None
    generic_draws: tuple[int, ...] | None = None
    kappa: float = 0.4
    resampling: str = "systematic"
    mode: str = "grid"
    particles: int = 20_000
    rounds: int = 4
    structure: str = "auto"
    refine: bool = True
    position_tol: float = 1e-10
    rotation_tol: float = 1e-10
    verify_tol: float = 1e-9
    duplicate_tol: float = 1e-5
    min_separation: float | None = None
    max_candidates: int = 512
    family_members: int = 8
    kernel: bool = True

    def __post_init__(self) -> None:
        for name in ("draws", "generic_draws"):
            if getattr(self, name) is None:
                continue
            value = getattr(self, name)
            if not _int_tuple(value) or any(n < 1 for n in value):
                raise InvalidArgumentError(f"{name} needs >= 1 draw per level, got {value!r}")
        for name in ("schedule", "generic_schedule"):
            if getattr(self, name) is None:
                continue
            value = getattr(self, name)
            if not _int_tuple(value) or any(n < 2 for n in value):
                raise InvalidArgumentError(
                    f"{name} needs >= 1 level of >= 2 divisions (a tuple of ints), got {value!r}"
                )
        checks = {"resampling": RESAMPLING_SCHEMES, "mode": MODES, "structure": STRUCTURES}
        for name, valid in checks.items():
            if getattr(self, name) not in valid:
                raise InvalidArgumentError(
                    f"{name} {getattr(self, name)!r} is not one of {', '.join(valid)}"
                )
        positive = ("kappa", "position_tol", "rotation_tol", "verify_tol", "duplicate_tol")
        for name in positive:
            if not float(getattr(self, name)) > 0:
                raise InvalidArgumentError(f"{name} must be > 0, got {getattr(self, name)}")
        for name in ("particles", "rounds", "max_candidates", "family_members"):
            if int(getattr(self, name)) < 1:
                raise InvalidArgumentError(f"{name} must be >= 1, got {getattr(self, name)}")


def _int_tuple(value: object) -> bool:
    """A non-empty tuple or list of ints."""
    return (
        isinstance(value, tuple | list)
        and len(value) > 0
        and all(isinstance(n, int) and not isinstance(n, bool) for n in value)
    )


def _wrist(robot: Robot, frame: str) -> SphericalWrist | None:
    cache = _WRISTS.setdefault(robot, {})
    if frame not in cache:
        cache[frame] = detect_spherical_wrist(robot, frame)
    return cache[frame]


def _search(problem: IKProblem, opts: SIROptions) -> tuple[Candidates, SphericalWrist | None]:
    robot, target, frame, rng = problem.robot, problem.target, problem.frame, problem.rng
    full = bool(problem.mask.all())
    wrist = _wrist(robot, frame) if opts.structure != "generic" and full else None
    if opts.structure == "wrist" and not full:
        raise InvalidArgumentError(
            "structure='wrist' solves full poses (it splits the pose between arm and wrist); "
            f"mask {mask_name(problem.mask)!r} leaves part of it free: use structure='auto'"
        )
    if opts.structure == "wrist" and wrist is None:
        raise InvalidArgumentError(
            f"structure='wrist' needs a spherical wrist; {robot.name!r} ({frame}) has none"
        )
    if opts.mode == "uniform":
        return uniform_search(
            robot, frame, target, opts.particles, opts.rounds, opts.kappa, rng, problem.mask
        ), wrist
    if wrist is not None:
        return wrist_search(
            robot,
            wrist,
            target,
            opts.schedule,
            opts.kappa,
            opts.resampling,
            rng,
            opts.draws,
            opts.refine,
            opts.family_members,
            opts.duplicate_tol,
            opts.kernel,
        ), wrist
    schedule, draws = generic_defaults(robot.dof)
    return generic_search(
        robot,
        frame,
        target,
        opts.generic_schedule or schedule,
        opts.kappa,
        opts.resampling,
        rng,
        opts.generic_draws or draws,
        problem.mask,
    ), wrist


def _to_rounding(
    robot: Robot, frame: str, target, refined: RefineResult, mask: np.ndarray
) -> RefineResult:
    """The converged rows refined on to rounding (:data:`~armplan.ik.arm_kernel.ROUNDING`),
    each kept where that lowered its error. Next to a fold of the map (an arm stretched to
    its reach) the error grows with the square of the distance to the fold, so rows stopped
    at the tolerance sit on either side of it, farther apart than the merge distance;
    iterated to rounding they meet and merge into the one solution on the fold."""
    ok = np.flatnonzero(refined.converged)
    more = refine_batch(
        robot,
        frame,
        target,
        refined.Q[ok],
        position_tol=ROUNDING,
        rotation_tol=ROUNDING,
        mask=mask,
    )
    before = refined.position_errors[ok] + refined.rotation_errors[ok]
    better = more.position_errors + more.rotation_errors <= before
    Q, pos, rot = refined.Q.copy(), refined.position_errors.copy(), refined.rotation_errors.copy()
    Q[ok[better]] = more.Q[better]
    pos[ok[better]], rot[ok[better]] = more.position_errors[better], more.rotation_errors[better]
    return RefineResult(
        Q,
        pos,
        rot,
        refined.converged,
        refined.iterations + more.iterations,
        refined.fk_evaluations + more.fk_evaluations,
    )


_RANKS: weakref.WeakKeyDictionary[Robot, dict[tuple, int]] = weakref.WeakKeyDictionary()


def _redundancy(robot: Robot, frame: str, mask: np.ndarray) -> int:
    """Joints beyond the independent constrained components: the dimension of the solution
    families (0: isolated solutions). The masked Jacobian's rank is the largest over a few
    configurations (a planar arm's height row is zero everywhere)."""
    ranks = _RANKS.setdefault(robot, {})
    key = (frame, tuple(mask.tolist()))
    if key not in ranks:
        Q = robot.random_configurations(4, np.random.default_rng(0))
        _, J = robot.jacobian_batch(Q, frame)
        ranks[key] = int(max(np.linalg.matrix_rank(j[mask]) for j in J))
    return max(0, robot.dof - ranks[key])


def generic_defaults(dof: int) -> tuple[tuple[int, ...], tuple[int, ...]]:
    """Schedule and draws of the all-joint filter, measured per arm class (see SIROptions)."""
    return ((6, 2, 2), (256, 8, 4)) if dof <= 6 else ((4, 2), (1024, 4))


def _kernel_wrist(problem: IKProblem, opts: SIROptions) -> SphericalWrist | None:
    """The wrist partition where :mod:`armplan.ik.sir_kernel` can take the problem: the
    method's defaults on what they may vary (one level, systematic resampling, refined,
    isolated solutions), a full pose, revolute joints; else None (the numpy path)."""
    robot = problem.robot
    eligible = (
        opts.kernel
        and opts.mode == "grid"
        and opts.refine
        and opts.structure != "generic"
        and opts.resampling == "systematic"
        and len(opts.schedule) == 1
        and not opts.min_separation
        and bool(problem.mask.all())
        and bool(robot.revolute.all())
    )
    return _wrist(robot, problem.frame) if eligible else None


def _kernel_results(
    problems: list[IKProblem], opts: SIROptions, wrist: SphericalWrist
) -> list[IKResult | None]:
    """The kernel's results of ``problems`` (one robot and frame), None where it declined;
    each problem's generator is left as the numpy path needs it (see :func:`solve_sir`)."""
    first = problems[0]
    check_size(opts.schedule, opts.draws, 2)  # as the numpy path's filter over (θ2, θ3) would
    model = wrist_model(first.robot, wrist, first.frame, opts.schedule[0])
    states = [p.rng.bit_generator.state for p in problems]
    u = np.array([p.rng.random() for p in problems])
    tols = np.array(
        [
            opts.duplicate_tol,
            opts.position_tol,
            opts.rotation_tol,
            opts.verify_tol,
            opts.duplicate_tol,
        ]
    )
    R = np.array([p.target.rotation for p in problems])
    P = np.array([p.target.position for p in problems])
    solved = []
    for start in range(0, len(problems), BATCH):  # bounded memory, and Ctrl-C between chunks
        part = slice(start, start + BATCH)
        solved += solve_wrist_many(
            model, R[part], P[part], u[part], opts.kappa, opts.draws[0], tols, opts.max_candidates
        )
    results: list[IKResult | None] = []
    for problem, state, answer in zip(problems, states, solved, strict=True):
        if answer.count == DECLINED:
            problem.rng.bit_generator.state = state  # the numpy path draws the same uniform
            results.append(None)
        else:
            results.append(_kernel_result(problem, model, answer))
    return results


def _kernel_result(problem: IKProblem, model: WristModel, answer: WristSolve) -> IKResult:
    """The IKResult of the kernel's answer, with the numpy path's level statistics."""
    n = model.divisions
    level = LevelStats(
        0, n, n**2, answer.alive, answer.alive * model.cell_volume / model.total_volume
    )
    return IKResult(
        IKStatus.SOLVED,
        answer.Q,
        answer.position_errors,
        answer.rotation_errors,
        problem.target,
        "sir",
        problem.frame,
        IKStats(iterations=1, fk_evaluations=answer.evaluations + answer.candidates),
        labels=tuple(LABELS[c] for c in answer.labels),
        levels=(level,),
    )


def solve_sir_many(problems: list[IKProblem], opts: SIROptions) -> list[IKResult]:
    """:func:`solve_sir` of each problem (one robot and frame), the kernel's share in one call
    over all of them (:func:`armplan.ik.sir_kernel.solve_wrist_many`, spread over the cores),
    the declined ones one by one on the numpy path."""
    if not problems:
        return []
    wrist = _kernel_wrist(problems[0], opts)
    fast: list[IKResult | None] = [None] * len(problems)
    if wrist is not None:
        fast = _kernel_results(problems, opts, wrist)
    return [
        r if r is not None else _solve_numpy(p, opts) for p, r in zip(problems, fast, strict=True)
    ]


@register_solver("sir", SIROptions, many=solve_sir_many)
def solve_sir(problem: IKProblem, opts: SIROptions) -> IKResult:
    """Run the SIR filter, refine, check and merge (see the module doc): the common case of a
    spherical wrist in one compiled kernel (:mod:`armplan.ik.sir_kernel`), which declines
    the rare cases to the numpy path, from the same random state."""
    wrist = _kernel_wrist(problem, opts)
    if wrist is not None:
        fast = _kernel_results([problem], opts, wrist)[0]
        if fast is not None:
            return fast
    return _solve_numpy(problem, opts)


def _solve_numpy(problem: IKProblem, opts: SIROptions) -> IKResult:
    robot, target, frame, mask = problem.robot, problem.target, problem.frame, problem.mask
    found, wrist = _search(problem, opts)
    Q = found.Q[: opts.max_candidates]
    stats = IKStats(iterations=len(found.levels), fk_evaluations=found.evaluations)
    if len(Q) == 0:
        return _unreachable(robot, target, frame, stats, found.levels, found.best_q, mask)
    if not opts.refine:  # the estimates as they are, those inside the limits
        Q = Q[robot.within_limits(Q)]
        if len(Q) == 0:
            return _unreachable(robot, target, frame, stats, found.levels, found.best_q, mask)
        batch = robot.fk_batch(Q, frame)
        pos, rot = pose_errors_batch(batch.position, batch.rotation, target, mask)
        keep = merge_duplicates(canonical(robot, Q), APPROXIMATE_MERGE_RAD, pos + rot)
        return IKResult(
            IKStatus.APPROXIMATE,
            Q[keep],
            pos[keep],
            rot[keep],
            target,
            "sir",
            frame,
            stats,
            levels=found.levels,
        )
    if found.refined:  # the wrist path's solutions are exact already (arm Newton, wrist solved)
        batch = robot.fk_batch(Q, frame)
        pos, rot = pose_errors_batch(batch.position, batch.rotation, target)
        converged = (pos <= opts.position_tol) & (rot <= opts.rotation_tol)
        refined = RefineResult(Q, pos, rot, converged, 0, len(Q))
    else:
        refined = refine_batch(
            robot,
            frame,
            target,
            Q,
            position_tol=opts.position_tol,
            rotation_tol=opts.rotation_tol,
            mask=mask,
        )
    stats = IKStats(
        iterations=len(found.levels) + refined.iterations,
        fk_evaluations=found.evaluations + refined.fk_evaluations,
    )
    ok = refined.converged
    if not found.refined and ok.any():
        refined = _to_rounding(robot, frame, target, refined, mask)
    score = refined.position_errors[ok] + refined.rotation_errors[ok]
    redundant = _redundancy(robot, frame, mask) > 0
    solutions, pos, rot = _admissible(
        robot, frame, target, refined.Q[ok], score, opts, mask, redundant
    )
    if len(solutions) == 0:
        i_best = int(np.argmin(refined.position_errors + refined.rotation_errors))
        return _unreachable(robot, target, frame, stats, found.levels, refined.Q[i_best], mask)
    if not mask.all():  # a partial target: the solutions, without the pose's singular sets
        families: tuple = ()
    elif found.shoulder:
        families, members = shoulder_families(solutions), solutions
    else:
        singular = None
        if wrist is not None:  # the closed-form wrist's rule decides
            singular = singular_distance(wrist, solutions[:, 3:]) <= FAMILY_TOL
        families, members = find_families(
            robot, frame, target, solutions, opts.family_members, opts.verify_tol, singular
        )
    if families:  # representatives replaced the raw members: errors anew
        solutions = members
        batch = robot.fk_batch(solutions, frame)
        pos, rot = pose_errors_batch(batch.position, batch.rotation, target)
    labels = branch_labels(robot, wrist, solutions) if wrist is not None else ()
    return IKResult(
        IKStatus.SOLVED,
        solutions,
        pos,
        rot,
        target,
        "sir",
        frame,
        stats,
        labels=labels,
        families=families,
        levels=found.levels,
    )


def _unreachable(
    robot: Robot,
    target,
    frame: str,
    stats: IKStats,
    levels: tuple,
    q_best: np.ndarray | None,
    mask: np.ndarray,
) -> IKResult:
    """The "unreachable" result, with the residual of the best configuration seen."""
    best: dict = {}
    if q_best is not None:
        q = robot.clamp(q_best)
        batch = robot.fk_batch(q[None], frame)
        pos, rot = pose_errors_batch(batch.position, batch.rotation, target, mask)
        best = {
            "best_q": q,
            "best_position_error": float(pos[0]),
            "best_rotation_error": float(rot[0]),
        }
    empty = np.empty((0, robot.dof))
    return IKResult(
        IKStatus.UNREACHABLE,
        empty,
        np.empty(0),
        np.empty(0),
        target,
        "sir",
        frame,
        stats,
        levels=levels,
        **best,
    )


def _admissible(
    robot: Robot,
    frame: str,
    target,
    Q: np.ndarray,
    score: np.ndarray,
    opts: SIROptions,
    mask: np.ndarray,
    redundant: bool,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Merge duplicates (keeping the lowest ``score``), list 2π copies, keep what FK reproduces
    inside the limits: solutions and their position and rotation errors."""
    none = (np.empty((0, robot.dof)), np.empty(0), np.empty(0))
    if len(Q) == 0:
        return none
    Q = expand_periodic(robot, Q[merge_duplicates(canonical(robot, Q), opts.duplicate_tol, score)])
    if len(Q) == 0:
        return none
    batch = robot.fk_batch(Q, frame)
    pos, rot = pose_errors_batch(batch.position, batch.rotation, target, mask)
    good = (pos <= opts.verify_tol) & (rot <= opts.verify_tol)
    Q, pos, rot = Q[good], pos[good], rot[good]
    separation = opts.min_separation
    if separation is None:
        separation = 0.1 if redundant else 0.0
    if separation > 0 and len(Q):
        keep = merge_duplicates(Q, separation, pos + rot)
        Q, pos, rot = Q[keep], pos[keep], rot[keep]
    return Q, pos, rot
