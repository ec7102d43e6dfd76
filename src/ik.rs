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
//!
//! The closed form's arithmetic ([`PoseCore`], [`rates_core`]) is written once, over
//! [`crate::lanes::Arith`]: `f64` for one leg, and [`crate::lanes::L`] for the three legs side by
//! side (the right-hand sides' input stage). Both do the same IEEE operations in the same order,
//! so the two agree to the bit.

use crate::error::{Error, Result};
use crate::lanes::Arith;
use crate::math;
use crate::model::{LegConsts, LegModel};
use crate::params::KneeBranch;
use nalgebra::Vector3;
use std::f64::consts::PI;

/// What the inverse kinematics computes of the joint angles: a right-hand side needs only their
/// sines and cosines (the two atan2 and the acos per leg were a tenth of a cycle's time).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Angles {
    Computed,
    SinCosOnly,
}

/// Joint angles, rates and accelerations of one leg. At least one of `q` and `sin_cos` is
/// there: the dynamics reads the sines and cosines, from `q` when the IK did not hand them on.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct JointMotion {
    /// The angles; None where only their sines and cosines were computed (a right-hand side's
    /// IK: the two atan2 and the acos per leg were a tenth of the cycle's time, for angles the
    /// dynamics does not read).
    pub q: Option<[f64; 3]>,
    pub qd: [f64; 3],
    pub qdd: [f64; 3],
    /// (sin, cos) of `q[j] + theta_offset[j]` when the IK has them already (the dynamics would
    /// otherwise compute the same nine sines and cosines again); None: computed from q.
    /// Whoever changes q must clear it.
    pub sin_cos: Option<[(f64, f64); 3]>,
    /// Joint 4, the wheel's spin about its axle (motion-driven like joints 1-3).
    pub wheel: WheelMotion,
}

/// The prescribed motion of a wheel about its axle (joint 4): angle, rate and acceleration
/// relative to link 3. The default is braked, at angle 0.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct WheelMotion {
    pub q: f64,
    pub qd: f64,
    pub qdd: f64,
}

impl WheelMotion {
    /// Braked at the angle `q`: no spin rate and no spin acceleration.
    pub fn braked(q: f64) -> Self {
        WheelMotion { q, qd: 0.0, qdd: 0.0 }
    }

    /// Whether the wheel turns relative to link 3 or accelerates so (else the sweep skips the
    /// spin's terms, and a braked wheel is the rigid link 3 to the bit).
    pub fn moves(&self) -> bool {
        self.qd != 0.0 || self.qdd != 0.0
    }
}

impl Default for JointMotion {
    /// At rest at the zero angles.
    fn default() -> Self {
        JointMotion { q: Some([0.0; 3]), qd: [0.0; 3], qdd: [0.0; 3], sin_cos: None, wheel: WheelMotion::default() }
    }
}

impl JointMotion {
    /// The angles of a motion the IK computed them for (every path but a right-hand side's).
    pub fn angles(&self) -> [f64; 3] {
        self.q.expect("joint angles asked of a right-hand side's IK, which computes only their sines and cosines")
    }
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
    let u = a1 + a2 * math::cos(th[1]) + a3 * math::cos(th[1] + th[2]);
    let rho_y = a2 * math::sin(th[1]) + a3 * math::sin(th[1] + th[2]);
    let (s1, c1) = math::sin_cos(th[0]);
    Vector3::new(u * c1 + e * s1, u * s1 - e * c1, leg.d[0] + rho_y)
}

/// The closed form's values for one wheel-centre target t (relative to the mount, platform
/// axes), before any check: the checks read `ph2` and `cos3` (with NaN where a square root
/// had a negative argument, which the checks then reject).
#[derive(Debug, Clone, Copy)]
pub struct PoseCore<T> {
    /// |t_xy|^2.
    pub ph2: T,
    /// The arm's length in the joint-2 plane, sqrt(|t_xy|^2 - e^2).
    pub u: T,
    /// (x1, y1) = |t_xy|^2 (cos th1, sin th1).
    pub y1: T,
    pub x1: T,
    /// The planar two-link problem: target (x, y), squared distance, cos th3, sin th3, and
    /// (x2, y2) = dist2 (cos th2, sin th2).
    pub x: T,
    pub y: T,
    pub dist2: T,
    pub cos3: T,
    pub sin3: T,
    pub y2: T,
    pub x2: T,
}

impl<T: Arith> PoseCore<T> {
    /// th1 = atan2(y, x) - atan2(-e, u) and th2 = atan2(y, x) - atan2(a3 sin th3, a2 + a3 cos th3),
    /// each as one angle difference; sin th3 = +-sqrt(1 - cos^2 th3) by the knee branch.
    #[inline(always)]
    pub fn new(c: &LegConsts<T>, t: [T; 3], knee_up: bool) -> Self {
        let [a1, a2, a3] = c.a;
        let e = c.e;
        let ph2 = t[0] * t[0] + t[1] * t[1];
        let u = (ph2 - e * e).sqrt();
        let (y1, x1) = (t[1] * u + t[0] * e, t[0] * u - t[1] * e);
        let x = u - a1;
        let y = t[2] - c.d1;
        let dist2 = x * x + y * y;
        let cos3 = (dist2 - a2 * a2 - a3 * a3) / (T::splat(2.0) * a2 * a3);
        let mag = (T::splat(1.0) - cos3 * cos3).sqrt();
        let sin3 = if knee_up { -mag } else { mag };
        let (bs, bc) = (a3 * sin3, a2 + a3 * cos3);
        let (y2, x2) = (y * bc - x * bs, x * bc + y * bs);
        PoseCore { ph2, u, y1, x1, x, y, dist2, cos3, sin3, y2, x2 }
    }

    /// (sin, cos) of th1, th2, th3.
    #[inline(always)]
    pub fn sin_cos(&self) -> [(T, T); 3] {
        [(self.y1 / self.ph2, self.x1 / self.ph2), (self.y2 / self.dist2, self.x2 / self.dist2), (self.sin3, self.cos3)]
    }
}

/// Joint rates and accelerations from the joint angles' sines and cosines and the wheel
/// centre's velocity and acceleration relative to the mount (platform axes):
/// qd = J^-1 v, qdd = J^-1 (a - Jdot qd), with J^-1 = adj(J) / det J written out (J's row 3
/// starts with 0: joint 1 turns about the platform vertical). Returns (qd, qdd, det J).
#[inline(always)]
pub fn rates_core<T: Arith>(c: &LegConsts<T>, sc: [(T, T); 3], vel: [T; 3], acc: [T; 3]) -> ([T; 3], [T; 3], T) {
    let [a1, a2, a3] = c.a;
    let e = c.e;
    let [(s1, c1), (s2, c2), (s3, c3)] = sc;
    let (s23, c23) = (s2 * c3 + c2 * s3, c2 * c3 - s2 * s3);
    // Arm length u and its partials du/dth2, du/dth3.
    let (u, du2, du3) = (a1 + a2 * c2 + a3 * c23, -(a2 * s2 + a3 * s23), -(a3 * s23));
    let (m11, m12, m13) = (-(u * s1) + e * c1, c1 * du2, c1 * du3);
    let (m21, m22, m23) = (u * c1 + e * s1, s1 * du2, s1 * du3);
    let (m32, m33) = (a2 * c2 + a3 * c23, a3 * c23);
    let (k11, k12, k13) = (m22 * m33 - m23 * m32, -(m21 * m33), m21 * m32);
    let (k21, k22, k23) = (-(m12 * m33 - m13 * m32), m11 * m33, -(m11 * m32));
    let (k31, k32, k33) = (m12 * m23 - m13 * m22, -(m11 * m23 - m13 * m21), m11 * m22 - m12 * m21);
    let det = m11 * k11 + m12 * k12 + m13 * k13;
    let inv = T::splat(1.0) / det;
    let solve = |b: [T; 3]| {
        [
            (k11 * b[0] + k21 * b[1] + k31 * b[2]) * inv,
            (k12 * b[0] + k22 * b[1] + k32 * b[2]) * inv,
            (k13 * b[0] + k23 * b[1] + k33 * b[2]) * inv,
        ]
    };
    let qd = solve(vel);
    // (dJ/dt) qd: the second derivative of the closed form at zero joint acceleration.
    let (w1, w2, w23) = (qd[0], qd[1], qd[1] + qd[2]);
    let udot = du2 * qd[1] + du3 * qd[2];
    let u_dd0 = -(a2 * c2 * w2 * w2 + a3 * c23 * w23 * w23);
    let r_dd0 = -(a2 * s2 * w2 * w2 + a3 * s23 * w23 * w23);
    let two = T::splat(2.0);
    let jdot_qd = [
        u_dd0 * c1 - two * udot * s1 * w1 - u * c1 * w1 * w1 - e * s1 * w1 * w1,
        u_dd0 * s1 + two * udot * c1 * w1 - u * s1 * w1 * w1 + e * c1 * w1 * w1,
        r_dd0,
    ];
    let qdd = solve([acc[0] - jdot_qd[0], acc[1] - jdot_qd[1], acc[2] - jdot_qd[2]]);
    (qd, qdd, det)
}

/// Joint angles for a wheel-centre target relative to the mount (platform axes), for the
/// foot in front of the joint-1 axis (u > 0; behind it is the same foot with q1 + pi). q1 is
/// returned in (-pi, pi] (continuous for any motion that keeps the leg within +-180 deg of its
/// mount azimuth, which walking always does); the error names the leg, the target and the reach.
pub fn solve_position(
    leg: &LegModel,
    leg_number: usize,
    target: &Vector3<f64>,
    knee: KneeBranch,
    time: f64,
) -> Result<[f64; 3]> {
    solve_pose(leg, leg_number, target, knee, time, Angles::Computed).map(|p| p.q.expect("asked for the angles"))
}

/// A leg's joint angles with the sines and cosines of th_j = q_j + theta_offset_j, which the
/// closed form yields without trigonometry: each angle is the atan2 of a vector whose length
/// is known (|(X1, Y1)| = |p_xy|^2 and |(X2, Y2)| = dist^2 by the law of cosines), and
/// sin th3 = +-sqrt(1 - cos^2 th3). The nine sin_cos calls per right-hand side were a twelfth
/// of its time.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LegPose {
    /// None when the angles were not asked for.
    pub q: Option<[f64; 3]>,
    pub sin_cos: [(f64, f64); 3],
}

/// A leg's [`LegPose`] for a wheel-centre target relative to the mount (platform axes), after
/// the reach checks of [`check_pose`].
/// With [`Angles::SinCosOnly`] only the sines and cosines are computed and q is None: the right-hand
/// sides need no angle (the dynamics reads the sines and cosines), and the two atan2 and the
/// acos per leg were a tenth of the cycle's time.
pub fn solve_pose(
    leg: &LegModel,
    leg_number: usize,
    target: &Vector3<f64>,
    knee: KneeBranch,
    time: f64,
    angles: Angles,
) -> Result<LegPose> {
    let c = LegConsts::of(std::slice::from_ref(leg));
    let core = PoseCore::new(&c, [target.x, target.y, target.z], knee == KneeBranch::Up);
    check_pose(leg, leg_number, target, time, &c, &core)?;
    Ok(LegPose {
        q: (angles == Angles::Computed).then(|| joint_angles(leg, core.y1, core.x1, core.y2, core.x2, core.cos3, knee)),
        sin_cos: core.sin_cos(),
    })
}

/// q_j = th_j - theta_offset_j from the closed form's vectors (x1, y1), (x2, y2) and cos th3.
pub fn joint_angles(leg: &LegModel, y1: f64, x1: f64, y2: f64, x2: f64, cos3: f64, knee: KneeBranch) -> [f64; 3] {
    let th3 = match knee {
        KneeBranch::Up => -math::acos(cos3),
        KneeBranch::Down => math::acos(cos3),
    };
    let th = [math::atan2(y1, x1), math::atan2(y2, x2), th3];
    std::array::from_fn(|j| wrap_pi(th[j] - leg.links[j].theta_offset))
}

/// Closest distance of the wheel centre's projection to the joint-1 axis (beyond the lateral
/// offset): on the axis q1 is undefined and qd1 = v / u grows without bound, so a pose target
/// there would end in a failed step that names no leg.
pub const AXIS_MARGIN: f64 = 1e-6;

/// Smallest |sin q3| (the knee's distance from the stretched or folded leg) the IK accepts:
/// det J is a2 a3 sin(q3) times the arm's distance from the joint-1 axis, so the Jacobian's
/// conditioning degrades as 1 / |sin q3|; below 1e-4 (0.006 degrees) the joint rates are 10^4
/// times the wheel's speed over the link length, and the pose is refused as a typed error
/// naming the leg instead of passing to the dynamics (the exact `det == 0` test let those by).
pub const KNEE_SIN_MIN: f64 = 1e-4;

/// The reach checks of [`solve_pose`] on the closed form's values: a target that is not
/// finite, inside the lateral offset, on the joint-1 axis, beyond the stretched or inside the
/// folded leg (a hair away from those two singularities, where qd would blow up) is the typed
/// error naming the leg.
pub fn check_pose(
    leg: &LegModel,
    leg_number: usize,
    target: &Vector3<f64>,
    time: f64,
    c: &LegConsts<f64>,
    core: &PoseCore<f64>,
) -> Result<()> {
    let [_, a2, a3] = leg.a;
    let (reach_min, reach_max) = ((a2 - a3).abs(), a2 + a3);
    let unreachable = |distance: Option<f64>, reason: &'static str| Error::Unreachable {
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
        return Err(unreachable(None, "target is not finite"));
    }
    match reach_fault(core.ph2, c.e, core.u, core.cos3) {
        Some(reason @ (Reach::InsideOffset | Reach::OnAxis)) => Err(unreachable(Some(core.ph2.sqrt()), reason.text())),
        Some(reason) => Err(unreachable(Some(core.dist2.sqrt()), reason.text())),
        None => Ok(()),
    }
}

/// Why a wheel-centre target is out of the closed form's reach.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Reach {
    InsideOffset,
    OnAxis,
    Stretched,
    Folded,
}

impl Reach {
    fn text(self) -> &'static str {
        match self {
            Reach::InsideOffset => "target lies inside the lateral offset d2 + d3",
            Reach::OnAxis => "target lies on the joint-1 axis, where q1 is undefined",
            Reach::Stretched => "beyond the stretched leg",
            Reach::Folded => "inside the folded leg",
        }
    }
}

/// The reach checks on one leg's closed-form values (|t_xy|^2, the lateral offset e, the arm
/// length u and cos th3), in the order [`check_pose`] reports them; the lanes path of the
/// input stage asks the same question of each leg.
pub fn reach_fault(ph2: f64, e: f64, u: f64, cos3: f64) -> Option<Reach> {
    if ph2 < e * e {
        Some(Reach::InsideOffset)
    } else if u < AXIS_MARGIN {
        Some(Reach::OnAxis)
    } else if cos3 > 1.0 - 0.5 * KNEE_SIN_MIN * KNEE_SIN_MIN {
        Some(Reach::Stretched)
    } else if cos3 < -1.0 + 0.5 * KNEE_SIN_MIN * KNEE_SIN_MIN {
        Some(Reach::Folded)
    } else {
        None
    }
}

/// Joint rates and accelerations from the wheel centre's velocity and acceleration relative
/// to the mount (platform axes): qd = J^-1 v, qdd = J^-1 (a - Jdot qd).
pub fn solve_rates(
    leg: &LegModel,
    leg_number: usize,
    pose: &LegPose,
    vel: &Vector3<f64>,
    acc: &Vector3<f64>,
    time: f64,
) -> Result<JointMotion> {
    let (qd, qdd, det) = rates_core(
        &LegConsts::of(std::slice::from_ref(leg)),
        pose.sin_cos,
        [vel.x, vel.y, vel.z],
        [acc.x, acc.y, acc.z],
    );
    // The IK keeps away from the singular stretched and folded poses, so J is well conditioned.
    if det == 0.0 {
        return Err(Error::Integration {
            time,
            cause: format!("leg {leg_number}: singular leg Jacobian at (sin, cos) of the joints {:?}", pose.sin_cos),
        });
    }
    Ok(JointMotion { q: pose.q, qd, qdd, sin_cos: Some(pose.sin_cos), wheel: WheelMotion::default() })
}
