//! # triwheel
//!
//! Walking-mode dynamics of a three-point wheel-legged robot (Antonov & Vorotnikov, "Solving
//! kinematic and dynamic problems for a three-point wheel-legged robot", Izv. VUZov
//! Mashinostroenie 2017 No. 3; equation numbers in the code are the paper's).
//!
//! The pipeline, one module each:
//!
//! [`params`] (validated, serde) -> [`model`] (DH table as joint placements, inertias) ->
//! [`input_stage`] ([`gait`] plan or host targets, through the closed-form [`ik`]) -> prescribed
//! q, qd, qdd -> [`dynamics`] (floating-base recursive Newton–Euler with the [`ground`]'s forces,
//! written once over the number types of [`lanes`] and run with the legs in SIMD lanes) -> platform
//! acceleration and joint load torques -> [`integrator`] (a Rosenbrock method by default) ->
//! [`outputs`]. [`simulation::Simulation`] ties them together; `src/fmi2/` exports it as an
//! FMI 2.0 Co-Simulation FMU.

pub mod byte_codec;
pub mod c_abi;
pub mod dh;
pub mod drive_plan;
pub mod drives;
pub mod dynamics;
pub mod error;
pub mod fmi2;
pub mod fmi3;
pub mod fmu;
pub mod gait;
pub mod ground;
pub mod height_map;
pub mod ik;
pub mod input_stage;
pub mod integrator;
pub mod lanes;
pub mod leg_motion;
pub mod leg_turn;
pub mod math;
pub mod model;
pub mod orientation;
pub mod outputs;
pub mod params;
pub mod scene;
pub mod simulation;
pub mod spatial;
pub mod state;
pub mod walk_metrics;
pub mod wheel_plan;

pub use error::{Error, Result};
pub use params::Params;
pub use simulation::Simulation;

/// Writes a CSV with one row per output time t0 + k dt up to `stop` (the names of
/// [`outputs::output_table`] as header, shortest round-trip number formatting).
pub fn simulate_to_csv(params: &Params, stop: f64, dt: f64, out: &mut impl std::io::Write) -> Result<()> {
    let mut sim = Simulation::new(params)?;
    let table = outputs::output_table();
    let io = |e: std::io::Error| Error::ParamFile(format!("writing results: {e}"));
    let mut header = String::from("time");
    for o in &table {
        header.push(',');
        header.push_str(&o.name);
    }
    writeln!(out, "{header}").map_err(io)?;
    let t0 = sim.time();
    let n = ((stop - t0) / dt + 1e-9).floor() as u64;
    const ONE: u64 = 0x3ff0_0000_0000_0000;
    debug_assert_eq!(ONE, 1.0f64.to_bits());
    let mut values = Vec::with_capacity(table.len());
    let mut line = String::with_capacity(32 * table.len());
    for k in 0..=n {
        let t = if k == n && ((stop - t0) / dt - n as f64).abs() < 1e-9 { stop } else { t0 + k as f64 * dt };
        sim.advance_to(t)?;
        sim.outputs(outputs::OutputSet::All, &mut values)?;
        line.clear();
        use std::fmt::Write;
        let _ = write!(line, "{:?}", sim.time());
        // Every value is there with OutputSet::All (Simulation::outputs checks it).
        for v in values.iter().flatten() {
            // The same text as `{:?}`, without the float formatter for the values most columns
            // of a run without drive limits hold (a margin of a limit that is off, a flag):
            // formatting was most of the cost of the drives' 63 columns.
            match v.to_bits() {
                0 => line.push_str(",0.0"),
                ONE => line.push_str(",1.0"),
                _ => {
                    let _ = write!(line, ",{v:?}");
                }
            }
        }
        writeln!(out, "{line}").map_err(io)?;
    }
    Ok(())
}

/// Shared by the unit tests.
#[cfg(test)]
mod test_support {
    /// Uniform numbers in [-0.5, 0.5) from a xorshift generator (reproducible, no dependency).
    pub fn uniform(mut seed: u64) -> impl FnMut() -> f64 {
        move || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        }
    }
}
