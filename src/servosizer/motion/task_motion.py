"""A task file's tasks sampled in actuator coordinates: moves in order, payload per move.

Errors name the file, the task, the move and the time at which it fails.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import partial
from typing import TYPE_CHECKING

import numpy as np

from ..io.errors import InputError
from ..model.names import Q_NAMES
from ..runtime import Machine
from ..runtime.checks import KinematicsError
from .moves import ActuatorMotion, LinearMove, PointToPointMove
from .profiles import MAX_SAMPLES, MIN_SAMPLES_PER_PHASE, Profile, sample_count, sample_times
from .sampled import check_junction
from .task_file import DEG, Actuator, Dwell, Joint, Linear, Sampled, Start, TaskError, TaskFile, TaskSpec

if TYPE_CHECKING:
    from ..runtime.checks import RangeLimitError
    from .task_cache import ExecutedMoves, SampledTasks


@dataclass(frozen=True)
class Segment:
    """One move of a task, as executed: where it sits in time and in the sample arrays."""

    label: str
    kind: str
    start_s: float
    end_s: float
    first: int
    stop: int
    payload_kg: float


@dataclass
class TaskMotion:
    """A task sampled in actuator coordinates, with a payload and a move index per sample."""

    name: str
    description: str
    repeat: bool
    t: np.ndarray
    q: np.ndarray
    qd: np.ndarray
    qdd: np.ndarray
    payload_kg: np.ndarray
    segments: list[Segment]
    warnings: list[str] = field(default_factory=list)
    required_life_h: float = 20000.0  # of the drive train on this task (the screws' L10)

    @property
    def duration_s(self) -> float:
        return float(self.t[-1] - self.t[0])


@dataclass
class SampleBudget:
    """Samples left for a task file; a move that would exceed them is refused before it is sampled."""

    limit: int = MAX_SAMPLES
    used: int = 0

    def take_rows(self, rows: int, where: str) -> None:
        """Count a sampled move's rows (its own samples, whatever their spacing)."""
        self._take(rows, where, f"{rows:,} samples")

    def take(self, duration_s: float, rate_hz: float, where: str) -> None:
        count = sample_count(duration_s, rate_hz)
        self._take(count, where, f"{duration_s:.6g} s at {rate_hz:g} Hz is {count:,} samples")

    def _take(self, count: int, where: str, what: str) -> None:
        if self.used + count > self.limit:
            raise TaskError(
                f"{where}: {what}, {self.used + count:,} in all: "
                f"more than the limit of {self.limit:,} samples per task file (max_samples raises it)",
                field="max_samples",
            )
        self.used += count


def task_motions(
    machine: Machine, tasks: TaskFile, max_samples: int = MAX_SAMPLES, cache: SampledTasks | None = None
) -> list[TaskMotion]:
    """Every task of a file, sampled; a move that cannot be executed raises :class:`TaskError`.

    ``cache``: tasks sampled before, found by the machine, the file's label and the task's spec
    (a task of sampled moves, which read files, is always sampled again); a task found there
    counts its samples against ``max_samples`` as a whole.
    """
    budget = SampleBudget(max_samples)
    out = []
    for spec in tasks.spec.task:
        where = f"{tasks.source}: task {spec.name!r}"
        if cache is None or any(isinstance(move, Sampled) for move in spec.move):
            out.append(build_task(machine, spec, where, budget))
            continue
        key = (machine.identity, where, spec.model_dump_json())
        task, kept = cache.get(key, partial(build_task, machine, spec, where, budget, cache.moves))
        if kept:
            budget.take_rows(task.t.size, where)
        out.append(task)
    return out


#: A move whose every coordinate travels less than this (m or rad) is negligible: it is sampled as
#: given, with a warning, however short its acceleration phase.
NEGLIGIBLE_TRAVEL = 1e-6


def check_sampling(
    profile: Profile, rate_hz: float, where: str, travel: float | None = None, remedy: str | None = None
) -> str | None:
    """Refuse a sample rate that cannot resolve a profile: fewer than ``MIN_SAMPLES_PER_PHASE`` samples
    in its acceleration phase (``remedy``: what to change, where the rate is not the user's to set).
    A move of negligible ``travel`` (m or rad; the profile's distance by default) gets a warning
    instead, returned."""
    travel = profile.distance if travel is None else travel
    if travel < NEGLIGIBLE_TRAVEL:
        return f"{where}: travels {travel:.3g} at most (negligible): it hardly moves; a dwell holds a pose"
    samples = profile.accel_time * rate_hz
    if samples < MIN_SAMPLES_PER_PHASE:
        needed = MIN_SAMPLES_PER_PHASE / profile.accel_time
        raise TaskError(
            f"{where}: {rate_hz:g} Hz gives {samples:.3g} samples over the {profile.accel_time:.4g} s "
            f"acceleration phase; at least {MIN_SAMPLES_PER_PHASE} are needed to resolve the peaks: "
            + (remedy or f"set rate_hz >= {needed:.4g}")
        )
    return None


def build_task(
    machine: Machine,
    spec: TaskSpec,
    where: str,
    budget: SampleBudget | None = None,
    moves: ExecutedMoves | None = None,
) -> TaskMotion:
    """Sample one task: moves in order, each from the previous end, payload per move (``moves``: moves
    executed before, taken where the same move starts from the same pose)."""
    budget = budget or SampleBudget()
    default_payload = machine.model.spec.payload.mass_kg if spec.payload_kg is None else spec.payload_kg
    q = _start_q(machine, spec.start, f"{where}: start")
    pieces: list[ActuatorMotion] = []
    segments: list[Segment] = []
    warnings: list[str] = []
    clock = 0.0
    first = 0
    for index, move in enumerate(spec.move):
        label = f"move[{index}]" + (f" {move.name!r}" if move.name else "") + f" ({move.type})"
        payload = default_payload if move.payload_kg is None else move.payload_kg
        context = f"{where}, {label}"
        where_move = {"entry": spec.name, "field": f"move.{index}"}
        try:
            planned, duration_s = _plan(machine, move, q)
        except InputError as error:
            raise TaskError(f"{context}, at t = {clock:.3f} s: {error}", **where_move) from None
        if isinstance(move, Sampled):
            budget.take_rows(move.samples.shape[0], context)
        else:
            budget.take(duration_s, spec.rate_hz, context)
        if planned is not None and not isinstance(planned, ActuatorMotion):
            warning = check_sampling(planned.profile, spec.rate_hz, context, _travel(planned))
            if warning is not None:
                warnings.append(warning)
        try:
            motion, violations = _executed(
                machine, planned, duration_s, q, spec.rate_hz, not spec.allow_range_violations, moves
            )
        except KinematicsError as error:
            local = planned.t if isinstance(planned, ActuatorMotion) else sample_times(duration_s, spec.rate_hz)
            time = clock + float(local[min(error.sample, local.size - 1)])
            raise TaskError(f"{context}, at t = {time:.3f} s: {error}", row=error.sample, **where_move) from None
        except InputError as error:
            raise TaskError(f"{context}: {error}", **where_move) from None
        for violation in violations:
            warnings.append(f"{label} leaves a range at t = {clock + motion.t[violation.sample]:.3f} s: {violation}")
        if pieces:
            _meet(pieces[-1], motion, f"{context}, at t = {clock:.3f} s", where_move)
        shifted = ActuatorMotion(motion.t + clock, motion.q, motion.qd, motion.qdd)
        pieces.append(shifted)
        stop = first + motion.t.size
        segments.append(Segment(label, move.type, clock, clock + float(motion.t[-1]), first, stop, payload))
        first = stop
        clock += float(motion.t[-1])
        q = motion.q[-1]
    payload_kg = np.concatenate([np.full(s.stop - s.first, s.payload_kg) for s in segments])
    qd = snap_to_rest(np.concatenate([p.qd for p in pieces]))
    qdd = snap_to_rest(np.concatenate([p.qdd for p in pieces]))
    result = TaskMotion(
        name=spec.name,
        description=spec.description,
        repeat=spec.repeat,
        t=np.concatenate([p.t for p in pieces]),
        q=np.concatenate([p.q for p in pieces]),
        qd=qd,
        qdd=qdd,
        payload_kg=payload_kg,
        segments=segments,
        warnings=warnings,
        required_life_h=spec.required_life_h,
    )
    if spec.repeat:
        _meet(pieces[-1], pieces[0], f"{where}: repeat = true, the end meeting the start", {"entry": spec.name})
        gap = np.abs(result.q[-1] - result.q[0])
        if gap.max() > 1e-6:
            k = int(np.argmax(gap))
            raise TaskError(
                f"{where}: repeat = true but the task ends {gap[k]:.3g} away from its start in {Q_NAMES[k]}; "
                "a cycle must return to its start pose"
            )
    return result


#: Rates below this (m/s, rad/s, m/s², rad/s²) are rounding noise of the inverse kinematics.
REST_TOLERANCE = 1e-10


def _meet(before: ActuatorMotion, after: ActuatorMotion, where: str, location: dict[str, str]) -> None:
    """Refuse a speed step where one move ends and the next begins (:func:`~.sampled.check_junction`)."""
    peak_qdd = np.maximum(np.abs(before.qdd).max(axis=0), np.abs(after.qdd).max(axis=0))
    spacings = [motion.t[1] - motion.t[0] for motion in (before, after) if motion.t.size > 1]
    step_s = float(max(spacings, default=0.0))  # the sampled side's: planned moves use the task's rate
    try:
        check_junction(before.qd[-1], after.qd[0], peak_qdd, step_s, where)
    except InputError as error:
        raise TaskError(str(error), **location) from None


def snap_to_rest(rates: np.ndarray) -> np.ndarray:
    """Set rates that are rounding noise to exactly 0: the friction rule takes the sign of a speed,
    and a coordinate that does not move (theta4 along the reference line: 1e-14 rad/s) is at rest."""
    return np.where(np.abs(rates) < REST_TOLERANCE, 0.0, rates)


def _start_q(machine: Machine, start: Start, where: str) -> np.ndarray:
    try:
        if start.tcp_m is not None:
            pose = np.concatenate([start.tcp_m, np.asarray(start.rotation, dtype=float).reshape(9)])
            result = machine.inverse_kinematics(pose[None, :], check_ranges=False)
            return result.vector("", Q_NAMES)[0]
        if start.joints_deg is not None:
            joints = np.asarray(start.joints_deg, dtype=float)[None, :] * DEG
            zero = np.zeros_like(joints)
            return machine.joint_to_actuator_motion(joints, zero, zero).vector("q_", Q_NAMES)[0]
        q = np.concatenate([start.strokes_m, np.asarray(start.wrist_deg) * DEG])
        machine.direct_kinematics(q[None, :], check_ranges=False)
        return q
    except KinematicsError as error:
        raise TaskError(f"{where}: {error}") from None


def _joints_of(machine: Machine, q: np.ndarray) -> np.ndarray:
    result = machine.direct_kinematics(q[None, :], check_ranges=False)
    return np.array([result["theta1"][0], result["beta"][0], result["alpha"][0], *q[3:]])


def _travel(planned: LinearMove | PointToPointMove) -> float:
    """The largest distance a coordinate covers (m or rad): the line's length, or the largest change."""
    if isinstance(planned, LinearMove):
        return planned.length_m
    return float(np.max(np.abs(np.subtract(planned.end, planned.start))))


def _plan(machine: Machine, move: Linear | Joint | Actuator | Dwell | Sampled, q: np.ndarray):
    """The move as a trajectory object from the current actuator coordinates, and its duration (s)."""
    if isinstance(move, Dwell):
        return None, move.duration_s
    if isinstance(move, Sampled):
        samples = move.samples
        motion = ActuatorMotion(samples[:, 0] - samples[0, 0], samples[:, 1:7], samples[:, 7:13], samples[:, 13:19])
        gap = np.abs(motion.q[0] - q)
        if gap.max() > 1e-6:
            k = int(np.argmax(gap))
            raise InputError(
                f"{move.file} starts {gap[k]:.3g} away from where the last move ended in {Q_NAMES[k]}: "
                "its first sample must be the pose the task is in"
            )
        return motion, float(motion.t[-1])
    if isinstance(move, Linear):
        start = machine.direct_kinematics(q[None, :], check_ranges=False)
        line = LinearMove(
            tuple(start.vector("tcp_", ("x", "y", "z"))[0]),
            tuple(move.to_m),
            tuple(map(tuple, start.rotation()[0])),
            move.acceleration_m_s2,
            move.speed_m_s,
            move.jerk_m_s3,
        )
        return line, line.profile.duration
    if isinstance(move, Joint):
        ptp = PointToPointMove(
            tuple(_joints_of(machine, q)),
            tuple(np.asarray(move.to_deg) * DEG),
            tuple(np.asarray(move.speed_deg_s) * DEG),
            tuple(np.asarray(move.acceleration_deg_s2) * DEG),
            space="joint",
            jerk_limits=None if move.jerk_deg_s3 is None else tuple(np.asarray(move.jerk_deg_s3) * DEG),
        )
        return ptp, ptp.profile.duration
    target = np.concatenate([move.strokes_m, np.asarray(move.wrist_deg) * DEG])
    speeds = np.concatenate([move.stroke_speed_m_s, np.asarray(move.wrist_speed_deg_s) * DEG])
    accelerations = np.concatenate([move.stroke_acceleration_m_s2, np.asarray(move.wrist_acceleration_deg_s2) * DEG])
    jerks = None
    if move.stroke_jerk_m_s3 is not None:
        jerks = tuple(np.concatenate([move.stroke_jerk_m_s3, np.asarray(move.wrist_jerk_deg_s3) * DEG]))
    ptp = PointToPointMove(
        tuple(q), tuple(target), tuple(speeds), tuple(accelerations), space="actuator", jerk_limits=jerks
    )
    return ptp, ptp.profile.duration


def _executed(
    machine: Machine,
    planned: LinearMove | PointToPointMove | ActuatorMotion | None,
    duration_s: float,
    q: np.ndarray,
    rate_hz: float,
    check_ranges: bool,
    moves: ExecutedMoves | None,
) -> tuple[ActuatorMotion, list[RangeLimitError]]:
    """The move executed from ``q`` and the ranges it leaves (taken from ``moves`` where it was executed
    from the same pose before; a sampled move, which reads a file, always again)."""

    def execute() -> tuple[ActuatorMotion, list[RangeLimitError]]:
        motion = _execute(machine, planned, duration_s, q, rate_hz, check_ranges)
        return motion, machine.range_violations(motion.q)

    if moves is None or isinstance(planned, ActuatorMotion):
        return execute()
    key = (machine.identity, planned, duration_s, q.tobytes(), rate_hz, check_ranges)
    return moves.get(key, execute)[0]


def _execute(
    machine: Machine,
    planned: LinearMove | PointToPointMove | None,
    duration_s: float,
    q: np.ndarray,
    rate_hz: float,
    check_ranges: bool,
) -> ActuatorMotion:
    if planned is None:
        t = sample_times(duration_s, rate_hz)
        zero = np.zeros((t.size, 6))
        return ActuatorMotion(t, np.repeat(q[None, :], t.size, axis=0), zero, zero.copy())
    if isinstance(planned, ActuatorMotion):  # a sampled move, taken as given
        machine.direct_kinematics(planned.q, check_ranges=check_ranges)  # reach and ranges, naming the sample
        return planned
    if isinstance(planned, LinearMove):  # theta4, theta6 at the turn the last move ended in
        motion = planned.actuator_motion(machine, rate_hz, check_ranges=check_ranges, previous_q=q)
        _check_continues(motion.q, q)
        return motion
    return planned.actuator_motion(machine, rate_hz, check_ranges=check_ranges)


def _check_continues(q: np.ndarray, previous: np.ndarray) -> None:
    """Refuse a linear move whose inverse kinematics starts away from where the last move ended."""
    gap = np.abs(q[0] - previous)
    if gap.max() > 1e-6:
        k = int(np.argmax(gap))
        raise InputError(
            f"the inverse kinematics starts this move {gap[k]:.3g} away from where the last one ended in "
            f"{Q_NAMES[k]} (another wrist solution); reach this pose with a joint move first"
        )
