"""FMU state through fmpy (issue 4, item 5): get/set, serialise/deserialise into a fresh instance, corrupted blobs.

Every comparison here is bitwise (`np.array_equal`): restoring a state must reproduce the run exactly, not
approximately, because a master that rolls back (iterative co-simulation, optimisers) relies on it.
"""

from __future__ import annotations

import numpy as np
import pytest
from conftest import heave_pitch_motion
from fmpy.fmi1 import FMICallException

H = 0.1  # communication step, s
MOTION = heave_pitch_motion(heave_m=1.0, heave_period_s=9.0, pitch_rad=0.01, pitch_period_s=11.0, ramp_s=20.0)


def steps(t0: float, t1: float) -> list[float]:
    return [H] * int(round((t1 - t0) / H))


@pytest.fixture
def at_50s(new_slave, drive):
    """An instance driven to t = 50 s (the master's clock t accumulated in 0.1 s steps), and that time."""
    slave = new_slave("state_a")
    times, _ = drive(slave, 0.0, steps(0.0, 50.0), MOTION)
    return slave, float(times[-1])


def test_get_set_state_reruns_bitwise(at_50s, drive, vrs, real_outputs):
    slave, t50 = at_50s
    state = slave.getFMUstate()
    first_t, first = drive(slave, t50, steps(50.0, 100.0), MOTION)
    ctw_payout_100 = slave.getReal([vrs["ctw.payout"]])[0]
    slave.setFMUstate(state)
    # the outputs are those of t = 50 s again, and the FMU's clock is back at 50 s
    assert slave.getRealStatus(2) == t50  # fmi2LastSuccessfulTime
    second_t, second = drive(slave, t50, steps(50.0, 100.0), MOTION)
    assert np.array_equal(first_t, second_t)
    assert np.array_equal(first, second), [n for n, d in zip(real_outputs, (first != second).any(axis=0)) if d]
    assert slave.getReal([vrs["ctw.payout"]])[0] == ctw_payout_100
    # the record is not trivially constant: the vessel moves and so does the mechanism
    assert np.ptp(first[:, real_outputs.index("lever.angle")]) > 1e-3
    slave.freeFMUstate(state)


def test_serialised_state_restores_into_a_fresh_instance_bitwise(at_50s, new_slave, drive, real_outputs):
    slave, t50 = at_50s
    state = slave.getFMUstate()
    blob = slave.serializeFMUstate(state)
    slave.freeFMUstate(state)
    assert isinstance(blob, bytes) and len(blob) > 100
    _, original = drive(slave, t50, steps(50.0, 100.0), MOTION)

    # a fresh instance that has been initialised with default parameters and never stepped
    fresh = new_slave("state_b")
    restored = fresh.deSerializeFMUstate(blob)
    fresh.setFMUstate(restored)
    fresh.freeFMUstate(restored)
    assert fresh.getRealStatus(2) == t50
    _, replay = drive(fresh, t50, steps(50.0, 100.0), MOTION)
    assert np.array_equal(original, replay), [n for n, d in zip(real_outputs, (original != replay).any(axis=0)) if d]


def test_serialised_state_carries_the_parameters(new_slave, drive, vrs):
    """A state taken with a non-default payload mass, restored into a default instance, runs with that mass (an FMU
    state holds the values of all variables, parameters included: FMI 2.0, section 2.1.8)."""
    heavy = new_slave("heavy", start_values={"payload.mass": 800000.0})
    times, _ = drive(heavy, 0.0, steps(0.0, 30.0), MOTION)
    state = heavy.getFMUstate()
    blob = heavy.serializeFMUstate(state)
    heavy.freeFMUstate(state)
    _, ref = drive(heavy, float(times[-1]), steps(30.0, 40.0), MOTION)

    default = new_slave("default")
    s = default.deSerializeFMUstate(blob)
    default.setFMUstate(s)
    default.freeFMUstate(s)
    assert default.getReal([vrs["payload.mass"]]) == [800000.0]
    _, replay = drive(default, float(times[-1]), steps(30.0, 40.0), MOTION)
    assert np.array_equal(ref, replay)


@pytest.mark.parametrize(
    "name, new_value",
    [("ctw.tension_setting", lambda v: 1.05 * v), ("efhc.engaged", lambda v: not v), ("stats.start_time", lambda v: 60.0)],
)
def test_rollback_undoes_a_tunable_change(at_50s, drive, model_description, vrs, real_outputs, name, new_value):
    """Set a tunable parameter after the state was taken, run, set the state back: the rerun with the parameter as
    it was must repeat the first run bitwise (the parameter is part of the FMU state)."""
    slave, t50 = at_50s
    var = next(v for v in model_description.modelVariables if v.name == name)
    state = slave.getFMUstate()
    _, first = drive(slave, t50, steps(50.0, 60.0), MOTION)
    slave.setFMUstate(state)
    if var.type == "Boolean":
        before = slave.getBoolean([vrs[name]])[0]
        slave.setBoolean([vrs[name]], [new_value(before)])
    else:
        before = slave.getReal([vrs[name]])[0]
        slave.setReal([vrs[name]], [new_value(before)])
    _, changed = drive(slave, t50, steps(50.0, 60.0), MOTION)
    assert not np.array_equal(first, changed), f"changing {name} made no difference; the test would prove nothing"
    slave.setFMUstate(state)
    after = slave.getBoolean([vrs[name]])[0] if var.type == "Boolean" else slave.getReal([vrs[name]])[0]
    assert after == before
    _, again = drive(slave, t50, steps(50.0, 60.0), MOTION)
    assert np.array_equal(first, again), [n for n, d in zip(real_outputs, (first != again).any(axis=0)) if d]
    slave.freeFMUstate(state)


def corruptions(blob: bytes) -> dict[str, bytes]:
    """Corrupted variants of a serialised state: a flipped bit in the middle, a flipped bit in the last
    (checksum) byte, a truncated blob, a foreign magic, an empty blob's stand-in (one zero byte)."""
    mid = len(blob) // 2
    return {
        "bit flip in the payload": blob[:mid] + bytes([blob[mid] ^ 0x01]) + blob[mid + 1 :],
        "bit flip in the checksum": blob[:-1] + bytes([blob[-1] ^ 0x80]),
        "truncated": blob[: len(blob) - 17],
        "foreign magic": b"NOTANFMU" + blob[8:],
        "one zero byte": b"\x00",
    }


@pytest.mark.parametrize("kind", list(corruptions(b"\x00" * 64)))
def test_corrupted_state_is_refused_with_a_message(at_50s, new_slave, drive, kind):
    slave, t50 = at_50s
    state = slave.getFMUstate()
    blob = slave.serializeFMUstate(state)
    slave.freeFMUstate(state)
    bad = corruptions(blob)[kind]

    fresh = new_slave("victim")
    with pytest.raises(FMICallException) as info:
        fresh.deSerializeFMUstate(bad)
    assert info.value.status == 3, info.value  # fmi2Error, not fmi2Fatal and not a crash
    errors = fresh.log.errors()
    problem = ("corrupted", "truncated", "not a serialized")
    assert any("fmi2DeSerializeFMUstate" in m and any(p in m for p in problem) for m in errors), errors
    # the process survived; fmi2Error leaves the instance in the error state, from which fmi2Reset recovers it
    fresh.reset()
    fresh.setupExperiment(startTime=0.0)
    fresh.enterInitializationMode()
    fresh.exitInitializationMode()
    t, _ = drive(fresh, 0.0, steps(0.0, 1.0), MOTION)
    assert abs(t[-1] - 1.0) < 1e-12
