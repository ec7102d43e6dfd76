//! The outputs of every step, under the structured names the CSV header and the FMU share.
//! [`output_table`] is the one list; [`compute`] fills the values in the same order.

use crate::dynamics::DynamicsResult;
use crate::input_stage::Prescribed;
use crate::orientation::EulerZyx;
use crate::state::State;

/// What values an output takes (its FMI type and variability).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum OutputKind {
    /// A continuous Real.
    Real,
    /// A small whole number that changes only at events (a discrete Integer).
    Integer,
    /// A 0/1 flag (a discrete Boolean).
    Boolean,
}

/// Name, unit, description, and the kind of value.
#[derive(Debug, Clone, PartialEq)]
pub struct OutputInfo {
    pub name: String,
    pub unit: &'static str,
    pub description: String,
    pub kind: OutputKind,
}

const LEG: [&str; 3] = ["rear", "left", "right"];
const JOINT: [&str; 3] = ["upper (joint 1, about the platform vertical)", "middle (joint 2)", "lower (joint 3)"];

pub fn output_table() -> Vec<OutputInfo> {
    let mut t = Vec::with_capacity(80);
    let mut push = |name: String, unit: &'static str, description: String| {
        t.push(OutputInfo { name, unit, description, kind: OutputKind::Real })
    };
    for i in 0..3 {
        for j in 0..3 {
            let p = format!("leg[{}].joint[{}]", i + 1, j + 1);
            let w = format!("{} joint of the {} leg", JOINT[j], LEG[i]);
            push(format!("{p}.q"), "rad", format!("Angle of the {w} (continuous, not wrapped)"));
            push(format!("{p}.qd"), "rad/s", format!("Angular velocity of the {w}"));
            push(format!("{p}.qdd"), "rad/s2", format!("Angular acceleration of the {w}"));
            push(format!("{p}.tau"), "N.m", format!("Load torque the actuator of the {w} must provide (eq. 6)"));
        }
    }
    for (n, u, d) in [
        ("x", "m", "Platform origin x, world"),
        ("y", "m", "Platform origin y, world"),
        ("z", "m", "Platform origin z, world"),
        ("roll", "rad", "Platform roll psi (Z-Y'-X'' Euler angles)"),
        ("pitch", "rad", "Platform pitch theta (Z-Y'-X'' Euler angles)"),
        ("yaw", "rad", "Platform yaw phi (Z-Y'-X'' Euler angles)"),
        ("vx", "m/s", "Platform origin velocity x, world"),
        ("vy", "m/s", "Platform origin velocity y, world"),
        ("vz", "m/s", "Platform origin velocity z, world"),
        ("wx", "rad/s", "Platform angular velocity x, world"),
        ("wy", "rad/s", "Platform angular velocity y, world"),
        ("wz", "rad/s", "Platform angular velocity z, world"),
    ] {
        push(format!("body.{n}"), u, d.into());
    }
    for i in 0..3 {
        for a in ["x", "y", "z"] {
            push(
                format!("leg[{}].foot.{a}", i + 1),
                "m",
                format!("Contact point (lowest wheel-rim point) of the {} leg, {a}, world", LEG[i]),
            );
        }
        for a in ["x", "y", "z"] {
            push(
                format!("leg[{}].contact.f{a}", i + 1),
                "N",
                format!("Ground force on the {} wheel, {a}, world", LEG[i]),
            );
        }
    }
    for i in 0..3 {
        push(
            format!("leg[{}].contact.penetration", i + 1),
            "m",
            format!("Depth of the {} contact point below the ground (0 when above)", LEG[i]),
        );
        push(
            format!("leg[{}].contact.slip", i + 1),
            "m/s",
            format!("Horizontal speed of the {} contact point", LEG[i]),
        );
    }
    push("s12".into(), "m", "Distance between the contact points of the rear and left feet".into());
    push("s13".into(), "m", "Distance between the contact points of the rear and right feet".into());
    for a in ["x", "y", "z"] {
        push(format!("com.{a}"), "m", format!("Centre of mass of the whole robot, {a}, world"));
    }
    push("energy.kinetic".into(), "J", "Kinetic energy of the whole robot".into());
    push("energy.potential".into(), "J", "Gravitational potential energy (zero at z = 0)".into());
    push("energy.contact".into(), "J", "Energy stored in the ground springs, sum of k z^2 / 2".into());
    push("power.actuators".into(), "W", "Sum of tau * qd over the nine joints".into());
    push("power.contact".into(), "W", "Sum of F . v over the contact points".into());
    push("work.actuators".into(), "J", "Time integral of power.actuators since the start".into());
    push("work.contact".into(), "J", "Time integral of power.contact since the start".into());
    push("gait.phase".into(), "1", "Fraction of the current walking cycle (0 after the last cycle)".into());
    t.push(OutputInfo {
        name: "gait.swing_leg".into(),
        unit: "",
        description: "Leg in swing in the plan (1 rear, 2 left, 3 right; 0 when all stand)".into(),
        kind: OutputKind::Integer,
    });
    for i in 0..3 {
        t.push(OutputInfo {
            name: format!("leg[{}].contact.active", i + 1),
            unit: "",
            description: format!("The {} wheel touches the ground", LEG[i]),
            kind: OutputKind::Boolean,
        });
    }
    t
}

/// Values in the order of [`output_table`] (without `time`).
pub fn compute(state: &State, pres: &Prescribed, d: &DynamicsResult, out: &mut Vec<f64>) {
    out.clear();
    for i in 0..3 {
        for j in 0..3 {
            let l = &pres.legs[i];
            out.extend_from_slice(&[l.q[j], l.qd[j], l.qdd[j], d.tau[i][j]]);
        }
    }
    let b = &state.base;
    let e = EulerZyx::from_quaternion(&b.rot);
    let rot = b.rot.to_rotation_matrix().into_inner();
    let v = rot * b.twist.v;
    let w = rot * b.twist.w;
    out.extend_from_slice(&[b.pos.x, b.pos.y, b.pos.z, e.roll, e.pitch, e.yaw, v.x, v.y, v.z, w.x, w.y, w.z]);
    for f in &d.feet {
        out.extend_from_slice(&[
            f.point.x,
            f.point.y,
            f.point.z,
            f.contact.force.x,
            f.contact.force.y,
            f.contact.force.z,
        ]);
    }
    for f in &d.feet {
        let pen = if f.contact.active { -f.contact.height } else { 0.0 };
        out.extend_from_slice(&[pen, crate::math::hypot(f.vel.x, f.vel.y)]);
    }
    out.push((d.feet[0].point - d.feet[1].point).norm());
    out.push((d.feet[0].point - d.feet[2].point).norm());
    let book = d.bookkeeping.expect("the outputs are evaluated with the bookkeeping");
    out.extend_from_slice(book.com.as_slice());
    out.extend_from_slice(&[
        book.kinetic_energy,
        book.potential_energy,
        d.contact_energy,
        d.power_actuators,
        d.power_contact,
    ]);
    out.extend_from_slice(&[state.work_actuators, state.work_contact, pres.plan.phase, pres.plan.swing_leg as f64]);
    for f in &d.feet {
        out.push(if f.contact.active { 1.0 } else { 0.0 });
    }
}
