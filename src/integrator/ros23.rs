//! The modified Rosenbrock triple of Shampine & Reichelt (SIAM J. Sci. Comput. 18, 1997,
//! §4.1; MATLAB's ode23s), on the Lie group of platform poses:
//!   W = I - h d J,  k1 = W^-1 (F0 + h d T),  F1 = f(t + h/2, y + h/2 k1),
//!   k2 = W^-1 (F1 - k1) + k1,  y1 = y + h k2,  F2 = f(t + h, y1),
//!   k3 = W^-1 (F2 - e32 (k2 - F1) - 2 (k1 - F0) + h d T),  err = h/6 (k1 - 2 k2 + k3).
//! The second-order solution comes with a third-order error estimate, so the step grows like
//! tol^(1/3) (a first-order estimate, as ROS2's, would force tol^(1/2)). It is
//! `Method::Rosenbrock`, and it takes the steps of ROS34PW2 that start at a grazing foot,
//! because it copes with the jumps of the contact law best. T = df/dt and the start cache are
//! shared with ROS34PW2 (`stepper.rs`).

use super::contact_jacobian::RosenbrockMatrix;
use super::error_norm12;
use super::stepper::{Attempt, PreviousStep, Slopes, StepStart, Stepper, energy_balance};
use super::switches::switched;
use super::tableaus::{ROS23_D, ROS23_E32};
use crate::dynamics::Options;
use crate::error::{Error, Result};
use crate::state::{State, StateRate};

/// One attempt of the triple from s with step h, ending at time t1.
pub(super) fn attempt(st: &mut Stepper, s: &State, h: f64, t1: f64) -> Result<Attempt> {
    let (sys, sp) = (st.sys, st.sp);
    let StepStart { f0, tv, jac, feet0: d0_feet, retry } = st.start(s)?;
    let f0v = f0.to_vec12();
    let lu = RosenbrockMatrix::new(&jac, ROS23_D * h);
    let singular = || Error::Integration { time: s.time, cause: "singular Rosenbrock matrix".into() };
    let hd_t = tv * (h * ROS23_D);
    let k1v = lu.solve(&(f0v + hd_t)).ok_or_else(singular)?;
    let k1 = StateRate::from_vec12(&k1v, f0.power_actuators, f0.power_contact);
    let (f1, _) = sys.rate(&s.retract(&k1.scaled(0.5 * h), 0.5 * h), &Options::RATES)?;
    let f1v = f1.to_vec12();
    let k2v = lu.solve(&(f1v - k1v)).ok_or_else(singular)? + k1v;
    let k2 = StateRate::from_vec12(&k2v, f1.power_actuators, f1.power_contact);
    let mut new = s.retract(&k2.scaled(h), h);
    new.time = t1;
    // At the end with the bookkeeping when the energy control is on, which holds the triple's
    // steps as it holds ROS34PW2's.
    let (f2, d2) = st.end_rate(&new)?;
    let balance = energy_balance(&new, &d2);
    let k3v = lu.solve(&(f2.to_vec12() - (k2v - f1v) * ROS23_E32 - (k1v - f0v) * 2.0 + hd_t)).ok_or_else(singular)?;
    let err = (k1v - 2.0 * k2v + k3v) * (h / 6.0);
    let mut e = error_norm12(&sp, sys.velocity_atol(&sp), &err, s, &new).max(st.energy_error(balance, &f2, h));
    // Across a contact switch the contact law jumps (Fz = -c1 zdot at z = 0-, the
    // tangential damping on or off), so the error estimate measures the jump rather than
    // integration error and no step short enough to pass it exists: the step halves down
    // to picometre motions of the wheel. A step of at most switch_step is accepted there.
    let switched = (0..3).any(|i| switched(&d0_feet[i].contact, &d2.feet[i].contact));
    if e.is_finite() && h <= sp.switch_step && switched {
        e = e.min(1.0);
    }
    if e <= 1.0 {
        let prev = PreviousStep::new(f0v, k2v, h, !switched && !retry, &d2.feet);
        let (f2, d2) = st.start_rate(&new, (f2, d2))?;
        st.accept(new, f2, &d2, prev, balance);
    }
    Ok(Attempt { end: new, error: e, slopes: Slopes::triple(k1, k2) })
}
