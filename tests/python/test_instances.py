"""Several instances in one process, and fmi2Reset (issue 4, item 6).

Two instances loaded from the same shared library must not share mutable state: stepping them interleaved, with
different parameters, gives each exactly (bitwise) what it gives when run alone. fmi2Reset followed by a new
initialisation reproduces the first run exactly.
"""

from __future__ import annotations

import numpy as np
from conftest import heave_pitch_motion

H = 0.1  # communication step, s
N = 300  # steps: 30 s
MOTION = heave_pitch_motion(heave_m=1.0, heave_period_s=8.0, pitch_rad=0.01, pitch_period_s=10.0, ramp_s=10.0)
OTHER = {"payload.mass": 650000.0, "lever.L_A": 2.2, "ef_wire.EA": 600e6}


def solo(new_slave, drive, name, start_values=None):
    slave = new_slave(name, start_values=start_values)
    return drive(slave, 0.0, [H] * N, MOTION)[1]


def test_two_instances_with_different_parameters_do_not_interfere(new_slave, drive, vrs, real_outputs):
    alone_a = solo(new_slave, drive, "alone_a")
    alone_b = solo(new_slave, drive, "alone_b", OTHER)
    # the parameters matter, so interference would be visible
    assert not np.allclose(alone_a, alone_b, rtol=1e-6, atol=0.0)

    a = new_slave("a")
    b = new_slave("b", start_values=OTHER)
    rows_a, rows_b = [], []
    t = 0.0
    for k in range(N):
        m = MOTION(t)
        # interleave every FMI call: set A, set B, step B, step A, read A, read B
        a.setReal([vrs[n] for n in m], list(m.values()))
        b.setReal([vrs[n] for n in m], list(m.values()))
        b.doStep(t, H)
        a.doStep(t, H)
        rows_a.append(a.getReal([vrs[n] for n in real_outputs]))
        rows_b.append(b.getReal([vrs[n] for n in real_outputs]))
        t += H
    assert np.array_equal(np.array(rows_a), alone_a)
    assert np.array_equal(np.array(rows_b), alone_b)
    for name, value in OTHER.items():
        assert a.getReal([vrs[name]]) != [value]
        assert b.getReal([vrs[name]]) == [value]


def test_an_instance_freed_mid_run_does_not_disturb_the_other(new_slave, drive, vrs, real_outputs):
    alone = solo(new_slave, drive, "alone")
    keep = new_slave("keep")
    gone = new_slave("gone", start_values=OTHER)
    times, first = drive(keep, 0.0, [H] * (N // 2), MOTION)
    drive(gone, 0.0, [H] * (N // 2), MOTION)
    gone.terminate()
    gone.freeInstance()  # fmi2FreeInstance, then fmpy closes its handle; `keep` holds its own
    gone.freed = True
    _, second = drive(keep, float(times[-1]), [H] * (N - N // 2), MOTION)
    assert np.array_equal(np.vstack([first, second]), alone)


def test_reset_then_rerun_reproduces_the_first_run(new_slave, drive, vrs, real_outputs):
    slave = new_slave("reset_me", start_values=OTHER)
    _, first = drive(slave, 0.0, [H] * N, MOTION)
    slave.reset()
    slave.setupExperiment(startTime=0.0)
    slave.enterInitializationMode()
    # fmi2Reset puts every variable back to its start value (fmi2GetReal is legal again in initialisation mode) ...
    for name, value in OTHER.items():
        assert slave.getReal([vrs[name]]) != [value], name
    # ... so set the parameters again, as a master does after a reset
    slave.setReal([vrs[n] for n in OTHER], list(OTHER.values()))
    slave.exitInitializationMode()
    slave_counts_before = slave.getInteger([vrs["ef_wire.slack_count"]])
    assert slave_counts_before == [0]
    _, second = drive(slave, 0.0, [H] * N, MOTION)
    assert np.array_equal(first, second), [n for n, d in zip(real_outputs, (first != second).any(axis=0)) if d]
