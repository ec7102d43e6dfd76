//! What one run is made of: the robot ([`Model`]), the ground under it ([`Ground`]) and the
//! run's settings ([`Params`]: the gait, the input stage, the integrator), built together from
//! one validated parameter set. The planner and the integrator read a `Scene`; the dynamics
//! read only its model and ground, which is what lets a new ground law, a terrain or a fourth
//! joint land in one place each.

use crate::error::Result;
use crate::ground::{Feet, Ground};
use crate::model::Model;
use crate::params::Params;
use crate::wheel_plan::WheelPlan;

#[derive(Debug, Clone)]
pub struct Scene {
    pub model: Model,
    pub ground: Ground,
    pub params: Params,
    /// How the run's trajectory meets the contact law ([`Feet::for_trajectory`]), chosen once.
    pub trajectory_feet: Feet,
    /// The wheels' spin (joint 4): braked unless a caller sets a plan (kept by a retune).
    pub wheels: WheelPlan,
}

impl Scene {
    /// Validates `params` and builds the robot and the ground from them.
    pub fn new(params: &Params) -> Result<Scene> {
        let model = Model::new(params)?;
        Ok(Scene::with_model(model, params))
    }

    /// The scene of new parameters for the same run: the robot is kept when `params` leave it
    /// as it is (a study's or an FMU's change of the ground or the gait), rebuilt otherwise.
    pub fn retuned(&self, params: &Params) -> Result<Scene> {
        if same_robot(&self.params, params) {
            params.validate()?;
            Ok(Scene { wheels: self.wheels, ..Scene::with_model(self.model.clone(), params) })
        } else {
            Ok(Scene { wheels: self.wheels, ..Scene::new(params)? })
        }
    }

    /// The scene of the same run in the other mode (a switch between walking and driving): the
    /// parameters validated again under that mode's rules (a drive needs valid `driving.*`),
    /// the rear wheel's free rolling set for it, the robot kept.
    pub fn in_mode(&self, mode: crate::params::Mode) -> Result<Scene> {
        let params = Params { mode, ..self.params };
        params.validate()?;
        Ok(Scene { wheels: self.wheels, ..Scene::with_model(self.model.clone(), &params) })
    }

    fn with_model(model: Model, params: &Params) -> Scene {
        Scene {
            model,
            ground: Ground::with_terrain(&params.contact, &params.terrain).with_free_rolling(free_rolling(params)),
            params: *params,
            trajectory_feet: Feet::for_trajectory(&params.solver),
            wheels: WheelPlan::Braked,
        }
    }
}

impl Scene {
    /// Which wheels' spin angles the travel log integrates: the freely rolling ones (their
    /// rate comes from the ground) and, with drive targets, the driven ones (their rate comes
    /// from the host, through the filter, which gives no angle).
    pub fn logged_spins(&self) -> [bool; 3] {
        let mut s = self.ground.free_rolling();
        if self.params.input.source == crate::params::InputSource::DriveTargets {
            s[1] = true;
            s[2] = true;
        }
        s
    }
}

/// Which wheels roll freely: the rear one while driving, unless `driving.rear_wheel = braked`.
fn free_rolling(p: &Params) -> [bool; 3] {
    let rear = p.mode == crate::params::Mode::Drive && p.driving.rear_wheel == crate::params::RearWheel::Free;
    [rear, false, false]
}

/// Whether two parameter sets build the same [`Model`]: the parameters it is built from are
/// gravity, the platform, the legs and the wheel. Conservative: a NaN makes it false.
fn same_robot(a: &Params, b: &Params) -> bool {
    a.gravity == b.gravity
        && a.platform == b.platform
        && a.leg == b.leg
        && a.wheel_radius == b.wheel_radius
        && a.wheel == b.wheel
}

/// `Scene` is constants only (like [`Model`]), so one can serve many threads.
const _: () = {
    const fn constants_only<T: Sync>() {}
    constants_only::<Scene>()
};
