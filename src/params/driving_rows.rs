//! The driving mode as parameters: `mode` and the built-in drive plan ([`DrivingParams`],
//! `driving.*`), its rows of the parameter table and the rules between them. The plan itself
//! (steering angles from the Ackermann condition, wheel speeds) is `crate::drive_plan`; the why
//! of each choice is docs/driving.md.

use super::ranges::Range;
use super::rows::{FIXED, Row, choice, real};
use super::{MODE_CHOICES, Mode, REAR_WHEEL_CHOICES, RearWheel, TURN_SIDE_CHOICES, TurnSide};
use serde::{Deserialize, Serialize};

/// The built-in drive plan: from rest, the platform speeds up to `speed` (a quintic ramp, whose
/// peak acceleration is `acceleration`), drives straight, and from `turn_start` on steers into
/// a circle of `turn_radius` (0: straight for ever) at a steering rate of at most `steer_rate`.
/// The legs hold the ride posture (`ride_q2`, `ride_q3`); the left and right legs steer by
/// joint 1 (their wheel plane is the leg plane), the rear wheel is passive.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct DrivingParams {
    /// Cruise speed of the platform origin, m/s.
    pub speed: f64,
    /// Peak acceleration of the speed ramp, m/s^2 (the ramp lasts 15/8 speed/acceleration).
    pub acceleration: f64,
    /// Time the speed ramp starts, s.
    pub start: f64,
    /// Radius of the platform origin's circle after the turn, m; 0: straight.
    pub turn_radius: f64,
    pub turn_side: TurnSide,
    /// Time the steering into the circle starts, s (after the speed ramp).
    pub turn_start: f64,
    /// Largest steering rate |qd1| of the steered legs, rad/s: it sets the steering ramp's
    /// length (a loaded leg that turns scrubs its wheel sideways, tau1 ~ c2 s^2 qd1).
    pub steer_rate: f64,
    /// Ride posture: joint 2 and joint 3 angles of every leg, rad (the default is the walk's
    /// standing posture on undeformed ground: wheel centres at the stance radius and body
    /// height of the gait's defaults).
    pub ride_q2: f64,
    pub ride_q3: f64,
    /// The platform's yaw at the start, rad (the direction of travel: the platform's x axis).
    pub heading: f64,
    /// The slip ratio's speed floor eps, m/s: kappa = (omega r - v) / max(|v|, eps).
    pub slip_eps: f64,
    pub rear_wheel: RearWheel,
    /// How long a braked stop lasts, s: a switch to walking (`input.mode`) brakes the drive to
    /// rest along a quintic in this time before the legs turn to the walk's stance.
    pub stop_time: f64,
    /// The energy control's tolerance while driving, W (in place of `solver.energy_tol`).
    /// Why one of its own: `solver.energy_tol` (3e-5 W) is sized to the walk, whose joints lift
    /// and lower the robot's weight; a drive turns over far less energy (0.84 J of |P| over a
    /// 5 s drive into a 1 m circle at 0.5 m/s), so at 3e-5 W the steps' defects add up to
    /// 6.6e-6 of the integral of |P|, over the contract's 1e-6. At 3e-6 W: 9.6e-7 for 16 % more
    /// right-hand sides (4,757 against 4,106); at the default 2e-6 W: 6.9e-7 for 19 % more (4,905);
    /// at 1e-6 W: 4.0e-7 for 27 % more.
    pub energy_tol: f64,
}

/// The walk's standing posture at the defaults (`gait.stance_radius` 0.22 m, `gait.body_height`
/// 0.10 m, the default legs, knee up), checked against the closed-form IK in the tests.
pub const RIDE_Q2_DEFAULT: f64 = 0.43924762347057134;
pub const RIDE_Q3_DEFAULT: f64 = -2.6419999925476385;

impl Default for DrivingParams {
    fn default() -> Self {
        DrivingParams {
            speed: 0.3,
            acceleration: 1.0,
            start: 0.2,
            turn_radius: 0.0,
            turn_side: TurnSide::Left,
            turn_start: 2.0,
            steer_rate: 0.5,
            ride_q2: RIDE_Q2_DEFAULT,
            ride_q3: RIDE_Q3_DEFAULT,
            heading: 0.0,
            slip_eps: 0.01,
            rear_wheel: RearWheel::Free,
            energy_tol: 2e-6,
            stop_time: 1.0,
        }
    }
}

impl DrivingParams {
    /// How long the speed ramp lasts, s: the quintic smoothstep's peak slope is 15/8 of its mean.
    pub fn speed_rise(&self) -> f64 {
        1.875 * self.speed / self.acceleration
    }
}

const TIME: Range = Range::new(0.0, 1e4, "0 to 1e4 s");
const ANGLE: Range = Range::new(-10.0, 10.0, "an angle within about 1.6 turns, rad");

/// `mode` and the drive plan's rows (after the drives: value references are append-only).
pub(super) const DRIVING: &[Row] = &[
    choice(
        "mode",
        "What the robot does: walk (the paper's gait, wheels braked) or drive (driving.*: steering by joint 1, wheels rolling)",
        MODE_CHOICES,
        |p| p.mode as usize,
        |p, v| p.mode = Mode::ALL[v.min(Mode::ALL.len() - 1)],
    ),
    real(
        "driving.speed",
        "m/s",
        "Cruise speed of the platform origin in the built-in drive plan",
        FIXED,
        Range::new(0.0, 5.0, "0 to 5 m/s"),
        |p, _| &mut p.driving.speed,
    ),
    real(
        "driving.acceleration",
        "m/s2",
        "Peak acceleration of the drive plan's speed ramp (a quintic ramp of 15/8 speed/acceleration)",
        FIXED,
        Range::new(1e-3, 20.0, "1e-3 to 20 m/s2"),
        |p, _| &mut p.driving.acceleration,
    ),
    real("driving.start", "s", "Time the drive plan's speed ramp starts", FIXED, TIME, |p, _| &mut p.driving.start),
    real(
        "driving.turn_radius",
        "m",
        "Radius of the platform origin's circle after the turn (0: straight); must leave the Ackermann centre outside the steered wheels",
        FIXED,
        Range::new(0.0, 1e4, "0 (straight) or a radius up to 10 km"),
        |p, _| &mut p.driving.turn_radius,
    ),
    choice(
        "driving.turn_side",
        "Which way the drive plan turns (seen from above, driving forward)",
        TURN_SIDE_CHOICES,
        |p| p.driving.turn_side as usize,
        |p, v| p.driving.turn_side = TurnSide::ALL[v.min(TurnSide::ALL.len() - 1)],
    ),
    real(
        "driving.turn_start",
        "s",
        "Time the steering into the circle starts (not before the speed ramp ends)",
        FIXED,
        TIME,
        |p, _| &mut p.driving.turn_start,
    ),
    real(
        "driving.steer_rate",
        "rad/s",
        "Largest steering rate |qd1| of the left and right legs while steering into the turn",
        FIXED,
        Range::new(1e-3, 10.0, "1e-3 to 10 rad/s"),
        |p, _| &mut p.driving.steer_rate,
    ),
    real("driving.ride_q2", "rad", "Ride posture while driving: joint 2 angle of every leg", FIXED, ANGLE, |p, _| {
        &mut p.driving.ride_q2
    }),
    real("driving.ride_q3", "rad", "Ride posture while driving: joint 3 angle of every leg", FIXED, ANGLE, |p, _| {
        &mut p.driving.ride_q3
    }),
    real(
        "driving.heading",
        "rad",
        "Platform yaw at the start of a drive (its x axis is the direction of travel)",
        FIXED,
        ANGLE,
        |p, _| &mut p.driving.heading,
    ),
    real(
        "driving.slip_eps",
        "m/s",
        "Speed floor eps of the slip ratio (omega r - v) / max(|v|, eps)",
        FIXED,
        Range::new(1e-6, 10.0, "1e-6 to 10 m/s"),
        |p, _| &mut p.driving.slip_eps,
    ),
    real(
        "driving.energy_tol",
        "W",
        "The energy control's tolerance while driving, in place of solver.energy_tol (sized to the walk's power flow); 0: not controlled",
        FIXED,
        Range::new(0.0, 1e3, "0 (off) to 1 kW"),
        |p, _| &mut p.driving.energy_tol,
    ),
    real(
        "driving.stop_time",
        "s",
        "How long the braked stop lasts when the host switches a drive to walking (input.mode)",
        FIXED,
        Range::new(0.05, 100.0, "0.05 to 100 s"),
        |p, _| &mut p.driving.stop_time,
    ),
    choice(
        "driving.rear_wheel",
        "The rear wheel while driving: free (rolls freely: no longitudinal ground force, the massless-wheel limit) or braked",
        REAR_WHEEL_CHOICES,
        |p| p.driving.rear_wheel as usize,
        |p, v| p.driving.rear_wheel = RearWheel::ALL[v.min(RearWheel::ALL.len() - 1)],
    ),
];
