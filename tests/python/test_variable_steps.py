"""Variable communication steps (issue 4, item 4).

Mixed communication steps between 0.01 s and 1 s must give the same result as fixed 0.05 s steps within the
integrator's tolerance, and every step must end at exactly t + h.

Why the comparison is fair, and the tolerance used
--------------------------------------------------
Within a communication step the FMU extrapolates the vessel motion from the position, velocity and acceleration
given at the step start, with the acceleration held. The test input is therefore a vessel motion whose
acceleration is piecewise constant, switching only at whole seconds, and every step sequence below lands on every
whole second: the extrapolation is then exact in every run, and the runs differ only by the integrator's
time-discretisation error. The FMU sub-steps each communication step into equal internal steps of at most
`solver.max_step` (0.05 s), so no run here integrates with internal steps longer than 0.05 s.

The yardstick is measured, not guessed: the difference d between fixed 0.05 s and fixed 0.025 s steps. The
generalised-alpha method is second order, so the 0.05 s run's own error is about (4/3) d and any run whose
internal steps are all <= 0.05 s has an error of at most about that; two such runs differ by at most about
(8/3) d. The test requires |mixed - fixed 0.05| <= 3 d (per output, maximum over the whole-second checkpoints),
plus a floor of 1e-9 of the output's scale for outputs whose d is at rounding level.

A second test drives a harmonic (smooth, non-polynomial) heave, where the acceleration-held extrapolation itself
has an error of order jerk * h^3 / 6 per step; there the budget adds the measured extrapolation error of the
longest step used (see that test).
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from conftest import heave_pitch_motion

DURATION = 48.0  # s, four periods of the bang-bang motion
OUTPUTS = [
    "payload.position.z",
    "payload.velocity.z",
    "crane_tip.position.z",
    "lever.angle",
    "lever.angular_velocity",
    "hoist_wire.tension",
    "ef_wire.tension",
    "ctw.tension",
    "ctw.payout",
    "vessel_load.force.z",
]


class BangBang:
    """A bounded motion with piecewise-constant acceleration, switching only at whole seconds.

    Over each 12 s period the acceleration is +a for 3 s, -a for 6 s, +a for 3 s: the velocity runs 0, 3a, -3a, 0
    and the displacement 0 -> 4.5a -> 4.5a -> 0, so the motion is periodic and starts from rest.
    """

    PATTERN = [1, 1, 1, -1, -1, -1, -1, -1, -1, 1, 1, 1]

    def __init__(self, a: float) -> None:
        self.a = a
        # position and velocity at every whole second of one period
        self.p, self.v = [0.0], [0.0]
        for s in self.PATTERN:
            acc = s * a
            self.p.append(self.p[-1] + self.v[-1] + 0.5 * acc)
            self.v.append(self.v[-1] + acc)
        assert abs(self.p[-1]) < 1e-12 and abs(self.v[-1]) < 1e-12

    def __call__(self, t: float) -> tuple[float, float, float]:
        """Position, velocity, acceleration at t (an accumulated clock within 1e-9 s of a whole second counts
        as that second, so a step starting there uses the new acceleration)."""
        k = math.floor(t + 1e-9)
        i = k % len(self.PATTERN)
        tau = t - k
        acc = self.PATTERN[i] * self.a
        return self.p[i] + self.v[i] * tau + 0.5 * acc * tau * tau, self.v[i] + acc * tau, acc


# crane tip moves ~0.6 m peak to peak (the thesis sea state's crane-tip SDA is 0.54 m); the EF wire stays taut
HEAVE = BangBang(0.04)  # m/s2: 0 .. 0.18 m, up to 0.12 m/s
PITCH = BangBang(0.0003)  # rad/s2: 0 .. 0.00135 rad (pure pitch: the rotation extrapolation is exact too)


def bang_bang_motion(t: float) -> dict[str, float]:
    z, vz, az = HEAVE(t)
    p, vp, ap = PITCH(t)
    return {
        "vessel.position.z": z,
        "vessel.velocity.z": vz,
        "vessel.acceleration.z": az,
        "vessel.orientation.pitch": p,
        "vessel.angular_velocity.y": vp,
        "vessel.angular_acceleration.y": ap,
    }


def mixed_steps(duration: float, seed: int = 4, h_max: float = 1.0) -> list[float]:
    """Random steps between 0.01 s and h_max (a mix of round and arbitrary sizes) that land on every whole
    second."""
    rng = np.random.default_rng(seed)
    menu = [h for h in (0.01, 0.02, 0.05, 0.1, 0.2, 0.25, 0.5, 1.0) if h <= h_max]
    steps: list[float] = []
    for _ in range(int(duration)):
        left = 1.0
        while left > 1e-12:
            h = float(rng.choice(menu)) if rng.random() < 0.6 else float(rng.uniform(0.01, h_max))
            if h >= left - 0.01:  # take the rest, never leaving a sliver below 0.01 s
                h = left
            steps.append(h)
            left -= h
    return steps


def run(new_slave, vrs, name, steps, motion):
    """Step with `steps`, checking after each one that the FMU's time is exactly the master's t + h.

    Returns the times after each step and the outputs there."""
    slave = new_slave(name)
    out = [vrs[n] for n in OUTPUTS]
    t, times, rows = 0.0, [], []
    for h in steps:
        m = motion(t)
        slave.setReal([vrs[k] for k in m], list(m.values()))
        slave.doStep(t, h)
        t = t + h
        # fmi2GetRealStatus(fmi2LastSuccessfulTime): the FMU's clock equals the master's, to the bit
        assert slave.getRealStatus(2) == t, (slave.getRealStatus(2), t)
        times.append(t)
        rows.append(slave.getReal(out))
    return np.array(times), np.array(rows)


def at_whole_seconds(times, rows, duration):
    """Rows at each whole second 1..duration (the sample whose time is within 1e-9 s of it)."""
    idx = []
    for s in range(1, int(duration) + 1):
        k = int(np.argmin(np.abs(times - s)))
        assert abs(times[k] - s) < 1e-9, (s, times[k])
        idx.append(k)
    return rows[idx]


def test_mixed_steps_match_fixed_steps_within_the_integrators_error(new_slave, vrs):
    steps = mixed_steps(DURATION)
    assert min(steps) >= 0.01 - 1e-12 and max(steps) <= 1.0 + 1e-12
    assert sum(h > 0.5 for h in steps) >= 5 and sum(h < 0.05 for h in steps) >= 20  # a real mix
    n05, n025 = int(round(DURATION / 0.05)), int(round(DURATION / 0.025))
    f05 = at_whole_seconds(*run(new_slave, vrs, "f05", [0.05] * n05, bang_bang_motion), DURATION)
    f025 = at_whole_seconds(*run(new_slave, vrs, "f025", [0.025] * n025, bang_bang_motion), DURATION)
    mixed = at_whole_seconds(*run(new_slave, vrs, "mixed", steps, bang_bang_motion), DURATION)

    scale = np.max(np.abs(f05), axis=0) + 1.0
    d = np.max(np.abs(f05 - f025), axis=0)  # yardstick: the integrator's own discretisation difference
    dev = np.max(np.abs(mixed - f05), axis=0)
    allowed = 3.0 * d + 1e-9 * scale
    report = "\n".join(
        f"  {n:<24} |mixed - f0.05| {e:10.3e}   |f0.05 - f0.025| {y:10.3e}   allowed {a:10.3e}"
        for n, e, y, a in zip(OUTPUTS, dev, d, allowed)
    )
    print("\nmixed 0.01-1 s steps against fixed 0.05 s (max over whole seconds):\n" + report)
    # the motion does exercise the mechanism
    assert np.ptp(f05[:, OUTPUTS.index("lever.angle")]) > 1e-3
    assert np.ptp(f05[:, OUTPUTS.index("crane_tip.position.z")]) > 0.3
    assert np.all(dev <= allowed), report


def test_step_end_is_checked_against_the_masters_clock(new_slave):
    """After doStep(t, h) the FMU is at exactly t + h: a following doStep from t + h is accepted, one from a time
    1e-9 s away is refused with fmi2Error and a message naming both times."""
    from fmpy.fmi1 import FMICallException

    slave = new_slave("clock")
    t = 0.0
    for h in (0.013, 0.7, 0.05, 0.31):
        slave.doStep(t, h)
        t += h
    slave.doStep(t, 0.1)
    t += 0.1
    with pytest.raises(FMICallException) as info:
        slave.doStep(t + 1e-9, 0.1)
    assert info.value.status == 3
    assert any("does not match" in m for m in slave.log.errors()), slave.log.errors()


def test_mixed_steps_with_a_harmonic_heave_stay_within_the_error_budget(new_slave, vrs):
    """Smooth harmonic heave and pitch, mixed steps of 0.01-0.2 s (the range masters use with this FMU) against
    fixed 0.05 s. Now the acceleration-held extrapolation has an error of its own, growing as h^3, so the budget
    is the discretisation part 3 d (d = |f0.05 - f0.025|, as above) plus 1.5 e, where e = |f0.2 - f0.05| is the
    extrapolation error of fixed 0.2 s steps (a 0.2 s communication step is integrated as 4 x 0.05 s internal
    steps, so e contains no extra discretisation error); 1.5 because the mixed run's extrapolation jumps fall at
    arbitrary phases of the sampled response. (With steps up to 1 s the jump at each communication point,
    jerk h^3 / 6 ~ 2 cm here, rings the stiff hoist wire by ~0.2 MN, more than fixed 1 s steps show at their
    step ends, measured when this test was written: a smooth input needs steps well below 1 s.)"""
    motion = heave_pitch_motion(heave_m=0.25, heave_period_s=9.0, pitch_rad=0.003, pitch_period_s=11.0, ramp_s=12.0)
    steps = mixed_steps(DURATION, seed=11, h_max=0.2)
    assert max(steps) <= 0.2 + 1e-12 and sum(h > 0.1 for h in steps) >= 20
    n = lambda h: int(round(DURATION / h))  # noqa: E731
    f05 = at_whole_seconds(*run(new_slave, vrs, "h05", [0.05] * n(0.05), motion), DURATION)
    f025 = at_whole_seconds(*run(new_slave, vrs, "h025", [0.025] * n(0.025), motion), DURATION)
    f02 = at_whole_seconds(*run(new_slave, vrs, "h02", [0.2] * n(0.2), motion), DURATION)
    mixed = at_whole_seconds(*run(new_slave, vrs, "hmixed", steps, motion), DURATION)
    scale = np.max(np.abs(f05), axis=0) + 1.0
    d = np.max(np.abs(f05 - f025), axis=0)
    e = np.max(np.abs(f02 - f05), axis=0)
    dev = np.max(np.abs(mixed - f05), axis=0)
    allowed = 3.0 * d + 1.5 * e + 1e-9 * scale
    report = "\n".join(
        f"  {n:<24} |mixed - f0.05| {x:10.3e}   d {y:10.3e}   e {z:10.3e}   allowed {a:10.3e}"
        for n, x, y, z, a in zip(OUTPUTS, dev, d, e, allowed)
    )
    print("\nharmonic heave, mixed 0.01-0.2 s against fixed 0.05 s:\n" + report)
    assert np.ptp(f05[:, OUTPUTS.index("crane_tip.position.z")]) > 0.5
    assert np.all(dev <= allowed), report
