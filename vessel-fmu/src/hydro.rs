//! Hull hydrodynamic data: the table written by `hydro/make_hull_data.py` (capytaine BEM of a box
//! stand-in for HLV Aegir), read from JSON, with interpolation of the added mass, radiation damping
//! and wave-excitation force in frequency and heading.
//!
//! Conventions (those of the file): vessel frame x forward, y to port, z up; loads and motions about
//! the reference point; the heading is the direction of wave travel relative to the vessel x axis
//! (180 deg = head seas). A complex excitation `F` means the load `a |F| cos(w t - k.r + arg F)` for
//! the wave `a cos(w t - k.r)` at the reference point. Headings above 180 deg follow from the hull's
//! port-starboard symmetry: sway, roll and yaw change sign.

use nalgebra::{Complex, Matrix6};
use serde::Deserialize;

/// The data file checked in at `data/hull/hydrodynamics.json`, built into the library so that the FMU
/// works without resources (the FMU also ships it in `resources/`).
pub const DEFAULT_HULL_JSON: &str = include_str!("../../data/hull/hydrodynamics.json");

/// The raw JSON layout of `hydrodynamics.json` (the fields the vessel model uses).
#[derive(Debug, Clone, Deserialize)]
pub struct HullFile {
    /// What the data describe.
    pub description: String,
    /// How they were made.
    pub source: String,
    /// Reference point in the vessel frame, m.
    pub reference_point_m: [f64; 3],
    /// Water depth, m.
    pub water_depth_m: f64,
    /// Water density, kg/m3.
    pub rho_kg_m3: f64,
    /// Gravity, m/s2.
    pub g_m_s2: f64,
    /// Rigid-body mass matrix about the reference point (kg, kg.m, kg.m2).
    pub mass_matrix: Vec<Vec<f64>>,
    /// Hydrostatic restoring matrix about the reference point (N/m, N.m/rad).
    pub hydrostatic_stiffness: Vec<Vec<f64>>,
    /// DP springs (thesis Table 3.5) on surge, sway and yaw.
    pub dp_stiffness: Vec<Vec<f64>>,
    /// Additional (viscous) damping: the thesis's roll damping on b44.
    pub extra_damping: Vec<Vec<f64>>,
    /// Frequencies, rad/s, ascending.
    pub omega_rad_s: Vec<f64>,
    /// Headings, deg, ascending, 0..180.
    pub heading_deg: Vec<f64>,
    /// Added mass `[omega][i][j]`.
    pub added_mass: Vec<Vec<Vec<f64>>>,
    /// Radiation damping `[omega][i][j]`.
    pub radiation_damping: Vec<Vec<Vec<f64>>>,
    /// Excitation amplitude per unit wave amplitude `[dof][heading][omega]` (N/m, N.m/m).
    pub excitation_amplitude: Vec<Vec<Vec<f64>>>,
    /// Excitation phase `[dof][heading][omega]`, rad.
    pub excitation_phase_rad: Vec<Vec<Vec<f64>>>,
}

/// Hull data ready for use: matrices as `Matrix6`, excitation as complex numbers.
#[derive(Debug, Clone)]
pub struct Hull {
    /// What the data describe (from the file).
    pub description: String,
    /// Where they come from (from the file).
    pub source: String,
    /// Reference point in the vessel frame, m.
    pub reference_point: [f64; 3],
    /// Water depth, m.
    pub water_depth: f64,
    /// Gravity, m/s2.
    pub g: f64,
    /// Rigid-body mass matrix about the reference point.
    pub mass: Matrix6<f64>,
    /// Hydrostatic restoring matrix.
    pub hydrostatic: Matrix6<f64>,
    /// DP spring matrix.
    pub dp: Matrix6<f64>,
    /// Additional damping matrix.
    pub extra_damping: Matrix6<f64>,
    /// Table frequencies, rad/s.
    pub omega: Vec<f64>,
    /// Table headings, deg.
    pub heading: Vec<f64>,
    added_mass: Vec<Matrix6<f64>>,
    damping: Vec<Matrix6<f64>>,
    /// `[heading][omega]` -> 6 complex loads per unit wave amplitude.
    excitation: Vec<Vec<[Complex<f64>; 6]>>,
}

fn matrix6(name: &str, rows: &[Vec<f64>]) -> Result<Matrix6<f64>, String> {
    if rows.len() != 6 || rows.iter().any(|r| r.len() != 6) {
        return Err(format!("{name} must be a 6 x 6 matrix"));
    }
    let mut m = Matrix6::zeros();
    for i in 0..6 {
        for j in 0..6 {
            let x = rows[i][j];
            if !x.is_finite() {
                return Err(format!("{name}[{i}][{j}] = {x} is not finite"));
            }
            m[(i, j)] = x;
        }
    }
    Ok(m)
}

fn ascending(name: &str, v: &[f64]) -> Result<(), String> {
    if v.len() < 2 || v.windows(2).any(|w| !(w[1] > w[0])) || v.iter().any(|x| !x.is_finite()) {
        return Err(format!("{name} must hold at least two finite values in ascending order"));
    }
    Ok(())
}

/// Bracketing index and weight for linear interpolation of `x` in the ascending table `v` (clamped).
fn bracket(v: &[f64], x: f64) -> (usize, f64) {
    if x <= v[0] {
        return (0, 0.0);
    }
    let n = v.len();
    if x >= v[n - 1] {
        return (n - 2, 1.0);
    }
    let i = v.partition_point(|&t| t <= x) - 1;
    (i, (x - v[i]) / (v[i + 1] - v[i]))
}

impl Hull {
    /// Parse and check `hydrodynamics.json`.
    pub fn from_json(text: &str) -> Result<Hull, String> {
        let f: HullFile = serde_json::from_str(text).map_err(|e| format!("hull data: {e}"))?;
        ascending("omega_rad_s", &f.omega_rad_s)?;
        ascending("heading_deg", &f.heading_deg)?;
        let (nw, nh) = (f.omega_rad_s.len(), f.heading_deg.len());
        if f.heading_deg[0] > 1e-9 || (f.heading_deg[nh - 1] - 180.0).abs() > 1e-9 {
            return Err("heading_deg must run from 0 to 180 (the rest follows from symmetry)".into());
        }
        if f.added_mass.len() != nw || f.radiation_damping.len() != nw {
            return Err(format!("added_mass and radiation_damping need {nw} matrices, one per frequency"));
        }
        let added_mass = f
            .added_mass
            .iter()
            .enumerate()
            .map(|(k, m)| matrix6(&format!("added_mass[{k}]"), m))
            .collect::<Result<Vec<_>, _>>()?;
        let damping = f
            .radiation_damping
            .iter()
            .enumerate()
            .map(|(k, m)| matrix6(&format!("radiation_damping[{k}]"), m))
            .collect::<Result<Vec<_>, _>>()?;
        let shape_ok =
            |t: &Vec<Vec<Vec<f64>>>| t.len() == 6 && t.iter().all(|h| h.len() == nh && h.iter().all(|w| w.len() == nw));
        if !shape_ok(&f.excitation_amplitude) || !shape_ok(&f.excitation_phase_rad) {
            return Err(format!("excitation tables must be [6 dofs][{nh} headings][{nw} frequencies]"));
        }
        let excitation = (0..nh)
            .map(|ih| {
                (0..nw)
                    .map(|iw| {
                        let mut c = [Complex::new(0.0, 0.0); 6];
                        for (d, cd) in c.iter_mut().enumerate() {
                            *cd = Complex::from_polar(
                                f.excitation_amplitude[d][ih][iw],
                                f.excitation_phase_rad[d][ih][iw],
                            );
                        }
                        c
                    })
                    .collect()
            })
            .collect();
        if !(f.g_m_s2 > 0.0 && f.rho_kg_m3 > 0.0 && f.water_depth_m > 0.0) {
            return Err("g_m_s2, rho_kg_m3 and water_depth_m must be > 0".into());
        }
        Ok(Hull {
            description: f.description,
            source: f.source,
            reference_point: f.reference_point_m,
            water_depth: f.water_depth_m,
            g: f.g_m_s2,
            mass: matrix6("mass_matrix", &f.mass_matrix)?,
            hydrostatic: matrix6("hydrostatic_stiffness", &f.hydrostatic_stiffness)?,
            dp: matrix6("dp_stiffness", &f.dp_stiffness)?,
            extra_damping: matrix6("extra_damping", &f.extra_damping)?,
            omega: f.omega_rad_s,
            heading: f.heading_deg,
            added_mass,
            damping,
            excitation,
        })
    }

    /// The checked-in default hull.
    pub fn default_hull() -> Hull {
        Hull::from_json(DEFAULT_HULL_JSON).expect("the built-in hull data are valid")
    }

    /// Frequency range of the table, rad/s.
    pub fn omega_range(&self) -> (f64, f64) {
        (self.omega[0], self.omega[self.omega.len() - 1])
    }

    /// Added mass at `omega` (linear interpolation, clamped to the table).
    pub fn added_mass_at(&self, omega: f64) -> Matrix6<f64> {
        let (i, w) = bracket(&self.omega, omega);
        self.added_mass[i] * (1.0 - w) + self.added_mass[i + 1] * w
    }

    /// Radiation damping at `omega` (linear interpolation, clamped to the table).
    pub fn damping_at(&self, omega: f64) -> Matrix6<f64> {
        let (i, w) = bracket(&self.omega, omega);
        self.damping[i] * (1.0 - w) + self.damping[i + 1] * w
    }

    /// Complex excitation per unit wave amplitude at `omega` for waves travelling toward
    /// `heading_deg` (any angle; headings in (180, 360) by port-starboard symmetry).
    pub fn excitation_at(&self, omega: f64, heading_deg: f64) -> [Complex<f64>; 6] {
        let mut h = heading_deg.rem_euclid(360.0);
        let mirrored = h > 180.0;
        if mirrored {
            h = 360.0 - h;
        }
        let (iw, ww) = bracket(&self.omega, omega);
        let (ih, wh) = bracket(&self.heading, h);
        let mut out = [Complex::new(0.0, 0.0); 6];
        for (d, o) in out.iter_mut().enumerate() {
            let at = |ih: usize| self.excitation[ih][iw][d] * (1.0 - ww) + self.excitation[ih][iw + 1][d] * ww;
            *o = at(ih) * (1.0 - wh) + at(ih + 1) * wh;
            if mirrored && (d == 1 || d == 3 || d == 5) {
                *o = -*o;
            }
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn default_hull_parses_and_is_symmetric() {
        let h = Hull::default_hull();
        assert_eq!(h.heading.len(), h.excitation.len());
        // mass and stiffness symmetric, positive heave and roll restoring
        assert!((h.mass - h.mass.transpose()).abs().max() <= 1e-9 * h.mass.abs().max());
        assert!(h.hydrostatic[(2, 2)] > 0.0 && h.hydrostatic[(3, 3)] > 0.0 && h.hydrostatic[(4, 4)] > 0.0);
        // head seas excite no sway, roll or yaw on a port-starboard symmetric hull
        let f = h.excitation_at(0.6, 180.0);
        let fz = f[2].norm();
        for d in [1, 3, 5] {
            assert!(f[d].norm() < 1e-6 * fz * 100.0, "dof {d}: {} vs heave {fz}", f[d].norm());
        }
    }

    #[test]
    fn mirrored_headings_flip_sway_roll_yaw() {
        let h = Hull::default_hull();
        let a = h.excitation_at(0.7, 60.0);
        let b = h.excitation_at(0.7, 300.0);
        for d in 0..6 {
            let s = if d == 1 || d == 3 || d == 5 { -1.0 } else { 1.0 };
            assert!((a[d] * s - b[d]).norm() <= 1e-12 * (1.0 + a[d].norm()), "dof {d}");
        }
    }

    #[test]
    fn interpolation_hits_table_points_and_clamps() {
        let h = Hull::default_hull();
        let k = 5;
        assert_eq!(h.added_mass_at(h.omega[k]), h.added_mass[k]);
        assert_eq!(h.damping_at(-1.0), h.damping[0]);
        let e = h.excitation_at(h.omega[3], h.heading[2]);
        for d in 0..6 {
            assert!((e[d] - h.excitation[2][3][d]).norm() <= 1e-9 * (1.0 + e[d].norm()));
        }
    }

    #[test]
    fn malformed_data_are_refused_with_the_field_named() {
        let mut v: serde_json::Value = serde_json::from_str(DEFAULT_HULL_JSON).unwrap();
        v["mass_matrix"] = serde_json::json!([[1.0, 2.0]]);
        let err = Hull::from_json(&v.to_string()).unwrap_err();
        assert!(err.contains("mass_matrix"), "{err}");
    }
}
