//! The library facade: build from parameters, advance to a time, read the outputs.
//!
//! `Simulation` owns everything the next step depends on (model, input stage with its filter
//! state, state, integrator memory), so cloning it is a complete snapshot; the FMU's
//! get/set/serialize FMU state relies on that.

pub mod drive_log;
mod mode_switch;
mod plan_cache;
pub mod saved_checks;
mod saved_state;
mod targets;
mod terrain_start;
pub mod travel_log;
mod work;

pub use drive_log::DriveLog;
pub use plan_cache::PlanCache;
pub use saved_checks::{Implausible, time_tol};
pub use targets::{StartTargets, TARGET_CHANNELS};
pub use travel_log::TravelLog;
pub use work::KnownWork;

use crate::dynamics::{self, BaseState, DynamicsResult, Options};
use crate::error::{Error, Result};
use crate::input_stage::{InputStage, Prescribed};
use crate::integrator::{AnyIntegrator, DenseStep, EvaluationBudget, StartCache, System};
use crate::outputs;
pub use crate::outputs::OutputSet;
use crate::params::Params;
use crate::scene::Scene;
use crate::spatial::Motion;
use crate::state::State;
use nalgebra::{Matrix3, Vector3};

#[derive(Debug, Clone)]
pub struct Simulation {
    /// The robot, its ground and the run's settings. Shared by clones (a retune makes a new
    /// one): the FMI 3.0 FMU copies the simulation before every step to roll a discarded one
    /// back, and the scene was most of that copy.
    pub scene: std::sync::Arc<Scene>,
    pub input: InputStage,
    /// The state at the current time (interpolated when the integrator has stepped past it).
    pub state: State,
    pub integrator: AnyIntegrator,
    /// With dense output: the integrator's last step, which ends at or after `state.time`;
    /// the next step starts from its end, not from `state`.
    pub dense: Option<DenseAhead>,
    /// Diagnostics, off unless asked for ([`Simulation::trace_contacts`]): every change of a
    /// foot's contact branch between accepted integrator steps. Not part of the trajectory nor
    /// of the FMU state, and its evaluations are not counted as right-hand sides.
    pub contact_trace: Option<ContactTrace>,
    /// A cap on the integrators' evaluations of the dynamics, armed by the FMU for one
    /// fmi2DoStep; unlimited otherwise. Not a parameter and not part of the FMU state.
    pub budget: EvaluationBudget,
    /// The time the run started at. The walk, the integrator, the filter and the saved state
    /// count time from it (every time inside is relative), so that a run started at t0 is the
    /// run started at 0 shifted by t0, bit for bit where t0 + t is exact (a host may start an
    /// FMU at any time; the walk used to be planned in absolute time, and a start at 1 s began
    /// mid-step). [`time`](Self::time) and [`advance_to`](Self::advance_to) speak absolute time.
    pub origin: f64,
    /// The drives' RMS windows and latches over the accepted steps (empty without limits).
    pub drives: DriveLog,
    /// The path length and the free wheels' spin angles over the accepted steps.
    pub travel: TravelLog,
    /// The mode asked for (`mode`, then `input.mode`); the mode the robot is in is the scene's
    /// (`scene.params.mode`), which follows it through the switch ([`Simulation::request_mode`]).
    pub requested_mode: crate::params::Mode,
}

/// One change of a foot's branch of the contact law, seen at the end of an accepted step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactSwitch {
    pub time: f64,
    /// Leg 1..3.
    pub leg: usize,
    pub from: crate::ground::Branch,
    pub to: crate::ground::Branch,
    /// Rim point and its velocity (world) at the step's end.
    pub point: Vector3<f64>,
    pub vel: Vector3<f64>,
}

/// The switch log: each foot's branch after the last accepted step and every change so far.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct ContactTrace {
    pub modes: Option<[crate::ground::Branch; 3]>,
    pub switches: Vec<ContactSwitch>,
}

/// The integrator's own position when it has stepped past the current time.
#[derive(Debug, Clone)]
pub struct DenseAhead {
    pub step: DenseStep,
    /// F0, df/dt and J at `step.y1` (a pure function of it; not part of the FMU state).
    pub cache: Option<StartCache>,
}

/// Where a new simulation's initial gait comes from.
enum InitialGait {
    /// Planned from the parameters ([`Gait::new`](crate::gait::Gait::new)).
    Plan,
    /// An earlier build's plan for the same parameters.
    Given(Box<crate::gait::Gait>),
    /// None yet: a saved plan is about to replace it.
    Unplanned,
}

impl Simulation {
    /// Validates, builds the model and the input stage, checks that the initial gait plan is
    /// reachable up to its first replan (each replan checks its own plan), and puts the platform at its planned initial pose (settled on the ground when
    /// `solver.settle`).
    pub fn new(params: &Params) -> Result<Self> {
        Self::with_start_time(params, 0.0)
    }

    pub fn with_start_time(params: &Params, t0: f64) -> Result<Self> {
        Self::with_plan_check(params, t0, true)
    }

    /// As [`with_start_time`](Self::with_start_time); `check_plan = false` skips the
    /// reachability check of the initial gait plan, for a caller that has already checked the
    /// same plan ([`Params::same_gait_plan`]). A target out of reach is then found when the
    /// run gets there, as a typed error, instead of up front.
    pub fn with_plan_check(params: &Params, t0: f64, check_plan: bool) -> Result<Self> {
        Self::build(params, t0, check_plan, InitialGait::Plan)
    }

    /// As [`with_plan_check`](Self::with_plan_check) without the check, from the initial gait
    /// plan `gait` that an earlier build with the same parameters made (see
    /// [`Params::same_gait_plan`]; [`InputStage::gait`] of a fresh simulation gives it). The
    /// FMU keeps one, so that fmi2Reset followed by a new initialisation, or restoring an FMU
    /// state, does not plan the walk again (about 10 ms, a seventh of the default run).
    pub fn with_initial_gait(params: &Params, t0: f64, gait: crate::gait::Gait) -> Result<Self> {
        Self::build(params, t0, false, InitialGait::Given(Box::new(gait)))
    }

    /// A simulation of `params` to put a saved run into ([`read_saved`](Self::read_saved)
    /// replaces its state, integrator step, filter and gait plan): the gait is
    /// [`Gait::unplanned`](crate::gait::Gait::unplanned), since the saved plan replaces the
    /// initial one anyway, and planning it was most of the cost of restoring an FMU state.
    pub fn for_saved_run(params: &Params, t0: f64) -> Result<Self> {
        Self::build(params, t0, false, InitialGait::Unplanned)
    }

    fn build(params: &Params, origin: f64, check_plan: bool, gait: InitialGait) -> Result<Self> {
        if !origin.is_finite() {
            return Err(Error::Integration { time: origin, cause: "the start time is not finite".into() });
        }
        Self::build_from_zero(params, origin, check_plan, gait).map_err(|e| e.shifted(origin))
    }

    /// [`build`](Self::build) with everything inside counting from the start
    /// ([`Simulation::origin`]).
    fn build_from_zero(params: &Params, origin: f64, check_plan: bool, gait: InitialGait) -> Result<Self> {
        let t0 = 0.0;
        let scene = Scene::new(params)?;
        let input = match gait {
            InitialGait::Given(g) => InputStage::with_gait(&scene, t0, *g)?,
            InitialGait::Unplanned => InputStage::with_gait(&scene, t0, crate::gait::Gait::unplanned(&scene)?)?,
            InitialGait::Plan => InputStage::new(&scene, t0)?,
        };
        if check_plan && let InputStage::Gait(g) = &input {
            // Reachability of the initial plan up to its first replan (each replan checks the
            // plan it makes in the same way). A check of the whole cycle's nominal plan up front
            // cost as much as the run's own replans (40 ms) and could only guess: the plans the
            // run makes follow the measured state, not the nominal one.
            check_reach(&scene, g, t0)?;
        }
        let pres = input.evaluate(&scene, t0)?;
        let body = &pres.plan.body;
        let rot = body.angles.to_quaternion();
        let (w, _) = body.angles.body_rates(&body.rates, &body.accels);
        let v = rot.inverse() * body.origin.vel;
        let base = BaseState { pos: body.origin.pos, rot, twist: Motion { w, v } };
        let mut state = State { time: t0, base, work_actuators: 0.0, work_contact: 0.0 };
        if params.solver.settle {
            state.base = settle(&scene, &pres, &state.base)?;
        }
        let mut drives = DriveLog::new(params);
        let mut travel = TravelLog::default();
        Self::log_step(&scene, &input, &mut drives, &mut travel, &state)?;
        Ok(Simulation {
            integrator: AnyIntegrator::new(&params.run_solver()),
            scene: scene.into(),
            input,
            state,
            dense: None,
            contact_trace: None,
            budget: EvaluationBudget::default(),
            origin,
            drives,
            travel,
            requested_mode: params.mode,
        })
    }

    /// Starts the contact-switch log (diagnostics for tests and tools; see [`ContactTrace`]).
    pub fn trace_contacts(&mut self) {
        self.contact_trace = Some(ContactTrace::default());
    }

    /// Records the feet's branches at `s` (the end of an accepted step) into the trace.
    fn record_contacts(scene: &Scene, input: &InputStage, trace: &mut ContactTrace, s: &State) -> Result<()> {
        let legs = input.evaluate_rates(scene, s.time)?;
        let d = dynamics::evaluate(&scene.model, &scene.ground, &s.base, &legs, &Options::OUTPUTS);
        let modes = d.feet.map(|f| f.contact.branch());
        if let Some(prev) = trace.modes {
            for i in 0..3 {
                if prev[i] != modes[i] {
                    let f = &d.feet[i];
                    trace.switches.push(ContactSwitch {
                        time: s.time,
                        leg: i + 1,
                        from: prev[i],
                        to: modes[i],
                        point: f.point,
                        vel: f.vel,
                    });
                }
            }
        }
        trace.modes = Some(modes);
        Ok(())
    }

    /// Feeds the logs the accepted point `s` (the start, or the end of an accepted step): the
    /// drives' log its motor points, the travel log its speed and free wheels' spin rates, from
    /// the same inverse dynamics as the outputs (not counted as a right-hand side), evaluated
    /// only when a log needs it (limits set, or a wheel rolling freely).
    fn log_step(
        scene: &Scene,
        input: &InputStage,
        log: &mut DriveLog,
        travel: &mut TravelLog,
        s: &State,
    ) -> Result<()> {
        let spins = (scene.ground.free_rolling(), scene.logged_spins());
        if !log.active() && !spins.1.contains(&true) {
            let v = s.base.rot * s.base.twist.v;
            travel.record(s.time, &travel_log::TravelRates { speed: crate::math::hypot(v.x, v.y), rates: [0.0; 3] });
            return Ok(());
        }
        let legs = input.evaluate_rates(scene, s.time)?;
        let options = Options { feet: scene.trajectory_feet, bookkeeping: false };
        let d = dynamics::evaluate(&scene.model, &scene.ground, &s.base, &legs, &options);
        travel.record(s.time, &travel_log::TravelRates::of(s, &d.feet, &legs, spins, scene.model.wheel_radius));
        if log.active() {
            log.record(&scene.params, s.time, &drive_log::motors(&scene.params, &legs, &d.tau, &d.tau_wheel));
        }
        Ok(())
    }

    /// The current time, absolute (the start time plus the time run).
    pub fn time(&self) -> f64 {
        self.origin + self.state.time
    }

    pub fn model(&self) -> &crate::model::Model {
        &self.scene.model
    }

    pub fn params(&self) -> &Params {
        &self.scene.params
    }

    /// Prescribes the wheels' spin (joint 4) from now on, its times counted from the run's start
    /// (as the input stage's); the walk's default is [`crate::wheel_plan::WheelPlan::Braked`]. The hook of a drive
    /// plan: the platform state is not touched, so a plan that starts moving before the current
    /// time jumps the wheels' rates. The plan is not part of a saved state (the FMU, which has
    /// no wheel inputs yet, always runs braked).
    pub fn set_wheel_plan(&mut self, plan: crate::wheel_plan::WheelPlan) {
        std::sync::Arc::make_mut(&mut self.scene).wheels = plan;
    }

    /// Integrates to the absolute time `t_end` (>= current time) with the configured method,
    /// stopping at the gait's replan times to rebuild the plan from the state there. Errors
    /// name absolute times.
    pub fn advance_to(&mut self, t_end: f64) -> Result<()> {
        let origin = self.origin;
        self.advance_relative(t_end - origin).map_err(|e| e.shifted(origin))
    }

    fn advance_relative(&mut self, t_end: f64) -> Result<()> {
        if !t_end.is_finite() || t_end < self.state.time {
            return Err(Error::Integration { time: self.state.time, cause: format!("cannot advance to t = {t_end}") });
        }
        if self.scene.params.solver.dense_output
            && matches!(self.input, InputStage::Gait(_) | InputStage::Drive(_) | InputStage::Turn(_))
            && matches!(self.integrator, AnyIntegrator::Rosenbrock(_))
        {
            return self.advance_dense(t_end);
        }
        loop {
            let stop = self.next_stop().filter(|&t| t <= t_end);
            let to = stop.unwrap_or(t_end);
            let sys = System::with_budget(&self.scene, &self.input, &self.budget);
            let mut s = self.state;
            let (scene, input, log, travel) = (&self.scene, &self.input, &mut self.drives, &mut self.travel);
            let mut on_step = |at: &State| Self::log_step(scene, input, log, travel, at);
            if let Err(e) = self.integrator.as_dyn().advance(&sys, &mut s, to, &mut on_step) {
                // The run goes on from the current state: its log ends there.
                self.drives.forget_after(self.state.time);
                self.travel.forget_after(self.state.time);
                return Err(e);
            }
            self.state = s;
            self.travel.prune_before(self.state.time);
            match stop {
                Some(t) => self.replan_at(t)?,
                None => return Ok(()),
            }
        }
    }

    /// Dense output: the integrator steps on its own rhythm (so the trajectory does not depend
    /// on the host's communication points), never across a replan time, and the state at
    /// `t_end` is interpolated in the step that covers it.
    fn advance_dense(&mut self, t_end: f64) -> Result<()> {
        if t_end == self.state.time {
            return Ok(());
        }
        loop {
            let stop = self.next_stop();
            let AnyIntegrator::Rosenbrock(ros) = &mut self.integrator else { unreachable!("checked by advance_to") };
            let sys = System::with_budget(&self.scene, &self.input, &self.budget);
            let limit = stop.unwrap_or(f64::INFINITY);
            let mut replan_due = false;
            loop {
                // Stepped in place: the step and its cache are updated where they live.
                let outcome = match &mut self.dense {
                    Some(d) if d.step.y1.time >= t_end => break,
                    Some(d) if d.step.y1.time >= limit => {
                        replan_due = true;
                        break;
                    }
                    Some(d) => {
                        let from = d.step.y1;
                        ros.step_dense(&sys, &from, Some(&d.step), &mut d.cache, limit).map(|step| d.step = step)
                    }
                    None => {
                        let mut cache = None;
                        let from = self.state;
                        ros.step_dense(&sys, &from, None, &mut cache, limit)
                            .map(|step| self.dense = Some(DenseAhead { step, cache }))
                    }
                };
                let outcome = match (outcome, &mut self.contact_trace, &self.dense) {
                    (Ok(()), Some(tr), Some(d)) => Self::record_contacts(&self.scene, &self.input, tr, &d.step.y1),
                    (outcome, _, _) => outcome,
                };
                let outcome = match (outcome, &self.dense) {
                    (Ok(()), Some(d)) => {
                        Self::log_step(&self.scene, &self.input, &mut self.drives, &mut self.travel, &d.step.y1)
                    }
                    (outcome, _) => outcome,
                };
                if let Err(e) = outcome {
                    // The state at the current time stays valid; a retry starts afresh from it.
                    self.dense = None;
                    self.drives.forget_after(self.state.time);
                    self.travel.forget_after(self.state.time);
                    return Err(e);
                }
            }
            if !replan_due {
                break;
            }
            let d = self.dense.as_mut().expect("stepped to the replan time");
            let at = d.step.y1;
            self.replan_from(&at)?;
            // The prescribed motion is C2 across the replan but its third derivative is not:
            // the next step measures df/dt afresh instead of from the step before.
            let d = self.dense.as_mut().expect("stepped to the replan time");
            d.cache = None;
            d.step.seeds_secant = false;
        }
        let d = self.dense.as_ref().expect("stepped to t_end");
        let mut s = d.step.at(t_end);
        s.time = t_end;
        self.state = s;
        self.travel.prune_before(t_end);
        Ok(())
    }

    /// Replans at the current state's time (the non-dense path stops there exactly).
    fn replan_at(&mut self, t: f64) -> Result<()> {
        let mut s = self.state;
        s.time = t;
        self.replan_from(&s)
    }

    /// Rebuilds the gait's plan from the state `s` at a replan time, then checks that the new
    /// plan is reachable up to the replan after next.
    fn replan_from(&mut self, s: &State) -> Result<()> {
        if self.next_switch() == Some(s.time) {
            return self.switch_at(s);
        }
        let InputStage::Gait(g) = &mut self.input else { return Ok(()) };
        let scene = &self.scene;
        let legs = {
            let plan = g.sample(s.time);
            crate::leg_motion::legs_for_plan(scene, &plan.body, &plan.feet, s.time)?
        };
        let d = dynamics::evaluate(&scene.model, &scene.ground, &s.base, &legs, &Options::OUTPUTS);
        let rot = s.base.rot;
        // Only a foot on the ground is measured (a foot in the air is where its plan puts it);
        // with no foot on the ground (a robot in flight) the plan goes on as planned.
        let plan = g.sample(s.time);
        let grounded = d.feet.map(|f| f.contact.active);
        let measured = if grounded.iter().any(|&on| on) {
            crate::gait::Measured {
                feet: std::array::from_fn(|i| if grounded[i] { d.feet[i].point } else { plan.feet[i].pos }),
                feet_vel: std::array::from_fn(|i| if grounded[i] { d.feet[i].vel } else { plan.feet[i].vel }),
                body: s.base.pos,
                body_vel: rot * s.base.twist.v,
                body_omega: rot * s.base.twist.w,
                body_tilt: rot.scaled_axis(),
                body_alpha: rot * d.base_acc.w,
            }
        } else {
            crate::gait::Measured {
                feet: plan.feet.map(|f| f.pos),
                feet_vel: plan.feet.map(|f| f.vel),
                body: plan.body.origin.pos,
                body_vel: plan.body.origin.vel,
                body_omega: Vector3::zeros(),
                body_tilt: Vector3::zeros(),
                body_alpha: Vector3::zeros(),
            }
        };
        g.replan_measured(scene, s.time, &measured, &rot)?;
        check_reach(scene, g, s.time)
    }

    /// Prescribed motion and dynamics at the current state, the bookkeeping included.
    pub fn evaluate(&self) -> Result<(Prescribed, DynamicsResult)> {
        self.evaluate_for(OutputSet::All)
    }

    fn evaluate_for(&self, set: OutputSet) -> Result<(Prescribed, DynamicsResult)> {
        let pres = self.input.evaluate(&self.scene, self.state.time)?;
        let d = self.dynamics_for(&pres, set);
        Ok((pres, d))
    }

    /// The dynamics at the current state under the prescribed motion `pres`. Apart from
    /// [`evaluate_for`](Self::evaluate_for) so that the outputs keep both where they are made:
    /// moving the pair through a Result copied both, a kilobyte each, five times per output.
    fn dynamics_for(&self, pres: &Prescribed, set: OutputSet) -> DynamicsResult {
        let bookkeeping = set == OutputSet::All;
        // The outputs see the law as the integrator does (resting feet on the sliding branch).
        let (scene, feet) = (&self.scene, self.scene.trajectory_feet);
        dynamics::evaluate(&scene.model, &scene.ground, &self.state.base, &pres.legs, &Options { feet, bookkeeping })
    }

    /// Output values in the order of [`outputs::output_table`]: every one with
    /// [`OutputSet::All`], None where [`outputs::needs_bookkeeping`] without the bookkeeping
    /// (every other value has the same bits either way). A value that is not finite is an error.
    pub fn outputs(&self, set: OutputSet, out: &mut Vec<Option<f64>>) -> Result<()> {
        // Read in place: `?` moved the sample (about 900 bytes) out of its Result once more.
        let evaluated = self.input.evaluate(&self.scene, self.state.time);
        let Ok(pres) = &evaluated else { return evaluated.map(drop) };
        let d = self.dynamics_for(pres, set);
        let drives =
            drive_log::readouts(&self.scene.params, &self.drives, self.state.time, &pres.legs, &d.tau, &d.tau_wheel);
        let scene = &self.scene;
        let spins = (scene.ground.free_rolling(), scene.logged_spins());
        let rates = travel_log::TravelRates::of(&self.state, &d.feet, &pres.legs, spins, scene.model.wheel_radius);
        let travel = self.travel.at(self.state.time, &rates);
        let ctx = outputs::Context::new(scene, travel);
        // Not finite, or missing from a set that promises every output (callers of
        // OutputSet::All read the values without their Option; only the bookkeeping's rows can
        // be missing, all of them when the evaluation went without it). The common case is
        // checked as the values are written (`compute` sums them; a pass over them afterwards
        // was a tenth of the outputs' instructions), the culprit searched for only when there
        // may be one.
        let finite = outputs::compute(&self.state, pres, &d, &drives, &ctx, out);
        let complete = set != OutputSet::All || d.bookkeeping.is_some();
        let bad = |v: &Option<f64>| v.map_or(set == OutputSet::All, |v| !v.is_finite());
        if (!finite || !complete)
            && let Some(k) = out.iter().position(bad)
        {
            return Err(Error::Integration {
                time: self.time(),
                cause: format!("output `{}` is not finite or not computed", outputs::output_table()[k].name),
            });
        }
        Ok(())
    }

    /// Replaces parameters that may change during a run (contact law, gravity). The caller
    /// guarantees that only such parameters differ; everything is validated again.
    pub fn retune(&mut self, params: &Params) -> Result<()> {
        // The mode is the run's own once it has switched (`params.mode` is where it started).
        let params = &Params { mode: self.scene.params.mode, ..*params };
        self.scene = std::sync::Arc::new(self.scene.retuned(params)?);
        // A step taken beyond the current time used the old parameters: continue from now.
        self.dense = None;
        self.drives.forget_after(self.state.time);
        self.travel.forget_after(self.state.time);
        Ok(())
    }
}

/// Static equilibrium on the ground: keeps the planned x, y and yaw, and solves the platform
/// height, roll and pitch so that the ground forces carry the weight with no net moment about
/// the centre of mass (zero velocities, the prescribed joint pose at rest). Damped Newton on
/// three unknowns with a finite-difference Jacobian.
pub fn settle(scene: &Scene, pres: &Prescribed, planned: &BaseState) -> Result<BaseState> {
    let (model, ground) = (&scene.model, &scene.ground);
    if ground.coefficients().k <= 0.0 || model.g == 0.0 {
        return Ok(*planned);
    }
    let e0 = crate::orientation::EulerZyx::from_quaternion(&planned.rot);
    let rest: [crate::ik::JointMotion; 3] =
        std::array::from_fn(|i| crate::ik::JointMotion { q: pres.legs[i].q, ..Default::default() });
    let pose = |x: &Vector3<f64>| BaseState {
        pos: Vector3::new(planned.pos.x, planned.pos.y, x[0]),
        rot: crate::orientation::EulerZyx::new(e0.yaw, x[2], x[1]).to_quaternion(),
        twist: Motion::default(),
    };
    let residual = |x: &Vector3<f64>| -> Vector3<f64> {
        let d = dynamics::evaluate(model, ground, &pose(x), &rest, &Options::OUTPUTS);
        let com = d.bookkeeping.expect("evaluated with the bookkeeping").com;
        let mut fz = 0.0;
        let mut moment = Vector3::zeros();
        for f in &d.feet {
            fz += f.contact.force.z;
            moment += (f.point - com).cross(&f.contact.force);
        }
        let w = model.total_mass * model.g;
        Vector3::new((fz - w) / w, moment.x / w, moment.y / w)
    };
    // The Newton start: each foot's static sinkage under a third of the weight.
    let sink = ground.settling_sinkage(model.total_mass * model.g);
    let mut x = Vector3::new(planned.pos.z - sink, 0.0, 0.0);
    if !ground.is_flat() {
        let heights = |x: &Vector3<f64>| {
            let d = dynamics::evaluate(model, ground, &pose(x), &rest, &Options::RATES);
            Vector3::from_fn(|i, _| d.feet[i].contact.height)
        };
        x = terrain_start::feet_on_surface(heights, x, sink);
    }
    let mut r = residual(&x);
    for _ in 0..50 {
        if r.norm() < 1e-14 {
            break;
        }
        let mut jac = Matrix3::zeros();
        let steps = [1e-9, 1e-9, 1e-9];
        for c in 0..3 {
            let mut xp = x;
            xp[c] += steps[c];
            jac.set_column(c, &((residual(&xp) - r) / steps[c]));
        }
        let Some(dx) = jac.lu().solve(&(-r)) else { break };
        let mut lambda = 1.0;
        loop {
            let xn = x + dx * lambda;
            let rn = residual(&xn);
            if rn.norm() < r.norm() || lambda < 1e-4 {
                x = xn;
                r = rn;
                break;
            }
            lambda *= 0.5;
        }
    }
    if r.norm() > 1e-9 {
        return Err(Error::Integration {
            time: 0.0,
            cause: format!(
                "could not settle the robot on the ground (residual {:e}); check gait.body_height and the leg geometry",
                r.norm()
            ),
        });
    }
    Ok(pose(&x))
}

/// Checks that the gait's current plan is reachable from `from` up to its next replan (and
/// 50 ms on), every 5 ms: a target out of reach is a typed error naming the leg, the time and
/// the parameters the plan comes from, found when the plan is made rather than when the run
/// gets there.
pub(super) fn check_reach(scene: &Scene, g: &crate::gait::Gait, from: f64) -> Result<()> {
    let until = g.next_replan(&scene.params).map_or(g.end_time(), |t| t + 0.05).max(from);
    let n = ((until - from) / 5e-3).ceil().max(1.0) as usize;
    for k in 0..=n {
        let t = from + (until - from) * k as f64 / n as f64;
        let plan = g.sample(t);
        crate::leg_motion::legs_for_plan(scene, &plan.body, &plan.feet, t)?;
    }
    Ok(())
}
