//! The targets a run starts at, without building the run: an FMU's start values of its inputs
//! are these, so that a run whose inputs a host never sets is the library's own run; and they
//! are wanted when a host loads the FMU (its variable table), where planning the walk (10 ms)
//! would be wasted.

use super::Simulation;
use crate::input_stage::{POSE_CHANNELS, pose_targets_of};
use crate::params::Params;

/// The external targets at t = 0 of a run of given parameters, in the channel order of
/// [`InputStage`](crate::input_stage::InputStage)'s target filters.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StartTargets {
    /// Platform origin, roll, pitch and yaw, then the three contact points (world).
    pub pose: [f64; POSE_CHANNELS],
    /// Each leg's joint angles for that pose; None where the leg cannot reach its start
    /// foothold or the parameters build no robot (the run itself then fails, naming why).
    pub joints: [Option<[f64; 3]>; 3],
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
        StartTargets { pose: pose_targets_of(&s), joints }
    }
}

#[cfg(test)]
mod tests {
    use crate::Simulation;
    use crate::input_stage::{InputStage, default_pose_targets};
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
}
