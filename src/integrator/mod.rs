//! Time integration of the platform's six degrees of freedom. Four methods behind one trait:
//!
//! - ROS34PW2 (default, `Method::Ros34pw2`, `ros34pw2.rs`): the Rosenbrock-W method of Rang &
//!   Angermann (order 3, L-stable, W-method), with located contact switches (each foot held on
//!   its branch of the law along a step), handing the steps that start with a foot grazing a
//!   switching surface to the triple.
//! - The modified Rosenbrock triple of Shampine & Reichelt (`Method::Rosenbrock`, `ros23.rs`,
//!   the ode23s formula: order 2, L-stable, third-order error estimate), adaptive, on the Lie
//!   group of platform poses. Both Rosenbrock methods, run by [`Rosenbrock`], use
//!   W = I - h g J with the contact Jacobian of the 6 platform DOF (stiffness k and damping
//!   c1, c2 of every active foot seen through the composite inertia; it matches a
//!   finite-difference Jacobian to ~1e-3 relative), so penalty contact stays stable for any k
//!   in 1e3..1e8 N/m without tuning.
//! - [`Dopri5`]: adaptive Dormand–Prince 5(4), FSAL, the accuracy reference.
//! - [`Rk4`]: classical fixed-step Runge–Kutta 4 (stable only below the limits in
//!   `docs/dynamics.md` §2.1).
//!
//! All are deterministic (no clocks, no randomness): the same inputs give bit-identical
//! results. A failure is an [`Error::Integration`] with the time and the cause.

//!
//! Files: this one holds the right-hand side ([`System`]), the step-size control the adaptive
//! methods share and the configured integrator ([`AnyIntegrator`]); `rosenbrock.rs` the
//! Rosenbrock integrator (the choice between its two methods, step control, dense steps),
//! `stepper.rs` what their steps share (start cache, df/dt), `ros34pw2.rs` and `ros23.rs` their
//! steps, `switches.rs` where a step meets the contact law's switching
//! surfaces, `tableaus.rs` the methods' coefficients and `dense.rs` the steps' continuous
//! extension; `contact_jacobian.rs` the approximate Jacobian and the Rosenbrock matrix built
//! from it; `explicit.rs` Dormand–Prince and RK4.

mod contact_jacobian;
mod dense;
mod explicit;
mod ros23;
mod ros34pw2;
mod rosenbrock;
mod stepper;
mod switches;
mod tableaus;

pub use contact_jacobian::ContactJacobian;
pub use dense::DenseStep;
pub use explicit::{Dopri5, Rk4};
pub use rosenbrock::Rosenbrock;
pub use stepper::StartCache;

use crate::dynamics::{self, DynamicsResult, Options};
use crate::error::{Error, Result};
use crate::input_stage::InputStage;
use crate::params::{Method, SolverParams};
use crate::scene::Scene;
use crate::state::{State, StateRate};
use nalgebra::SVector;
use std::cell::Cell;

/// How many more right-hand sides the integrators may evaluate. When it runs out, every further
/// evaluation fails with an error, which the integrators treat as a failed step: they shrink
/// the step to `solver.min_step` within a few dozen attempts and return an error, leaving the
/// state at the start of the step. The caller then asks
/// [`EvaluationBudget::disarm`] whether the budget was the cause.
#[derive(Debug, Clone, Default)]
pub struct EvaluationBudget {
    left: std::cell::Cell<Option<u64>>,
    exhausted: std::cell::Cell<bool>,
}

impl EvaluationBudget {
    pub fn arm(&self, evaluations: u64) {
        self.left.set(Some(evaluations));
        self.exhausted.set(false);
    }
    /// Back to unlimited; true if the budget ran out since [`arm`](Self::arm).
    pub fn disarm(&self) -> bool {
        self.left.set(None);
        self.exhausted.replace(false)
    }
    /// Counts one evaluation; false once the budget is spent.
    pub fn spend(&self) -> bool {
        match self.left.get() {
            None => true,
            Some(0) => {
                self.exhausted.set(true);
                false
            }
            Some(n) => {
                self.left.set(Some(n - 1));
                true
            }
        }
    }
}

/// The right-hand side: state -> rate, with the full dynamics result for outputs and Jacobians.
pub struct System<'a> {
    pub scene: &'a Scene,
    pub input: &'a InputStage,
    /// The cap the evaluations count against, if any ([`System::with_budget`]).
    budget: Option<&'a EvaluationBudget>,
    /// Right-hand sides evaluated so far (for [`StepStats`]).
    pub evaluations: std::cell::Cell<u64>,
    /// The last prescribed motion and its time: ROS34PW2's last stage and the end of its step
    /// are at the same time (alpha_4 = 1), and so are the retries of a located switch, so one
    /// in four right-hand sides of a step need not redo the gait plan and the IK (a function of
    /// the time alone while a step is taken).
    last_input: Cell<Option<(f64, [crate::ik::JointMotion; 3])>>,
}

impl<'a> System<'a> {
    pub fn new(scene: &'a Scene, input: &'a InputStage) -> Self {
        System { scene, input, budget: None, evaluations: std::cell::Cell::new(0), last_input: Cell::new(None) }
    }

    /// As [`new`](Self::new), every evaluation counted against `budget`.
    pub fn with_budget(scene: &'a Scene, input: &'a InputStage, budget: &'a EvaluationBudget) -> Self {
        System { budget: Some(budget), ..Self::new(scene, input) }
    }

    /// The state's rate and the whole evaluation, with the feet and the bookkeeping as `options`
    /// say: [`Options::RATES`] for a right-hand side, the feet [`crate::ground::Feet::Held`] on a step's
    /// starting branches, the bookkeeping for the Rosenbrock methods' energy control (the kinetic
    /// and potential energy at each step's end).
    pub fn rate(&self, s: &State, options: &Options) -> Result<(StateRate, DynamicsResult)> {
        self.evaluations.set(self.evaluations.get() + 1);
        // The integrators' evaluations count against the run's [`EvaluationBudget`]: past it an
        // evaluation fails, which the integrators treat as a failed step.
        if self.budget.is_some_and(|b| !b.spend()) {
            return Err(Error::Integration {
                time: s.time,
                cause: "the evaluation budget of this call is spent".into(),
            });
        }
        let pres = self.prescribed(s.time)?;
        let scene = self.scene;
        let d = dynamics::evaluate(&scene.model, &scene.ground, &s.base, &pres, options);
        Self::state_rate(s, d)
    }

    /// The absolute tolerance of the platform's velocities on this system's ground
    /// ([`SolverParams::velocity_atol`]; the damping is read here because it is tunable).
    pub fn velocity_atol(&self, sp: &SolverParams) -> f64 {
        let c = self.scene.ground.coefficients();
        sp.velocity_atol(c.c1, c.c2)
    }

    /// F at s as ROS34PW2's steps start from it: feet resting on the ground on the sliding
    /// branch (see [`dynamics::resting_from`]), from the natural `f` at s.
    pub(crate) fn resting_from(
        &self,
        s: &State,
        natural: (StateRate, DynamicsResult),
    ) -> Result<(StateRate, DynamicsResult)> {
        if !natural.1.feet.iter().any(dynamics::holds_within_band) {
            return Ok(natural);
        }
        self.evaluations.set(self.evaluations.get() + 1);
        let pres = self.prescribed(s.time)?;
        Self::state_rate(s, dynamics::resting_from(&self.scene.model, &self.scene.ground, &s.base, &pres, natural.1))
    }

    /// The prescribed joint motion at t, remembered for the next call at the same time (only the
    /// legs: copying the whole plan sample in and out of the cell was a twentieth of a cycle).
    fn prescribed(&self, t: f64) -> Result<[crate::ik::JointMotion; 3]> {
        Ok(match self.last_input.get() {
            Some((at, p)) if at == t => p,
            _ => {
                let p = self.input.evaluate_rates(self.scene, t)?;
                self.last_input.set(Some((t, p)));
                p
            }
        })
    }

    fn state_rate(s: &State, d: DynamicsResult) -> Result<(StateRate, DynamicsResult)> {
        let rot = s.base.rot.to_rotation_matrix().into_inner();
        let r = StateRate {
            pos: rot * s.base.twist.v,
            ang: s.base.twist.w,
            twist: d.base_acc,
            power_actuators: d.power_actuators,
            power_contact: d.power_contact,
        };
        if !(r.to_vec12().iter().all(|v| v.is_finite()) && r.power_actuators.is_finite() && r.power_contact.is_finite())
        {
            return Err(Error::Integration { time: s.time, cause: "non-finite platform acceleration".into() });
        }
        Ok((r, d))
    }
}

/// What an integrator has done since it was created: the cost figures of a run (steps,
/// rejections, right-hand sides), for benchmarks and for users tuning tolerances. Not part of
/// the trajectory: two runs with different statistics but the same state continue identically.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct StepStats {
    pub accepted: u64,
    pub rejected: u64,
    pub evaluations: u64,
}

/// What an integrator calls with the end of every accepted step (the drives' log,
/// `simulation/drive_log.rs`); an error from it ends the advance.
pub type OnStep<'a> = &'a mut dyn FnMut(&State) -> Result<()>;

/// One integration method. `advance` integrates exactly to `t_end`, sub-stepping as needed,
/// and gives `on_step` the end of each accepted step.
pub trait Integrator {
    fn advance(&mut self, sys: &System, state: &mut State, t_end: f64, on_step: OnStep) -> Result<()>;
    /// The step the method will try next (its only memory besides the state).
    fn next_step(&self) -> f64;
    fn set_next_step(&mut self, h: f64);
}

/// How a method's steps follow its scaled error: `k` is the order of the embedded (lower)
/// method plus one, the step-size exponent; the next step aims at `safety` of the tolerance
/// (h err^(-1/k) safety), grows at most `growth` fold, and with `hold_after_reject` does not grow
/// right after a rejection (Hairer, Norsett and Wanner, Solving ODEs I, II.4).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Control {
    pub(super) k: f64,
    pub(super) safety: f64,
    pub(super) growth: f64,
    pub(super) hold_after_reject: bool,
}

impl Control {
    /// The textbook controller (0.9, fourfold), as Dormand–Prince, the reference method, keeps it.
    pub(super) const fn textbook(k: f64) -> Control {
        Control { k, safety: 0.9, growth: 4.0, hold_after_reject: false }
    }
}

/// Chooses the next step from a scaled error.
fn step_factor(err: f64, c: Control) -> f64 {
    if err == 0.0 { c.growth } else { (c.safety * crate::math::pow(err, -1.0 / c.k)).clamp(0.2, c.growth) }
}

/// The step to try after one of h (tried first: h_try) was accepted with scaled error err.
/// A step shortened only to land on the limit says nothing against the longer one.
fn next_step(sp: &SolverParams, c: Control, h: f64, h_try: f64, err: f64, landed: bool, rejected: bool) -> f64 {
    let proposal = h * step_factor(err, c);
    let h = if rejected && c.hold_after_reject {
        proposal.min(h)
    } else if landed && !rejected {
        proposal.max(h_try)
    } else {
        proposal
    };
    h.min(sp.max_step)
}

/// Time tolerance for landing on t_end: steps that would leave less than this are stretched.
fn time_eps(t: f64) -> f64 {
    1e-12 * t.abs().max(1.0)
}

fn check_state(s: &State) -> Result<()> {
    if s.is_finite() { Ok(()) } else { Err(Error::Integration { time: s.time, cause: "non-finite state".into() }) }
}

/// The adaptive steps shared by the Rosenbrock triple and DoPri5: cut to land on t_end, reject on error > 1.
/// `control` says how the steps follow the error.
/// An attempt's outcome as (new state, scaled error): a failed stage (non-finite acceleration,
/// say) counts as a rejected step, unless the step is already near its minimum.
fn judge(outcome: Result<(State, f64)>, state: &State, h: f64, sp: &SolverParams) -> Result<(State, f64)> {
    match outcome {
        Ok((new, err)) if err.is_finite() && new.is_finite() => Ok((new, err)),
        Ok(_) => Ok((*state, f64::INFINITY)),
        Err(e) if h <= sp.min_step * 4.0 => Err(e),
        Err(_) => Ok((*state, f64::INFINITY)),
    }
}

/// The step closure gets (state, h, t1) and must return the new state at time exactly t1
/// (t1 = t_end when the step lands there, so that a stage evaluated at the new state is valid
/// for the next step: first-same-as-last survives output points).
#[allow(clippy::too_many_arguments)]
fn adaptive_loop(
    sp: &SolverParams,
    control: Control,
    h_next: &mut f64,
    stats: &mut StepStats,
    state: &mut State,
    t_end: f64,
    hint: Option<&Cell<Option<f64>>>,
    on_step: OnStep,
    mut step: impl FnMut(&State, f64, f64) -> Result<(State, f64)>,
) -> Result<()> {
    while t_end - state.time > time_eps(t_end) {
        let remaining = t_end - state.time;
        let h_try = h_next.min(sp.max_step);
        let mut h = h_try.min(remaining);
        if remaining - h < 4.0 * time_eps(t_end) {
            h = remaining;
        }
        let (h, err, rejected) = accept_one(sp, control, stats, state, h, remaining, t_end, hint, &mut step)?;
        *h_next = next_step(sp, control, h, h_try, err, h == remaining, rejected);
        on_step(state)?;
    }
    state.time = t_end;
    check_state(state)
}

/// Tries steps from h down until one is accepted; `state` becomes its end. Returns the accepted
/// step, its scaled error and whether a rejection came first. A step of exactly `remaining`
/// ends at `t_end` (pass infinity for an open end).
#[allow(clippy::too_many_arguments)]
fn accept_one(
    sp: &SolverParams,
    control: Control,
    stats: &mut StepStats,
    state: &mut State,
    mut h: f64,
    remaining: f64,
    t_end: f64,
    hint: Option<&Cell<Option<f64>>>,
    step: &mut impl FnMut(&State, f64, f64) -> Result<(State, f64)>,
) -> Result<(f64, f64, bool)> {
    let mut rejected = false;
    loop {
        if h < sp.min_step && h < remaining {
            return Err(Error::Integration {
                time: state.time,
                cause: format!("step size {h:e} s fell below solver.min_step = {:e} s", sp.min_step),
            });
        }
        let t1 = if h == remaining { t_end } else { state.time + h };
        let (new, err) = judge(step(state, h, t1), state, h, sp)?;
        if err <= 1.0 {
            stats.accepted += 1;
            *state = new;
            return Ok((h, err, rejected));
        }
        rejected = true;
        stats.rejected += 1;
        let controlled = h * if err.is_finite() { step_factor(err, control).min(0.5) } else { 0.25 };
        // An attempt that ended past a contact switch says where the switch is (ROS34PW2).
        h = match hint.and_then(Cell::take) {
            Some(x) if x > 0.0 && err.is_finite() => x.min(0.99 * h),
            _ => controlled,
        };
    }
}

/// RMS norm of a 12-component tangent error against atol + rtol |y|, with the velocities'
/// own absolute tolerance `atol_v` ([`System::velocity_atol`]).
fn error_norm12(sp: &SolverParams, atol_v: f64, e: &SVector<f64, 12>, a: &State, b: &State) -> f64 {
    let ya =
        StateRate { pos: a.base.pos, ang: nalgebra::Vector3::repeat(1.0), twist: a.base.twist, ..Default::default() }
            .to_vec12();
    let yb =
        StateRate { pos: b.base.pos, ang: nalgebra::Vector3::repeat(1.0), twist: b.base.twist, ..Default::default() }
            .to_vec12();
    let mut sum = 0.0;
    for k in 0..12 {
        let atol = if k < 6 { sp.atol } else { atol_v };
        let sc = atol + sp.rtol * ya[k].abs().max(yb[k].abs());
        sum += (e[k] / sc).powi(2);
    }
    (sum / 12.0).sqrt()
}

/// One adaptive step from `state` with no end time but a time it must not pass (`limit`,
/// infinity for none; dense output, which stops at the gait's replan times): the step the
/// error control chooses, rejected and retried as in [`adaptive_loop`].
#[allow(clippy::too_many_arguments)]
fn adaptive_single(
    sp: &SolverParams,
    control: Control,
    h_next: &mut f64,
    stats: &mut StepStats,
    state: &mut State,
    limit: f64,
    hint: Option<&Cell<Option<f64>>>,
    mut step: impl FnMut(&State, f64, f64) -> Result<(State, f64)>,
) -> Result<f64> {
    let h_try = h_next.min(sp.max_step);
    let (mut h, remaining, t_end) = if limit.is_finite() {
        let remaining = limit - state.time;
        let h = h_try.min(remaining);
        (if remaining - h < 4.0 * time_eps(limit) { remaining } else { h }, remaining, limit)
    } else {
        (h_try, f64::INFINITY, f64::INFINITY)
    };
    if h <= 0.0 {
        h = remaining;
    }
    let (h, err, rejected) = accept_one(sp, control, stats, state, h, remaining, t_end, hint, &mut step)?;
    *h_next = next_step(sp, control, h, h_try, err, h == remaining, rejected);
    check_state(state)?;
    Ok(h)
}

/// The configured integrator (enum dispatch keeps it `Clone` for FMU state snapshots).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum AnyIntegrator {
    Rosenbrock(Rosenbrock),
    Dopri5(Dopri5),
    Rk4(Rk4),
}

impl AnyIntegrator {
    pub fn new(sp: &SolverParams) -> Self {
        let h0 = (sp.max_step * 0.1).max(sp.min_step * 10.0).min(1e-4);
        match sp.method {
            Method::Rosenbrock | Method::Ros34pw2 => {
                AnyIntegrator::Rosenbrock(Rosenbrock { params: *sp, h_next: h0, stats: StepStats::default() })
            }
            Method::Dopri5 => AnyIntegrator::Dopri5(Dopri5 { params: *sp, h_next: h0, stats: StepStats::default() }),
            Method::Rk4 => AnyIntegrator::Rk4(Rk4 { params: *sp, stats: StepStats::default() }),
        }
    }
    /// New settings for the steps to come (a switch of mode changes the energy tolerance); the
    /// next step's size and the statistics are kept.
    pub fn set_solver(&mut self, sp: &SolverParams) {
        match self {
            AnyIntegrator::Rosenbrock(i) => i.params = *sp,
            AnyIntegrator::Dopri5(i) => i.params = *sp,
            AnyIntegrator::Rk4(i) => i.params = *sp,
        }
    }

    pub fn as_dyn(&mut self) -> &mut dyn Integrator {
        match self {
            AnyIntegrator::Rosenbrock(i) => i,
            AnyIntegrator::Dopri5(i) => i,
            AnyIntegrator::Rk4(i) => i,
        }
    }
    pub fn stats(&self) -> StepStats {
        match self {
            AnyIntegrator::Rosenbrock(i) => i.stats,
            AnyIntegrator::Dopri5(i) => i.stats,
            AnyIntegrator::Rk4(i) => i.stats,
        }
    }
    pub fn next_step(&self) -> f64 {
        match self {
            AnyIntegrator::Rosenbrock(i) => i.next_step(),
            AnyIntegrator::Dopri5(i) => i.next_step(),
            AnyIntegrator::Rk4(i) => i.next_step(),
        }
    }
}
