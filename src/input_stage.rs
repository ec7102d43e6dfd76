//! The inverse-kinematics input stage: turns one of three sources into the prescribed joint
//! motion (q, qd, qdd of all nine joints) that drives the dynamics.
//!
//! - `Gait`: the built-in walking plan, through the closed-form IK.
//! - `PoseTargets`: body pose and foot positions from the host, each through a critically
//!   damped second-order filter (so that velocities and accelerations exist), then the IK.
//! - `JointAngles`: joint angles from the host, through the same filter.
//!
//! External targets are held constant between communication points (zero-order hold) and the
//! filter is solved in closed form, so the prescribed motion inside a step does not depend on
//! the integrator's sub-steps.

use crate::error::{Error, Result};
use crate::gait::{BodyMotion, Gait, GaitSample, PointMotion};
use crate::ik::{self, JointMotion};
use crate::model::Model;
use crate::orientation::EulerZyx;
use crate::params::{InputSource, KneeBranch};
use nalgebra::Vector3;

/// The prescribed motion at one instant, with the planned body pose it was computed for.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Prescribed {
    pub legs: [JointMotion; 3],
    pub plan: GaitSample,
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
        let ex = (-w * s).exp();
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

#[derive(Debug, Clone)]
pub enum InputStage {
    Gait(Gait),
    /// Channels: body x, y, z, roll, pitch, yaw, then feet 1..3 x, y, z (world contact points).
    PoseTargets(TargetFilter),
    /// Channels: leg 1 q1..q3, leg 2 q1..q3, leg 3 q1..q3.
    JointAngles(TargetFilter),
}

/// Joint motion of leg `i` that puts its wheel centre on `foot` (a planned contact point) while
/// the platform follows `body`.
pub fn leg_motion(model: &Model, i: usize, body: &BodyMotion, foot: &PointMotion, knee: KneeBranch, t: f64) -> Result<JointMotion> {
    leg_motion_in(model, i, &BodyFrame::new(body), foot, knee, t, true)
}

/// The platform's orientation and body rates of one plan sample: shared by the three legs'
/// inverse kinematics (each leg recomputing them was a third of the input stage).
struct BodyFrame<'a> {
    body: &'a BodyMotion,
    rt: nalgebra::Matrix3<f64>,
    w: Vector3<f64>,
    wd: Vector3<f64>,
    /// Level and not turning: platform axes are world axes, and the frame's rates vanish.
    level: bool,
}

impl<'a> BodyFrame<'a> {
    fn new(body: &'a BodyMotion) -> Self {
        // The built-in gait keeps the platform level: skip the five sines and cosines and the
        // rotation products, whose results would be the identity and zeros.
        let a = &body.angles;
        if a.yaw == 0.0 && a.pitch == 0.0 && a.roll == 0.0 && body.rates == Vector3::zeros() && body.accels == Vector3::zeros() {
            return BodyFrame { body, rt: nalgebra::Matrix3::identity(), w: Vector3::zeros(), wd: Vector3::zeros(), level: true };
        }
        let rot = body.angles.to_matrix();
        let (w, wd) = body.angles.body_rates(&body.rates, &body.accels);
        BodyFrame { body, rt: rot.transpose(), w, wd, level: false }
    }
}

fn leg_motion_in(model: &Model, i: usize, bf: &BodyFrame, foot: &PointMotion, knee: KneeBranch, t: f64, angles: bool) -> Result<JointMotion> {
    let leg = &model.legs[i];
    let (body, rt, w, wd) = (bf.body, &bf.rt, &bf.w, &bf.wd);
    let centre = foot.pos + Vector3::new(0.0, 0.0, model.params.wheel_radius);
    let d = centre - body.origin.pos;
    let dd = foot.vel - body.origin.vel;
    let ddd = foot.acc - body.origin.acc;
    // r = R^T d in platform axes; rdot and rddot follow from R' = R [w]x (for a level frame the
    // products with the identity and the zero rates give d and its derivatives back exactly).
    let (r, rd, rdd) = if bf.level {
        (d, dd, ddd)
    } else {
        let r = rt * d;
        let rd = rt * dd - w.cross(&r);
        (r, rd, rt * ddd - 2.0 * w.cross(&rd) - w.cross(&w.cross(&r)) - wd.cross(&r))
    };
    let pose = ik::solve_pose(leg, i + 1, &(r - leg.mount), knee, t, angles)?;
    ik::solve_rates(leg, i + 1, &pose, &rd, &rdd, t)
}

/// All three legs for one body motion.
fn legs_motion(model: &Model, body: &BodyMotion, feet: &[PointMotion; 3], knee: KneeBranch, t: f64, angles: bool) -> Result<[JointMotion; 3]> {
    let bf = BodyFrame::new(body);
    let mut legs = [JointMotion::default(); 3];
    for (i, leg) in legs.iter_mut().enumerate() {
        *leg = leg_motion_in(model, i, &bf, &feet[i], knee, t, angles)?;
    }
    Ok(legs)
}

impl InputStage {
    pub fn new(model: &Model, t0: f64) -> Result<Self> {
        let p = &model.params;
        let gait = Gait::new(model)?;
        let omega = 2.0 * std::f64::consts::PI * p.input.filter_frequency;
        Ok(match p.input.source {
            InputSource::Gait => InputStage::Gait(gait),
            InputSource::PoseTargets => InputStage::PoseTargets(TargetFilter::new(omega, t0, &default_pose_targets(&gait))),
            InputSource::JointAngles => {
                let s = gait.sample(0.0);
                let mut init = [0.0; JOINT_CHANNELS];
                for i in 0..3 {
                    let m = leg_motion(model, i, &s.body, &s.feet[i], p.gait.knee, 0.0)?;
                    init[3 * i..3 * i + 3].copy_from_slice(&m.q);
                }
                InputStage::JointAngles(TargetFilter::new(omega, t0, &init))
            }
        })
    }

    pub fn evaluate(&self, model: &Model, t: f64) -> Result<Prescribed> {
        self.evaluate_with(model, t, true)
    }

    /// As [`evaluate`](Self::evaluate) for a right-hand side: from the inverse kinematics only
    /// the joint angles' sines and cosines, rates and accelerations (`q` is NaN), which is all
    /// the dynamics reads.
    /// Only the legs are returned (the plan sample is for the outputs; copying it out was a
    /// tenth of this call).
    pub fn evaluate_rates(&self, model: &Model, t: f64) -> Result<[JointMotion; 3]> {
        if let InputStage::Gait(g) = self {
            let plan = g.sample(t);
            return legs_motion(model, &plan.body, &plan.feet, model.params.gait.knee, t, false);
        }
        self.evaluate_with(model, t, false).map(|p| p.legs)
    }

    fn evaluate_with(&self, model: &Model, t: f64, angles: bool) -> Result<Prescribed> {
        let knee = model.params.gait.knee;
        match self {
            InputStage::Gait(g) => {
                let plan = g.sample(t);
                let legs = legs_motion(model, &plan.body, &plan.feet, knee, t, angles)?;
                Ok(Prescribed { legs, plan })
            }
            InputStage::PoseTargets(f) => {
                let ch = |k: usize| f.eval(k, t);
                let v3 = |k: usize| {
                    let (a, b, c) = (ch(k), ch(k + 1), ch(k + 2));
                    PointMotion { pos: Vector3::new(a.0, b.0, c.0), vel: Vector3::new(a.1, b.1, c.1), acc: Vector3::new(a.2, b.2, c.2) }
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
                let legs = legs_motion(model, &body, &feet, knee, t, angles)?;
                Ok(Prescribed { legs, plan: GaitSample { body, feet, phase: 0.0, swing_leg: 0 } })
            }
            InputStage::JointAngles(f) => {
                let mut legs = [JointMotion::default(); 3];
                for (i, leg) in legs.iter_mut().enumerate() {
                    for j in 0..3 {
                        let (q, qd, qdd) = f.eval(3 * i + j, t);
                        leg.q[j] = q;
                        leg.qd[j] = qd;
                        leg.qdd[j] = qdd;
                    }
                }
                Ok(Prescribed { legs, plan: GaitSample::default() })
            }
        }
    }

    /// Sets external target channel `k` at time t (filter advanced to t first).
    pub fn set_target(&mut self, k: usize, value: f64, t: f64) -> Result<()> {
        let f = match self {
            InputStage::Gait(_) => return Ok(()),
            InputStage::PoseTargets(f) | InputStage::JointAngles(f) => f,
        };
        if !value.is_finite() {
            return Err(Error::InvalidInput { name: format!("target channel {k}"), value, rule: "must be finite".into() });
        }
        if k >= f.u.len() {
            return Err(Error::InvalidInput { name: format!("target channel {k}"), value, rule: format!("only {} channels", f.u.len()) });
        }
        f.advance(t);
        f.u[k] = value;
        Ok(())
    }

    pub fn filter(&self) -> Option<&TargetFilter> {
        match self {
            InputStage::Gait(_) => None,
            InputStage::PoseTargets(f) | InputStage::JointAngles(f) => Some(f),
        }
    }

    pub fn filter_mut(&mut self) -> Option<&mut TargetFilter> {
        match self {
            InputStage::Gait(_) => None,
            InputStage::PoseTargets(f) | InputStage::JointAngles(f) => Some(f),
        }
    }
}

/// Start values of the pose-target channels: the gait's initial stance.
pub fn default_pose_targets(gait: &Gait) -> [f64; POSE_CHANNELS] {
    let s = gait.sample(0.0);
    let b = s.body.origin.pos;
    let mut v = [0.0; POSE_CHANNELS];
    v[0..3].copy_from_slice(b.as_slice());
    for i in 0..3 {
        v[6 + 3 * i..9 + 3 * i].copy_from_slice(s.feet[i].pos.as_slice());
    }
    v
}
