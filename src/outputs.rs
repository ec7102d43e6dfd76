//! The outputs of every step, under the structured names the CSV header and the FMU share.
//! [`table`] is the one list: each row declares its name, unit, description, kind, the inputs
//! that act on it at once, and its fill, given as an evaluation's or as the bookkeeping's
//! (which an FMU step leaves out until a host asks for one of those outputs).
//! [`output_table`] and [`compute`] both run through it, so a value's place is its row's by
//! construction.

use std::sync::OnceLock;

use nalgebra::Vector3;

use crate::dynamics::{Bookkeeping, DynamicsResult};
use crate::input_stage::{DRIVE_CHANNELS, JOINT_CHANNELS, POSE_CHANNELS, Prescribed};
use crate::orientation::EulerZyx;
mod drive_rows;
mod travel_rows;
use crate::simulation::drive_log::{JOINTS, Readout};
use crate::simulation::travel_log::TravelReadout;
use crate::state::State;
use drive_rows::drive_rows;
use travel_rows::travel_rows;

/// What the outputs read of the run besides one instant's state and evaluation: which wheels'
/// spin comes from the travel log (freely rolling ones, and the host-driven ones' angle), the robot's weight, the slip
/// ratio's floor, and the travel log's integrals at the output time.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Context {
    /// The wheels whose spin angle and rate come from the travel log ([`crate::scene::Scene::logged_spins`]).
    pub logged: [bool; 3],
    pub weight: f64,
    pub slip_eps: f64,
    pub travel: TravelReadout,
}

impl Context {
    pub fn new(scene: &crate::scene::Scene, travel: TravelReadout) -> Context {
        Context {
            logged: scene.logged_spins(),
            weight: scene.model.total_mass * scene.model.g,
            slip_eps: scene.params.driving.slip_eps,
            travel,
        }
    }
}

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
            Feedthrough::AllInputs => (0..POSE_CHANNELS + JOINT_CHANNELS + DRIVE_CHANNELS).collect(),
            Feedthrough::JointAccel { leg, joint } => {
                let mut c: Vec<usize> = (0..6).collect();
                c.extend(6 + 3 * leg..9 + 3 * leg);
                c.push(POSE_CHANNELS + 3 * leg + joint);
                // The steering angle of a steered leg (drive targets) acts on its joint 1.
                if joint == 0 && leg > 0 {
                    c.push(POSE_CHANNELS + JOINT_CHANNELS + 2 + (leg - 1));
                }
                c
            }
        }
    }
}
/// Name, unit, description, the kind of value, which inputs act on it at once, and whether it
/// needs the evaluation's bookkeeping.
#[derive(Debug, Clone, PartialEq)]
pub struct OutputInfo {
    pub name: String,
    pub unit: &'static str,
    pub description: String,
    pub kind: OutputKind,
    pub feedthrough: Feedthrough,
    /// Filled from the bookkeeping ([`needs_bookkeeping`]).
    pub bookkeeping: bool,
}

/// One row's declaration besides its fill. `name` and `description` are templates, `{i}` and
/// `{j}` the 1-based leg and joint of the row's place, `{leg}` and `{joint}` their names.
struct Row {
    name: &'static str,
    unit: &'static str,
    description: &'static str,
    kind: OutputKind,
    feedthrough: Feedthrough,
}

const fn real(name: &'static str, unit: &'static str, description: &'static str, feedthrough: Feedthrough) -> Row {
    Row { name, unit, description, kind: OutputKind::Real, feedthrough }
}

/// The leg and joint (0-based) a row is repeated for, `None` outside that repetition.
#[derive(Debug, Clone, Copy, Default)]
struct Place {
    leg: Option<usize>,
    joint: Option<usize>,
}

/// What the rows are filled from, with the platform's angles and world velocities worked out
/// once per call rather than once per row that reads them.
struct Sources<'a> {
    state: &'a State,
    /// The joints' drives, leg-major (joint j of leg i at 3 i + j).
    drives: &'a [Readout; JOINTS],
    pres: &'a Prescribed,
    d: &'a DynamicsResult,
    ctx: &'a Context,
    euler: EulerZyx,
    v: Vector3<f64>,
    w: Vector3<f64>,
    /// Each wheel's axes (e_long, e_lat), world ([`travel_rows::wheel_axes`]), once per call.
    axes: [(Vector3<f64>, Vector3<f64>); 3],
}

/// What a pass over [`table`] does with each row: [`output_table`] collects the declarations,
/// [`compute`] the values. The method a row is given to says what it needs: `evaluation` rows
/// are filled from the state, the prescribed motion and the evaluation without its bookkeeping;
/// `bookkeeping` rows from the bookkeeping (energies, centre of mass), a fifth of the outputs'
/// sweep that a study, which reads torques, forces and angles, never uses. Generic, so that in
/// `compute` every fill is inlined: a step pays no call per output.
trait Visit {
    fn evaluation(&mut self, place: Place, row: Row, fill: impl Fn(&Sources) -> f64);
    fn bookkeeping(&mut self, place: Place, row: Row, fill: impl Fn(&Bookkeeping) -> f64);
}

const LEG: [&str; 3] = ["rear", "left", "right"];
const JOINT: [&str; 3] = ["upper (joint 1, about the platform vertical)", "middle (joint 2)", "lower (joint 3)"];

/// Every output once, in the order of the CSV columns and the FMU's outputs.
fn table(v: &mut impl Visit) {
    use Feedthrough::{AllInputs, JointAccel, StatesOnly};
    for i in 0..3 {
        for j in 0..3 {
            let at = Place { leg: Some(i), joint: Some(j) };
            v.evaluation(
                at,
                real(
                    "leg[{i}].joint[{j}].q",
                    "rad",
                    "Angle of the {joint} joint of the {leg} leg (continuous, not wrapped)",
                    StatesOnly,
                ),
                |s| s.pres.legs[i].angles()[j],
            );
            v.evaluation(
                at,
                real(
                    "leg[{i}].joint[{j}].qd",
                    "rad/s",
                    "Angular velocity of the {joint} joint of the {leg} leg",
                    StatesOnly,
                ),
                |s| s.pres.legs[i].qd[j],
            );
            v.evaluation(
                at,
                real(
                    "leg[{i}].joint[{j}].qdd",
                    "rad/s2",
                    "Angular acceleration of the {joint} joint of the {leg} leg",
                    JointAccel { leg: i, joint: j },
                ),
                |s| s.pres.legs[i].qdd[j],
            );
            v.evaluation(
                at,
                real(
                    "leg[{i}].joint[{j}].tau",
                    "N.m",
                    "Load torque the actuator of the {joint} joint of the {leg} leg must provide (eq. 6)",
                    AllInputs,
                ),
                |s| s.d.tau[i][j],
            );
        }
    }
    let once = Place::default();
    v.evaluation(once, real("body.x", "m", "Platform origin x, world", StatesOnly), |s| s.state.base.pos.x);
    v.evaluation(once, real("body.y", "m", "Platform origin y, world", StatesOnly), |s| s.state.base.pos.y);
    v.evaluation(once, real("body.z", "m", "Platform origin z, world", StatesOnly), |s| s.state.base.pos.z);
    v.evaluation(once, real("body.roll", "rad", "Platform roll psi (Z-Y'-X'' Euler angles)", StatesOnly), |s| {
        s.euler.roll
    });
    v.evaluation(once, real("body.pitch", "rad", "Platform pitch theta (Z-Y'-X'' Euler angles)", StatesOnly), |s| {
        s.euler.pitch
    });
    v.evaluation(once, real("body.yaw", "rad", "Platform yaw phi (Z-Y'-X'' Euler angles)", StatesOnly), |s| {
        s.euler.yaw
    });
    v.evaluation(once, real("body.vx", "m/s", "Platform origin velocity x, world", StatesOnly), |s| s.v.x);
    v.evaluation(once, real("body.vy", "m/s", "Platform origin velocity y, world", StatesOnly), |s| s.v.y);
    v.evaluation(once, real("body.vz", "m/s", "Platform origin velocity z, world", StatesOnly), |s| s.v.z);
    v.evaluation(once, real("body.wx", "rad/s", "Platform angular velocity x, world", StatesOnly), |s| s.w.x);
    v.evaluation(once, real("body.wy", "rad/s", "Platform angular velocity y, world", StatesOnly), |s| s.w.y);
    v.evaluation(once, real("body.wz", "rad/s", "Platform angular velocity z, world", StatesOnly), |s| s.w.z);
    for i in 0..3 {
        let at = Place { leg: Some(i), joint: None };
        v.evaluation(
            at,
            real(
                "leg[{i}].foot.x",
                "m",
                "Contact point (lowest wheel-rim point) of the {leg} leg, x, world",
                StatesOnly,
            ),
            |s| s.d.feet[i].point.x,
        );
        v.evaluation(
            at,
            real(
                "leg[{i}].foot.y",
                "m",
                "Contact point (lowest wheel-rim point) of the {leg} leg, y, world",
                StatesOnly,
            ),
            |s| s.d.feet[i].point.y,
        );
        v.evaluation(
            at,
            real(
                "leg[{i}].foot.z",
                "m",
                "Contact point (lowest wheel-rim point) of the {leg} leg, z, world",
                StatesOnly,
            ),
            |s| s.d.feet[i].point.z,
        );
        v.evaluation(
            at,
            real("leg[{i}].contact.fx", "N", "Ground force on the {leg} wheel, x, world", StatesOnly),
            |s| s.d.feet[i].contact.force.x,
        );
        v.evaluation(
            at,
            real("leg[{i}].contact.fy", "N", "Ground force on the {leg} wheel, y, world", StatesOnly),
            |s| s.d.feet[i].contact.force.y,
        );
        v.evaluation(
            at,
            real("leg[{i}].contact.fz", "N", "Ground force on the {leg} wheel, z, world", StatesOnly),
            |s| s.d.feet[i].contact.force.z,
        );
    }
    for i in 0..3 {
        let at = Place { leg: Some(i), joint: None };
        v.evaluation(
            at,
            real(
                "leg[{i}].contact.penetration",
                "m",
                "Depth of the {leg} contact point below the ground (0 when above)",
                StatesOnly,
            ),
            |s| {
                let c = &s.d.feet[i].contact;
                if c.active { -c.height } else { 0.0 }
            },
        );
        v.evaluation(
            at,
            real("leg[{i}].contact.slip", "m/s", "Horizontal speed of the {leg} contact point", StatesOnly),
            |s| crate::math::hypot(s.d.feet[i].vel.x, s.d.feet[i].vel.y),
        );
    }
    v.evaluation(
        once,
        real("s12", "m", "Distance between the contact points of the rear and left feet", StatesOnly),
        |s| (s.d.feet[0].point - s.d.feet[1].point).norm(),
    );
    v.evaluation(
        once,
        real("s13", "m", "Distance between the contact points of the rear and right feet", StatesOnly),
        |s| (s.d.feet[0].point - s.d.feet[2].point).norm(),
    );
    v.bookkeeping(once, real("com.x", "m", "Centre of mass of the whole robot, x, world", StatesOnly), |b| b.com.x);
    v.bookkeeping(once, real("com.y", "m", "Centre of mass of the whole robot, y, world", StatesOnly), |b| b.com.y);
    v.bookkeeping(once, real("com.z", "m", "Centre of mass of the whole robot, z, world", StatesOnly), |b| b.com.z);
    v.bookkeeping(once, real("energy.kinetic", "J", "Kinetic energy of the whole robot", StatesOnly), |b| {
        b.kinetic_energy
    });
    v.bookkeeping(
        once,
        real("energy.potential", "J", "Gravitational potential energy (zero at z = 0)", StatesOnly),
        |b| b.potential_energy,
    );
    v.evaluation(
        once,
        real(
            "energy.contact",
            "J",
            "Energy stored in the ground, the law's elastic potential summed over the feet (k z^2 / 2; Hunt-Crossley k delta^(n+1) / (n+1))",
            StatesOnly,
        ),
        |s| s.d.contact_energy,
    );
    v.evaluation(
        once,
        real("power.actuators", "W", "Sum of tau * qd over the nine leg joints and the three wheels", AllInputs),
        |s| s.d.power_actuators,
    );
    v.evaluation(once, real("power.contact", "W", "Sum of F . v over the contact points", StatesOnly), |s| {
        s.d.power_contact
    });
    v.evaluation(
        once,
        real("work.actuators", "J", "Time integral of power.actuators since the start", StatesOnly),
        |s| s.state.work_actuators,
    );
    v.evaluation(once, real("work.contact", "J", "Time integral of power.contact since the start", StatesOnly), |s| {
        s.state.work_contact
    });
    v.evaluation(
        once,
        real("gait.phase", "1", "Fraction of the current walking cycle (0 after the last cycle)", StatesOnly),
        |s| s.pres.plan.phase,
    );
    let swing_leg = Row {
        name: "gait.swing_leg",
        unit: "",
        description: "Leg in swing in the plan (1 rear, 2 left, 3 right; 0 when all stand)",
        kind: OutputKind::Integer,
        feedthrough: StatesOnly,
    };
    v.evaluation(once, swing_leg, |s| s.pres.plan.swing_leg as f64);
    for i in 0..3 {
        let active = Row {
            name: "leg[{i}].contact.active",
            unit: "",
            description: "The {leg} wheel touches the ground",
            kind: OutputKind::Boolean,
            feedthrough: StatesOnly,
        };
        v.evaluation(
            Place { leg: Some(i), joint: None },
            active,
            |s| if s.d.feet[i].contact.active { 1.0 } else { 0.0 },
        );
    }
    // Joint 4, the wheels' spin (after the older outputs: the CSV's columns keep their places).
    for i in 0..3 {
        let at = Place { leg: Some(i), joint: None };
        v.evaluation(
            at,
            real(
                "leg[{i}].wheel.q",
                "rad",
                "Spin angle of the {leg} wheel about its axle relative to the lower link (joint 4; a freely rolling wheel's from its rolling)",
                StatesOnly,
            ),
            |s| if s.ctx.logged[i] { s.ctx.travel.angles[i] } else { s.pres.legs[i].wheel.q },
        );
        v.evaluation(
            at,
            real(
                "leg[{i}].wheel.qd",
                "rad/s",
                "Spin rate of the {leg} wheel relative to the lower link (0: braked; a freely rolling wheel's rolls it without slip)",
                StatesOnly,
            ),
            |s| if s.ctx.logged[i] { s.ctx.travel.rates[i] } else { s.pres.legs[i].wheel.qd },
        );
        v.evaluation(
            at,
            real(
                "leg[{i}].wheel.qdd",
                "rad/s2",
                "Spin acceleration of the {leg} wheel relative to the lower link",
                StatesOnly,
            ),
            |s| s.pres.legs[i].wheel.qdd,
        );
        v.evaluation(
            at,
            real(
                "leg[{i}].wheel.tau",
                "N.m",
                "Load torque about the axle of the {leg} wheel: the drive's torque, or the brake's while braked",
                AllInputs,
            ),
            |s| s.d.tau_wheel[i],
        );
    }
    // Last, so that the earlier outputs keep their value references (append-only).
    drive_rows(v);
    travel_rows(v);
}

/// A row's template with the indices of `place` written in (the placeholders: [`Row`]).
fn fill(template: &str, place: Place) -> String {
    let mut s = template.to_string();
    if let Some(i) = place.leg {
        s = s.replace("{i}", &(i + 1).to_string()).replace("{leg}", LEG[i]);
    }
    if let Some(j) = place.joint {
        s = s.replace("{j}", &(j + 1).to_string()).replace("{joint}", JOINT[j]);
    }
    s
}

/// [`table`]'s declarations.
struct Declarations(Vec<OutputInfo>);

impl Declarations {
    fn push(&mut self, place: Place, row: Row, bookkeeping: bool) {
        self.0.push(OutputInfo {
            name: fill(row.name, place),
            unit: row.unit,
            description: fill(row.description, place),
            kind: row.kind,
            feedthrough: row.feedthrough,
            bookkeeping,
        })
    }
}

impl Visit for Declarations {
    fn evaluation(&mut self, place: Place, row: Row, _: impl Fn(&Sources) -> f64) {
        self.push(place, row, false)
    }
    fn bookkeeping(&mut self, place: Place, row: Row, _: impl Fn(&Bookkeeping) -> f64) {
        self.push(place, row, true)
    }
}

pub fn output_table() -> Vec<OutputInfo> {
    let mut d = Declarations(Vec::with_capacity(160));
    table(&mut d);
    d.0
}

/// Whether output `k` (an index into [`output_table`]) is filled from the evaluation's
/// bookkeeping, which [`compute`] leaves out (NaN) when the evaluation went without it.
pub fn needs_bookkeeping(k: usize) -> bool {
    static NEEDS: OnceLock<Vec<bool>> = OnceLock::new();
    NEEDS.get_or_init(|| output_table().iter().map(|o| o.bookkeeping).collect()).get(k).copied().unwrap_or(false)
}

/// [`table`]'s values, written in place: the slots are [`COUNT`] long from the start, so a row
/// is a store at its own place (a push per value, with its capacity check and length update,
/// was a third of the outputs' table), and the values are summed as they are written, for the
/// finite check.
struct Values<'a> {
    sources: Sources<'a>,
    slots: &'a mut [Option<f64>; COUNT],
    next: usize,
    sum: f64,
}

impl Values<'_> {
    #[inline(always)]
    fn put(&mut self, value: Option<f64>) {
        if let Some(x) = value {
            self.sum += x;
        }
        self.slots[self.next] = value;
        self.next += 1;
    }
}

impl Visit for Values<'_> {
    #[inline(always)]
    fn evaluation(&mut self, _: Place, _: Row, fill: impl Fn(&Sources) -> f64) {
        let x = fill(&self.sources);
        self.put(Some(x))
    }
    #[inline(always)]
    fn bookkeeping(&mut self, _: Place, _: Row, fill: impl Fn(&Bookkeeping) -> f64) {
        let x = self.sources.d.bookkeeping.as_ref().map(fill);
        self.put(x)
    }
}

/// Which outputs an evaluation fills: all, or all but the bookkeeping's (energies, centre of
/// mass: a fifth of the sweep, which an FMU step leaves out until a host asks for one).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum OutputSet {
    All,
    WithoutBookkeeping,
}

/// The number of outputs, [`output_table`]'s length (without `time`): a constant, so that
/// [`compute`] writes each value at a place known when it is compiled. Only ever grows with
/// the table (append-only); a test holds the two equal.
pub const COUNT: usize = 212;

/// The output values in the order of [`output_table`] (without `time`), `out` made [`COUNT`]
/// long; without `d.bookkeeping`, None where [`needs_bookkeeping`] (every other value has the
/// same bits either way). Returns whether every value is finite, as the sum of the values
/// written (NaN or infinite if one is, so one branch per call instead of one per value): false
/// can also mean finite values past 1e300 whose sum overflowed, so a false is a reason to look
/// for the culprit, not a verdict.
pub fn compute(
    state: &State,
    pres: &Prescribed,
    d: &DynamicsResult,
    drives: &[Readout; JOINTS],
    ctx: &Context,
    out: &mut Vec<Option<f64>>,
) -> bool {
    let b = &state.base;
    let rot = b.rot.to_rotation_matrix().into_inner();
    let sources = Sources {
        state,
        drives,
        pres,
        d,
        ctx,
        // The matrix is the one EulerZyx::from_quaternion would build again.
        euler: EulerZyx::from_matrix(&rot),
        v: rot * b.twist.v,
        w: rot * b.twist.w,
        axes: std::array::from_fn(|i| travel_rows::wheel_axes(&d.feet[i], &rot.column(0).into())),
    };
    // Every slot is written below; after the first call this changes nothing.
    out.resize(COUNT, None);
    let Ok(slots) = <&mut [Option<f64>; COUNT]>::try_from(out.as_mut_slice()) else { unreachable!("resized to COUNT") };
    let mut values = Values { sources, slots, next: 0, sum: 0.0 };
    table(&mut values);
    debug_assert_eq!(values.next, COUNT, "outputs::COUNT is the table's length");
    values.sum.is_finite()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_template_is_filled_and_every_name_is_unique() {
        let t = output_table();
        for o in &t {
            assert!(
                !(o.name.contains(['{', '}']) || o.description.contains(['{', '}'])),
                "{}: {}",
                o.name,
                o.description
            );
        }
        let mut names: Vec<&str> = t.iter().map(|o| o.name.as_str()).collect();
        names.sort_unstable();
        names.dedup();
        assert_eq!(names.len(), t.len());
    }

    #[test]
    fn the_count_is_the_tables_length() {
        assert_eq!(output_table().len(), COUNT);
    }
}
