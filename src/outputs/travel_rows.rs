//! The driving outputs (issue 32, item 6; docs/driving.md): per wheel the ground force in the
//! wheel's axes, the slip, the spin power; the platform's speed, the plan's kinematic
//! prediction, the path length and the cost of transport. After every older output
//! (append-only). Apart from `outputs.rs` because they are a group of their own.
//!
//! The wheel's axes: e_long, the rolling direction on the ground turned to the platform's +x
//! side (the direction of travel when driving forward: the side wheels roll along +h, the rear
//! along -h), and e_lat = z x e_long, to its left. The hub's velocity v (the wheel centre's) and
//! the material velocity of the rim point at the contact give the slip.

use super::{Feedthrough, OutputKind, Place, Row, Sources, Visit, real};
use crate::dynamics::FootResult;
use nalgebra::Vector3;

/// The wheel's axes (e_long, e_lat) for the foot `f` of a platform with x axis `x_body`
/// (world); the world's x, y for a wheel lying flat.
pub(super) fn wheel_axes(f: &FootResult, x_body: &Vector3<f64>) -> (Vector3<f64>, Vector3<f64>) {
    let Some((long, _)) = crate::ground::wheel_frame(&f.axle) else { return (Vector3::x(), Vector3::y()) };
    let e = if long.dot(x_body) < 0.0 { -long } else { long };
    (e, Vector3::new(-e.y, e.x, 0.0))
}

/// The longitudinal slip ratio kappa = (omega r - v) / max(|v|, eps): with the rolling speed
/// omega r = v - v_rim (v_rim the rim point's material velocity along e_long), -v_rim / max(|v|,
/// eps). Positive when the wheel spins faster than it travels (driving), negative braking.
fn slip_ratio(s: &Sources, i: usize) -> f64 {
    let f = &s.d.feet[i];
    let (e, _) = s.axes[i];
    -f.vel.dot(&e) / f.hub_vel.dot(&e).abs().max(s.ctx.slip_eps)
}

/// The slip angle: from the wheel's heading e_long to its hub's velocity, positive to the left,
/// atan2(v_lat, max(|v_long|, eps)) (0 at rest rather than undefined).
fn slip_angle(s: &Sources, i: usize) -> f64 {
    let f = &s.d.feet[i];
    let (e, l) = s.axes[i];
    crate::math::atan2(f.hub_vel.dot(&l), f.hub_vel.dot(&e).abs().max(s.ctx.slip_eps))
}

pub(super) fn travel_rows(v: &mut impl Visit) {
    use Feedthrough::{AllInputs, StatesOnly};
    for i in 0..3 {
        let at = Place { leg: Some(i), joint: None };
        v.evaluation(
            at,
            real(
                "leg[{i}].wheel.force_long",
                "N",
                "Ground force on the {leg} wheel along its rolling direction e_long (turned to the platform's +x side)",
                StatesOnly,
            ),
            |s| s.d.feet[i].contact.force.dot(&s.axes[i].0),
        );
        v.evaluation(
            at,
            real(
                "leg[{i}].wheel.force_lat",
                "N",
                "Ground force on the {leg} wheel along e_lat = z x e_long (to the left of its rolling direction)",
                StatesOnly,
            ),
            |s| s.d.feet[i].contact.force.dot(&s.axes[i].1),
        );
        v.evaluation(
            at,
            real("leg[{i}].wheel.force_normal", "N", "Normal ground force on the {leg} wheel", StatesOnly),
            |s| s.d.feet[i].contact.force.z,
        );
        v.evaluation(
            at,
            real(
                "leg[{i}].wheel.slip_velocity",
                "m/s",
                "Velocity of the {leg} wheel's rim point at the contact along e_long (0 when it rolls without slip)",
                StatesOnly,
            ),
            |s| s.d.feet[i].vel.dot(&s.axes[i].0),
        );
        v.evaluation(
            at,
            real(
                "leg[{i}].wheel.slip_ratio",
                "1",
                "Slip ratio of the {leg} wheel, (omega r - v) / max(|v|, driving.slip_eps) along e_long (positive driving)",
                StatesOnly,
            ),
            |s| slip_ratio(s, i),
        );
        v.evaluation(
            at,
            real(
                "leg[{i}].wheel.slip_angle",
                "rad",
                "Slip angle of the {leg} wheel: from e_long to the hub's velocity, positive to the left (atan2(v_lat, max(|v_long|, driving.slip_eps)))",
                StatesOnly,
            ),
            |s| slip_angle(s, i),
        );
        v.evaluation(
            at,
            real(
                "leg[{i}].wheel.power",
                "W",
                "Power of the {leg} wheel's drive, tau4 qd4 (0 for a freely rolling wheel)",
                AllInputs,
            ),
            |s| s.d.tau_wheel[i] * s.pres.legs[i].wheel.qd,
        );
    }
    let once = Place::default();
    v.evaluation(once, real("body.speed", "m/s", "Horizontal speed of the platform origin", StatesOnly), |s| {
        crate::math::hypot(s.v.x, s.v.y)
    });
    v.evaluation(
        once,
        real(
            "plan.speed",
            "m/s",
            "The drive plan's platform speed (its kinematic, rolling prediction; 0 when walking)",
            StatesOnly,
        ),
        |s| s.pres.plan_speed,
    );
    v.evaluation(
        once,
        real(
            "plan.yaw_rate",
            "rad/s",
            "The drive plan's yaw rate (its kinematic, rolling prediction, to compare with body.wz; 0 when walking)",
            StatesOnly,
        ),
        |s| s.pres.plan_yaw_rate,
    );
    v.evaluation(
        once,
        real("travel.path_length", "m", "Length of the platform origin's horizontal path since the start", StatesOnly),
        |s| s.ctx.travel.path,
    );
    let cot = Row {
        name: "travel.cost_of_transport",
        unit: "1",
        description: "Cost of transport since the start: work.actuators / (m g travel.path_length) (0 before 1 mm of travel)",
        kind: OutputKind::Real,
        feedthrough: StatesOnly,
    };
    v.evaluation(once, cot, |s| {
        let path = s.ctx.travel.path;
        if path < 1e-3 || s.ctx.weight <= 0.0 { 0.0 } else { s.state.work_actuators / (s.ctx.weight * path) }
    });
    let stage = Row {
        name: "mode.stage",
        unit: "",
        description: "What the robot is doing: 0 walking (or standing, or following targets), 1 driving, 2 braking to walk, 3 turning its legs between the modes (input.mode)",
        kind: OutputKind::Integer,
        feedthrough: StatesOnly,
    };
    v.evaluation(once, stage, |s| s.pres.stage as u8 as f64);
}
