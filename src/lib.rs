//! efhc: an earth-fixed heave compensator (EFHC) as an FMI 2.0 Co-Simulation FMU.
//!
//! The physics core (`rig`, `vessel`, `wire`, `mechanism`, `integrator`, `linear`, `simulation`) has no FMI
//! types in it; the FMI layer (`fmi2`) has no EFHC knowledge; `fmu` joins them.

// Index loops over small dense vectors and matrices read like the equations they implement.
#![allow(clippy::needless_range_loop)]

pub mod fmi2;
pub mod fmu;
pub mod integrator;
pub mod linalg;
pub mod linear;
pub mod losses;
pub mod mechanism;
pub mod rig;
pub mod sea;
pub mod simulation;
pub mod vessel;
pub mod winch;
pub mod wire;
