//! Switching between walking and driving at a communication point (`input.mode`), from the
//! robot's actual state. A switch, once begun, runs to its end:
//! - drive to walk: the drive brakes to rest over `driving.stop_time` (a quintic in the speed,
//!   from the speed, acceleration and jerk it had), the legs turn from the ride posture to the
//!   walk's start stance at the standstill ([`LegTurn`]: the steered wheels scrub, at most
//!   `driving.steer_rate`), and the walk is planned from the measured state, laid down where
//!   the platform stands and the way it heads ([`Placement`]), for its `gait.cycles` cycles;
//! - walk to drive: after the walk's last landing and its return over the feet (the end of
//!   its plan), the legs turn to the ride posture, the side legs yawed ahead, and the drive
//!   plan starts over from there (its speed ramp `driving.start` later), from the measured
//!   pose.
//!
//! Each boundary is a stop of the integrator, as a replan is ([`Simulation::next_switch`]):
//! the new stage's motion starts from the old one's joint motion at that instant (C2), and the
//! mode's own settings (the rear wheel's free rolling, the energy tolerance) change there,
//! with the robot at rest. Only the built-in plans switch (`input.source = gait`): a host that
//! drives the joints itself switches by what it sends.

use super::Simulation;
use crate::drive_plan::DrivePlan;
use crate::dynamics::{self, Options};
use crate::error::{Error, Result};
use crate::gait::{Gait, Measured, Placement};
use crate::input_stage::{InputStage, Prescribed};
use crate::leg_turn::LegTurn;
use crate::orientation::EulerZyx;
use crate::params::{InputSource, Mode};
use crate::scene::Scene;
use crate::state::State;

impl Simulation {
    /// The mode the robot is in (switching included: a turn of the legs counts as the mode it
    /// leads into once the drive has stopped).
    pub fn mode(&self) -> Mode {
        self.scene.params.mode
    }

    /// Asks for `mode` from the current time on (a communication point). A drive asked to walk
    /// starts braking now; a walk asked to drive switches when its plan ends (now, if it has).
    /// Refused, naming `input.mode`, when the run does not use the built-in plans or the
    /// other mode's parameters are not valid (the error names the parameter).
    pub fn request_mode(&mut self, mode: Mode) -> Result<()> {
        if mode == self.requested_mode {
            return Ok(());
        }
        if self.scene.params.input.source != InputSource::Gait {
            return Err(Error::param(
                "input.mode",
                mode as u8 as f64,
                format!(
                    "a switch of mode needs the built-in plans (input.source = gait), not {}",
                    crate::params::SOURCE_CHOICES[self.scene.params.input.source as usize]
                ),
            ));
        }
        self.scene.in_mode(mode).map_err(|e| e.shifted(self.origin))?;
        self.requested_mode = mode;
        let t = self.state.time;
        if let (InputStage::Drive(d), Mode::Walk) = (&mut self.input, mode) {
            d.stop_at(t, self.scene.params.driving.stop_time)?;
            self.forget_ahead();
        }
        if self.next_switch().is_some_and(|at| at <= t) {
            self.forget_ahead();
            let s = self.state;
            self.switch_at(&s)?;
        }
        Ok(())
    }

    /// The integrator's step beyond the current time followed the old plan: continue from now.
    fn forget_ahead(&mut self) {
        self.dense = None;
        self.drives.forget_after(self.state.time);
        self.travel.forget_after(self.state.time);
    }

    /// Where the integrator must stop next: a replan of the walk or a boundary of a switch.
    pub(super) fn next_stop(&self) -> Option<f64> {
        match (self.input.next_replan(&self.scene), self.next_switch()) {
            (Some(a), Some(b)) => Some(a.min(b)),
            (a, b) => a.or(b),
        }
    }

    /// The next boundary of a switch under way, if any (relative time).
    pub(super) fn next_switch(&self) -> Option<f64> {
        match &self.input {
            InputStage::Drive(d) => d.stop_end(),
            InputStage::Turn(turn) => Some(turn.t1),
            InputStage::Gait(g) if self.requested_mode == Mode::Drive => {
                g.next_replan(&self.scene.params).is_none().then(|| g.end_time().max(self.state.time))
            }
            _ => None,
        }
    }

    /// Crosses the boundary of the switch due at `s.time`.
    pub(super) fn switch_at(&mut self, s: &State) -> Result<()> {
        let t = s.time;
        let scene = self.scene.clone();
        let pres = self.input.evaluate(&scene, t)?;
        let spins = self.wheel_angles(s, &pres)?;
        let yaw = EulerZyx::from_quaternion(&s.base.rot).yaw;
        let pose = (s.base.pos, yaw);
        let rate = scene.params.driving.steer_rate;
        let next = match &self.input {
            // The stop is over: the legs turn to the walk's start stance, the rear wheel brakes.
            InputStage::Drive(_) => {
                let walk = scene.in_mode(Mode::Walk)?;
                let target = walk_stance(&walk)?;
                self.set_scene(walk);
                InputStage::Turn(LegTurn::new(t, &pres.legs, target, rate, spins, Mode::Walk, pose))
            }
            InputStage::Turn(turn) if turn.to == Mode::Walk => {
                let placement = Placement::new(t, s.base.pos.x, s.base.pos.y, yaw);
                let g = Gait::placed(&scene, placement, &measured(&scene, s, &pres), &s.base.rot)?;
                super::check_reach(&scene, &g, t)?;
                InputStage::Gait(g)
            }
            InputStage::Turn(_) => {
                let drive = scene.in_mode(Mode::Drive)?;
                let plan = DrivePlan::new(&drive.params, &drive.model)?.resumed(t, s.base.pos, yaw, spins);
                self.set_scene(drive);
                InputStage::Drive(plan)
            }
            // The walk is over and a drive asked for: the legs turn to the ride posture.
            InputStage::Gait(_) => {
                let drive = scene.in_mode(Mode::Drive)?;
                let plan = DrivePlan::new(&drive.params, &drive.model)?;
                let target = plan.ride_legs().map(|m| m.angles());
                InputStage::Turn(LegTurn::new(t, &pres.legs, target, rate, spins, Mode::Drive, pose))
            }
            _ => return Ok(()),
        };
        self.input = next;
        Ok(())
    }

    /// A new scene for the same run (the other mode's), with the integrator's settings for it.
    fn set_scene(&mut self, scene: Scene) {
        self.integrator.set_solver(&scene.params.run_solver());
        self.scene = std::sync::Arc::new(scene);
    }

    /// Each wheel's spin angle as the outputs give it at `s`: the travel log's for a logged
    /// wheel (a free or host-driven one), the plan's otherwise. A braked wheel is held there.
    fn wheel_angles(&self, s: &State, pres: &Prescribed) -> Result<[f64; 3]> {
        let scene = &self.scene;
        let spins = (scene.ground.free_rolling(), scene.logged_spins());
        let d = dynamics::evaluate(&scene.model, &scene.ground, &s.base, &pres.legs, &Options::OUTPUTS);
        let rates = super::travel_log::TravelRates::of(s, &d.feet, &pres.legs, spins, scene.model.wheel_radius);
        let travel = self.travel.at(s.time, &rates);
        Ok(std::array::from_fn(|i| if spins.1[i] { travel.angles[i] } else { pres.legs[i].wheel.q }))
    }
}

/// The walk's start stance as joint angles: what its plan starts from (the IK of its initial
/// pose, which the walk from the origin starts from too).
fn walk_stance(scene: &Scene) -> Result<[[f64; 3]; 3]> {
    let s = Gait::initial_sample(&scene.params);
    let legs = crate::leg_motion::legs_for_plan(scene, &s.body, &s.feet, 0.0)?;
    Ok(legs.map(|m| m.angles()))
}

/// The robot's state as a walk is planned from it: every foot's rim point and velocity and the
/// platform's motion, world axes.
fn measured(scene: &Scene, s: &State, pres: &Prescribed) -> Measured {
    let d = dynamics::evaluate(&scene.model, &scene.ground, &s.base, &pres.legs, &Options::OUTPUTS);
    let rot = s.base.rot;
    Measured {
        feet: d.feet.map(|f| f.point),
        feet_vel: d.feet.map(|f| f.vel),
        body: s.base.pos,
        body_vel: rot * s.base.twist.v,
        body_omega: rot * s.base.twist.w,
        body_tilt: rot.scaled_axis(),
        body_alpha: rot * d.base_acc.w,
    }
}
