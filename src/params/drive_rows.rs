//! The joints' drives as parameters: [`DriveParams`], its rows of the parameter table
//! (`drive.j{d}.*`, one set per joint index, shared by the three legs) and the rules between
//! them. Apart from `table.rs` because a drive is a group of its own (a gearbox, a motor and its
//! limits) that the wheel joints will repeat. The motor law is `crate::drives`; the why of each
//! choice is docs/drives.md.

use super::defaults;
use super::ranges::Range;
use super::rows::{FIXED, Row, real};
use super::{DRIVES, Params};
use crate::error::{Error, Result};
use serde::{Deserialize, Serialize};

/// One joint's drive: a gearbox and a motor, with the motor's limits. Nothing of it acts on the
/// trajectory (the joints are motion-driven, so a drive only says what its motor must deliver
/// for the prescribed motion). The default is an ideal direct drive (N = 1, eta = 1, no rotor)
/// with every limit off; a limit at 0 is "no such limit" (0 rather than infinity because the
/// FMU's start values and a parameter file's numbers must be finite).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DriveParams {
    /// Motor turns per joint turn, N (motor speed = N qd).
    #[serde(default = "defaults::default_gear_ratio")]
    pub gear_ratio: f64,
    /// Gearbox efficiency eta in (0, 1], the same in both directions of power flow.
    #[serde(default = "defaults::default_efficiency")]
    pub efficiency: f64,
    /// Rotor inertia on the motor side, kg m^2 (reflected to the joint: J_r N^2).
    #[serde(default)]
    pub rotor_inertia: f64,
    /// Largest |motor torque|, N m (0: no limit).
    #[serde(default)]
    pub peak_torque: f64,
    /// Largest RMS of the motor torque over `rms_window`, N m (0: no limit).
    #[serde(default)]
    pub rms_torque: f64,
    /// Length of the sliding window of the RMS torque, s.
    #[serde(default = "defaults::default_rms_window")]
    pub rms_window: f64,
    /// Largest |motor speed|, rad/s (0: no limit).
    #[serde(default)]
    pub max_speed: f64,
    /// Torque-speed line: the motor torque available at standstill, N m (0: no line).
    #[serde(default)]
    pub stall_torque: f64,
    /// Torque-speed line: the motor speed at which the torque available falls to 0, rad/s.
    #[serde(default)]
    pub no_load_speed: f64,
}

impl Default for DriveParams {
    /// An ideal direct drive with every limit off.
    fn default() -> Self {
        DriveParams {
            gear_ratio: defaults::default_gear_ratio(),
            efficiency: defaults::default_efficiency(),
            rotor_inertia: 0.0,
            peak_torque: 0.0,
            rms_torque: 0.0,
            rms_window: defaults::default_rms_window(),
            max_speed: 0.0,
            stall_torque: 0.0,
            no_load_speed: 0.0,
        }
    }
}

impl DriveParams {
    /// Whether any limit is set (the simulation logs the accepted steps only then).
    pub fn has_limits(&self) -> bool {
        self.peak_torque > 0.0 || self.rms_torque > 0.0 || self.max_speed > 0.0 || self.stall_torque > 0.0
    }
}

/// A limit: 0 (no limit) or positive.
const TORQUE_LIMIT: Range = Range::new(0.0, 1e6, "0 (no limit) to 1 MN.m");
const SPEED_LIMIT: Range = Range::new(0.0, 1e6, "0 (no limit) to 1e6 rad/s");

/// One drive's rows; `{d}` is the joint index, `{joint}` its name.
pub(super) const DRIVE: &[Row] = &[
    real(
        "drive.j{d}.gear_ratio",
        "1",
        "Gear ratio N of the drives of the {joint} joints of all legs (motor speed = N qd; 1: direct drive)",
        FIXED,
        Range::new(1e-3, 1e5, "a positive ratio, 1e-3 to 1e5"),
        |p, at| &mut p.drive[at.drive()].gear_ratio,
    ),
    real(
        "drive.j{d}.efficiency",
        "1",
        "Gearbox efficiency eta of the drives of joint {d}: motor torque tau/(N eta) when the motor drives, tau eta/N when the load drives back",
        FIXED,
        Range::new(1e-3, 1.0, "a fraction in (0, 1], 1 ideal"),
        |p, at| &mut p.drive[at.drive()].efficiency,
    ),
    real(
        "drive.j{d}.rotor_inertia",
        "kg.m2",
        "Rotor inertia J_r of the motors of joint {d}, motor side (adds J_r N qdd to the motor torque; J_r N^2 reflected to the joint)",
        FIXED,
        Range::new(0.0, 1.0, "0 to 1 kg.m2"),
        |p, at| &mut p.drive[at.drive()].rotor_inertia,
    ),
    real(
        "drive.j{d}.peak_torque",
        "N.m",
        "Largest |motor torque| of the drives of joint {d}; 0: no limit",
        FIXED,
        TORQUE_LIMIT,
        |p, at| &mut p.drive[at.drive()].peak_torque,
    ),
    real(
        "drive.j{d}.rms_torque",
        "N.m",
        "Largest RMS motor torque (continuous torque) of the drives of joint {d} over drive.j{d}.rms_window; 0: no limit",
        FIXED,
        TORQUE_LIMIT,
        |p, at| &mut p.drive[at.drive()].rms_torque,
    ),
    real(
        "drive.j{d}.rms_window",
        "s",
        "Length of the sliding window of the RMS motor torque of joint {d} (before a window has passed, the RMS is over the time run)",
        FIXED,
        Range::new(1e-3, 1e4, "1 ms to 1e4 s"),
        |p, at| &mut p.drive[at.drive()].rms_window,
    ),
    real(
        "drive.j{d}.max_speed",
        "rad/s",
        "Largest |motor speed| of the drives of joint {d}; 0: no limit",
        FIXED,
        SPEED_LIMIT,
        |p, at| &mut p.drive[at.drive()].max_speed,
    ),
    real(
        "drive.j{d}.stall_torque",
        "N.m",
        "Torque-speed line of the motors of joint {d}: torque available at standstill, falling linearly to 0 at drive.j{d}.no_load_speed; 0: no line",
        FIXED,
        TORQUE_LIMIT,
        |p, at| &mut p.drive[at.drive()].stall_torque,
    ),
    real(
        "drive.j{d}.no_load_speed",
        "rad/s",
        "Torque-speed line of the motors of joint {d}: motor speed at which the torque available falls to 0 (needed when drive.j{d}.stall_torque is set)",
        FIXED,
        SPEED_LIMIT,
        |p, at| &mut p.drive[at.drive()].no_load_speed,
    ),
];

/// The rules between a drive's fields (their ranges are the rows'): the torque-speed line
/// needs both its ends.
pub(super) fn check_drives(p: &Params) -> Result<()> {
    for (d, v) in p.drive.iter().enumerate().take(DRIVES) {
        let name = |field: &str| format!("drive.j{}.{field}", d + 1);
        if v.stall_torque > 0.0 && v.no_load_speed <= 0.0 {
            return Err(Error::param(
                name("no_load_speed"),
                v.no_load_speed,
                format!(
                    "must be positive when {} is set (the torque-speed line needs both ends)",
                    name("stall_torque")
                ),
            ));
        }
        if v.stall_torque == 0.0 && v.no_load_speed != 0.0 {
            return Err(Error::param(
                name("no_load_speed"),
                v.no_load_speed,
                format!("is set but {} = 0 (no torque-speed line): set both or neither", name("stall_torque")),
            ));
        }
    }
    Ok(())
}
