//! The outputs of every step, under the structured names the CSV header and the FMU share.
//! [`output_table`] is the one list; [`compute`] fills the values in the same order.

use crate::dynamics::DynamicsResult;
use crate::input_stage::{JOINT_CHANNELS, POSE_CHANNELS, Prescribed};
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

/// Which input channels change an output at once, without passing through an integrated
/// state: the FMU's `<ModelStructure>` dependencies. Declared beside each output so that a
/// new or renamed output states its own, instead of being recognised by its name. The target
/// filter is second order, so a new target changes joint accelerations at once (and through
/// the floating-base dynamics every joint torque and the actuator power), while angles,
/// rates, the platform and the contacts only change after time passes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Feedthrough {
    /// No input: only the states and time.
    StatesOnly,
    /// Every input channel.
    AllInputs,
    /// The acceleration of joint `joint` of leg `leg` (both 0-based): the body-pose channels,
    /// that leg's foot target (both through the inverse kinematics) and that joint's target.
    JointAccel { leg: usize, joint: usize },
}

impl Feedthrough {
    /// The input channels it names, ascending, as indices into the instance's input array
    /// (the pose channels, body then feet as in [`crate::input_stage::pose_targets_of`],
    /// then the joint channels).
    pub fn channels(self) -> Vec<usize> {
        match self {
            Feedthrough::StatesOnly => Vec::new(),
            Feedthrough::AllInputs => (0..POSE_CHANNELS + JOINT_CHANNELS).collect(),
            Feedthrough::JointAccel { leg, joint } => {
                let mut c: Vec<usize> = (0..6).collect();
                c.extend(6 + 3 * leg..9 + 3 * leg);
                c.push(POSE_CHANNELS + 3 * leg + joint);
                c
            }
        }
    }
}

/// Name, unit, description, the kind of value and which inputs act on it at once.
#[derive(Debug, Clone, PartialEq)]
pub struct OutputInfo {
    pub name: String,
    pub unit: &'static str,
    pub description: String,
    pub kind: OutputKind,
    pub feedthrough: Feedthrough,
}

const LEG: [&str; 3] = ["rear", "left", "right"];
const JOINT: [&str; 3] = ["upper (joint 1, about the platform vertical)", "middle (joint 2)", "lower (joint 3)"];

pub fn output_table() -> Vec<OutputInfo> {
    use Feedthrough::{AllInputs, JointAccel, StatesOnly};
    let mut t = Vec::with_capacity(80);
    let mut push = |name: String, unit: &'static str, description: String, feedthrough: Feedthrough| {
        t.push(OutputInfo { name, unit, description, kind: OutputKind::Real, feedthrough })
    };
    for i in 0..3 {
        for j in 0..3 {
            let p = format!("leg[{}].joint[{}]", i + 1, j + 1);
            let w = format!("{} joint of the {} leg", JOINT[j], LEG[i]);
            push(format!("{p}.q"), "rad", format!("Angle of the {w} (continuous, not wrapped)"), StatesOnly);
            push(format!("{p}.qd"), "rad/s", format!("Angular velocity of the {w}"), StatesOnly);
            push(
                format!("{p}.qdd"),
                "rad/s2",
                format!("Angular acceleration of the {w}"),
                JointAccel { leg: i, joint: j },
            );
            push(
                format!("{p}.tau"),
                "N.m",
                format!("Load torque the actuator of the {w} must provide (eq. 6)"),
                AllInputs,
            );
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
        push(format!("body.{n}"), u, d.into(), StatesOnly);
    }
    for i in 0..3 {
        for a in ["x", "y", "z"] {
            push(
                format!("leg[{}].foot.{a}", i + 1),
                "m",
                format!("Contact point (lowest wheel-rim point) of the {} leg, {a}, world", LEG[i]),
                StatesOnly,
            );
        }
        for a in ["x", "y", "z"] {
            push(
                format!("leg[{}].contact.f{a}", i + 1),
                "N",
                format!("Ground force on the {} wheel, {a}, world", LEG[i]),
                StatesOnly,
            );
        }
    }
    for i in 0..3 {
        push(
            format!("leg[{}].contact.penetration", i + 1),
            "m",
            format!("Depth of the {} contact point below the ground (0 when above)", LEG[i]),
            StatesOnly,
        );
        push(
            format!("leg[{}].contact.slip", i + 1),
            "m/s",
            format!("Horizontal speed of the {} contact point", LEG[i]),
            StatesOnly,
        );
    }
    push("s12".into(), "m", "Distance between the contact points of the rear and left feet".into(), StatesOnly);
    push("s13".into(), "m", "Distance between the contact points of the rear and right feet".into(), StatesOnly);
    for a in ["x", "y", "z"] {
        push(format!("com.{a}"), "m", format!("Centre of mass of the whole robot, {a}, world"), StatesOnly);
    }
    push("energy.kinetic".into(), "J", "Kinetic energy of the whole robot".into(), StatesOnly);
    push("energy.potential".into(), "J", "Gravitational potential energy (zero at z = 0)".into(), StatesOnly);
    push("energy.contact".into(), "J", "Energy stored in the ground, the law's elastic potential summed over the feet (k z^2 / 2; Hunt-Crossley k delta^(n+1) / (n+1))".into(), StatesOnly);
    push("power.actuators".into(), "W", "Sum of tau * qd over the nine joints".into(), AllInputs);
    push("power.contact".into(), "W", "Sum of F . v over the contact points".into(), StatesOnly);
    push("work.actuators".into(), "J", "Time integral of power.actuators since the start".into(), StatesOnly);
    push("work.contact".into(), "J", "Time integral of power.contact since the start".into(), StatesOnly);
    push("gait.phase".into(), "1", "Fraction of the current walking cycle (0 after the last cycle)".into(), StatesOnly);
    t.push(OutputInfo {
        name: "gait.swing_leg".into(),
        unit: "",
        description: "Leg in swing in the plan (1 rear, 2 left, 3 right; 0 when all stand)".into(),
        kind: OutputKind::Integer,
        feedthrough: StatesOnly,
    });
    for i in 0..3 {
        t.push(OutputInfo {
            name: format!("leg[{}].contact.active", i + 1),
            unit: "",
            description: format!("The {} wheel touches the ground", LEG[i]),
            kind: OutputKind::Boolean,
            feedthrough: StatesOnly,
        });
    }
    t
}

/// Where [`compute`] puts the outputs that need the evaluation's bookkeeping (`com.x`, `com.y`,
/// `com.z`, `energy.kinetic`, `energy.potential`; a test checks the names). An FMU step leaves
/// them out until a host asks for one: a fifth of the outputs' sweep that a study, which reads
/// torques, forces and angles, never uses.
pub const BOOKKEEPING_OUTPUTS: std::ops::Range<usize> = 74..79;

/// The output values in the order of [`output_table`] (without `time`); without
/// `d.bookkeeping`, NaN at [`BOOKKEEPING_OUTPUTS`] (every other value has the same bits
/// either way).
pub fn compute(state: &State, pres: &Prescribed, d: &DynamicsResult, out: &mut Vec<f64>) {
    out.clear();
    for i in 0..3 {
        for j in 0..3 {
            let l = &pres.legs[i];
            out.extend_from_slice(&[l.angles()[j], l.qd[j], l.qdd[j], d.tau[i][j]]);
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
    match &d.bookkeeping {
        Some(book) => {
            out.extend_from_slice(book.com.as_slice());
            out.extend_from_slice(&[book.kinetic_energy, book.potential_energy]);
        }
        None => out.extend_from_slice(&[f64::NAN; 5]),
    }
    out.extend_from_slice(&[d.contact_energy, d.power_actuators, d.power_contact]);
    out.extend_from_slice(&[state.work_actuators, state.work_contact, pres.plan.phase, pres.plan.swing_leg as f64]);
    for f in &d.feet {
        out.push(if f.contact.active { 1.0 } else { 0.0 });
    }
}
