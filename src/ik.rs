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
}

fn wrap_pi(a: f64) -> f64 {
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
}

impl LegTrig {
    fn new(leg: &LegModel, q: &[f64; 3]) -> Self {
        let th: [f64; 3] = std::array::from_fn(|j| q[j] + leg.links[j].theta_offset);
        let (s1, c1) = th[0].sin_cos();
        let (s2, c2) = th[1].sin_cos();
        let (s23, c23) = (th[1] + th[2]).sin_cos();
        LegTrig { s1, c1, s2, c2, s23, c23 }
    }
}

/// Jacobian dp/dq and the velocity-product term (dJ/dt) qd, from the closed form above.
pub fn jacobian(leg: &LegModel, q: &[f64; 3], qd: &[f64; 3]) -> (Matrix3<f64>, Vector3<f64>) {
    let tr = LegTrig::new(leg, q);
    (jacobian_of(leg, &tr), jdot_qd_of(leg, &tr, qd))
}

fn jacobian_of(leg: &LegModel, tr: &LegTrig) -> Matrix3<f64> {
    let [a1, a2, a3] = leg.a;
    let e = leg.d[1] + leg.d[2];
    let LegTrig { s1, c1, s2, c2, s23, c23 } = *tr;
    let u = a1 + a2 * c2 + a3 * c23;
    let du2 = -(a2 * s2 + a3 * s23);
    let du3 = -a3 * s23;
    let dr2 = a2 * c2 + a3 * c23;
    let dr3 = a3 * c23;
    Matrix3::new(
        -u * s1 + e * c1, c1 * du2, c1 * du3, //
        u * c1 + e * s1, s1 * du2, s1 * du3, //
        0.0, dr2, dr3,
    )
}

fn jdot_qd_of(leg: &LegModel, tr: &LegTrig, qd: &[f64; 3]) -> Vector3<f64> {
    let [a1, a2, a3] = leg.a;
    let e = leg.d[1] + leg.d[2];
    let LegTrig { s1, c1, s2, c2, s23, c23 } = *tr;
    let u = a1 + a2 * c2 + a3 * c23;
    let du2 = -(a2 * s2 + a3 * s23);
    let du3 = -a3 * s23;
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
    let th1 = target.y.atan2(target.x) - (-e).atan2(u);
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
    let th3_mag = cos3.acos();
    let th3 = match knee {
        KneeBranch::Up => -th3_mag,
        KneeBranch::Down => th3_mag,
    };
    let th2 = y.atan2(x) - (a3 * th3.sin()).atan2(a2 + a3 * th3.cos());
    let th = [th1, th2, th3];
    Ok(std::array::from_fn(|j| wrap_pi(th[j] - leg.links[j].theta_offset)))
}

/// Joint rates and accelerations from the wheel centre's velocity and acceleration relative
/// to the mount (platform axes): qd = J^-1 v, qdd = J^-1 (a - Jdot qd).
pub fn solve_rates(leg: &LegModel, leg_number: usize, q: &[f64; 3], vel: &Vector3<f64>, acc: &Vector3<f64>, time: f64) -> Result<JointMotion> {
    let tr = LegTrig::new(leg, q);
    let lu = jacobian_of(leg, &tr).lu();
    let singular = || Error::Integration { time, cause: format!("leg {leg_number}: singular leg Jacobian at q = {q:?}") };
    let qd_v = lu.solve(vel).ok_or_else(singular)?;
    let qd = [qd_v.x, qd_v.y, qd_v.z];
    let jdot_qd = jdot_qd_of(leg, &tr, &qd);
    let qdd_v = lu.solve(&(acc - jdot_qd)).ok_or_else(singular)?;
    Ok(JointMotion { q: *q, qd, qdd: [qdd_v.x, qdd_v.y, qdd_v.z] })
}
