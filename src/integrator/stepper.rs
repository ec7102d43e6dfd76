//! What the two Rosenbrock methods (`ros34pw2.rs`, `ros23.rs`) share along a step: the start
//! cache (F0, df/dt and the contact Jacobian, kept across retries and handed on as the next
//! step's F0), the step before it for the secant df/dt, the energy-balance defect, and the
//! attempt's slopes for the continuous extension. A module of its own below both methods and
//! below the integrator that picks between them (`rosenbrock.rs`), so that the methods import
//! it and nothing imports back up.

use super::System;
use super::contact_jacobian::ContactJacobian;
use super::switches::hands_to_triple;
use crate::dynamics::{self, DynamicsResult, Options};
use crate::error::Result;
use crate::ground::Feet;
use crate::params::SolverParams;
use crate::state::{State, StateRate};
use nalgebra::SVector;
use std::cell::Cell;

/// What a Rosenbrock step can reuse at its start state: F0 and its dynamics, then df/dt and the
/// contact Jacobian. Kept for the retries after a rejection (which then cost two right-hand
/// sides instead of three), and F2 of an accepted step is F0 of the next (first same as last).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StartCache {
    at: State,
    f0: StateRate,
    /// The feet and the composite inertia of F0's evaluation (the Jacobian and the switch
    /// check need only these; the whole result was most of what a step copied).
    feet0: [dynamics::FootResult; 3],
    composite0: crate::spatial::RigidInertia,
    tv: Option<(SVector<f64, 12>, ContactJacobian)>,
    prev: Option<PreviousStep>,
    /// Attempts made from this start so far.
    attempts: u32,
    /// [`energy_balance`] at the start, when the energy control is on.
    balance0: Option<f64>,
}

impl StartCache {
    pub(super) fn new(
        at: State,
        f0: StateRate,
        d0: &DynamicsResult,
        prev: Option<PreviousStep>,
        balance0: Option<f64>,
    ) -> Self {
        StartCache { at, f0, feet0: d0.feet, composite0: d0.composite, tv: None, prev, attempts: 0, balance0 }
    }
}

/// The natural F at a step's end, which is the next step's start: with the bookkeeping when the
/// energy control is on, so that [`energy_balance`] can be read from it.
pub(super) fn end_rate(sys: &System, sp: &SolverParams, s: &State) -> Result<(StateRate, DynamicsResult)> {
    let bookkeeping = sp.energy_tol > 0.0;
    sys.rate(s, &Options { bookkeeping, ..Options::RATES })
}

/// Kinetic + potential energy minus the integrated work of actuators and ground at `y`, from an
/// evaluation there with the bookkeeping (None without): constant along an exact solution, so
/// its change over a step is that step's energy-balance defect, which `solver.energy_tol`
/// bounds. Why a check of its own: the work integrals are not in the error norm, and with the
/// velocities held to 5e-4 N / c alone the defects of the shifts' 5 ms steps added up to 4.5e-5
/// of the integral of |P| over the default cycle, where issue 13 holds it to 1e-6.
pub(super) fn energy_balance(y: &State, d: &DynamicsResult) -> Option<f64> {
    d.bookkeeping.map(|b| b.kinetic_energy + b.potential_energy - y.work_actuators - y.work_contact)
}

/// Whether every foot is clear of the contact law's switching surfaces: not held by the
/// no-adhesion clamp and more than [`SECANT_SURFACE_MARGIN`] from the ground plane.
fn clear_of_switches(feet: &[dynamics::FootResult; 3]) -> bool {
    feet.iter().all(|f| !f.contact.clamped && f.contact.height.abs() >= SECANT_SURFACE_MARGIN)
}

/// Near the switching surfaces (a wheel sliding along z = 0 after a landing, the clamp
/// engaging) F is one-sided along a step even when no switch is seen at its ends, and a secant
/// there is measured across that kink: it made the torque error after the rear leg's chatter
/// several times larger (`docs/decisions.md`, Integrators).
const SECANT_SURFACE_MARGIN: f64 = 1e-6;

/// Shortest step whose secant seeds the next step's df/dt. In the contact transients and the
/// chatter (steps below ~10 us) F changes too fast along a step, and the secant cost more
/// rejected steps than it saved right-hand sides.
const SECANT_MIN_STEP: f64 = 1e-5;

/// The accepted step that ended at a cache's state: F at its start, its slope k2 and length,
/// and whether it may seed the secant df/dt of the next step: no contact switch within it, at
/// least [`SECANT_MIN_STEP`] long, ending [`clear_of_switches`], and accepted at the first try
/// (across a switch or after a rejection the secant is measured poorly, and the difference
/// quotient costs fewer steps than it saves right-hand sides).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct PreviousStep {
    f0: SVector<f64, 12>,
    k2: SVector<f64, 12>,
    h: f64,
    seeds_secant: bool,
}

impl PreviousStep {
    /// The step from F0 = `f0` with slope `k2` and length h, ending with the feet `end`;
    /// `clean`: no switch within it and accepted at the first try.
    pub(super) fn new(
        f0: SVector<f64, 12>,
        k2: SVector<f64, 12>,
        h: f64,
        clean: bool,
        end: &[dynamics::FootResult; 3],
    ) -> Self {
        PreviousStep { f0, k2, h, seeds_secant: clean && h >= SECANT_MIN_STEP && clear_of_switches(end) }
    }

    /// The step before a restored dense step, which the saved step's flag says may seed the
    /// secant (it was judged when that step was accepted, from what a restore no longer has).
    pub(super) fn seeding(f0: SVector<f64, 12>, k2: SVector<f64, 12>, h: f64) -> Self {
        PreviousStep { f0, k2, h, seeds_secant: true }
    }
}

/// What an attempt needs from its start: F0, df/dt, the contact Jacobian, the feet of F0's
/// evaluation, and whether it retries a rejected attempt.
pub(super) struct StepStart {
    pub(super) f0: StateRate,
    pub(super) tv: SVector<f64, 12>,
    pub(super) jac: ContactJacobian,
    pub(super) feet0: [dynamics::FootResult; 3],
    pub(super) retry: bool,
}

/// The slopes of an attempt that the continuous extension of the step needs, should it be
/// accepted (see [`DenseStep`]).
#[derive(Debug, Clone, Copy)]
pub(super) struct Slopes {
    pub(super) k1: StateRate,
    pub(super) k2: StateRate,
    pub(super) k3: StateRate,
    pub(super) hermite: bool,
}

impl Slopes {
    /// The triple's own extension from its k1 and k2.
    pub(super) fn triple(k1: StateRate, k2: StateRate) -> Self {
        Slopes { k1, k2, k3: StateRate::default(), hermite: false }
    }

    /// A cubic extension in Hermite form: its slopes at the start and the end, and the mean
    /// slope (y1 = y0 ⊕ h mean).
    pub(super) fn hermite(start: StateRate, mean: StateRate, end: StateRate) -> Self {
        Slopes { k1: start, k2: mean, k3: end, hermite: true }
    }
}

/// One attempt's end, its scaled error, and the slopes for dense output.
pub(super) struct Attempt {
    pub(super) end: State,
    pub(super) error: f64,
    pub(super) slopes: Slopes,
}

/// What the attempts of one integration share: the right-hand side, the parameters, the start
/// cache, and the step to retry with after a rejection when the attempt knows better than the
/// error controller (ROS34PW2 across a contact switch).
pub(super) struct Stepper<'s> {
    pub(super) sys: &'s System<'s>,
    pub(super) sp: SolverParams,
    /// Borrowed, not owned: the cache is a couple of kB, and moving it in and out of every
    /// dense step was a twentieth of the cycle's time.
    cache: &'s mut Option<StartCache>,
    pub(super) hint: &'s Cell<Option<f64>>,
}

impl<'s> Stepper<'s> {
    pub(super) fn new(
        sys: &'s System<'s>,
        sp: SolverParams,
        cache: &'s mut Option<StartCache>,
        hint: &'s Cell<Option<f64>>,
    ) -> Self {
        Stepper { sys, sp, cache, hint }
    }

    /// F at a step's start from the natural F there: with `solver.sliding`, ROS34PW2 starts
    /// resting feet on the sliding branch; otherwise every method integrates the law as it is.
    pub(super) fn start_rate(
        &self,
        s: &State,
        natural: (StateRate, DynamicsResult),
    ) -> Result<(StateRate, DynamicsResult)> {
        match self.sys.scene.trajectory_feet {
            Feet::Resting => self.sys.resting_from(s, natural),
            Feet::Natural | Feet::Held(_) => Ok(natural),
        }
    }

    /// Whether a foot starts a step from s grazing a switching surface, so that ROS34PW2 hands
    /// it to the triple (F0 there is primed into the cache first, for the step to reuse).
    pub(super) fn grazing_at(&mut self, s: &State) -> Result<bool> {
        self.prime(s)?;
        let feet = &self.cache.as_ref().expect("primed").feet0;
        Ok(hands_to_triple(feet, &self.sys.scene.ground))
    }

    /// Whether the step last accepted may seed the next one's secant df/dt (a dense step keeps
    /// the flag, so that a restored FMU state seeds it alike).
    pub(super) fn seeds_secant(&self) -> bool {
        self.cache.as_ref().and_then(|c| c.prev.as_ref()).is_some_and(|p| p.seeds_secant)
    }

    /// Makes the cache hold F0 at s.
    fn prime(&mut self, s: &State) -> Result<()> {
        if !matches!(&*self.cache, Some(c) if c.at == *s) {
            let natural = self.end_rate(s)?;
            let balance0 = energy_balance(s, &natural.1);
            let (f0, d0) = self.start_rate(s, natural)?;
            *self.cache = Some(StartCache::new(*s, f0, &d0, None, balance0));
        }
        Ok(())
    }

    /// The natural F at a step's end (the next one's start), see [`end_rate`].
    pub(super) fn end_rate(&self, s: &State) -> Result<(StateRate, DynamicsResult)> {
        end_rate(self.sys, &self.sp, s)
    }

    /// The energy-balance defect of the step from the cache's start to its end (`end_balance`,
    /// with the actuators' and the ground's power there, `end_rate`) against `solver.energy_tol`
    /// plus `solver.rtol` times the mean of |P| at the ends, per unit step length h; 0 when the
    /// control is off. The relative part keeps violent motions (a host's pose targets far out of
    /// reach, kilowatts) from being held to the walk's milliwatts, where no step is short enough.
    pub(super) fn energy_error(&self, end_balance: Option<f64>, end_rate: &StateRate, h: f64) -> f64 {
        let Some(c) = self.cache.as_ref() else { return 0.0 };
        match (c.balance0, end_balance) {
            (Some(b0), Some(b1)) if self.sp.energy_tol > 0.0 => {
                let power = |r: &StateRate| r.power_actuators.abs() + r.power_contact.abs();
                let tol = self.sp.energy_tol + self.sp.rtol * 0.5 * (power(&c.f0) + power(end_rate));
                (b1 - b0).abs() / (tol * h)
            }
            _ => 0.0,
        }
    }

    /// F0, df/dt and the contact Jacobian at the start s (from the cache when it holds them),
    /// the start's feet, and whether this is a retry after a rejection.
    ///
    /// T = df/dt (the prescribed joint motion makes f strongly time dependent) comes from the
    /// step before when it can: along that step dF/dt = T + J y', so
    ///   T(t1) ~ (F(t1, y1) - F(t0, y0)) / h - J(y1) k2,
    /// an O(h) estimate that keeps the triple second order (ROS34PW2, a W-method, takes any
    /// T) and saves the right-hand side a difference quotient costs. Otherwise (see
    /// [`PreviousStep`]) it is a forward difference in time with delta = sqrt(eps) max(|t|, 1):
    /// a delta tied to h made T mostly rounding noise, a floor under the error estimate that
    /// pinned stiff grounds at tiny steps.
    pub(super) fn start(&mut self, s: &State) -> Result<StepStart> {
        let sys = self.sys;
        self.prime(s)?;
        let c = self.cache.as_mut().expect("set above");
        // A retry from the same start (after a rejection) does not seed the next step's secant.
        let retry = c.attempts > 0;
        c.attempts += 1;
        let (f0, f0v) = (c.f0, c.f0.to_vec12());
        if c.tv.is_none()
            && let Some(prev) = &c.prev
            && prev.seeds_secant
        {
            let jac = ContactJacobian::new(&sys.scene.ground, s, &c.feet0, &c.composite0);
            c.tv = Some(((f0v - prev.f0) / prev.h - jac.apply(&prev.k2), jac));
        }
        if c.tv.is_none() {
            let dt = 1.5e-8 * s.time.abs().max(1.0);
            let mut st = *s;
            st.time += dt;
            // On the start's branches when a foot slides (the natural law a moment later is
            // the other side of the surface, and its jump over dt would be taken for df/dt).
            let (ft, _) = if c.feet0.iter().any(|f| f.contact.sliding.is_some()) {
                sys.rate(&st, &Options { feet: Feet::Held(c.feet0.map(|f| f.contact.branch())), ..Options::RATES })?
            } else {
                sys.rate(&st, &Options::RATES)?
            };
            c.tv =
                Some(((ft.to_vec12() - f0v) / dt, ContactJacobian::new(&sys.scene.ground, s, &c.feet0, &c.composite0)));
        }
        let (tv, jac) = c.tv.expect("set above");
        Ok(StepStart { f0, tv, jac, feet0: c.feet0, retry })
    }

    /// Makes the end of an accepted step the next one's start: F there (`f0`, `d0`, as the next
    /// step starts from it) and the step itself, for the next step's secant df/dt.
    pub(super) fn accept(
        &mut self,
        at: State,
        f0: StateRate,
        d0: &DynamicsResult,
        prev: PreviousStep,
        balance: Option<f64>,
    ) {
        *self.cache = Some(StartCache::new(at, f0, d0, Some(prev), balance));
    }
}
