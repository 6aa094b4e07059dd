"""One axis's response over a task for one transmission: every figure affine in the axis's shaft inertia.

The equations of motion are linear in the inertias, so the motor torque, the loads passed to
the transmission and the reflected inertia of axis ``a`` are exact affine functions of that
axis's shaft inertia J_a. Two compiled evaluations (J_a = 0 and J_a = 1e-4 kg·m²) give every
candidate motor's figures on that transmission without evaluating the dynamics again.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Literal

import numpy as np

from ..motion.task_motion import TaskMotion
from ..runtime import DriveParameters, DynamicsOptions, Friction, Machine, Result
from .check_result import AxisDemand
from .demand import axis_demand
from .response_cache import ResponseCache, RowState, TaskSamples
from .transmission import Transmission

#: The loss models: the paper's preload friction alone, or with the parts' efficiency as a power loss.
Losses = Literal["preload", "efficiency"]
_PROBE_KG_M2 = 1e-4
#: The motor acceleration the load inertia is probed with: large, so that the inertia torque it
#: adds (>= 10 N·m for 1e-5 kg·m²) outweighs the torques it is told apart from by far.
_LOAD_PROBE_RAD_S2 = 1e6


@dataclass(frozen=True)
class AxisResponse:
    """Axis ``axis`` over ``task`` with ``transmission``; figures at J_a = 0 and their slopes in J_a."""

    task: TaskMotion
    axis: int
    transmission: Transmission
    result: Result  # inverse dynamics at J_a = 0: speeds, accelerations and bands (they do not depend on J_a)
    torque_nm: tuple[np.ndarray, np.ndarray]  # motor torque at J_a = 0 and d/dJ_a
    through_nm: tuple[np.ndarray, np.ndarray]  # torque the motor shaft passes to the transmission
    load_inertia: tuple[np.ndarray, np.ndarray]  # d torque / d motor acceleration, rotor excluded
    axial_force_n: tuple[np.ndarray, np.ndarray] | None  # screw axes: Q_a
    held: Result

    def shaft_inertia(self, rotor_inertia_kg_m2: float) -> float:
        return self.transmission.inertia_kg_m2 + rotor_inertia_kg_m2

    def _at(self, pair: tuple[np.ndarray, np.ndarray], rotor_inertia_kg_m2: float) -> np.ndarray:
        return pair[0] + self.shaft_inertia(rotor_inertia_kg_m2) * pair[1]

    def through(self, rotor_inertia_kg_m2: float) -> np.ndarray:
        return self._at(self.through_nm, rotor_inertia_kg_m2)

    def axial_force(self, rotor_inertia_kg_m2: float) -> np.ndarray | None:
        return None if self.axial_force_n is None else self._at(self.axial_force_n, rotor_inertia_kg_m2)

    def motor_torque(self, rotor_inertia_kg_m2: float, losses: Losses) -> np.ndarray:
        """The motor torque; with ``efficiency``, the power through the transmission loses 1 - eta."""
        torque = self._at(self.torque_nm, rotor_inertia_kg_m2)
        eta = self.transmission.efficiency
        if losses == "preload" or eta is None:
            return torque
        through = self.through(rotor_inertia_kg_m2)
        speed = self.result[f"w{self.axis + 1}"]
        driving = through * speed >= 0.0  # the motor drives the load (or holds it)
        factor = np.where(driving, 1.0 / eta, eta)
        return torque + through * (factor - 1.0)

    def demand(self, rotor_inertia_kg_m2: float, losses: Losses) -> AxisDemand:
        """The axis demand with a motor of this rotor inertia (what does not depend on it computed once)."""
        return self.shared_demand(losses).with_torque(self.motor_torque(rotor_inertia_kg_m2, losses))

    def shared_demand(self, losses: Losses) -> AxisDemand:
        """The demand's figures that every motor on this transmission shares, computed once; its torque is
        that without the rotor (a placeholder for the motor's own)."""
        cache = self.__dict__.setdefault("_shared_demands", {})
        if losses not in cache:
            load = self.load_inertia[0] + self.transmission.inertia_kg_m2 * self.load_inertia[1]
            motion = self.motion_demand()
            shared = replace(
                motion,
                load_inertia_kg_m2=load,
                hold_torque_nm=motion.hold_torque_nm * _hold_scale(self.transmission.efficiency, losses),
                peak_load_sample=int(np.argmax(load)),
            )
            shared.share_speed_figures(motion)  # the same speeds at the same times
            cache[losses] = shared
        return cache[losses]

    def motion_demand(self) -> AxisDemand:
        """The demand's figures that depend on the motion alone (speeds, rest states, torques at rest):
        computed once for every transmission that shares this response's evaluation (see
        :meth:`sharing`)."""
        motion = self.__dict__.setdefault("_motion", {})
        if not motion:
            motion["demand"] = axis_demand(self.result, self.axis, self.task.t, repeat=self.task.repeat, held=self.held)
        return motion["demand"]

    @property
    def nbytes(self) -> int:
        """The memory of its arrays (a cache counts twice as much: the demands, batches and transmission
        variants it keeps once read take about as much again)."""
        pairs = (self.torque_nm, self.through_nm, self.load_inertia, self.axial_force_n or ())
        return self.result.array.nbytes + self.held.array.nbytes + sum(x.nbytes for pair in pairs for x in pair)

    def on(self, task: TaskMotion) -> AxisResponse:
        """This response for another task of the same samples, times and figures (the same task sampled
        again): the figures it has computed kept."""
        other = replace(self, task=task)
        other.__dict__.update({k: v for k, v in self.__dict__.items() if k.startswith("_") and k != "_sharing"})
        return other

    def sharing(self, transmission: Transmission) -> AxisResponse:
        """This response for another transmission of the same :func:`response_key`: the same evaluation,
        its motion demand shared; made once per transmission (kept here with the figures it computes,
        for the next sizing that holds this response)."""
        kept = self.__dict__.setdefault("_sharing", {})
        other = kept.get(transmission.name)
        if other is None or not (other.transmission is transmission or other.transmission == transmission):
            other = kept[transmission.name] = replace(self, transmission=transmission)
            other.__dict__["_motion"] = self.__dict__.setdefault("_motion", {})
        return other


def _hold_scale(eta: float | None, losses: Losses) -> float:
    return 1.0 / eta if losses == "efficiency" and eta is not None else 1.0


def through_torque_nm(result: Result, drive: DriveParameters, axis: int) -> np.ndarray:
    """The torque the motor shaft passes on: k Q for a screw, the column of K^T (M4, M5, M6) for the wrist."""
    if axis < 3:
        return drive.screw_ratio_m_rad[axis] * result[f"Q{axis + 1}"]
    column = np.asarray(drive.wrist_reduction, dtype=float)[:, axis - 3]
    return sum(column[i] * result[f"Q{4 + i}"] for i in range(3))


def response_key(transmission: Transmission) -> tuple:
    """What an :class:`AxisResponse` depends on besides J_a: the axis, its lead or column, its friction."""
    return (transmission.axis, transmission.lead_m, transmission.reduction_column, transmission.friction_torque_nm)


def axis_responses(
    machine: Machine,
    task: TaskMotion,
    drive: DriveParameters,
    requests: list[tuple[Transmission, float | None]],
    friction: Friction,
    cache: ResponseCache | None = None,
    samples: TaskSamples | None = None,
) -> list[AxisResponse]:
    """The response of each (transmission, rotor) over ``task``, the other axes as in ``drive``.

    A response depends on its transmission only through :func:`response_key`: another
    transmission with the same key takes it with ``dataclasses.replace(response, transmission=...)``.
    With a rotor inertia (one motor only, e.g. a pinned one) the figures are evaluated at that
    rotor directly and the slopes are zero: the response then holds for that motor alone; with
    None, at J_a = 0 and J_a = 1e-4 kg·m², whose difference is the slope. A run of identical
    samples (a dwell) is evaluated once. With a ``cache``, a request's response to a task it holds
    whole is taken as it is, and of the others only the stretches of the task (from rest to rest)
    it does not hold for this drive are evaluated (``samples``: the task's, when already made).
    """
    samples = TaskSamples.of(task) if samples is None else samples
    if cache is None:
        return _responses(machine, samples, drive, requests, friction, None, [])
    contexts = _contexts(machine, drive, friction, requests)
    digest = samples.digest
    found = cache.responses(contexts, digest)
    missing = [k for k, response in enumerate(found) if response is None]
    if missing:
        made = _responses(
            machine, samples, drive, [requests[k] for k in missing], friction, cache, [contexts[k] for k in missing]
        )
        cache.keep_responses([contexts[k] for k in missing], digest, made, [2 * response.nbytes for response in made])
        for k, response in zip(missing, made, strict=True):
            found[k] = response
    return [_on(response, task) for response in found]  # type: ignore[arg-type]


def held_responses(
    machine: Machine,
    task: TaskMotion,
    drive: DriveParameters,
    requests: list[tuple[Transmission, float | None]],
    friction: Friction,
    cache: ResponseCache,
    digest: bytes,
) -> list[AxisResponse | None]:
    """The responses ``cache`` holds whole for ``task`` (None where it does not): nothing is evaluated."""
    found = cache.responses(_contexts(machine, drive, friction, requests), digest)
    return [None if response is None else _on(response, task) for response in found]  # type: ignore[arg-type]


def _on(response: AxisResponse, task: TaskMotion) -> AxisResponse:
    return response if response.task is task else response.on(task)


def _contexts(
    machine: Machine, drive: DriveParameters, friction: Friction, requests: list[tuple[Transmission, float | None]]
) -> list[tuple]:
    """What each request's figures depend on besides the samples (the cache's contexts)."""
    return [(machine.identity, drive, friction, _request_key(request)) for request in requests]


def _responses(
    machine: Machine,
    samples: TaskSamples,
    drive: DriveParameters,
    requests: list[tuple[Transmission, float | None]],
    friction: Friction,
    cache: ResponseCache | None,
    contexts: list[tuple],
) -> list[AxisResponse]:
    """:func:`axis_responses` of requests the cache does not hold whole for ``task`` (their stretches may be)."""
    task, spread, state, held_state = samples.task, samples.spread, samples.state, samples.held_state

    def figures_of(part: RowState, which: list[int]) -> list[dict[str, np.ndarray | None]]:
        return _row_figures(machine, part, drive, [requests[k] for k in which], friction)

    def held_of(which: list[int]) -> list[Result]:
        return _held(machine, held_state, drive, [requests[k] for k in which], friction)

    everything = list(range(len(requests)))
    if cache is None:
        figures, helds = figures_of(state, everything), held_of(everything)
    else:
        figures, helds = cache.figures(contexts, state, figures_of), cache.held(contexts, held_state, held_of)
    out = []
    for (transmission, _), held, own in zip(requests, helds, figures, strict=True):
        n = str(transmission.axis + 1)
        pairs = {
            name: None if own[f"{name}0"] is None else (own[f"{name}0"][spread], own[f"{name}1"][spread])
            for name in ("torque_nm", "through_nm", "load_inertia", "axial_force_n")
        }
        columns = (f"M{n}", f"band{n}", f"w{n}", f"wd{n}")
        result = Result(np.stack([own[c][spread] for c in columns]).T, columns)
        out.append(
            AxisResponse(
                task=task, axis=transmission.axis, transmission=transmission, result=result, held=held, **pairs
            )
        )
    return out


def _request_key(request: tuple[Transmission, float | None]) -> tuple:
    transmission, rotor = request
    return (*response_key(transmission), rotor)


def _row_figures(
    machine: Machine,
    state: RowState,
    drive: DriveParameters,
    requests: list[tuple[Transmission, float | None]],
    friction: Friction,
) -> list[dict[str, np.ndarray | None]]:
    """Each request's figures on the rows of ``state``: the axis's columns and, for the torque, the
    torque through the transmission, the load inertia and the screw force, at J_a = 0 (``…0``) and their
    slopes in J_a (``…1``)."""
    torque_drives: list[DriveParameters] = []  # per request: one (rotor given) or two (J_a = 0, probe)
    load_drives: list[DriveParameters] = []  # the rotor left out, as always
    for transmission, rotor in requests:
        if rotor is not None:
            torque_drives.append(transmission.apply(drive, rotor))
            load_drives.append(transmission.apply(drive, 0.0))
        else:
            zero = transmission.apply(drive, -transmission.inertia_kg_m2)
            torque_drives += [zero, transmission.apply(drive, _PROBE_KG_M2 - transmission.inertia_kg_m2)]
            load_drives += torque_drives[-2:]
    options = DynamicsOptions(payload_kg=state.payload_kg, friction=friction, motion=True)
    samples = (state.q, state.qd, state.qdd)
    torque_columns = [_columns(t.axis) for t, rotor in requests for _ in range(1 if rotor is not None else 2)]
    load_columns = [
        (f"M{t.axis + 1}", f"Mt{t.axis + 1}") for t, rotor in requests for _ in range(1 if rotor is not None else 2)
    ]
    # Each load drive once more with the accelerations along its axis's motor, _LOAD_PROBE_RAD_S2 of
    # motor acceleration: the torques less friction are affine in q̈, so the difference over the probe
    # is the load inertia (d torque / d motor acceleration) exactly, without a Jacobian.
    probes = []
    for transmission, rotor in requests:
        probe = (
            state.qdd + _LOAD_PROBE_RAD_S2 * transmission.apply(drive, 0.0).actuator_from_motor()[:, transmission.axis]
        )
        probes += [probe] * (1 if rotor is not None else 2)
    # one call: the task's own accelerations (one array: a load drive equal to a torque drive runs once)
    # for the torque and load drives, then the probed ones
    unprobed = [state.qdd] * (len(torque_drives) + len(load_drives))
    evaluated = machine.dynamics_per_drive(
        "inverse_dynamics",
        *samples,
        options,
        torque_drives + load_drives + load_drives,
        unprobed + probes,
        torque_columns + load_columns + load_columns,
    )
    results = iter(evaluated[: len(torque_drives)])
    bases = evaluated[len(torque_drives) : len(unprobed)]
    probed = iter(evaluated[len(unprobed) :])
    loads = ((base, next(probed)) for base in bases)
    out: list[dict[str, np.ndarray | None]] = []
    for transmission, rotor in requests:
        axis, n = transmission.axis, str(transmission.axis + 1)
        lever = transmission.apply(drive, 0.0)  # leads and reduction: those of every trial of this request
        result, zero = _figures(next(results), next(loads), axis, lever)
        if rotor is not None:
            # _at() adds the shaft inertia times a zero slope: the values stand for this rotor exactly
            slopes: tuple[np.ndarray | None, ...] = tuple(None if x is None else np.zeros(x.size) for x in zero)
        else:
            _, probe = _figures(next(results), next(loads), axis, lever)
            slopes = tuple(None if x is None else (y - x) / _PROBE_KG_M2 for x, y in zip(zero, probe, strict=True))  # type: ignore[operator]
        own: dict[str, np.ndarray | None] = {c: result[c] for c in (f"M{n}", f"band{n}", f"w{n}", f"wd{n}")}
        for name, x, slope in zip(
            ("torque_nm", "through_nm", "load_inertia", "axial_force_n"), zero, slopes, strict=True
        ):
            own[f"{name}0"], own[f"{name}1"] = x, slope
        out.append(own)
    return out


def _columns(axis: int) -> tuple[str, ...]:
    """The outputs an axis's figures read: its torque, friction, band, speed, acceleration and the torque through
    its transmission (the screw's force, or the three wrist joint moments)."""
    n = str(axis + 1)
    through = (f"Q{n}",) if axis < 3 else ("Q4", "Q5", "Q6")
    return (f"M{n}", f"Mt{n}", f"band{n}", f"w{n}", f"wd{n}", *through)


def _held(
    machine: Machine,
    state: RowState,
    drive: DriveParameters,
    requests: list[tuple[Transmission, float | None]],
    friction: Friction,
) -> list[Result]:
    """The task's start and end poses held at rest, each request's transmission with no rotor."""
    return machine.dynamics_per_drive(
        "inverse_dynamics",
        state.q,
        state.qd,
        state.qdd,
        DynamicsOptions(payload_kg=state.payload_kg, friction=friction, motion=False),
        [transmission.apply(drive, 0.0) for transmission, _ in requests],
        columns=[_columns(transmission.axis) for transmission, _ in requests],
    )


def _figures(
    result: Result, loads: tuple[Result, Result], axis: int, lever: DriveParameters
) -> tuple[Result, tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray | None]]:
    """One trial's figures of ``axis``: motor torque, the torque through the transmission, the load
    inertia (d torque / d motor acceleration along the axis's motor, from ``loads``: the load drive
    at the task's accelerations and probed along the motor) and, for a screw, its force."""
    n = str(axis + 1)
    base, probed = loads
    inertial = (probed[f"M{n}"] - probed[f"Mt{n}"]) - (base[f"M{n}"] - base[f"Mt{n}"])
    load = inertial / _LOAD_PROBE_RAD_S2
    force = result[f"Q{n}"] if axis < 3 else None
    return result, (result[f"M{n}"], through_torque_nm(result, lever, axis), load, force)
