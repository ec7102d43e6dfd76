//! The whole robot's inverse kinematics at one instant of a planned motion: the joint motion
//! of each leg that puts its wheel centre over a planned contact point while the platform
//! follows a planned pose, with the motion types it is written in. Separate from the gait and
//! from the input stage because both use it: the gait for the inverse dynamics of its plans
//! (balance, creep, rolling), the input stage for the prescribed motion that drives the
//! dynamics. Neither imports the other through it.

use crate::error::Result;
use crate::ik::{self, Angles, JointMotion};
use crate::lanes::L;
use crate::model::Model;
use crate::orientation::EulerZyx;
use crate::params::KneeBranch;
use crate::scene::Scene;
use nalgebra::Vector3;

/// Position, velocity and acceleration of a point (world axes).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct PointMotion {
    pub pos: Vector3<f64>,
    pub vel: Vector3<f64>,
    pub acc: Vector3<f64>,
}

impl std::ops::Add for PointMotion {
    type Output = PointMotion;
    fn add(self, o: PointMotion) -> PointMotion {
        PointMotion { pos: self.pos + o.pos, vel: self.vel + o.vel, acc: self.acc + o.acc }
    }
}
impl std::ops::Sub for PointMotion {
    type Output = PointMotion;
    fn sub(self, o: PointMotion) -> PointMotion {
        PointMotion { pos: self.pos - o.pos, vel: self.vel - o.vel, acc: self.acc - o.acc }
    }
}

impl PointMotion {
    pub(crate) fn rest(pos: Vector3<f64>) -> Self {
        PointMotion { pos, ..Default::default() }
    }
}

/// Planned platform pose and its first two derivatives.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct BodyMotion {
    pub origin: PointMotion,
    pub angles: EulerZyx,
    /// Euler-angle rates (yaw, pitch, roll) and their derivatives.
    pub rates: Vector3<f64>,
    pub accels: Vector3<f64>,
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
    leg_motion_in(model, i, &BodyFrame::new(body), foot, knee, t, Angles::Computed)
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
    let centre = foot.pos + Vector3::new(0.0, 0.0, model.wheel_radius);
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
    angles: Angles,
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
    angles: Angles,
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
pub fn legs_for_plan(scene: &Scene, body: &BodyMotion, feet: &[PointMotion; 3], t: f64) -> Result<[JointMotion; 3]> {
    legs_motion(&scene.model, body, feet, scene.params.gait.knee, t, Angles::Computed)
}

/// All three legs for one body motion: their closed forms side by side in SIMD lanes, the
/// same operations as leg by leg (so the same bits; a test checks it), then the angles leg by
/// leg when asked (a right-hand side needs only their sines and cosines). A leg that fails a reach check, or has a singular
/// Jacobian, sends the call to the leg-by-leg path, whose error names it.
pub(crate) fn legs_motion(
    model: &Model,
    body: &BodyMotion,
    feet: &[PointMotion; 3],
    knee: KneeBranch,
    t: f64,
    angles: Angles,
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
    let q: [Option<[f64; 3]>; 3] = if angles == Angles::Computed {
        let [y1, x1, y2, x2] = [core.y1, core.x1, core.y2, core.x2].map(L::legs);
        std::array::from_fn(|i| Some(ik::joint_angles(&model.legs[i], y1[i], x1[i], y2[i], x2[i], cos3[i], knee)))
    } else {
        [None; 3]
    };
    Ok(std::array::from_fn(|i| JointMotion {
        q: q[i],
        qd: qd.map(|x| x[i]),
        qdd: qdd.map(|x| x[i]),
        sin_cos: Some(sc.map(|(s, c)| (s[i], c[i]))),
        wheel: Default::default(),
    }))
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
            let scene = Scene::new(&p).unwrap();
            let model = &scene.model;
            let gait = crate::gait::OpenLoop::new(&scene).unwrap();
            for k in 0..=920 {
                let t = k as f64 * 5e-3;
                let angles = if k % 4 < 2 { Angles::Computed } else { Angles::SinCosOnly };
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
                let lanes = legs_motion(model, &s.body, &s.feet, knee, t, angles);
                let one_by_one = legs_one_by_one(model, &s.body, &s.feet, knee, t, angles);
                match (lanes, one_by_one) {
                    (Ok(a), Ok(b)) => {
                        for i in 0..3 {
                            assert_eq!(bits(&a[i]), bits(&b[i]), "t {t} leg {} knee {knee:?}", i + 1);
                            if angles == Angles::Computed {
                                assert_eq!(
                                    a[i].angles().map(f64::to_bits),
                                    b[i].angles().map(f64::to_bits),
                                    "t {t} leg {} angles",
                                    i + 1
                                );
                            } else {
                                assert!(a[i].q.is_none() && b[i].q.is_none());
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
                    let (t0, _, _) = leg_target(model, leg, &BodyFrame::new(&s.body), &s.feet[leg]);
                    let e = lm.d[1] + lm.d[2];
                    let r = (lm.a[0] * lm.a[0] + e * e).sqrt();
                    let xy = Vector3::new(t0.x, t0.y, 0.0).normalize() * r;
                    let t = Vector3::new(xy.x, xy.y, lm.d[0]);
                    s.feet[leg].pos = s.body.origin.pos + lm.mount + t - Vector3::new(0.0, 0.0, p.wheel_radius);
                } else {
                    s.feet[leg].pos += shift;
                }
                let (a, b) = (
                    legs_motion(model, &s.body, &s.feet, knee, 1.0, Angles::SinCosOnly),
                    legs_one_by_one(model, &s.body, &s.feet, knee, 1.0, Angles::SinCosOnly),
                );
                let (a, b) = (a.expect_err(reason).to_string(), b.expect_err(reason).to_string());
                assert_eq!(a, b);
                assert!(a.contains(&format!("leg {}", leg + 1)) && a.contains(reason), "{reason}: {a}");
            }
        }
        assert!(checked > 2 * 900, "{checked} of {} samples in reach", 2 * 921);
    }
}
