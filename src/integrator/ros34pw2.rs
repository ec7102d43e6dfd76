//! ROS34PW2 of Rang & Angermann (see [`tableaus::ros34pw2`](super::tableaus::ros34pw2)), the
//! default method, with located contact switches: every foot is held on the branch of the law
//! it starts a step on. Its start cache and df/dt are shared with the triple (`stepper.rs`), its
//! step-size controller too (`rosenbrock.rs`, which hands the steps that start at a grazing foot
//! to the triple).

use super::contact_jacobian::RosenbrockMatrix;
use super::error_norm12;
use super::stepper::{Attempt, PreviousStep, Slopes, StepStart, Stepper, energy_balance};
use super::switches::{left_branch, switch_fraction};
use super::tableaus::ros34pw2::{ALPHA, B, B_EMBEDDED, DENSE, GAMMA, GAMMA_DIAG, GAMMA_SUM};
use crate::dynamics::Options;
use crate::error::{Error, Result};
use crate::ground::Feet;
use crate::state::{State, StateRate};
use nalgebra::{SVector, Vector3};

/// One attempt of ROS34PW2 from s with step h, ending at time t1.
///
/// Every foot is held on the branch of the contact law it starts on, so the stages see a
/// smooth right-hand side and the error estimate measures integration error, not the jump
/// of the law. A step whose end lies past a switching surface is accepted only when the
/// part beyond the switch (estimated from the switching function, see [`switch_fraction`])
/// costs less than a tenth of the tolerance on the held branch; otherwise it is retried to
/// end just past the estimated switch. The next step then starts on the new branch.
pub(super) fn attempt(st: &mut Stepper, s: &State, h: f64, t1: f64) -> Result<Attempt> {
    let (sys, sp) = (st.sys, st.sp);
    let StepStart { f0, tv, jac, feet0: d0_feet, retry } = st.start(s)?;
    let held = Options { feet: Feet::Held(d0_feet.map(|f| f.contact.branch())), ..Options::RATES };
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
            let (fi, _) = sys.rate(&s.retract(&StateRate::from_vec12(&xi, 0.0, 0.0), alpha * h), &held)?;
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
    let natural_end = st.end_rate(&new)?;
    let natural_feet = natural_end.1.feet;
    let balance = energy_balance(&new, &natural_end.1);
    let (f_end, d_end) = st.start_rate(&new, natural_end)?;
    let atol_v = sys.velocity_atol(&sp);
    let mut e = error_norm12(&sp, atol_v, &err, s, &new).max(st.energy_error(balance, &natural_end.0, h));
    let switched = (0..3).any(|i| left_branch(&d0_feet[i].contact, &natural_feet[i].contact, &d_end.feet[i].contact));
    // The held branch's rate at the end: the continuous extension ends on it.
    let mut f_held = f_end;
    if switched && e <= 1.0 {
        let (fh, dh) = sys.rate(&new, &held)?;
        f_held = fh;
        let theta = switch_fraction(&sys.scene.ground, &d0_feet, &natural_feet, &dh.feet, h);
        let beyond = (f_end.to_vec12() - f_held.to_vec12()) * ((1.0 - theta) * h);
        // Just past the switch: a millionth of the retry's length plus 0.1 ps. A switch
        // closer than solver.min_step is stepped over as it is, rather than failing the run.
        let h_retry = theta * h * (1.0 + 1e-6) + 1e-13;
        if error_norm12(&sp, atol_v, &beyond, s, &new) > 0.1 && h_retry >= sp.min_step {
            st.hint.set(Some(h_retry));
            e = e.max(1.0 + 1e-9);
        }
    }
    if e <= 1.0 {
        let prev = PreviousStep::new(f0.to_vec12(), mean.to_vec12(), h, !switched && !retry, &d_end.feet);
        st.accept(new, f_end, &d_end, prev, balance);
    }
    // The continuous extension: the state from the stages (tableaus::ros34pw2::DENSE), a cubic
    // written in Hermite form by its end slopes c1 and c1 + 2 c2 + 3 c3. A Hermite cubic from
    // F(y0) and F(y1) weighs F(y0) by s - 2 s^2 + s^3, and on stiff ground F(y0) carries h lambda
    // times the fast contact mode's offset at the step's start: Hunt-Crossley at k = 1e8 N/m
    // was 3.3e-3 N m off in the middle of a 1.7 ms step and 2e-5 at its ends; the stages are
    // damped by the Rosenbrock matrix. The work integrals keep the Hermite cubic of the powers
    // at the ends: the stages' own powers P(Y_i) are poor (their extension was 9.3e-5 J off the
    // energy mid-step, against the balance's 1e-6 of the integral of |P|).
    let mut c = [SVector::<f64, 12>::zeros(); 3];
    for (m, cm) in c.iter_mut().enumerate() {
        for i in 0..4 {
            *cm += k[i] * DENSE[i][m];
        }
    }
    let start = StateRate::from_vec12(&c[0], f0.power_actuators, f0.power_contact);
    let end = StateRate::from_vec12(&(c[0] + c[1] * 2.0 + c[2] * 3.0), f_held.power_actuators, f_held.power_contact);
    Ok(Attempt { end: new, error: e, slopes: Slopes::hermite(start, mean, end) })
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::input_stage::InputStage;
    use crate::integrator::{Dopri5, Integrator, StepStats, System};
    use crate::params::{Method, Params, SolverParams};
    use crate::scene::Scene;
    use std::cell::Cell;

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
        let scene = Scene::new(&p).unwrap();
        let input = InputStage::new(&scene, 0.0).unwrap();
        let sys = System::new(&scene, &input);
        let mut s0 = crate::Simulation::new(&p).unwrap().state;
        // Inside one 10 ms piece of the stance feet's rolling paths (the prescribed motion is
        // smooth there; at a knot its fourth derivative jumps, which the error's h^4 law sees).
        s0.time = 0.301;
        s0.base.twist.w = Vector3::new(0.6, -0.4, 0.9);
        s0.base.twist.v = Vector3::new(0.05, 0.02, -0.03);
        // The plan stands the robot on the ground wherever it is; lift it clear.
        s0.base.pos.z += 1.0;
        assert!(sys.rate(&s0, &Options::RATES).unwrap().1.feet.iter().all(|f| !f.contact.active));
        let local_error = |h: f64| {
            let mut cache = None;
            let hint = Cell::new(None);
            let mut stepper = Stepper::new(&sys, p.solver, &mut cache, &hint);
            let y = attempt(&mut stepper, &s0, h, s0.time + h).unwrap().end;
            let mut reference = Dopri5 {
                params: SolverParams { rtol: 1e-11, atol: 1e-13, atol_velocity: 1e-13, ..p.solver },
                h_next: 1e-5,
                stats: StepStats::default(),
            };
            let mut r = s0;
            reference.advance(&sys, &mut r, s0.time + h, &mut |_| Ok(())).unwrap();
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
