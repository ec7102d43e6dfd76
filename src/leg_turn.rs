//! The legs turned from one mode's posture to the other's at a standstill, wheels braked: the
//! joint motion between the end of a drive (legs steered, the left and right ones pointing
//! ahead) and the start of a walk (legs radial in the walk's stance), and back. Each joint
//! follows a quintic from the angle, rate and acceleration it had to the target at rest, so the
//! motion stays C2 across both ends. The feet stay on the ground: a steered leg's wheel, turned
//! about the joint-1 axis at a reach s, scrubs sideways (the ground's lateral law resists with
//! a torque about c2 s^2 qd1 on joint 1), which is why the turn's length comes from the
//! steering-rate limit `driving.steer_rate`.

use crate::gait::{Hermite, PointMotion};
use crate::ik::{JointMotion, WheelMotion};
use crate::params::Mode;
use nalgebra::Vector3;

/// The shortest turn, s: a posture change of a few milliradians still takes this long.
pub const MIN_TURN_TIME: f64 = 0.5;

#[derive(Debug, Clone, PartialEq)]
pub struct LegTurn {
    pub t0: f64,
    pub t1: f64,
    /// Per leg, joints 1..3 as the components of one quintic.
    joints: [Hermite; 3],
    target: [[f64; 3]; 3],
    /// The wheels' spin angles, held (braked) through the turn.
    pub spins: [f64; 3],
    /// The mode the turn leads into.
    pub to: Mode,
    /// The platform's pose where the turn began (for the plan outputs): origin and yaw.
    pub pose: (Vector3<f64>, f64),
}

impl LegTurn {
    /// The turn from the joint motion `from` at `t0` to the angles `target` at rest, as short as
    /// the rate limit `rate` (rad/s, on every joint) allows and at least [`MIN_TURN_TIME`]:
    /// a quintic from rest peaks at 15/8 of its mean rate.
    pub fn new(
        t0: f64,
        from: &[JointMotion; 3],
        target: [[f64; 3]; 3],
        rate: f64,
        spins: [f64; 3],
        to: Mode,
        pose: (Vector3<f64>, f64),
    ) -> LegTurn {
        let mut largest = 0.0f64;
        for i in 0..3 {
            let q = from[i].angles();
            for j in 0..3 {
                largest = largest.max((target[i][j] - q[j]).abs());
            }
        }
        let length = (1.875 * largest / rate).max(MIN_TURN_TIME);
        Self::with_length(t0, length, from, target, spins, to, pose)
    }

    fn with_length(
        t0: f64,
        length: f64,
        from: &[JointMotion; 3],
        target: [[f64; 3]; 3],
        spins: [f64; 3],
        to: Mode,
        pose: (Vector3<f64>, f64),
    ) -> LegTurn {
        let t1 = t0 + length;
        let joints = std::array::from_fn(|i| {
            let m = &from[i];
            let a = PointMotion { pos: Vector3::from(m.angles()), vel: Vector3::from(m.qd), acc: Vector3::from(m.qdd) };
            Hermite::new(t0, t1, &a, &PointMotion { pos: Vector3::from(target[i]), ..Default::default() })
        });
        LegTurn { t0, t1, joints, target, spins, to, pose }
    }

    /// The legs at t: the quintic inside the turn, the target at rest from its end on (exactly
    /// the target, which the next mode's plan starts from).
    pub fn sample(&self, t: f64) -> [JointMotion; 3] {
        std::array::from_fn(|i| {
            let wheel = WheelMotion::braked(self.spins[i]);
            if t >= self.t1 {
                return JointMotion { q: Some(self.target[i]), wheel, ..Default::default() };
            }
            let m = self.joints[i].eval(t.max(self.t0));
            JointMotion { q: Some(m.pos.into()), qd: m.vel.into(), qdd: m.acc.into(), sin_cos: None, wheel }
        })
    }

    /// As numbers, for the FMU state: t0, t1, the start motion (q, qd, qdd of 9 joints), the
    /// target angles, the spins, the mode led into, the pose.
    pub fn to_f64s(&self) -> Vec<f64> {
        let mut v = vec![self.t0, self.t1];
        for h in &self.joints {
            let a = h.eval(self.t0);
            v.extend(a.pos.iter().chain(a.vel.iter()).chain(a.acc.iter()));
        }
        v.extend(self.target.iter().flatten());
        v.extend_from_slice(&self.spins);
        v.push(self.to as u8 as f64);
        v.extend_from_slice(&[self.pose.0.x, self.pose.0.y, self.pose.0.z, self.pose.1]);
        v
    }

    pub fn from_f64s(v: &[f64]) -> Option<LegTurn> {
        if v.len() != 2 + 27 + 9 + 3 + 1 + 4 || !v.iter().all(|x| x.is_finite()) || v[1] <= v[0] {
            return None;
        }
        let from: [JointMotion; 3] = std::array::from_fn(|i| {
            let b = 2 + 9 * i;
            JointMotion {
                q: Some([v[b], v[b + 1], v[b + 2]]),
                qd: [v[b + 3], v[b + 4], v[b + 5]],
                qdd: [v[b + 6], v[b + 7], v[b + 8]],
                ..Default::default()
            }
        });
        let target = std::array::from_fn(|i| [v[29 + 3 * i], v[30 + 3 * i], v[31 + 3 * i]]);
        let spins = [v[38], v[39], v[40]];
        let to = *Mode::ALL.get(v[41] as usize).filter(|_| v[41].fract() == 0.0)?;
        let pose = (Vector3::new(v[42], v[43], v[44]), v[45]);
        Some(Self::with_length(v[0], v[1] - v[0], &from, target, spins, to, pose))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn start() -> [JointMotion; 3] {
        std::array::from_fn(|i| JointMotion {
            q: Some([-1.0 + i as f64, 0.4, -2.6]),
            qd: [0.1, 0.0, -0.05],
            qdd: [0.3, 0.0, 0.2],
            ..Default::default()
        })
    }

    #[test]
    fn the_turn_is_c2_at_both_ends_and_keeps_to_the_rate_limit() {
        let from = start();
        let target = [[0.0, 0.44, -2.64]; 3];
        let turn = LegTurn::new(1.0, &from, target, 0.5, [0.2, 0.0, -0.1], Mode::Walk, (Vector3::zeros(), 0.0));
        let a = turn.sample(1.0);
        for i in 0..3 {
            for j in 0..3 {
                assert!((a[i].angles()[j] - from[i].angles()[j]).abs() < 1e-14);
                assert!((a[i].qd[j] - from[i].qd[j]).abs() < 1e-12);
                assert!((a[i].qdd[j] - from[i].qdd[j]).abs() < 1e-10);
            }
        }
        let b = turn.sample(turn.t1 - 1e-9);
        let c = turn.sample(turn.t1);
        for i in 0..3 {
            assert_eq!(c[i].angles(), target[i]);
            for j in 0..3 {
                assert!((b[i].angles()[j] - target[i][j]).abs() < 1e-9);
                assert!(b[i].qd[j].abs() < 1e-7 && b[i].qdd[j].abs() < 1e-5);
            }
        }
        // The rate limit, on a turn from rest (a start at speed may exceed it a little).
        let rest = std::array::from_fn(|i| JointMotion { q: from[i].q, ..Default::default() });
        let calm = LegTurn::new(0.0, &rest, target, 0.5, [0.0; 3], Mode::Walk, (Vector3::zeros(), 0.0));
        let peak = (0..=1000)
            .map(|k| calm.sample(calm.t1 * k as f64 / 1000.0))
            .flat_map(|l| l.into_iter().flat_map(|m| m.qd))
            .fold(0.0f64, |a, x| a.max(x.abs()));
        assert!((peak - 0.5).abs() < 1e-3, "peak rate {peak}");
        assert_eq!(c[0].wheel.q, 0.2);
    }

    #[test]
    fn the_turn_survives_its_numbers() {
        let turn = LegTurn::new(
            1.0,
            &start(),
            [[0.0, 0.44, -2.64]; 3],
            0.5,
            [0.2, 0.0, -0.1],
            Mode::Drive,
            (Vector3::new(1.0, 2.0, 0.1), 0.3),
        );
        let back = LegTurn::from_f64s(&turn.to_f64s()).expect("restores");
        for t in [1.0, 1.7, 2.5, 9.0] {
            assert_eq!(back.sample(t), turn.sample(t));
        }
        assert_eq!(back.to, Mode::Drive);
    }
}
