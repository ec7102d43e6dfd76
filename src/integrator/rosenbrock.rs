//! The two Rosenbrock methods (ROS34PW2, the default, and the modified triple), the location
//! of contact switches along a step, and the steps' continuous extension for dense output
//! (its type, [`DenseStep`], in `dense.rs`; the methods' coefficients in `tableaus.rs`).

use super::contact_jacobian::{ContactJacobian, RosenbrockMatrix};
use super::dense::DenseStep;
use super::tableaus::{ROS23_D, ROS23_E32, ros34pw2};
use super::{Integrator, StepStats, System, adaptive_loop, adaptive_single, error_norm12};
use crate::dynamics::{self, DynamicsResult};
use crate::error::{Error, Result};
use crate::params::{Method, SolverParams};
use crate::state::{State, StateRate};
use nalgebra::{SVector, Vector3};
use std::cell::Cell;

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Rosenbrock {
    pub params: SolverParams,
    pub h_next: f64,
    pub stats: StepStats,
}

/// Whether a foot's contact changed between two evaluations (touchdown, liftoff, the
/// no-adhesion clamp engaging or releasing).
fn switched(a: &crate::contact::ContactForce, b: &crate::contact::ContactForce) -> bool {
    a.active != b.active || a.clamped != b.clamped
}

/// Whether a foot that started a step on branch `a` ends it elsewhere: a sliding foot when it
/// no longer rests (`resting`: the end as the next step starts from it), any other when the
/// law's own branch at the end (`natural`) differs. Coming to rest is not located: it is a
/// band around the surface, not a surface, and the next step starts on the sliding branch.
fn left_branch(
    a: &crate::contact::ContactForce,
    natural: &crate::contact::ContactForce,
    resting: &crate::contact::ContactForce,
) -> bool {
    if a.sliding.is_some() { resting.sliding.is_none() } else { switched(a, natural) }
}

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
}

/// Whether every foot is clear of the contact law's switching surfaces: not held by the
/// no-adhesion clamp and more than [`SECANT_SURFACE_MARGIN`] from the ground plane.
fn clear_of_switches(feet: &[dynamics::FootResult; 3]) -> bool {
    feet.iter().all(|f| !f.contact.clamped && f.contact.height.abs() >= SECANT_SURFACE_MARGIN)
}

/// Near the switching surfaces (a wheel sliding along z = 0 after a landing, the clamp
/// engaging) F is one-sided along a step even when no switch is seen at its ends, and a secant
/// there made the torque error after the rear leg's chatter 1.4e-3..2.0e-3 N m (with the
/// difference quotient, or with this margin, 2.5e-4..5.7e-4 over rtol 0.98e-6..1.02e-6).
const SECANT_SURFACE_MARGIN: f64 = 1e-6;

/// Shortest step whose secant seeds the next step's df/dt. Steps below ~10 us are the contact
/// transients and the chatter, where F changes too fast along the step: there the secant cost
/// more rejected steps than it saved right-hand sides (k = 1e8: 1.04M -> 1.5M right-hand sides
/// without this floor; with it 1.05M, and the default cycle gains 20 % either way).
const SECANT_MIN_STEP: f64 = 1e-5;

/// The accepted step that ended at a cache's state: F at its start, its slope k2 and length,
/// and whether it may seed the secant df/dt of the next step: no contact switch within it, at
/// least [`SECANT_MIN_STEP`] long, ending [`clear_of_switches`], and accepted at the first try
/// (across a switch or after a rejection the secant is measured poorly, and the difference
/// quotient costs fewer steps than it saves right-hand sides).
#[derive(Debug, Clone, Copy, PartialEq)]
struct PreviousStep {
    f0: SVector<f64, 12>,
    k2: SVector<f64, 12>,
    h: f64,
    seeds_secant: bool,
}

/// What an attempt needs from its start: F0, df/dt, the contact Jacobian, the feet of F0's
/// evaluation, and whether it retries a rejected attempt.
struct StepStart {
    f0: StateRate,
    tv: SVector<f64, 12>,
    jac: ContactJacobian,
    feet0: [dynamics::FootResult; 3],
    retry: bool,
}

struct RosenbrockStepper<'s, 'a, 'c, 'h> {
    sys: &'s System<'a>,
    sp: SolverParams,
    /// Borrowed, not owned: the cache is a couple of kB, and moving it in and out of every
    /// dense step was a twentieth of the cycle's time.
    cache: &'c mut Option<StartCache>,
    /// The slopes of the last attempt that the continuous extension of an accepted step
    /// needs (see [`DenseStep`]).
    last: Option<(StateRate, StateRate, StateRate, bool)>,
    /// The step to retry with after a rejection, when the attempt knows better than the error
    /// controller (ROS34PW2 across a contact switch).
    hint: &'h Cell<Option<f64>>,
}

impl RosenbrockStepper<'_, '_, '_, '_> {
    /// One attempt of the configured Rosenbrock scheme from s with step h, ending at time t1.
    fn attempt(&mut self, s: &State, h: f64, t1: f64) -> Result<(State, f64)> {
        if self.sp.method == Method::Ros34pw2 {
            self.prime(s)?;
            let c = &self.sys.model.params.contact;
            let feet = &self.cache.as_ref().expect("primed").feet0;
            // A sliding foot is on its surface by design; ROS34PW2 holds it there.
            let sliding = feet.iter().any(|f| f.contact.sliding.is_some());
            if sliding || !feet.iter().any(|f| grazing(f, c)) {
                return self.attempt_ros34pw2(s, h, t1);
            }
        }
        self.attempt_ros23(s, h, t1)
    }

    /// F at a step's start from the natural F there: with `solver.sliding`, ROS34PW2 starts
    /// resting feet on the sliding branch; otherwise every method integrates the law as it is.
    fn start_rate(&self, s: &State, natural: (StateRate, DynamicsResult)) -> Result<(StateRate, DynamicsResult)> {
        if self.sp.slides() { self.sys.resting_from(s, natural) } else { Ok(natural) }
    }

    /// Makes the cache hold F0 at s.
    fn prime(&mut self, s: &State) -> Result<()> {
        if !matches!(&*self.cache, Some(c) if c.at == *s) {
            let (f0, d0) = self.start_rate(s, self.sys.rate(s)?)?;
            *self.cache = Some(StartCache {
                at: *s,
                f0,
                feet0: d0.feet,
                composite0: d0.composite,
                tv: None,
                prev: None,
                attempts: 0,
            });
        }
        Ok(())
    }

    /// F0, df/dt and the contact Jacobian at the start s (from the cache when it holds them),
    /// the start's feet, and whether this is a retry after a rejection.
    fn start(&mut self, s: &State) -> Result<StepStart> {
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
            let jac = ContactJacobian::new(sys.model, s, &c.feet0, &c.composite0);
            c.tv = Some(((f0v - prev.f0) / prev.h - jac.apply(&prev.k2), jac));
        }
        if c.tv.is_none() {
            let dt = 1.5e-8 * s.time.abs().max(1.0);
            let mut st = *s;
            st.time += dt;
            // On the start's branches when a foot slides (the natural law a moment later is
            // the other side of the surface, and its jump over dt would be taken for df/dt).
            let (ft, _) = if c.feet0.iter().any(|f| f.contact.sliding.is_some()) {
                sys.rate_in(&st, Some(&c.feet0.map(|f| f.contact.mode())))?
            } else {
                sys.rate(&st)?
            };
            c.tv = Some(((ft.to_vec12() - f0v) / dt, ContactJacobian::new(sys.model, s, &c.feet0, &c.composite0)));
        }
        let (tv, jac) = c.tv.expect("set above");
        Ok(StepStart { f0, tv, jac, feet0: c.feet0, retry })
    }

    /// One attempt of the modified Rosenbrock triple from s with step h, ending at time t1.
    fn attempt_ros23(&mut self, s: &State, h: f64, t1: f64) -> Result<(State, f64)> {
        let (sys, sp) = (self.sys, self.sp);
        let StepStart { f0, tv, jac, feet0: d0_feet, retry } = self.start(s)?;
        let f0v = f0.to_vec12();
        let lu = RosenbrockMatrix::new(&jac, ROS23_D * h);
        let singular = || Error::Integration { time: s.time, cause: "singular Rosenbrock matrix".into() };
        let hd_t = tv * (h * ROS23_D);
        let k1v = lu.solve(&(f0v + hd_t)).ok_or_else(singular)?;
        let k1 = StateRate::from_vec12(&k1v, f0.power_actuators, f0.power_contact);
        let (f1, _) = sys.rate(&s.retract(&k1.scaled(0.5 * h), 0.5 * h))?;
        let f1v = f1.to_vec12();
        let k2v = lu.solve(&(f1v - k1v)).ok_or_else(singular)? + k1v;
        let k2 = StateRate::from_vec12(&k2v, f1.power_actuators, f1.power_contact);
        let mut new = s.retract(&k2.scaled(h), h);
        new.time = t1;
        let (f2, d2) = sys.rate(&new)?;
        let k3v =
            lu.solve(&(f2.to_vec12() - (k2v - f1v) * ROS23_E32 - (k1v - f0v) * 2.0 + hd_t)).ok_or_else(singular)?;
        let err = (k1v - 2.0 * k2v + k3v) * (h / 6.0);
        let mut e = error_norm12(&sp, sp.velocity_atol(), &err, s, &new);
        // Across a contact switch the contact law jumps (Fz = -c1 zdot at z = 0-, the
        // tangential damping on or off), so the error estimate measures the jump rather than
        // integration error and no step short enough to pass it exists: the step halves down
        // to picometre motions of the wheel. A step of at most switch_step is accepted there.
        let switched = (0..3).any(|i| switched(&d0_feet[i].contact, &d2.feet[i].contact));
        if e.is_finite() && h <= sp.switch_step && switched {
            e = e.min(1.0);
        }
        self.last = Some((k1, k2, StateRate::default(), false));
        if e <= 1.0 {
            let prev = Some(PreviousStep {
                f0: f0v,
                k2: k2v,
                h,
                seeds_secant: !switched && !retry && h >= SECANT_MIN_STEP && clear_of_switches(&d2.feet),
            });
            let (f2, d2) = self.start_rate(&new, (f2, d2))?;
            *self.cache = Some(StartCache {
                at: new,
                f0: f2,
                feet0: d2.feet,
                composite0: d2.composite,
                tv: None,
                prev,
                attempts: 0,
            });
        }
        Ok((new, e))
    }

    /// One attempt of ROS34PW2 (see [`ros34pw2`]) from s with step h, ending at time t1.
    ///
    /// Every foot is held on the branch of the contact law it starts on, so the stages see a
    /// smooth right-hand side and the error estimate measures integration error, not the jump
    /// of the law. A step whose end lies past a switching surface is accepted only when the
    /// part beyond the switch (estimated from the switching function, see [`switch_fraction`])
    /// costs less than a tenth of the tolerance on the held branch; otherwise it is retried to
    /// end just past the estimated switch. The next step then starts on the new branch.
    fn attempt_ros34pw2(&mut self, s: &State, h: f64, t1: f64) -> Result<(State, f64)> {
        use ros34pw2::{ALPHA, B, B_EMBEDDED, GAMMA, GAMMA_DIAG, GAMMA_SUM};
        let (sys, sp) = (self.sys, self.sp);
        let StepStart { f0, tv, jac, feet0: d0_feet, retry } = self.start(s)?;
        let modes = d0_feet.map(|f| f.contact.mode());
        let lu = RosenbrockMatrix::new(&jac, GAMMA_DIAG * h);
        let singular = || Error::Integration { time: s.time, cause: "singular Rosenbrock matrix".into() };
        let mut k = [SVector::<f64, 12>::zeros(); 4];
        let mut powers = [(f0.power_actuators, f0.power_contact); 4];
        for i in 0..4 {
            let fi = if i == 0 {
                f0.to_vec12()
            } else {
                let mut xi = k[0] * (h * ALPHA[i][0]);
                for j in 1..i {
                    xi += k[j] * (h * ALPHA[i][j]);
                }
                let alpha: f64 = ALPHA[i].iter().sum();
                let (fi, _) =
                    sys.rate_in(&s.retract(&StateRate::from_vec12(&xi, 0.0, 0.0), alpha * h), Some(&modes))?;
                powers[i] = (fi.power_actuators, fi.power_contact);
                local_rate(&fi, &xi)
            };
            // (I - h g J) k_i = F_i + h J sum_j g_ij k_j + g_i h T.
            let mut rhs = fi + tv * (GAMMA_SUM[i] * h);
            if i > 0 {
                let mut acc = k[0] * GAMMA[i][0];
                for j in 1..i {
                    acc += k[j] * GAMMA[i][j];
                }
                rhs += jac.apply(&acc) * h;
            }
            k[i] = lu.solve(&rhs).ok_or_else(singular)?;
        }
        let (mut mean, mut err) = (SVector::<f64, 12>::zeros(), SVector::<f64, 12>::zeros());
        let (mut pa, mut pc) = (0.0, 0.0);
        for i in 0..4 {
            mean += k[i] * B[i];
            err += k[i] * (h * (B[i] - B_EMBEDDED[i]));
            pa += powers[i].0 * B[i];
            pc += powers[i].1 * B[i];
        }
        let mean = StateRate::from_vec12(&mean, pa, pc);
        let mut new = s.retract(&mean.scaled(h), h);
        new.time = t1;
        let natural_end = sys.rate(&new)?;
        let natural_feet = natural_end.1.feet;
        let (f_end, d_end) = self.start_rate(&new, natural_end)?;
        let mut e = error_norm12(&sp, sp.velocity_atol(), &err, s, &new);
        let switched =
            (0..3).any(|i| left_branch(&d0_feet[i].contact, &natural_feet[i].contact, &d_end.feet[i].contact));
        // The held branch's rate at the end: the continuous extension ends on it.
        let mut f_held = f_end;
        if switched && e <= 1.0 {
            let (fh, dh) = sys.rate_in(&new, Some(&modes))?;
            f_held = fh;
            let theta = switch_fraction(&sys.model.params.contact, &d0_feet, &natural_feet, &dh.feet, h);
            let beyond = (f_end.to_vec12() - f_held.to_vec12()) * ((1.0 - theta) * h);
            // Just past the switch: a millionth of the retry's length plus 0.1 ps. A switch
            // closer than solver.min_step is stepped over as it is, rather than failing the run.
            let retry = theta * h * (1.0 + 1e-6) + 1e-13;
            if error_norm12(&sp, sp.velocity_atol(), &beyond, s, &new) > 0.1 && retry >= sp.min_step {
                self.hint.set(Some(retry));
                e = e.max(1.0 + 1e-9);
            }
        }
        let end_slope = StateRate::from_vec12(
            &local_rate(&f_held, &(mean.to_vec12() * h)),
            f_held.power_actuators,
            f_held.power_contact,
        );
        self.last = Some((f0, mean, end_slope, true));
        if e <= 1.0 {
            let prev = Some(PreviousStep {
                f0: f0.to_vec12(),
                k2: mean.to_vec12(),
                h,
                seeds_secant: !switched && !retry && h >= SECANT_MIN_STEP && clear_of_switches(&d_end.feet),
            });
            *self.cache = Some(StartCache {
                at: new,
                f0: f_end,
                feet0: d_end.feet,
                composite0: d_end.composite,
                tv: None,
                prev,
                attempts: 0,
            });
        }
        Ok((new, e))
    }
}

/// Whether a foot starts a step within [`GRAZING_MARGIN`] of a switching surface (its height,
/// or its unclamped normal force over k).
fn grazing(f: &dynamics::FootResult, c: &crate::params::ContactParams) -> bool {
    let z = f.contact.height;
    z.abs() < GRAZING_MARGIN || (f.contact.active && crate::contact::near_clamp(c, z, f.vel.z, GRAZING_MARGIN))
}

/// Within this distance of a switching surface ROS34PW2 hands the step to the triple.
///
/// A grazing foot (a wheel lifting off with micrometres per second, a sliding wheel skimming
/// the ground) switches by the hundred at femtometre heights. On stiff ground, locating each
/// switch was ruinous (3.7M right-hand sides per cycle at k = 1e6, 15M at 1e7, 37M at 1e8,
/// where the triple takes 0.14M, 0.43M, 1.04M), and letting ROS34PW2's third-order error
/// control step across the jumps instead was little better (0.95M, 1.7M, 6.0M). The triple
/// copes with jumps best, so it takes the steps that start there; the two share the start
/// cache, df/dt and the step-size controller (both control a second-order error).
const GRAZING_MARGIN: f64 = 1e-9;

/// Where in a step (0..1) the first foot that changed branch crossed its switching surface:
/// the root of its switching function between the step's ends, the height for touchdown and
/// liftoff (cubic Hermite with the rim point's vertical velocity, Newton from the chord's
/// root), the unclamped normal force -c1 zdot - k z for the no-adhesion clamp (the chord).
/// Both are functions of the state alone and smooth along a step held on one branch, so the
/// estimate improves as the retries close in. (The chord alone landed 0.2-1 % short of the
/// root when the foot accelerated, and the retries then crept up on it geometrically.)
/// A sliding foot leaves its branch when its share lambda (`held`: the end evaluated on the
/// step's branches) leaves [0, 1]; the chord of lambda - bound locates that.
fn switch_fraction(
    c: &crate::params::ContactParams,
    before: &[dynamics::FootResult; 3],
    after: &[dynamics::FootResult; 3],
    held: &[dynamics::FootResult; 3],
    h: f64,
) -> f64 {
    let g = |f: &dynamics::FootResult, by_height: bool| {
        if by_height { f.contact.height } else { crate::contact::unclamped_normal(c, f.contact.height, f.vel.z) }
    };
    let mut theta = 1.0f64;
    for ((a, b), held) in before.iter().zip(after).zip(held) {
        if let (Some(l0), Some(l1)) = (a.contact.sliding, held.contact.sliding) {
            let bound = if l1 > 1.0 { 1.0 } else { 0.0 };
            if !(0.0..=1.0).contains(&l1) {
                theta = theta.min(((l0 - bound) / (l0 - l1)).clamp(0.0, 1.0));
            }
            continue;
        }
        if !switched(&a.contact, &b.contact) {
            continue;
        }
        let by_height = a.contact.active != b.contact.active;
        let (g0, g1) = (g(a, by_height), g(b, by_height));
        if !(g0 != g1 && g0 * g1 <= 0.0) {
            continue;
        }
        let mut s = g0 / (g0 - g1);
        if by_height {
            // The height's rate is the rim point's vertical velocity: Newton on the cubic
            // Hermite interpolant of the height, from the chord's root.
            let (d0, d1) = (a.vel.z * h, b.vel.z * h);
            for _ in 0..8 {
                let (s2, s3) = (s * s, s * s * s);
                let p = g0 * (2.0 * s3 - 3.0 * s2 + 1.0)
                    + d0 * (s3 - 2.0 * s2 + s)
                    + g1 * (3.0 * s2 - 2.0 * s3)
                    + d1 * (s3 - s2);
                let dp = g0 * (6.0 * s2 - 6.0 * s)
                    + d0 * (3.0 * s2 - 4.0 * s + 1.0)
                    + g1 * (6.0 * s - 6.0 * s2)
                    + d1 * (3.0 * s2 - 2.0 * s);
                if dp == 0.0 {
                    break;
                }
                let next = (s - p / dp).clamp(0.0, 1.0);
                if (next - s).abs() < 1e-15 {
                    s = next;
                    break;
                }
                s = next;
            }
        }
        theta = theta.min(s);
    }
    theta.clamp(0.0, 1.0)
}

/// The rate of a state y0 ⊕ xi expressed in the tangent coordinates xi at y0: the orientation
/// is y0's times exp(xi_ang), so d xi_ang / dt = dexp^-1(w) = w + 1/2 xi_ang x w + O(|xi|^2 w).
/// The triple's order 2 does not see the correction; a third-order scheme loses its order on
/// a turning platform without it. (The 1/12 xi x (xi x w) term is fourth order here.)
fn local_rate(f: &StateRate, xi: &SVector<f64, 12>) -> SVector<f64, 12> {
    let mut v = f.to_vec12();
    let xi_ang = Vector3::new(xi[3], xi[4], xi[5]);
    let corr = xi_ang.cross(&f.ang) * 0.5;
    v[3] += corr.x;
    v[4] += corr.y;
    v[5] += corr.z;
    v
}

impl Rosenbrock {
    /// One accepted step from `from` for dense output. `cache` carries F0 (and df/dt, J) from
    /// one call to the next; `before` is the step that ended at `from`, if any. The cache is a
    /// function of `from` and `before`, rebuilt when missing (an FMU state restored from
    /// bytes), so dropping it changes no bit of the result.
    pub fn step_dense(
        &mut self,
        sys: &System,
        from: &State,
        before: Option<&DenseStep>,
        cache: &mut Option<StartCache>,
        limit: f64,
    ) -> Result<DenseStep> {
        let sp = self.params;
        let e0 = sys.evaluations.get();
        if cache.is_none()
            && let Some(b) = before
            && b.seeds_secant
            && b.y1 == *from
        {
            let (f0, d0) = sys.rate(from)?;
            let prev =
                PreviousStep { f0: sys.rate(&b.y0)?.0.to_vec12(), k2: b.k2.to_vec12(), h: b.h, seeds_secant: true };
            *cache = Some(StartCache {
                at: *from,
                f0,
                feet0: d0.feet,
                composite0: d0.composite,
                tv: None,
                prev: Some(prev),
                attempts: 0,
            });
        }
        let hint = Cell::new(None);
        let mut stepper = RosenbrockStepper { sys, sp, cache, last: None, hint: &hint };
        let mut y = *from;
        let out =
            adaptive_single(&sp, 3.0, &mut self.h_next, &mut self.stats, &mut y, limit, Some(&hint), |s, h, t1| {
                stepper.attempt(s, h, t1)
            });
        self.stats.evaluations += sys.evaluations.get() - e0;
        let h = out?;
        let (k1, k2, k3, hermite) = stepper.last.expect("an accepted step made an attempt");
        let seeds_secant = stepper.cache.as_ref().and_then(|c| c.prev.as_ref()).is_some_and(|p| p.seeds_secant);
        Ok(DenseStep { y0: *from, y1: y, k1, k2, k3, h, hermite, seeds_secant })
    }
}

impl Integrator for Rosenbrock {
    /// One step of the modified Rosenbrock triple of Shampine & Reichelt (SIAM J. Sci. Comput.
    /// 18, 1997, §4.1; MATLAB's ode23s), on the Lie group of platform poses:
    ///   W = I - h d J,  k1 = W^-1 (F0 + h d T),  F1 = f(t + h/2, y + h/2 k1),
    ///   k2 = W^-1 (F1 - k1) + k1,  y1 = y + h k2,  F2 = f(t + h, y1),
    ///   k3 = W^-1 (F2 - e32 (k2 - F1) - 2 (k1 - F0) + h d T),  err = h/6 (k1 - 2 k2 + k3).
    /// The second-order solution comes with a third-order error estimate, so the step grows
    /// like tol^(1/3) (the first-order estimate of ROS2 forced tol^(1/2) and 5 us steps).
    /// T = df/dt (the prescribed joint motion makes f strongly time dependent) comes from the
    /// step before when it can: along that step dF/dt = T + J y', so
    ///   T(t1) ~ (F(t1, y1) - F(t0, y0)) / h - J(y1) k2,
    /// an O(h) estimate that keeps the method second order and saves the right-hand side a
    /// difference quotient costs (54.5k -> 44.4k per default cycle, for 5 % more steps).
    /// Otherwise (see `PreviousStep`) it is a forward difference in time with
    /// delta = sqrt(eps) max(|t|, 1): a delta tied to h (it was 1e-7 h) made T mostly rounding
    /// noise, which set a floor under the error estimate and pinned stiff
    /// grounds at 50 us steps (k = 1e7: 9 s per cycle; 2.6 s after that fix).
    fn advance(&mut self, sys: &System, state: &mut State, t_end: f64) -> Result<()> {
        let sp = self.params;
        let mut cache = None;
        let hint = Cell::new(None);
        let mut stepper = RosenbrockStepper { sys, sp, cache: &mut cache, last: None, hint: &hint };
        let e0 = sys.evaluations.get();
        let out = adaptive_loop(&sp, 3.0, &mut self.h_next, &mut self.stats, state, t_end, Some(&hint), |s, h, t1| {
            stepper.attempt(s, h, t1)
        });
        self.stats.evaluations += sys.evaluations.get() - e0;
        out
    }
    fn next_step(&self) -> f64 {
        self.h_next
    }
    fn set_next_step(&mut self, h: f64) {
        self.h_next = h;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::input_stage::InputStage;
    use crate::integrator::Dopri5;
    use crate::model::Model;
    use crate::params::Params;

    /// The local error of one ROS34PW2 step against Dormand–Prince at rtol 1e-11 on a smooth
    /// flight phase (no gravity, the robot 1 m above the ground, the legs moving as in a shift, the platform spinning at
    /// about 1 rad/s): a third-order method's local error is O(h^4), so halving h divides it by
    /// ~16. Without the rotation correction of the stages (`local_rate`) it is O(h^3) on a
    /// turning platform, and the ratios drop to 10.8 and 8.5 (the triple's are ~8).
    #[test]
    #[allow(clippy::field_reassign_with_default)]
    fn ros34pw2_local_error_is_fourth_order_on_a_spinning_platform() {
        let mut p = Params::default();
        p.gravity = 0.0;
        p.solver.method = Method::Ros34pw2;
        let model = Model::new(&p).unwrap();
        let input = InputStage::new(&model, 0.0).unwrap();
        let sys = System::new(&model, &input);
        let mut s0 = crate::Simulation::new(&p).unwrap().state;
        // Inside one 10 ms piece of the stance feet's rolling paths (the prescribed motion is
        // smooth there; at a knot its fourth derivative jumps, which the error's h^4 law sees).
        s0.time = 0.301;
        s0.base.twist.w = Vector3::new(0.6, -0.4, 0.9);
        s0.base.twist.v = Vector3::new(0.05, 0.02, -0.03);
        // The plan stands the robot on the ground wherever it is; lift it clear.
        s0.base.pos.z += 1.0;
        assert!(sys.rate(&s0).unwrap().1.feet.iter().all(|f| !f.contact.active));
        let local_error = |h: f64| {
            let mut cache = None;
            let hint = Cell::new(None);
            let mut stepper = RosenbrockStepper { sys: &sys, sp: p.solver, cache: &mut cache, last: None, hint: &hint };
            let (y, _) = stepper.attempt_ros34pw2(&s0, h, s0.time + h).unwrap();
            let mut reference = Dopri5 {
                params: SolverParams { rtol: 1e-11, atol: 1e-13, atol_velocity: 1e-13, ..p.solver },
                h_next: 1e-5,
                stats: StepStats::default(),
            };
            let mut r = s0;
            reference.advance(&sys, &mut r, s0.time + h).unwrap();
            let dq = (r.base.rot.inverse() * y.base.rot).angle();
            (y.base.pos - r.base.pos).norm()
                + dq
                + (y.base.twist.w - r.base.twist.w).norm() * h
                + (y.base.twist.v - r.base.twist.v).norm() * h
        };
        let e: Vec<f64> = [4e-3, 2e-3, 1e-3].iter().map(|&h| local_error(h)).collect();
        for w in e.windows(2) {
            let ratio = w[0] / w[1];
            assert!((12.0..21.0).contains(&ratio), "local errors {e:?}: ratio {ratio}, want ~16");
        }
    }
}
