//! Closed-form inverse kinematics of one leg, and the joint rates that make the prescribed
//! motion consistent to machine precision.
//!
//! With the paper's structure (joint 1 about the platform vertical, alpha_1 = 90 deg, joints 2
//! and 3 parallel) the wheel centre relative to the mount O_i0, in platform axes, is
//!   p = Rz(th1) (u, -e, 0) + (0, 0, d1 + rho_y),
//!   u = a1 + a2 cos th2 + a3 cos(th2 + th3),  rho_y = a2 sin th2 + a3 sin(th2 + th3),  e = d2 + d3,
//! with th_j = q_j + theta_offset_j. q1 follows from the foot's azimuth, then (th2, th3) from
//! the planar two-link problem. This is the paper's closed chain solved per leg: given the
//! platform pose and each foot's world position, every joint is determined.

use crate::error::{Error, Result};
use crate::model::LegModel;
use crate::params::KneeBranch;
use nalgebra::{Matrix3, Vector3};
use std::f64::consts::PI;

/// Joint angles, rates and accelerations of one leg.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct JointMotion {
    pub q: [f64; 3],
    pub qd: [f64; 3],
    pub qdd: [f64; 3],
    /// (sin, cos) of q[j] + theta_offset[j] when the IK has them already (the dynamics would
    /// otherwise compute the same nine sines and cosines again); None: computed from q.
    /// Whoever changes q must clear it.
    pub sin_cos: Option<[(f64, f64); 3]>,
}

fn wrap_pi(a: f64) -> f64 {
    // The IK's angles are within a turn or two of (-pi, pi]: a subtraction is exact enough and
    // a tenth of the cost of the floating-point remainder.
    if a > -PI && a <= PI {
        return a;
    }
    if a > PI && a <= 3.0 * PI {
        return a - 2.0 * PI;
    }
    if a > -3.0 * PI && a <= -PI {
        return a + 2.0 * PI;
    }
    let mut x = (a + PI).rem_euclid(2.0 * PI) - PI;
    if x <= -PI {
        x += 2.0 * PI;
    }
    x
}

/// Forward position of the wheel centre relative to the mount (platform axes).
pub fn forward(leg: &LegModel, q: &[f64; 3]) -> Vector3<f64> {
    let th: [f64; 3] = std::array::from_fn(|j| q[j] + leg.links[j].theta_offset);
    let [a1, a2, a3] = leg.a;
    let e = leg.d[1] + leg.d[2];
    let u = a1 + a2 * th[1].cos() + a3 * (th[1] + th[2]).cos();
    let rho_y = a2 * th[1].sin() + a3 * (th[1] + th[2]).sin();
    let (s1, c1) = th[0].sin_cos();
    Vector3::new(u * c1 + e * s1, u * s1 - e * c1, leg.d[0] + rho_y)
}

/// Sines and cosines of one leg's joint angles and the arm length u: computed once per
/// evaluation and shared by the Jacobian and its derivative (`solve_rates` needs both, and the
/// trigonometry was a tenth of every right-hand side).
struct LegTrig {
    s1: f64,
    c1: f64,
    s2: f64,
    c2: f64,
    s23: f64,
    c23: f64,
    /// Arm length u and its partials du/dth2, du/dth3 (J and Jdot both need them).
    u: f64,
    du2: f64,
    du3: f64,
    /// (sin, cos) of each th_j, handed on to the dynamics.
    each: [(f64, f64); 3],
}

impl LegTrig {
    fn new(leg: &LegModel, q: &[f64; 3]) -> Self {
        Self::from_sin_cos(leg, std::array::from_fn(|j| (q[j] + leg.links[j].theta_offset).sin_cos()))
    }

    fn from_sin_cos(leg: &LegModel, each: [(f64, f64); 3]) -> Self {
        let [(s1, c1), (s2, c2), (s3, c3)] = each;
        let (s23, c23) = (s2 * c3 + c2 * s3, c2 * c3 - s2 * s3);
        let [a1, a2, a3] = leg.a;
        let (u, du2, du3) = (a1 + a2 * c2 + a3 * c23, -(a2 * s2 + a3 * s23), -a3 * s23);
        LegTrig { s1, c1, s2, c2, s23, c23, u, du2, du3, each }
    }
}

/// Jacobian dp/dq and the velocity-product term (dJ/dt) qd, from the closed form above.
pub fn jacobian(leg: &LegModel, q: &[f64; 3], qd: &[f64; 3]) -> (Matrix3<f64>, Vector3<f64>) {
    let tr = LegTrig::new(leg, q);
    (jacobian_of(leg, &tr), jdot_qd_of(leg, &tr, qd))
}

fn jacobian_of(leg: &LegModel, tr: &LegTrig) -> Matrix3<f64> {
    let [_, a2, a3] = leg.a;
    let e = leg.d[1] + leg.d[2];
    let LegTrig { s1, c1, c2, c23, u, du2, du3, .. } = *tr;
    let dr2 = a2 * c2 + a3 * c23;
    let dr3 = a3 * c23;
    Matrix3::new(
        -u * s1 + e * c1, c1 * du2, c1 * du3, //
        u * c1 + e * s1, s1 * du2, s1 * du3, //
        0.0, dr2, dr3,
    )
}

fn jdot_qd_of(leg: &LegModel, tr: &LegTrig, qd: &[f64; 3]) -> Vector3<f64> {
    let [_, a2, a3] = leg.a;
    let e = leg.d[1] + leg.d[2];
    let LegTrig { s1, c1, s2, c2, s23, c23, u, du2, du3, .. } = *tr;
    let (w1, w2, w23) = (qd[0], qd[1], qd[1] + qd[2]);
    let udot = du2 * qd[1] + du3 * qd[2];
    let u_dd0 = -(a2 * c2 * w2 * w2 + a3 * c23 * w23 * w23);
    let r_dd0 = -(a2 * s2 * w2 * w2 + a3 * s23 * w23 * w23);
    Vector3::new(
        u_dd0 * c1 - 2.0 * udot * s1 * w1 - u * c1 * w1 * w1 - e * s1 * w1 * w1,
        u_dd0 * s1 + 2.0 * udot * c1 * w1 - u * s1 * w1 * w1 + e * c1 * w1 * w1,
        r_dd0,
    )
}

/// Joint angles for a wheel-centre target relative to the mount (platform axes), for the
/// foot in front of the joint-1 axis (u > 0; behind it is the same foot with q1 + pi). q1 is
/// returned in (-pi, pi] (continuous for any motion that keeps the leg within +-180 deg of its
/// mount azimuth, which walking always does); the error names the leg, the target and the reach.
pub fn solve_position(leg: &LegModel, leg_number: usize, target: &Vector3<f64>, knee: KneeBranch, time: f64) -> Result<[f64; 3]> {
    solve_pose(leg, leg_number, target, knee, time, true).map(|p| p.q)
}

/// A leg's joint angles with the sines and cosines of th_j = q_j + theta_offset_j, which the
/// closed form yields without trigonometry: each angle is the atan2 of a vector whose length
/// is known (|(X1, Y1)| = |p_xy|^2 and |(X2, Y2)| = dist^2 by the law of cosines), and
/// sin th3 = +-sqrt(1 - cos^2 th3). The nine sin_cos calls per right-hand side were a twelfth
/// of its time.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LegPose {
    pub q: [f64; 3],
    pub sin_cos: [(f64, f64); 3],
}

///
/// With `angles` false only the sines and cosines are computed and q is NaN: the right-hand
/// sides need no angle (the dynamics reads the sines and cosines), and the two atan2 and the
/// acos per leg were a tenth of the cycle's time.
pub fn solve_pose(leg: &LegModel, leg_number: usize, target: &Vector3<f64>, knee: KneeBranch, time: f64, angles: bool) -> Result<LegPose> {
    let [a1, a2, a3] = leg.a;
    let e = leg.d[1] + leg.d[2];
    let (reach_min, reach_max) = ((a2 - a3).abs(), a2 + a3);
    let unreachable = |distance: f64, reason: &'static str| Error::Unreachable {
        leg: leg_number,
        time,
        x: target.x + leg.mount.x,
        y: target.y + leg.mount.y,
        z: target.z + leg.mount.z,
        distance,
        reach_min,
        reach_max,
        reason,
    };
    if !target.iter().all(|v| v.is_finite()) {
        return Err(unreachable(f64::NAN, "target is not finite"));
    }
    let ph2 = target.x * target.x + target.y * target.y;
    if ph2 < e * e {
        return Err(unreachable(ph2.sqrt(), "target lies inside the lateral offset d2 + d3"));
    }
    let u = (ph2 - e * e).sqrt();
    // th1 = atan2(y, x) - atan2(-e, u) as one angle difference (both vectors have positive
    // length: |target| >= e and u >= 0).
    let (y1, x1) = (target.y * u + target.x * e, target.x * u - target.y * e);
    let th1 = if angles { y1.atan2(x1) } else { f64::NAN };
    let x = u - a1;
    let y = target.z - leg.d[0];
    let dist2 = x * x + y * y;
    let dist = dist2.sqrt();
    // Keep a hair away from the stretched and folded singularities, where qd would blow up.
    let cos3 = (dist2 - a2 * a2 - a3 * a3) / (2.0 * a2 * a3);
    if cos3 > 1.0 - 1e-12 {
        return Err(unreachable(dist, "beyond the stretched leg"));
    }
    if cos3 < -1.0 + 1e-12 {
        return Err(unreachable(dist, "inside the folded leg"));
    }
    let th3_mag = if angles { cos3.acos() } else { f64::NAN };
    let sin3_mag = (1.0 - cos3 * cos3).sqrt();
    let (th3, sin3) = match knee {
        KneeBranch::Up => (-th3_mag, -sin3_mag),
        KneeBranch::Down => (th3_mag, sin3_mag),
    };
    // th2 = atan2(y, x) - atan2(a3 sin th3, a2 + a3 cos th3), again as one difference.
    let (bs, bc) = (a3 * sin3, a2 + a3 * cos3);
    let (y2, x2) = (y * bc - x * bs, x * bc + y * bs);
    let th2 = if angles { y2.atan2(x2) } else { f64::NAN };
    let th = [th1, th2, th3];
    Ok(LegPose {
        q: if angles { std::array::from_fn(|j| wrap_pi(th[j] - leg.links[j].theta_offset)) } else { [f64::NAN; 3] },
        sin_cos: [(y1 / ph2, x1 / ph2), (y2 / dist2, x2 / dist2), (sin3, cos3)],
    })
}

/// Joint rates and accelerations from the wheel centre's velocity and acceleration relative
/// to the mount (platform axes): qd = J^-1 v, qdd = J^-1 (a - Jdot qd).
pub fn solve_rates(leg: &LegModel, leg_number: usize, pose: &LegPose, vel: &Vector3<f64>, acc: &Vector3<f64>, time: f64) -> Result<JointMotion> {
    let q = &pose.q;
    let tr = LegTrig::from_sin_cos(leg, pose.sin_cos);
    // The closed-form 3x3 inverse (cofactors) is a third of an LU with two solves; the IK
    // keeps away from the singular stretched and folded poses, so J is well conditioned.
    let singular = || Error::Integration { time, cause: format!("leg {leg_number}: singular leg Jacobian at q = {q:?}") };
    let j_inv = jacobian_of(leg, &tr).try_inverse().ok_or_else(singular)?;
    let qd_v = j_inv * vel;
    let qd = [qd_v.x, qd_v.y, qd_v.z];
    let jdot_qd = jdot_qd_of(leg, &tr, &qd);
    let qdd_v = j_inv * (acc - jdot_qd);
    Ok(JointMotion { q: *q, qd, qdd: [qdd_v.x, qdd_v.y, qdd_v.z], sin_cos: Some(tr.each) })
}
