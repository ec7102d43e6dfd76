//! The joints' drives: from a joint's load torque and motion (the inverse dynamics' tau, the
//! prescribed qd and qdd) to what its motor must deliver, and the margins to the motor's
//! limits. Pure functions of one joint; the RMS over a window and the latch over the
//! integrator's accepted steps are `simulation/drive_log.rs`. The formulas and their why:
//! docs/drives.md.
//!
//! A drive acts on nothing: the joints are motion-driven, so the trajectory, the joint torques
//! and every other output are the same with any drive.

use crate::params::DriveParams;

/// The motor's side of one joint at one instant.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Motor {
    /// Motor torque, N m (the sign of the joint torque).
    pub tau: f64,
    /// Motor speed, rad/s (N qd).
    pub speed: f64,
}

/// The motor of joint torque `tau` at joint speed `qd` and acceleration `qdd`:
/// tau/(N eta) when the motor drives the load (tau qd >= 0), tau eta/N when the load drives the
/// motor back (the gearbox's loss then helps the motor), plus J_r N qdd for the rotor's own
/// inertia; speed N qd.
pub fn motor(d: &DriveParams, tau: f64, qd: f64, qdd: f64) -> Motor {
    let n = d.gear_ratio;
    let through_gear = if tau * qd >= 0.0 { tau / (n * d.efficiency) } else { tau * d.efficiency / n };
    // Only added when there is a rotor, so that the default drive gives tau itself, bit for bit
    // (0 * qdd would turn a -0.0 into +0.0).
    let tau_m = if d.rotor_inertia != 0.0 { through_gear + d.rotor_inertia * n * qdd } else { through_gear };
    Motor { tau: tau_m, speed: n * qd }
}

/// The margins to each limit (limit - value; negative: over it) and whether any is exceeded.
/// A limit that is off (0) has margin 0 and never sets `over`.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Margins {
    pub peak: f64,
    pub rms: f64,
    pub speed: f64,
    pub line: f64,
    pub over: bool,
}

/// The torque the torque-speed line allows at motor speed `speed` (negative beyond the
/// no-load speed: no torque is available there, so any torque, even 0, is over the line).
pub fn line_torque(d: &DriveParams, speed: f64) -> f64 {
    d.stall_torque * (1.0 - speed.abs() / d.no_load_speed)
}

/// The margins of motor point `m` with RMS torque `rms` (over the window, see
/// `simulation/drive_log.rs`) to the limits of `d`.
pub fn margins(d: &DriveParams, m: Motor, rms: f64) -> Margins {
    // A drive without limits (the default) has every margin 0 and is never over: the same
    // values as below, without their work (twelve drives at every output point).
    if !d.has_limits() {
        return Margins::default();
    }
    let margin = |limit: f64, value: f64| if limit > 0.0 { limit - value } else { 0.0 };
    let peak = margin(d.peak_torque, m.tau.abs());
    let rms = margin(d.rms_torque, rms);
    let speed = margin(d.max_speed, m.speed.abs());
    let line = if d.stall_torque > 0.0 { line_torque(d, m.speed) - m.tau.abs() } else { 0.0 };
    let over = [peak, rms, speed, line].iter().any(|&x| x < 0.0);
    Margins { peak, rms, speed, line, over }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn drive() -> DriveParams {
        DriveParams { gear_ratio: 50.0, efficiency: 0.8, rotor_inertia: 2e-5, ..DriveParams::default() }
    }

    #[test]
    fn motoring_divides_by_the_efficiency_and_regenerating_multiplies() {
        let d = drive();
        // Motoring: 10 N m at +2 rad/s, qdd = 3: 10 / (50 * 0.8) + 2e-5 * 50 * 3 = 0.25 + 0.003.
        let m = motor(&d, 10.0, 2.0, 3.0);
        assert!((m.tau - 0.253).abs() < 1e-15, "{}", m.tau);
        assert_eq!(m.speed, 100.0);
        // Regenerating: 10 N m against -2 rad/s: 10 * 0.8 / 50 + 2e-5 * 50 * 3 = 0.16 + 0.003.
        let m = motor(&d, 10.0, -2.0, 3.0);
        assert!((m.tau - 0.163).abs() < 1e-15, "{}", m.tau);
        assert_eq!(m.speed, -100.0);
        // Negative torque, negative speed: motoring, -10 / 40 - 0.003.
        let m = motor(&d, -10.0, -2.0, -3.0);
        assert!((m.tau + 0.253).abs() < 1e-15, "{}", m.tau);
        // At standstill the motor holds the load through the gear's loss: motoring.
        assert!((motor(&d, 10.0, 0.0, 0.0).tau - 0.25).abs() < 1e-15);
    }

    #[test]
    fn the_default_drive_is_the_joint_itself_bit_for_bit() {
        let d = DriveParams::default();
        for (tau, qd, qdd) in [(1.234_567_890_123, -0.3, 7.0), (-0.0, 0.0, 1.0), (-3.5e-7, 2.0, -9.0)] {
            let m = motor(&d, tau, qd, qdd);
            assert_eq!(m.tau.to_bits(), tau.to_bits());
            assert_eq!(m.speed.to_bits(), qd.to_bits());
            let g = margins(&d, m, 5.0);
            assert_eq!((g.peak, g.rms, g.speed, g.line, g.over), (0.0, 0.0, 0.0, 0.0, false));
        }
    }

    #[test]
    fn margins_are_limit_minus_value_and_any_negative_one_is_over() {
        let d = DriveParams {
            peak_torque: 2.0,
            rms_torque: 1.0,
            max_speed: 300.0,
            stall_torque: 3.0,
            no_load_speed: 400.0,
            ..drive()
        };
        let m = Motor { tau: -1.5, speed: 200.0 };
        let g = margins(&d, m, 0.75);
        assert_eq!(g.peak, 0.5);
        assert_eq!(g.rms, 0.25);
        assert_eq!(g.speed, 100.0);
        // The line at 200 of 400 rad/s allows 3 * (1 - 0.5) = 1.5 N m: margin 0, not over.
        assert_eq!(g.line, 0.0);
        assert!(!g.over);
        // Each limit alone.
        assert!(margins(&d, Motor { tau: 2.01, speed: 0.0 }, 0.0).over);
        assert!(margins(&d, Motor { tau: 0.0, speed: 0.0 }, 1.01).over);
        assert!(margins(&d, Motor { tau: 0.0, speed: -301.0 }, 0.0).over);
        let g = margins(&d, Motor { tau: 1.6, speed: -200.0 }, 0.0);
        assert!((g.line + 0.1).abs() < 1e-15 && g.over, "{g:?}");
        // Beyond the no-load speed nothing is available (and the speed limit would flag too).
        let free = DriveParams { max_speed: 0.0, ..d };
        assert!(margins(&free, Motor { tau: 0.0, speed: 401.0 }, 0.0).line < 0.0);
    }
}
