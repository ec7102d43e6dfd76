//! The external targets of a run, in one channel list for every input source: pose targets
//! (platform origin and angles, three contact points), then joint angles. A host-facing
//! interface offers all of them whatever `input.source` is, so that its variables do not depend
//! on a parameter, and sets them here by their place in that list.
//!
//! And the targets a run starts at, without building the run: an FMU's start values of its
//! inputs are these, so that a run whose inputs a host never sets is the library's own run;
//! they are wanted when a host loads the FMU (its variable table), where planning the walk
//! (10 ms) would be wasted.

use super::Simulation;
use crate::error::Result;
use crate::input_stage::{DRIVE_CHANNELS, InputStage, JOINT_CHANNELS, POSE_CHANNELS, pose_targets_of};
use crate::params::Params;

/// Channels of the list: [`POSE_CHANNELS`] pose targets, then [`JOINT_CHANNELS`] joint angles
/// (leg 1 q1..q3, leg 2, leg 3), then the [`DRIVE_CHANNELS`] drive targets (left and right
/// wheel spin rates, left and right joint-1 angles; after the older ones, append-only).
pub const TARGET_CHANNELS: usize = POSE_CHANNELS + JOINT_CHANNELS + DRIVE_CHANNELS;

/// The external targets at t = 0 of a run of given parameters, in the channel order of
/// [`InputStage`](crate::input_stage::InputStage)'s target filters.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StartTargets {
    /// Platform origin, roll, pitch and yaw, then the three contact points (world).
    pub pose: [f64; POSE_CHANNELS],
    /// Each leg's joint angles for that pose; None where the leg cannot reach its start
    /// foothold or the parameters build no robot (the run itself then fails, naming why).
    pub joints: [Option<[f64; 3]>; 3],
    /// The drive targets: wheels at rest, the steered legs straight ahead (q1 = -azimuth).
    pub drive: [f64; DRIVE_CHANNELS],
}

impl StartTargets {
    /// As the channel list; a leg out of reach starts at 0 (the run itself then fails, naming
    /// the leg).
    pub fn channels(&self) -> [f64; TARGET_CHANNELS] {
        let mut out = [0.0; TARGET_CHANNELS];
        out[..POSE_CHANNELS].copy_from_slice(&self.pose);
        for (i, q) in self.joints.iter().enumerate() {
            if let Some(q) = q {
                out[POSE_CHANNELS + 3 * i..POSE_CHANNELS + 3 * i + 3].copy_from_slice(q);
            }
        }
        out[POSE_CHANNELS + JOINT_CHANNELS..].copy_from_slice(&self.drive);
        out
    }
}

impl Simulation {
    /// The gait's pose at t = 0 (the initial stance at rest) and the IK's joint angles there,
    /// to the bit what a run planned from `params` starts at (a test checks), without planning.
    pub fn start_targets(params: &Params) -> StartTargets {
        let s = crate::gait::Gait::initial_sample(params);
        let model = crate::model::Model::new(params).ok();
        let joints = std::array::from_fn(|i| {
            let model = model.as_ref()?;
            crate::leg_motion::leg_motion(model, i, &s.body, &s.feet[i], params.gait.knee, 0.0).ok().map(|m| m.angles())
        });
        let az = |i: usize| params.leg[i].link[0].dh.theta_offset;
        StartTargets { pose: pose_targets_of(&s), joints, drive: [0.0, 0.0, -az(1), -az(2)] }
    }

    /// Sets channel `k` of the list to `value` from the current time on (through the target
    /// filter); a channel this run's input source does not read is ignored.
    pub fn set_target(&mut self, k: usize, value: f64) -> Result<()> {
        let first = match self.input {
            InputStage::Gait(_) | InputStage::Drive(_) | InputStage::Turn(_) => return Ok(()),
            InputStage::PoseTargets(_) => 0,
            InputStage::JointAngles(_) => POSE_CHANNELS,
            InputStage::DriveTargets(..) => POSE_CHANNELS + JOINT_CHANNELS,
        };
        let n = self.input.filter().map_or(0, |f| f.u.len());
        if !(first..first + n).contains(&k) {
            return Ok(());
        }
        // The filter counts time from the start, as everything inside does.
        let t = self.state.time;
        self.input.set_target(k - first, value, t).map_err(|e| e.shifted(self.origin))
    }
}

#[cfg(test)]
mod tests {
    use super::TARGET_CHANNELS;
    use crate::Simulation;
    use crate::input_stage::{InputStage, POSE_CHANNELS, default_pose_targets};
    use crate::params::{InputSource, Params};
    use crate::scene::Scene;

    /// The start targets come from the initial pose without planning; they are the planned
    /// gait's own pose and the joint-angle source's own filter targets at t = 0, to the bit.
    #[test]
    fn start_targets_are_the_planned_gaits_pose_at_t0() {
        let mut p = Params::default();
        let gait = crate::gait::Gait::new(&Scene::new(&p).unwrap()).unwrap();
        let want_pose = default_pose_targets(&gait);
        p.input.source = InputSource::JointAngles;
        let stage = InputStage::new(&Scene::new(&p).unwrap(), 0.0).unwrap();
        let want_joints = &stage.filter().unwrap().u;
        let got = Simulation::start_targets(&Params::default());
        assert_eq!(got.pose.map(f64::to_bits), want_pose.map(f64::to_bits), "{got:?} vs {want_pose:?}");
        let joints: Vec<u64> = got.joints.iter().flat_map(|j| j.unwrap()).map(f64::to_bits).collect();
        assert_eq!(joints, want_joints.iter().map(|x| x.to_bits()).collect::<Vec<_>>(), "{got:?} vs {want_joints:?}");
    }

    /// Each source reads its own part of the list and ignores the rest: a pose target set on
    /// the joint-angle source (or the reverse) would otherwise move a joint (or the platform).
    #[test]
    fn each_source_takes_its_own_channels_of_the_list() {
        for (source, first) in [(InputSource::PoseTargets, 0), (InputSource::JointAngles, POSE_CHANNELS)] {
            let mut p = Params::default();
            p.input.source = source;
            let mut sim = Simulation::new(&p).unwrap();
            let before = sim.input.filter().unwrap().u.clone();
            for k in 0..TARGET_CHANNELS {
                sim.set_target(k, 0.125 + k as f64 * 1e-3).unwrap();
            }
            let u = &sim.input.filter().unwrap().u;
            assert_eq!(u.len(), before.len());
            for (j, x) in u.iter().enumerate() {
                assert_eq!(*x, 0.125 + (first + j) as f64 * 1e-3, "{source:?} channel {j}");
            }
        }
        let mut gait = Simulation::new(&Params::default()).unwrap();
        assert!(gait.set_target(0, f64::NAN).is_ok(), "the built-in gait reads no target");
    }
}
