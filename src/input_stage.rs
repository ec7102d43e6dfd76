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
use crate::lanes::L;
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
}

/// Joint motion of leg `i` that puts its wheel centre on `foot` (a planned contact point) while
/// the platform follows `body`.
pub fn leg_motion(
    model: &Model,
    i: usize,
    body: &BodyMotion,
    foot: &PointMotion,
    knee: KneeBranch,
    t: f64,
) -> Result<JointMotion> {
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
        if a.yaw == 0.0
            && a.pitch == 0.0
            && a.roll == 0.0
            && body.rates == Vector3::zeros()
            && body.accels == Vector3::zeros()
        {
            return BodyFrame {
                body,
                rt: nalgebra::Matrix3::identity(),
                w: Vector3::zeros(),
                wd: Vector3::zeros(),
                level: true,
            };
        }
        let rot = body.angles.to_matrix();
        let (w, wd) = body.angles.body_rates(&body.rates, &body.accels);
        BodyFrame { body, rt: rot.transpose(), w, wd, level: false }
    }
}

/// Leg i's wheel-centre target relative to its mount, with its velocity and acceleration, in
/// platform axes: the closed form's input.
fn leg_target(
    model: &Model,
    i: usize,
    bf: &BodyFrame,
    foot: &PointMotion,
) -> (Vector3<f64>, Vector3<f64>, Vector3<f64>) {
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
    (r - leg.mount, rd, rdd)
}

fn leg_motion_in(
    model: &Model,
    i: usize,
    bf: &BodyFrame,
    foot: &PointMotion,
    knee: KneeBranch,
    t: f64,
    angles: bool,
) -> Result<JointMotion> {
    let (target, rd, rdd) = leg_target(model, i, bf, foot);
    let pose = ik::solve_pose(&model.legs[i], i + 1, &target, knee, t, angles)?;
    ik::solve_rates(&model.legs[i], i + 1, &pose, &rd, &rdd, t)
}

/// All three legs leg by leg: the reference of [`legs_motion`], and the path whose errors name
/// the leg that failed.
fn legs_one_by_one(
    model: &Model,
    body: &BodyMotion,
    feet: &[PointMotion; 3],
    knee: KneeBranch,
    t: f64,
    angles: bool,
) -> Result<[JointMotion; 3]> {
    let bf = BodyFrame::new(body);
    let mut legs = [JointMotion::default(); 3];
    for (i, leg) in legs.iter_mut().enumerate() {
        *leg = leg_motion_in(model, i, &bf, &feet[i], knee, t, angles)?;
    }
    Ok(legs)
}

/// All three legs' joint motion (angles included) for a plan sample, on the configured knee
/// branch; a leg out of reach is a typed error naming it.
pub fn legs_for_plan(model: &Model, body: &BodyMotion, feet: &[PointMotion; 3], t: f64) -> Result<[JointMotion; 3]> {
    legs_motion(model, body, feet, model.params.gait.knee, t, true)
}

/// All three legs for one body motion: their closed forms side by side in SIMD lanes, the
/// same operations as leg by leg (so the same bits; a test checks it), then the angles leg by
/// leg when asked (a right-hand side needs only their sines and cosines). A leg that fails a reach check, or has a singular
/// Jacobian, sends the call to the leg-by-leg path, whose error names it.
fn legs_motion(
    model: &Model,
    body: &BodyMotion,
    feet: &[PointMotion; 3],
    knee: KneeBranch,
    t: f64,
    angles: bool,
) -> Result<[JointMotion; 3]> {
    let bf = BodyFrame::new(body);
    // By quantity (target, velocity, acceleration), component and leg.
    let mut by = [[[0.0; 3]; 3]; 3];
    let mut finite = true;
    for (i, foot) in feet.iter().enumerate() {
        let (r, rd, rdd) = leg_target(model, i, &bf, foot);
        finite &= r.iter().all(|v| v.is_finite());
        for c in 0..3 {
            (by[0][c][i], by[1][c][i], by[2][c][i]) = (r[c], rd[c], rdd[c]);
        }
    }
    let v3 = |k: usize| {
        let q = &by[k];
        [L::from_legs(|i| q[0][i]), L::from_legs(|i| q[1][i]), L::from_legs(|i| q[2][i])]
    };
    let c = &model.lanes.ik;
    let core = ik::PoseCore::new(c, v3(0), knee == KneeBranch::Up);
    let sc = core.sin_cos();
    let (qd, qdd, det) = ik::rates_core(c, sc, v3(1), v3(2));
    let (ph2, cos3, det, e) = (core.ph2.legs(), core.cos3.legs(), det.legs(), c.e.legs());
    let u = core.u.legs();
    let fails = |i: usize| ik::reach_fault(ph2[i], e[i], u[i], cos3[i]).is_some() || det[i] == 0.0;
    if !finite || (0..3).any(fails) {
        return legs_one_by_one(model, body, feet, knee, t, angles);
    }
    let (qd, qdd) = (qd.map(L::legs), qdd.map(L::legs));
    let sc = sc.map(|(s, c)| (s.legs(), c.legs()));
    let q: [[f64; 3]; 3] = if angles {
        let [y1, x1, y2, x2] = [core.y1, core.x1, core.y2, core.x2].map(L::legs);
        std::array::from_fn(|i| ik::joint_angles(&model.legs[i], y1[i], x1[i], y2[i], x2[i], cos3[i], knee))
    } else {
        [[f64::NAN; 3]; 3]
    };
    Ok(std::array::from_fn(|i| JointMotion {
        q: q[i],
        qd: qd.map(|x| x[i]),
        qdd: qdd.map(|x| x[i]),
        sin_cos: Some(sc.map(|(s, c)| (s[i], c[i]))),
    }))
}

impl InputStage {
    pub fn new(model: &Model, t0: f64) -> Result<Self> {
        Self::with_gait(model, t0, Gait::new(model)?)
    }

    /// As [`new`](Self::new), with the initial plan `gait` that [`Gait::new`] made for the same
    /// parameters (a caller's cache: planning is most of the cost of building a simulation).
    pub fn with_gait(model: &Model, t0: f64, gait: Gait) -> Result<Self> {
        let p = &model.params;
        let omega = 2.0 * std::f64::consts::PI * p.input.filter_frequency;
        Ok(match p.input.source {
            InputSource::Gait => InputStage::Gait(gait),
            InputSource::PoseTargets => {
                InputStage::PoseTargets(TargetFilter::new(omega, t0, &default_pose_targets(&gait)))
            }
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
    pub fn next_replan(&self, model: &Model) -> Option<f64> {
        match self {
            InputStage::Gait(g) => g.next_replan(&model.params),
            _ => None,
        }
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Params;

    use crate::test_support::uniform;

    fn bits(m: &JointMotion) -> Vec<u64> {
        let sc = m.sin_cos.expect("the IK hands on the sines and cosines");
        m.qd.iter().chain(&m.qdd).chain(sc.iter().flat_map(|(s, c)| [s, c])).map(|x| x.to_bits()).collect()
    }

    /// The three legs' IK in lanes reproduces the leg-by-leg IK to the bit, with and without angles: along the default
    /// gait every 5 ms (stance, swings, body shifts), and for random tilted, turning platforms
    /// with moving feet, on both knee branches. A leg out of reach gives the leg-by-leg error.
    #[test]
    fn the_lanes_ik_is_the_leg_by_leg_ik_to_the_bit() {
        let mut rnd = uniform(0x9e37_79b9_7f4a_7c15);
        let mut checked = 0;
        for knee in [KneeBranch::Up, KneeBranch::Down] {
            let mut p = Params::default();
            p.gait.knee = knee;
            let model = Model::new(&p).unwrap();
            let gait = crate::gait::OpenLoop::new(&model).unwrap();
            for k in 0..=920 {
                let t = k as f64 * 5e-3;
                let angles = k % 4 < 2;
                let mut s = gait.sample(t);
                if k % 2 == 1 {
                    let b = &mut s.body;
                    b.angles = EulerZyx::new(rnd() * 0.6, rnd() * 0.3, rnd() * 0.3);
                    b.rates = Vector3::new(rnd(), rnd(), rnd());
                    b.accels = Vector3::new(rnd(), rnd(), rnd()) * 10.0;
                    b.origin.vel += Vector3::new(rnd(), rnd(), rnd()) * 0.2;
                    for f in &mut s.feet {
                        f.pos += Vector3::new(rnd(), rnd(), rnd()) * 0.02;
                        f.vel = Vector3::new(rnd(), rnd(), rnd()) * 0.3;
                        f.acc = Vector3::new(rnd(), rnd(), rnd()) * 5.0;
                    }
                }
                let lanes = legs_motion(&model, &s.body, &s.feet, knee, t, angles);
                let one_by_one = legs_one_by_one(&model, &s.body, &s.feet, knee, t, angles);
                match (lanes, one_by_one) {
                    (Ok(a), Ok(b)) => {
                        for i in 0..3 {
                            assert_eq!(bits(&a[i]), bits(&b[i]), "t {t} leg {} knee {knee:?}", i + 1);
                            if angles {
                                assert_eq!(
                                    a[i].q.map(f64::to_bits),
                                    b[i].q.map(f64::to_bits),
                                    "t {t} leg {} angles",
                                    i + 1
                                );
                            } else {
                                assert!(a[i].q.iter().all(|q| q.is_nan()));
                            }
                        }
                        checked += 1;
                    }
                    (Err(a), Err(b)) => assert_eq!(a.to_string(), b.to_string()),
                    (a, b) => panic!("t {t}: lanes {a:?}, leg by leg {b:?}"),
                }
            }
            // Out of reach (on the joint-1 axis, beyond the stretched leg, inside the folded one)
            // or not finite: the same error, naming the leg.
            let cases: [(usize, Vector3<f64>, &str); 4] = [
                (0, Vector3::zeros(), "joint-1 axis"),
                (1, Vector3::new(0.0, 0.0, -1.0), "beyond the stretched leg"),
                (2, Vector3::zeros(), "inside the folded leg"),
                (0, Vector3::new(f64::NAN, 0.0, 0.0), "not finite"),
            ];
            for (leg, shift, reason) in cases {
                let mut s = gait.sample(1.0);
                if reason == "joint-1 axis" {
                    // The wheel centre straight below the mount (within the margin of its axis).
                    let lm = &model.legs[leg];
                    s.feet[leg].pos = s.body.origin.pos + lm.mount + Vector3::new(3e-7, 0.0, -0.15);
                } else if reason == "inside the folded leg" {
                    // The wheel centre on joint 2's axis (u = a1, height d1), the leg's
                    // azimuth kept: distance 0 from joint 2, inside the folded leg's reach.
                    let lm = &model.legs[leg];
                    let (t0, _, _) = leg_target(&model, leg, &BodyFrame::new(&s.body), &s.feet[leg]);
                    let e = lm.d[1] + lm.d[2];
                    let r = (lm.a[0] * lm.a[0] + e * e).sqrt();
                    let xy = Vector3::new(t0.x, t0.y, 0.0).normalize() * r;
                    let t = Vector3::new(xy.x, xy.y, lm.d[0]);
                    s.feet[leg].pos = s.body.origin.pos + lm.mount + t - Vector3::new(0.0, 0.0, p.wheel_radius);
                } else {
                    s.feet[leg].pos += shift;
                }
                let (a, b) = (
                    legs_motion(&model, &s.body, &s.feet, knee, 1.0, false),
                    legs_one_by_one(&model, &s.body, &s.feet, knee, 1.0, false),
                );
                let (a, b) = (a.expect_err(reason).to_string(), b.expect_err(reason).to_string());
                assert_eq!(a, b);
                assert!(a.contains(&format!("leg {}", leg + 1)) && a.contains(reason), "{reason}: {a}");
            }
        }
        assert!(checked > 2 * 900, "{checked} of {} samples in reach", 2 * 921);
    }
}
