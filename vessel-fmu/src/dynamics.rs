//! The 6-DoF linear vessel: Cummins' equation with the radiation memory replaced by constant added
//! mass `A(w_c)` and damping `B(w_c)` at one chosen frequency `w_c`,
//!
//! `(M + A(w_c)) q'' + (B(w_c) + B_extra) q' + (C_hydro + C_DP) q = F_wave(t) + F_ext(t)`,
//!
//! with `q = (x, y, z, roll, pitch, yaw)` of the reference point (global position, Euler angles of
//! `R = Rz(yaw) Ry(pitch) Rx(roll)`). Integrated with the Newmark average-acceleration rule
//! (trapezoidal: unconditionally stable, second order, no numerical damping) on equal internal steps
//! that end exactly at the end of each communication step.
//!
//! The outputs follow the EFHC FMU's input conventions: global position, velocity and acceleration of
//! the reference point; body rates and angular accelerations in the vessel frame, obtained from the
//! Euler-angle rates with the exact kinematic map `omega_body = E(roll, pitch) q'_rot`.

use crate::hydro::Hull;
use nalgebra::{Matrix3, Matrix6, Vector3, Vector6, LU, U6};
use serde::{Deserialize, Serialize};

/// Constant-coefficient matrices of the equation of motion.
#[derive(Debug, Clone, PartialEq)]
pub struct LinearVessel {
    /// `M + A(w_c)`.
    pub inertia: Matrix6<f64>,
    /// `B(w_c) + B_extra`.
    pub damping: Matrix6<f64>,
    /// `C_hydro + C_DP`.
    pub stiffness: Matrix6<f64>,
}

/// Tunable parts of the vessel beyond the hull table (defaults from the table: thesis Table 3.5).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct VesselSettings {
    /// Frequency at which the added mass and radiation damping are taken, rad/s.
    pub omega_ref: f64,
    /// DP surge stiffness, N/m.
    pub dp_surge: f64,
    /// DP sway stiffness, N/m.
    pub dp_sway: f64,
    /// DP yaw stiffness, N.m/rad.
    pub dp_yaw: f64,
    /// Additional roll damping, N.m.s/rad.
    pub roll_damping: f64,
}

impl VesselSettings {
    /// The hull table's DP springs and roll damping, `omega_ref` as given.
    pub fn from_hull(hull: &Hull, omega_ref: f64) -> VesselSettings {
        VesselSettings {
            omega_ref,
            dp_surge: hull.dp[(0, 0)],
            dp_sway: hull.dp[(1, 1)],
            dp_yaw: hull.dp[(5, 5)],
            roll_damping: hull.extra_damping[(3, 3)],
        }
    }
}

impl LinearVessel {
    /// Assemble the matrices from the hull table.
    pub fn new(hull: &Hull, s: &VesselSettings) -> LinearVessel {
        let mut dp = hull.dp;
        dp[(0, 0)] = s.dp_surge;
        dp[(1, 1)] = s.dp_sway;
        dp[(5, 5)] = s.dp_yaw;
        let mut extra = hull.extra_damping;
        extra[(3, 3)] = s.roll_damping;
        LinearVessel {
            inertia: hull.mass + hull.added_mass_at(s.omega_ref),
            damping: hull.damping_at(s.omega_ref) + extra,
            stiffness: hull.hydrostatic + dp,
        }
    }

    /// Undamped natural frequencies (rad/s), ascending: eigenvalues of `(M+A)^-1 C`.
    pub fn natural_frequencies(&self) -> Vec<f64> {
        let m = self.inertia.try_inverse().expect("inertia matrix is invertible") * self.stiffness;
        let mut w: Vec<f64> = m.complex_eigenvalues().iter().map(|l| l.re.max(0.0).sqrt()).collect();
        w.sort_by(|a, b| a.partial_cmp(b).unwrap());
        w
    }

    /// Frequency-domain response to a complex load: `(-w^2 M - i w B + C) X = F`.
    pub fn frequency_response(&self, omega: f64, f: &[nalgebra::Complex<f64>; 6]) -> [nalgebra::Complex<f64>; 6] {
        use nalgebra::Complex;
        let h = self.inertia.map(|x| Complex::new(-omega * omega * x, 0.0))
            + self.damping.map(|x| Complex::new(0.0, omega * x))
            + self.stiffness.map(|x| Complex::new(x, 0.0));
        // the file's convention is cos(w t + phase), i.e. time factor exp(+i w t): velocity = +i w X
        let rhs = Vector6::from_iterator(f.iter().copied());
        let x = h.lu().solve(&rhs).expect("vessel impedance is regular");
        let mut out = [Complex::new(0.0, 0.0); 6];
        for d in 0..6 {
            out[d] = x[d];
        }
        out
    }
}

/// Position, velocity and acceleration of the 6 generalised coordinates.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct VesselState {
    /// Time, s.
    pub t: f64,
    /// Coordinates (m, rad).
    pub q: [f64; 6],
    /// Rates (m/s, rad/s of the Euler angles).
    pub v: [f64; 6],
    /// Second derivatives.
    pub a: [f64; 6],
}

/// Newmark average-acceleration stepper with the effective matrix factorised once per step size.
#[derive(Debug, Clone)]
pub struct Newmark {
    dt: f64,
    lu: LU<f64, U6, U6>,
}

impl Newmark {
    /// Stepper for internal step `dt`.
    pub fn new(v: &LinearVessel, dt: f64) -> Newmark {
        let s = v.inertia + v.damping * (0.5 * dt) + v.stiffness * (0.25 * dt * dt);
        Newmark { dt, lu: s.lu() }
    }

    /// The internal step, s.
    pub fn dt(&self) -> f64 {
        self.dt
    }

    /// One step to `t + dt` with the load `f_next` at the end of the step.
    pub fn step(&self, v: &LinearVessel, s: &VesselState, f_next: &[f64; 6]) -> VesselState {
        let dt = self.dt;
        let q = Vector6::from_column_slice(&s.q);
        let qd = Vector6::from_column_slice(&s.v);
        let qdd = Vector6::from_column_slice(&s.a);
        let qp = q + qd * dt + qdd * (0.25 * dt * dt);
        let vp = qd + qdd * (0.5 * dt);
        let rhs = Vector6::from_column_slice(f_next) - v.damping * vp - v.stiffness * qp;
        let a1 = self.lu.solve(&rhs).expect("Newmark matrix is regular");
        let q1 = qp + a1 * (0.25 * dt * dt);
        let v1 = vp + a1 * (0.5 * dt);
        let mut out = VesselState { t: s.t + dt, ..*s };
        out.q.copy_from_slice(q1.as_slice());
        out.v.copy_from_slice(v1.as_slice());
        out.a.copy_from_slice(a1.as_slice());
        out
    }
}

/// Acceleration consistent with the equation of motion for given `q`, `v` and load.
pub fn acceleration(v: &LinearVessel, q: &[f64; 6], qd: &[f64; 6], f: &[f64; 6]) -> [f64; 6] {
    let rhs = Vector6::from_column_slice(f)
        - v.damping * Vector6::from_column_slice(qd)
        - v.stiffness * Vector6::from_column_slice(q);
    let a = v.inertia.lu().solve(&rhs).expect("inertia matrix is regular");
    let mut out = [0.0; 6];
    out.copy_from_slice(a.as_slice());
    out
}

/// `R = Rz(yaw) Ry(pitch) Rx(roll)`: vessel frame to global frame.
pub fn rotation(roll: f64, pitch: f64, yaw: f64) -> Matrix3<f64> {
    let (sr, cr) = roll.sin_cos();
    let (sp, cp) = pitch.sin_cos();
    let (sy, cy) = yaw.sin_cos();
    let rz = Matrix3::new(cy, -sy, 0.0, sy, cy, 0.0, 0.0, 0.0, 1.0);
    let ry = Matrix3::new(cp, 0.0, sp, 0.0, 1.0, 0.0, -sp, 0.0, cp);
    let rx = Matrix3::new(1.0, 0.0, 0.0, 0.0, cr, -sr, 0.0, sr, cr);
    rz * ry * rx
}

/// `E(roll, pitch)`: Euler-angle rates to body rates, `omega_body = E q'_rot`.
pub fn euler_rate_map(roll: f64, pitch: f64) -> Matrix3<f64> {
    let (sr, cr) = roll.sin_cos();
    let (sp, cp) = pitch.sin_cos();
    Matrix3::new(1.0, 0.0, -sp, 0.0, cr, sr * cp, 0.0, -sr, cr * cp)
}

/// Generalised load on the 6 coordinates from a global-frame force and a global-frame moment about
/// the reference point: the force as is; the moment mapped by `E^T R^T` (virtual work).
pub fn generalised_load(q: &[f64; 6], force: &[f64; 3], moment: &[f64; 3]) -> [f64; 6] {
    let r = rotation(q[3], q[4], q[5]);
    let e = euler_rate_map(q[3], q[4]);
    let m = e.transpose() * (r.transpose() * Vector3::from_column_slice(moment));
    [force[0], force[1], force[2], m[0], m[1], m[2]]
}

/// The EFHC FMU's 18 vessel inputs from the vessel state, in its order: position (3), orientation
/// (3), velocity (3, global), angular velocity (3, body), acceleration (3, global), angular
/// acceleration (3, body).
pub fn efhc_inputs(s: &VesselState) -> [f64; 18] {
    let (roll, pitch) = (s.q[3], s.q[4]);
    let e = euler_rate_map(roll, pitch);
    let rate = Vector3::new(s.v[3], s.v[4], s.v[5]);
    let acc = Vector3::new(s.a[3], s.a[4], s.a[5]);
    let w = e * rate;
    // dE/dt from d(roll)/dt and d(pitch)/dt
    let (sr, cr) = roll.sin_cos();
    let (sp, cp) = pitch.sin_cos();
    let (dr, dp) = (s.v[3], s.v[4]);
    let edot = Matrix3::new(
        0.0,
        0.0,
        -cp * dp,
        0.0,
        -sr * dr,
        cr * cp * dr - sr * sp * dp,
        0.0,
        -cr * dr,
        -sr * cp * dr - cr * sp * dp,
    );
    let wd = e * acc + edot * rate;
    let mut out = [0.0; 18];
    out[0..6].copy_from_slice(&s.q);
    out[6..9].copy_from_slice(&s.v[0..3]);
    out[9..12].copy_from_slice(w.as_slice());
    out[12..15].copy_from_slice(&s.a[0..3]);
    out[15..18].copy_from_slice(wd.as_slice());
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::waves::WaveField;
    use nalgebra::Complex;
    use std::f64::consts::PI;

    fn vessel() -> (Hull, LinearVessel) {
        let hull = Hull::default_hull();
        let v = LinearVessel::new(&hull, &VesselSettings::from_hull(&hull, 0.65));
        (hull, v)
    }

    /// Free decay from an initial offset in one dof; period from the mean spacing of upward zero
    /// crossings, logarithmic decrement from successive maxima.
    fn decay(v: &LinearVessel, dof: usize, q0: f64, dt: f64, t_end: f64) -> (f64, f64) {
        let nm = Newmark::new(v, dt);
        let mut s = VesselState::default();
        s.q[dof] = q0;
        s.a = acceleration(v, &s.q, &s.v, &[0.0; 6]);
        let mut ups = Vec::new();
        let mut peaks = Vec::new();
        let (mut prev, mut prev2) = (s.q[dof], s.q[dof]);
        while s.t < t_end {
            let n = nm.step(v, &s, &[0.0; 6]);
            let x = n.q[dof];
            if prev < 0.0 && x >= 0.0 {
                ups.push(s.t + dt * (-prev) / (x - prev));
            }
            if prev > prev2 && prev > x && prev > 0.0 {
                peaks.push(prev);
            }
            prev2 = prev;
            prev = x;
            s = n;
        }
        let period = (ups[ups.len() - 1] - ups[0]) / (ups.len() - 1) as f64;
        let delta = (peaks[0] / peaks[1]).ln();
        (period, delta)
    }

    #[test]
    fn hydrostatic_natural_periods_from_free_decay() {
        let (_, v) = vessel();
        let wn = v.natural_frequencies();
        // heave: uncoupled on the fore-aft symmetric box; compare with sqrt(C33 / (M33 + A33))
        let w_heave = (v.stiffness[(2, 2)] / v.inertia[(2, 2)]).sqrt();
        assert!(wn.iter().any(|w| (w / w_heave - 1.0).abs() < 0.02), "heave {w_heave} not among {wn:?}");
        let zeta = v.damping[(2, 2)] / (2.0 * (v.stiffness[(2, 2)] * v.inertia[(2, 2)]).sqrt());
        let (t_heave, delta) = decay(&v, 2, 0.5, 0.05, 120.0);
        let wd = w_heave * (1.0 - zeta * zeta).sqrt();
        assert!((t_heave / (2.0 * PI / wd) - 1.0).abs() < 0.01, "heave period {t_heave} vs {}", 2.0 * PI / wd);
        let zeta_meas = delta / (4.0 * PI * PI + delta * delta).sqrt();
        assert!((zeta_meas / zeta - 1.0).abs() < 0.05, "heave damping ratio {zeta_meas} vs {zeta}");
        // roll: coupled with sway through the mass matrix; compare with the eigenvalue nearest
        // sqrt(C44 / (M44 + A44)) and the decay period
        let w_roll_1dof = (v.stiffness[(3, 3)] / v.inertia[(3, 3)]).sqrt();
        let w_roll =
            *wn.iter().min_by(|a, b| (*a - w_roll_1dof).abs().partial_cmp(&(*b - w_roll_1dof).abs()).unwrap()).unwrap();
        let (t_roll, _) = decay(&v, 3, 0.02, 0.05, 400.0);
        assert!((t_roll * w_roll / (2.0 * PI) - 1.0).abs() < 0.03, "roll period {t_roll} vs {}", 2.0 * PI / w_roll);
        let (t_pitch, _) = decay(&v, 4, 0.005, 0.05, 120.0);
        let w_pitch = (v.stiffness[(4, 4)] / v.inertia[(4, 4)]).sqrt();
        assert!(
            (t_pitch * w_pitch / (2.0 * PI) - 1.0).abs() < 0.03,
            "pitch period {t_pitch} vs {}",
            2.0 * PI / w_pitch
        );
    }

    /// Amplitude and phase (cos convention) of `x(t)` over whole periods by projection.
    fn harmonic(ts: &[f64], xs: &[f64], omega: f64) -> Complex<f64> {
        let n = ts.len() as f64;
        let (mut c, mut s) = (0.0, 0.0);
        for (t, x) in ts.iter().zip(xs) {
            c += x * (omega * t).cos();
            s += x * (omega * t).sin();
        }
        // x = A cos(w t + p) = A cos p cos - A sin p sin
        Complex::new(2.0 * c / n, -2.0 * s / n)
    }

    #[test]
    fn time_domain_reproduces_the_frequency_domain_rao_in_regular_waves() {
        let (hull, v) = vessel();
        let dt = 0.05;
        let nm = Newmark::new(&v, dt);
        for (omega, heading) in [(0.5, 180.0), (0.65, 180.0), (0.9, 135.0), (0.65, 90.0)] {
            let waves = WaveField::regular(1.0, omega, heading, &hull, 60.0);
            let x_fd = v.frequency_response(omega, &hull.excitation_at(omega, heading));
            let mut s = VesselState::default();
            let period = 2.0 * PI / omega;
            // settle: the slowest mode (surge/sway on DP springs, ~200 s) decays slowly, so run
            // long and analyse the last 10 periods of the heave/roll/pitch response
            let t_end = 3000.0;
            let t_an = t_end - 10.0 * period;
            let (mut ts, mut xs) = (Vec::new(), vec![Vec::new(); 6]);
            while s.t < t_end - 1e-9 {
                let f = waves.load(s.t + dt);
                s = nm.step(&v, &s, &f);
                if s.t > t_an {
                    ts.push(s.t);
                    for d in 0..6 {
                        xs[d].push(s.q[d]);
                    }
                }
            }
            let dofs: &[usize] = if heading == 180.0 { &[2, 4] } else { &[2, 3, 4] };
            for &d in dofs {
                let x_td = harmonic(&ts, &xs[d], omega);
                let rel = (x_td - x_fd[d]).norm() / x_fd[d].norm();
                assert!(
                    rel < 0.02,
                    "w {omega} heading {heading} dof {d}: time domain {x_td} vs frequency domain {}",
                    x_fd[d]
                );
            }
        }
    }

    #[test]
    fn constant_coefficients_match_the_capytaine_rao_at_the_reference_frequency() {
        // motion_raos.json uses A(w), B(w) at every frequency; at w_c the constant-coefficient vessel
        // must reproduce it (same matrices, same DP springs and roll damping)
        let text = include_str!("../../data/hull/motion_raos.json");
        let r: serde_json::Value = serde_json::from_str(text).unwrap();
        let omegas: Vec<f64> = serde_json::from_value(r["omega_rad_s"].clone()).unwrap();
        let headings: Vec<f64> = serde_json::from_value(r["heading_deg"].clone()).unwrap();
        let hull = Hull::default_hull();
        let iw = omegas.iter().position(|w| (w - 0.65).abs() < 1e-9).expect("0.65 rad/s in the table");
        let v = LinearVessel::new(&hull, &VesselSettings::from_hull(&hull, omegas[iw]));
        for (ih, h) in headings.iter().enumerate() {
            let x = v.frequency_response(omegas[iw], &hull.excitation_at(omegas[iw], *h));
            for d in [2usize, 3, 4] {
                let a = r["amplitude"][d][ih][iw].as_f64().unwrap();
                let p = r["phase_rad"][d][ih][iw].as_f64().unwrap();
                let want = Complex::from_polar(a, p);
                if a > 1e-6 {
                    assert!((x[d] - want).norm() / a < 1e-6, "heading {h} dof {d}: {} vs {want}", x[d]);
                }
            }
        }
    }

    #[test]
    fn kinematics_outputs_are_consistent_with_euler_rates() {
        // body rates from E(roll, pitch) and their derivative, checked by finite differences
        let s0 = VesselState {
            t: 0.0,
            q: [0.0, 0.0, 0.0, 0.1, -0.05, 0.2],
            v: [0.0, 0.0, 0.0, 0.03, 0.02, -0.01],
            a: [0.0, 0.0, 0.0, 0.001, -0.002, 0.003],
        };
        let h = 1e-5;
        let adv = |s: &VesselState, dt: f64| {
            let mut o = *s;
            for d in 3..6 {
                o.q[d] += s.v[d] * dt + 0.5 * s.a[d] * dt * dt;
                o.v[d] += s.a[d] * dt;
            }
            o
        };
        let p = efhc_inputs(&adv(&s0, h));
        let m = efhc_inputs(&adv(&s0, -h));
        let c = efhc_inputs(&s0);
        for k in 0..3 {
            let fd = (p[9 + k] - m[9 + k]) / (2.0 * h);
            assert!((fd - c[15 + k]).abs() < 1e-8, "angular acceleration {k}: {fd} vs {}", c[15 + k]);
        }
        // the rotation matrix's derivative matches R [w]x
        let r0 = rotation(s0.q[3], s0.q[4], s0.q[5]);
        let sp = adv(&s0, h);
        let sm = adv(&s0, -h);
        let rd = (rotation(sp.q[3], sp.q[4], sp.q[5]) - rotation(sm.q[3], sm.q[4], sm.q[5])) / (2.0 * h);
        let w = Vector3::new(c[9], c[10], c[11]);
        assert!((rd - r0 * w.cross_matrix()).abs().max() < 1e-8);
    }

    #[test]
    fn generalised_moment_does_the_same_virtual_work() {
        let q = [0.0, 0.0, 0.0, 0.2, 0.1, -0.3];
        let m = [1.0e6, -2.0e6, 3.0e5];
        let g = generalised_load(&q, &[0.0; 3], &m);
        let rate = Vector3::new(0.01, -0.02, 0.03);
        let w_body = euler_rate_map(q[3], q[4]) * rate;
        let w_glob = rotation(q[3], q[4], q[5]) * w_body;
        let p1 = Vector3::from_column_slice(&m).dot(&w_glob);
        let p2 = g[3] * rate[0] + g[4] * rate[1] + g[5] * rate[2];
        assert!((p1 - p2).abs() < 1e-9 * p1.abs().max(1.0));
    }
}
