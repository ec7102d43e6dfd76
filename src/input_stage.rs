//! The inverse-kinematics input stage: turns one of three sources into the prescribed joint
//! motion (q, qd, qdd of all nine joints) that drives the dynamics.
//!
//! - `Gait`: the built-in walking plan, through the closed-form IK.
//! - `PoseTargets`: body pose and foot positions from the host, each through a critically
//!   damped second-order filter (so that velocities and accelerations exist), then the IK.
//! - `JointAngles`: joint angles from the host, through the same filter.
//!
//! The wheels' spin (joint 4) comes from the scene's [`WheelPlan`] whatever the source: braked
//! by default, as the walk has them; the hook where a drive plan or a host's wheel speeds go.
//!
//! External targets are held constant between communication points (zero-order hold) and the
//! filter is solved in closed form, so the prescribed motion inside a step does not depend on
//! the integrator's sub-steps.

use crate::drive_plan::DrivePlan;
use crate::error::{Error, Result};
use crate::gait::{Gait, GaitSample};
use crate::ik::{Angles, JointMotion};
use crate::leg_motion::{BodyMotion, PointMotion, leg_motion, legs_motion};
use crate::leg_turn::LegTurn;
use crate::orientation::EulerZyx;
use crate::params::{InputSource, Mode};
use crate::scene::Scene;
pub use crate::wheel_plan::WheelPlan;
use nalgebra::Vector3;

/// The prescribed motion at one instant, with the planned body pose it was computed for.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Prescribed {
    pub legs: [JointMotion; 3],
    pub plan: GaitSample,
    /// The drive plan's platform speed (m/s) and yaw rate (rad/s): its kinematic, rolling
    /// prediction; 0 outside the driving mode.
    pub plan_speed: f64,
    pub plan_yaw_rate: f64,
    /// What the robot is doing ([`Stage`]), for the `mode.stage` output.
    pub stage: Stage,
}

/// What the robot is doing, as the `mode.stage` output numbers it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Stage {
    /// Walking, or standing in the walk's stance, or following host targets.
    #[default]
    Walking = 0,
    Driving = 1,
    /// A drive braking to rest before a walk.
    Braking = 2,
    /// The legs turning between the modes' postures at a standstill.
    Turning = 3,
}

/// Critically damped second-order filter x'' = w^2 (u - x) - 2 w x' on many channels, with its
/// state (x, x') at `t0` and the held input u.
#[derive(Debug, Clone, PartialEq)]
pub struct TargetFilter {
    pub omega: f64,
    pub t0: f64,
    pub x: Vec<f64>,
    pub xd: Vec<f64>,
    pub u: Vec<f64>,
}

impl TargetFilter {
    pub fn new(omega: f64, t0: f64, initial: &[f64]) -> Self {
        Self { omega, t0, x: initial.to_vec(), xd: vec![0.0; initial.len()], u: initial.to_vec() }
    }
    /// (x, x', x'') of channel k at time t >= t0, exact for the held input:
    /// e(s) = (e0 + (e0' + w e0) s) exp(-w s), e = x - u.
    #[inline]
    pub fn eval(&self, k: usize, t: f64) -> (f64, f64, f64) {
        let s = (t - self.t0).max(0.0);
        let w = self.omega;
        let e0 = self.x[k] - self.u[k];
        let b = self.xd[k] + w * e0;
        let ex = crate::math::exp(-w * s);
        let a = e0 + b * s;
        (self.u[k] + a * ex, (b - w * a) * ex, (-2.0 * w * b + w * w * a) * ex)
    }
    /// Moves the filter state to time t (the held input unchanged).
    pub fn advance(&mut self, t: f64) {
        if t <= self.t0 {
            return;
        }
        for k in 0..self.x.len() {
            let (x, xd, _) = self.eval(k, t);
            self.x[k] = x;
            self.xd[k] = xd;
        }
        self.t0 = t;
    }
}

/// Number of external channels per source.
pub const POSE_CHANNELS: usize = 15;
pub const JOINT_CHANNELS: usize = 9;
/// The drive targets: left and right wheel spin rates (rad/s), then left and right joint-1
/// angles (rad).
pub const DRIVE_CHANNELS: usize = 4;

// One per simulation, read on every right-hand side: the plan's few hundred bytes inline are
// cheaper than an indirection.
#[allow(clippy::large_enum_variant)]
#[derive(Debug, Clone)]
pub enum InputStage {
    Gait(Gait),
    /// Channels: body x, y, z, roll, pitch, yaw, then feet 1..3 x, y, z (world contact points).
    PoseTargets(TargetFilter),
    /// Channels: leg 1 q1..q3, leg 2 q1..q3, leg 3 q1..q3.
    JointAngles(TargetFilter),
    /// `mode = drive`: the built-in drive plan (a function of time; nothing comes in).
    Drive(DrivePlan),
    /// `mode = drive` with the host's drive targets ([`DRIVE_CHANNELS`]); the plan is kept for
    /// the ride posture's start pose.
    DriveTargets(TargetFilter, DrivePlan),
    /// Between the modes (a switch asked for by `input.mode`): the legs turned from one mode's
    /// posture to the other's at a standstill.
    Turn(LegTurn),
}

impl InputStage {
    pub fn new(scene: &Scene, t0: f64) -> Result<Self> {
        if scene.params.mode == Mode::Drive {
            return Self::with_gait(scene, t0, Gait::unplanned(scene)?);
        }
        Self::with_gait(scene, t0, Gait::new(scene)?)
    }

    /// As [`new`](Self::new), with the initial plan `gait` that [`Gait::new`] made for the same
    /// parameters (a caller's cache: planning is most of the cost of building a simulation).
    pub fn with_gait(scene: &Scene, t0: f64, gait: Gait) -> Result<Self> {
        let p = &scene.params;
        let omega = 2.0 * std::f64::consts::PI * p.input.filter_frequency;
        if p.mode == Mode::Drive {
            let plan = DrivePlan::new(p, &scene.model)?;
            if p.input.source == InputSource::DriveTargets {
                return Ok(InputStage::DriveTargets(TargetFilter::new(omega, t0, &plan.start_targets()), plan));
            }
            return Ok(InputStage::Drive(plan));
        }
        Ok(match p.input.source {
            InputSource::Gait => InputStage::Gait(gait),
            InputSource::PoseTargets => {
                InputStage::PoseTargets(TargetFilter::new(omega, t0, &default_pose_targets(&gait)))
            }
            // Refused by the parameters' rules outside the driving mode.
            InputSource::DriveTargets => unreachable!("drive targets outside mode = drive"),
            InputSource::JointAngles => {
                let s = gait.sample(0.0);
                let mut init = [0.0; JOINT_CHANNELS];
                for i in 0..3 {
                    let m = leg_motion(&scene.model, i, &s.body, &s.feet[i], p.gait.knee, 0.0)?;
                    init[3 * i..3 * i + 3].copy_from_slice(&m.angles());
                }
                InputStage::JointAngles(TargetFilter::new(omega, t0, &init))
            }
        })
    }

    pub fn evaluate(&self, scene: &Scene, t: f64) -> Result<Prescribed> {
        self.evaluate_with(scene, t, Angles::Computed)
    }

    /// As [`evaluate`](Self::evaluate) for a right-hand side: from the inverse kinematics only
    /// the joint angles' sines and cosines, rates and accelerations (`q` is None), which is all
    /// the dynamics reads.
    /// Only the legs are returned (the plan sample is for the outputs; copying it out was a
    /// tenth of this call).
    pub fn evaluate_rates(&self, scene: &Scene, t: f64) -> Result<[JointMotion; 3]> {
        let mut legs = if let InputStage::Gait(g) = self {
            let plan = g.sample(t);
            legs_motion(&scene.model, &plan.body, &plan.feet, scene.params.gait.knee, t, Angles::SinCosOnly)?
        } else {
            return Ok(self.evaluate_with(scene, t, Angles::SinCosOnly)?.legs);
        };
        scene.wheels.apply(t, &mut legs);
        Ok(legs)
    }

    /// The prescribed motion of every source, the wheels' plan applied to the legs as each
    /// source makes them: taking the whole sample out of its Result to apply it and putting it
    /// back in copied the sample twice per output point.
    fn evaluate_with(&self, scene: &Scene, t: f64, angles: Angles) -> Result<Prescribed> {
        let knee = scene.params.gait.knee;
        let wheels = |mut legs: [JointMotion; 3]| {
            scene.wheels.apply(t, &mut legs);
            legs
        };
        match self {
            InputStage::Gait(g) => {
                let plan = g.sample(t);
                let legs = legs_motion(&scene.model, &plan.body, &plan.feet, knee, t, angles)?;
                Ok(Prescribed { legs: wheels(legs), plan, ..Default::default() })
            }
            InputStage::PoseTargets(f) => {
                let ch = |k: usize| f.eval(k, t);
                let v3 = |k: usize| {
                    let (a, b, c) = (ch(k), ch(k + 1), ch(k + 2));
                    PointMotion {
                        pos: Vector3::new(a.0, b.0, c.0),
                        vel: Vector3::new(a.1, b.1, c.1),
                        acc: Vector3::new(a.2, b.2, c.2),
                    }
                };
                let o = v3(0);
                let (roll, pitch, yaw) = (ch(3), ch(4), ch(5));
                let body = BodyMotion {
                    origin: o,
                    angles: EulerZyx::new(yaw.0, pitch.0, roll.0),
                    rates: Vector3::new(yaw.1, pitch.1, roll.1),
                    accels: Vector3::new(yaw.2, pitch.2, roll.2),
                };
                let feet = [v3(6), v3(9), v3(12)];
                let legs = legs_motion(&scene.model, &body, &feet, knee, t, angles)?;
                Ok(Prescribed {
                    legs: wheels(legs),
                    plan: GaitSample { body, feet, phase: 0.0, swing_leg: 0 },
                    ..Default::default()
                })
            }
            InputStage::JointAngles(f) => {
                let mut legs = [JointMotion::default(); 3];
                for (i, leg) in legs.iter_mut().enumerate() {
                    let mut angles = [0.0; 3];
                    for j in 0..3 {
                        let (q, qd, qdd) = f.eval(3 * i + j, t);
                        angles[j] = q;
                        leg.qd[j] = qd;
                        leg.qdd[j] = qdd;
                    }
                    leg.q = Some(angles);
                }
                Ok(Prescribed { legs: wheels(legs), ..Default::default() })
            }
            InputStage::Drive(d) => {
                let sample = d.sample(t, angles == Angles::Computed)?;
                let (pos, yaw) = d.start_pose();
                let body = BodyMotion {
                    origin: PointMotion { pos, ..Default::default() },
                    angles: EulerZyx::new(yaw, 0.0, 0.0),
                    ..Default::default()
                };
                Ok(Prescribed {
                    legs: wheels(sample.legs),
                    plan: GaitSample { body, ..Default::default() },
                    plan_speed: sample.speed,
                    plan_yaw_rate: sample.yaw_rate,
                    stage: if d.stop_end().is_some() { Stage::Braking } else { Stage::Driving },
                })
            }
            InputStage::Turn(turn) => {
                let (pos, yaw) = turn.pose;
                let body = BodyMotion {
                    origin: PointMotion { pos, ..Default::default() },
                    angles: EulerZyx::new(yaw, 0.0, 0.0),
                    ..Default::default()
                };
                Ok(Prescribed {
                    legs: wheels(turn.sample(t)),
                    plan: GaitSample { body, ..Default::default() },
                    stage: Stage::Turning,
                    ..Default::default()
                })
            }
            InputStage::DriveTargets(f, d) => {
                let mut legs = d.ride_legs();
                for (k, i) in [1, 2].into_iter().enumerate() {
                    let (w, wd, _) = f.eval(k, t);
                    let (q, qd, qdd) = f.eval(2 + k, t);
                    let ride = legs[i].angles();
                    legs[i].q = Some([q, ride[1], ride[2]]);
                    legs[i].qd[0] = qd;
                    legs[i].qdd[0] = qdd;
                    // The spin angle integrates the rate: the travel log's, as for a free wheel.
                    legs[i].wheel = crate::ik::WheelMotion { q: 0.0, qd: w, qdd: wd };
                }
                let (pos, yaw) = d.start_pose();
                let body = BodyMotion {
                    origin: PointMotion { pos, ..Default::default() },
                    angles: EulerZyx::new(yaw, 0.0, 0.0),
                    ..Default::default()
                };
                Ok(Prescribed {
                    legs: wheels(legs),
                    plan: GaitSample { body, ..Default::default() },
                    stage: Stage::Driving,
                    ..Default::default()
                })
            }
        }
    }

    /// Sets external target channel `k` at time t (filter advanced to t first).
    pub fn set_target(&mut self, k: usize, value: f64, t: f64) -> Result<()> {
        let f = match self {
            InputStage::Gait(_) | InputStage::Drive(_) | InputStage::Turn(_) => return Ok(()),
            InputStage::PoseTargets(f) | InputStage::JointAngles(f) | InputStage::DriveTargets(f, _) => f,
        };
        if !value.is_finite() {
            return Err(Error::InvalidInput {
                name: format!("target channel {k}"),
                value,
                rule: "must be finite".into(),
            });
        }
        if k >= f.u.len() {
            return Err(Error::InvalidInput {
                name: format!("target channel {k}"),
                value,
                rule: format!("only {} channels", f.u.len()),
            });
        }
        f.advance(t);
        f.u[k] = value;
        Ok(())
    }

    /// The built-in gait's next replan time (where the integrator must stop), if any.
    pub fn next_replan(&self, scene: &Scene) -> Option<f64> {
        match self {
            InputStage::Gait(g) => g.next_replan(&scene.params),
            _ => None,
        }
    }

    pub fn filter(&self) -> Option<&TargetFilter> {
        match self {
            InputStage::Gait(_) | InputStage::Drive(_) | InputStage::Turn(_) => None,
            InputStage::PoseTargets(f) | InputStage::JointAngles(f) | InputStage::DriveTargets(f, _) => Some(f),
        }
    }

    pub fn filter_mut(&mut self) -> Option<&mut TargetFilter> {
        match self {
            InputStage::Gait(_) | InputStage::Drive(_) | InputStage::Turn(_) => None,
            InputStage::PoseTargets(f) | InputStage::JointAngles(f) | InputStage::DriveTargets(f, _) => Some(f),
        }
    }

    /// The built-in gait, whose plan is rebuilt at its replan times (part of the FMU state).
    pub fn gait(&self) -> Option<&Gait> {
        match self {
            InputStage::Gait(g) => Some(g),
            _ => None,
        }
    }

    pub fn gait_mut(&mut self) -> Option<&mut Gait> {
        match self {
            InputStage::Gait(g) => Some(g),
            _ => None,
        }
    }
}

/// Start values of the pose-target channels: the gait's initial stance.
pub fn default_pose_targets(gait: &Gait) -> [f64; POSE_CHANNELS] {
    pose_targets_of(&gait.sample(0.0))
}

/// The pose channels (platform origin, zero angles, the three contact points) of a sample.
pub fn pose_targets_of(s: &crate::gait::GaitSample) -> [f64; POSE_CHANNELS] {
    let b = s.body.origin.pos;
    let mut v = [0.0; POSE_CHANNELS];
    v[0..3].copy_from_slice(b.as_slice());
    for i in 0..3 {
        v[6 + 3 * i..9 + 3 * i].copy_from_slice(s.feet[i].pos.as_slice());
    }
    v
}
