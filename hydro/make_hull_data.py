"""Hull hydrodynamics of a box-shaped stand-in for HLV Aegir, computed with capytaine.

Writes ``data/hull/hydrodynamics.json`` (added mass, radiation damping, excitation-force RAOs,
hydrostatic stiffness, mass matrix, DP springs and extra roll damping, conventions) and
``data/hull/motion_raos.json`` (motion RAOs at the vessel reference point).

Run from the repository root with the separate hydro venv (capytaine is not a dependency of the
project's tests; the data files are checked in):

    python3 -m venv .venv-hydro && .venv-hydro/bin/pip install -r hydro/requirements.txt
    nice -n 10 .venv-hydro/bin/python hydro/make_hull_data.py

Conventions (the same as the EFHC FMU): vessel frame x forward, y to port, z up; the reference
point is midships, on the centreline, at the still waterline, which is also the origin of the
EFHC rig's vessel frame. Rotations are about axes through the reference point. Wave heading is the
direction of travel relative to the vessel x axis (180 deg = head seas). Every complex quantity Q
is stored as amplitude |Q| and phase p such that q(t) = a |Q| cos(w t - k.r + p) for a wave
a cos(w t - k.r) measured at the reference point.
"""

import argparse
import json
import sys
import time
from pathlib import Path

import numpy as np

# --- Vessel description (box stand-in for HLV Aegir at its 9 m operational draught) -------------
LENGTH_M = 211.0  # length between the end walls of the box (Aegir: 211 m overall)
BEAM_M = 46.0  # Aegir: 46.2 m
DRAUGHT_M = 9.0  # the thesis's operational draught
WATER_DEPTH_M = 60.0  # the thesis's water depth (capytaine's finite-depth Green function)
RHO_KG_M3 = 1025.0
G_M_S2 = 9.81
# The thesis gives no GM or radii of gyration of Aegir. Chosen values, typical of a heavy-lift
# vessel with a crane load, stated in hydro/README.md:
GM_T_M = 7.0  # transverse metacentric height
K_XX_OVER_B = 0.38  # roll radius of gyration / beam
K_YY_OVER_L = 0.25  # pitch radius of gyration / length
K_ZZ_OVER_L = 0.26  # yaw radius of gyration / length
# Thesis Table 3.5: DP springs (added to c11, c22, c66) and additional roll damping (b44).
DP_SURGE_N_M = 100e3
DP_SWAY_N_M = 200e3
DP_YAW_NM_RAD = 200000e3
EXTRA_ROLL_DAMPING_NMS_RAD = 870000e3

DOFS = ["surge", "sway", "heave", "roll", "pitch", "yaw"]
CPT_DOFS = ["Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw"]


def box_geometry():
    """Displaced volume (m3), centre of buoyancy z (m), KG-derived centre of gravity z (m)."""
    volume = LENGTH_M * BEAM_M * DRAUGHT_M
    z_b = -DRAUGHT_M / 2.0
    bm_t = BEAM_M**2 / (12.0 * DRAUGHT_M)
    # GM = z_B + BM - z_G (all measured from the waterline, z up)
    z_g = z_b + bm_t - GM_T_M
    return volume, z_b, z_g


def mass_matrix(mass, z_g):
    """Rigid-body 6x6 mass matrix about the reference point (waterline), CoG at (0, 0, z_g)."""
    kxx, kyy, kzz = K_XX_OVER_B * BEAM_M, K_YY_OVER_L * LENGTH_M, K_ZZ_OVER_L * LENGTH_M
    m = np.zeros((6, 6))
    m[0, 0] = m[1, 1] = m[2, 2] = mass
    m[0, 4] = m[4, 0] = mass * z_g
    m[1, 3] = m[3, 1] = -mass * z_g
    m[3, 3] = mass * (kxx**2 + z_g**2)
    m[4, 4] = mass * (kyy**2 + z_g**2)
    m[5, 5] = mass * kzz**2
    return m


def analytic_hydrostatics(volume, z_b, z_g, mass):
    """Hydrostatic stiffness of the box about the waterline reference point (for a cross-check)."""
    c = np.zeros((6, 6))
    awp = LENGTH_M * BEAM_M
    c[2, 2] = RHO_KG_M3 * G_M_S2 * awp
    i_t = LENGTH_M * BEAM_M**3 / 12.0
    i_l = BEAM_M * LENGTH_M**3 / 12.0
    c[3, 3] = RHO_KG_M3 * G_M_S2 * (i_t + volume * z_b) - mass * G_M_S2 * z_g
    c[4, 4] = RHO_KG_M3 * G_M_S2 * (i_l + volume * z_b) - mass * G_M_S2 * z_g
    return c


def cos_convention(z):
    """Amplitude and phase (rad) of capytaine's complex amplitude (time factor exp(-i w t))."""
    return np.abs(z), -np.angle(z)


def main():
    """Run the BEM computation and write the two JSON files."""
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", default="data/hull", help="output folder (default data/hull)")
    ap.add_argument("--panel", type=float, default=3.0, help="target panel size, m (default 3.0)")
    ap.add_argument("--omega-min", type=float, default=0.1)
    ap.add_argument("--omega-max", type=float, default=2.0)
    ap.add_argument("--omega-step", type=float, default=0.05)
    ap.add_argument("--heading-step", type=float, default=15.0, help="deg, headings 0..180")
    args = ap.parse_args()

    import capytaine as cpt
    import xarray as xr

    cpt.set_logging("WARNING")
    volume, z_b, z_g = box_geometry()
    mass = RHO_KG_M3 * volume

    nx = max(2, int(round(LENGTH_M / args.panel / 2)) * 2)
    ny = max(2, int(round(BEAM_M / args.panel / 2)) * 2)
    nz = max(2, int(round(DRAUGHT_M / args.panel)))
    mesh = cpt.mesh_parallelepiped(
        size=(LENGTH_M, BEAM_M, DRAUGHT_M), center=(0.0, 0.0, -DRAUGHT_M / 2.0),
        resolution=(nx, ny, nz), missing_sides={"top"}, reflection_symmetry=True, name="box_hull")
    # An internal lid removes the irregular frequencies (the first is near 1.15 rad/s for this box,
    # inside the range computed). Tried at 1.2 rad/s: a lid at 0.18 m depth (one tenth of a panel)
    # makes its own spike, at 1 m and 3 m the results are smooth and agree; 1 m is used.
    lid = mesh.generate_lid(z=-1.0, faces_max_radius=args.panel)
    body = cpt.FloatingBody(mesh=mesh, lid_mesh=lid, dofs=cpt.rigid_body_dofs(rotation_center=(0.0, 0.0, 0.0)),
                            center_of_mass=(0.0, 0.0, z_g), mass=mass, name="box_hull")
    c_cpt = np.asarray(body.compute_hydrostatic_stiffness(rho=RHO_KG_M3, g=G_M_S2).values, dtype=float)
    c_ref = analytic_hydrostatics(volume, z_b, z_g, mass)
    for i in (2, 3, 4):
        rel = abs(c_cpt[i, i] - c_ref[i, i]) / abs(c_ref[i, i])
        print(f"hydrostatic c{i+1}{i+1}: box formula {c_ref[i, i]:.6e}, capytaine mesh {c_cpt[i, i]:.6e} "
              f"({100 * rel:.2f} %)")
        if rel > 0.05:
            sys.exit("capytaine's hydrostatics disagree with the box formula by more than 5 %")
    # The box formula is exact; capytaine's mesh integration of the open (lid-less) hull differs
    # by about 2 % in roll, so the formula is used.
    c_hydro = c_ref

    omegas = np.round(np.arange(args.omega_min, args.omega_max + 1e-9, args.omega_step), 6)
    headings = np.arange(0.0, 180.0 + 1e-9, args.heading_step)
    ds = xr.Dataset(coords={
        "omega": omegas, "wave_direction": np.radians(headings), "radiating_dof": CPT_DOFS,
        "water_depth": [WATER_DEPTH_M], "rho": [RHO_KG_M3], "g": [G_M_S2]})
    t0 = time.time()
    print(f"mesh: {mesh.nb_faces} hull panels ({nx} x {ny} x {nz}), lid {lid.nb_faces}; "
          f"{len(omegas)} frequencies x {len(headings)} headings", flush=True)
    res = cpt.BEMSolver().fill_dataset(ds, body, n_jobs=1, progress_bar=False)
    elapsed = time.time() - t0
    print(f"BEM solved in {elapsed:.0f} s", flush=True)

    sel = dict(water_depth=WATER_DEPTH_M, rho=RHO_KG_M3, g=G_M_S2)

    def squeeze(da):
        for k, v in sel.items():
            if k in da.dims:
                da = da.sel({k: v})
        return da

    a = squeeze(res.added_mass).transpose("omega", "influenced_dof", "radiating_dof").values
    b = squeeze(res.radiation_damping).transpose("omega", "influenced_dof", "radiating_dof").values
    fex = squeeze(res.excitation_force).transpose("influenced_dof", "wave_direction", "omega").values

    m = mass_matrix(mass, z_g)
    c_dp = np.diag([DP_SURGE_N_M, DP_SWAY_N_M, 0.0, 0.0, 0.0, DP_YAW_NM_RAD])
    b_extra = np.zeros((6, 6))
    b_extra[3, 3] = EXTRA_ROLL_DAMPING_NMS_RAD
    c_total = c_hydro + c_dp

    rao = np.zeros((6, len(headings), len(omegas)), dtype=complex)
    for iw, w in enumerate(omegas):
        h = -w**2 * (m + a[iw]) - 1j * w * (b[iw] + b_extra) + c_total
        for ih in range(len(headings)):
            rao[:, ih, iw] = np.linalg.solve(h, fex[:, ih, iw])

    fa, fp = cos_convention(fex)
    ra, rp = cos_convention(rao)
    ref = [0.0, 0.0, 0.0]
    conventions = (
        "vessel frame x forward, y to port, z up; reference point midships, centreline, still waterline "
        "(the EFHC rig's vessel-frame origin); rotations about axes through the reference point; "
        "heading_deg = direction of wave travel relative to the vessel x axis (180 = head seas, waves "
        "travel toward -x; 90 = waves travel toward +y); a complex quantity is stored as amplitude A and "
        "phase p with q(t) = a*A*cos(w t - k.r + p) for the wave a*cos(w t - k.r) at the reference point; "
        "matrices [i][j] = load in dof i per unit motion (acceleration, velocity) of dof j; SI units "
        "(N, N.m, kg, kg.m2, N/m, N.m/rad, N.s/m, N.m.s/rad); headings 180..360 follow from port-starboard "
        "symmetry (sway, roll, yaw change sign)")
    source = (f"capytaine {cpt.__version__} BEM (hydro/make_hull_data.py), box {LENGTH_M} x {BEAM_M} m, draught "
              f"{DRAUGHT_M} m, water depth {WATER_DEPTH_M} m, {mesh.nb_faces} hull panels + lid")
    hydro = {
        "description": "Linear hydrodynamics of a box-shaped stand-in for HLV Aegir (not Aegir's own data)",
        "source": source,
        "conventions": conventions,
        "dofs": DOFS,
        "reference_point_m": ref,
        "main_dimensions_m": {"length": LENGTH_M, "beam": BEAM_M, "draught": DRAUGHT_M},
        "water_depth_m": WATER_DEPTH_M, "rho_kg_m3": RHO_KG_M3, "g_m_s2": G_M_S2,
        "displacement_m3": volume, "mass_kg": mass, "center_of_gravity_m": [0.0, 0.0, z_g],
        "center_of_buoyancy_m": [0.0, 0.0, z_b], "gm_t_m": GM_T_M,
        "gm_l_m": z_b + BEAM_M * LENGTH_M**3 / 12.0 / volume - z_g,
        "radii_of_gyration_m": [K_XX_OVER_B * BEAM_M, K_YY_OVER_L * LENGTH_M, K_ZZ_OVER_L * LENGTH_M],
        "mass_matrix": m.tolist(),
        "hydrostatic_stiffness": c_hydro.tolist(),
        "dp_stiffness": c_dp.tolist(),
        "extra_damping": b_extra.tolist(),
        "omega_rad_s": omegas.tolist(),
        "heading_deg": headings.tolist(),
        "added_mass": a.tolist(),
        "radiation_damping": b.tolist(),
        "excitation_amplitude": fa.tolist(),
        "excitation_phase_rad": fp.tolist(),
        "bem_seconds": round(elapsed, 1),
    }
    raos = {
        "description": ("Motion RAOs of the box stand-in for HLV Aegir (211 x 46 m, 9 m draught, 60 m water) with "
                        "the thesis's DP springs and extra roll damping (Table 3.5), at the vessel reference point"),
        "source": source + "; RAO = solve(-w^2 (M + A) - i w (B + B_extra) + C_hydro + C_DP, F_exc)",
        "reference_point_m": ref,
        "omega_rad_s": omegas.tolist(),
        "heading_deg": headings.tolist(),
        "dofs": DOFS,
        "amplitude": ra.tolist(),
        "phase_rad": rp.tolist(),
    }
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    (out / "hydrodynamics.json").write_text(json.dumps(hydro, indent=1) + "\n")
    (out / "motion_raos.json").write_text(json.dumps(raos, indent=1) + "\n")
    print(f"wrote {out / 'hydrodynamics.json'} and {out / 'motion_raos.json'}")

    # Sanity summary
    ih180 = int(np.argmin(abs(headings - 180.0)))
    ih90 = int(np.argmin(abs(headings - 90.0)))
    print(f"heave RAO head seas at w={omegas[0]}: {ra[2, ih180, 0]:.3f} m/m, phase {rp[2, ih180, 0]:.3f} rad")
    for name, i in (("heave", 2), ("pitch", 4)):
        k = int(np.argmax(ra[i, ih180]))
        print(f"{name} RAO head seas: peak {ra[i, ih180, k]:.4f} at w={omegas[k]} rad/s")
    k = int(np.argmax(ra[3, ih90]))
    print(f"roll RAO beam seas: peak {np.degrees(ra[3, ih90, k]):.3f} deg/m at w={omegas[k]} rad/s")
    for i, name in ((2, "heave"), (3, "roll"), (4, "pitch")):
        # undamped natural frequency with A(w) evaluated at the frequency itself (fixed point)
        w = 0.5
        for _ in range(50):
            aw = np.interp(w, omegas, a[:, i, i])
            w = np.sqrt(c_total[i, i] / (m[i, i] + aw))
        print(f"{name} natural period {2 * np.pi / w:.2f} s (w = {w:.3f} rad/s)")


if __name__ == "__main__":
    main()
