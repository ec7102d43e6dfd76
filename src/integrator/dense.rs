//! The continuous extension of an accepted Rosenbrock step ([`DenseStep`]), for dense
//! output. Separate from the steppers: the outputs between steps read only this, never the
//! stepper's state.

use super::tableaus::ROS23_D;
use crate::state::{State, StateRate};

/// One accepted step of the Rosenbrock triple with its continuous extension, for dense output:
/// the integrator steps past a communication point and the outputs there are interpolated, so
/// the steps no longer depend on the communication grid (landing on every 1 ms point cost a
/// sixth of the right-hand sides of the default cycle).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DenseStep {
    pub y0: State,
    pub y1: State,
    /// The triple: its k1 and k2 (y1 = y0 ⊕ h k2). ROS34PW2: the cubic's slopes at the start
    /// (`k1`) and the end (`k3`) in y0's tangent coordinates, and the mean slope
    /// (y1 = y0 ⊕ h k2). The state's cubic is the scheme's continuous extension from its
    /// stages; the work integrals' (the power fields) is the Hermite cubic of the powers at the
    /// step's ends (see `ros34pw2::attempt`).
    pub k1: StateRate,
    pub k2: StateRate,
    pub k3: StateRate,
    pub h: f64,
    /// A cubic in Hermite form from k1, k2, k3 (ROS34PW2) instead of the triple's own.
    pub hermite: bool,
    /// The next step may take its df/dt from this one (see `PreviousStep`).
    pub seeds_secant: bool,
}

impl DenseStep {
    /// The triple: Shampine & Reichelt's continuous extension (second order, equal to y0 and
    /// y1 at the ends): y(t0 + s h) = y0 + h [s (1 - s) k1 + s (s - 2 d) k2] / (1 - 2 d).
    /// ROS34PW2: the cubic in y0's tangent coordinates with end slopes k1, k3 and mean slope
    /// k2 (third order, as the scheme):
    /// xi(s) = h [s k1 + s^2 (3 k2 - 2 k1 - k3) + s^3 (k1 + k3 - 2 k2)].
    pub fn at(&self, t: f64) -> State {
        if t >= self.y1.time {
            return self.y1;
        }
        if t <= self.y0.time {
            return self.y0;
        }
        let s = (t - self.y0.time) / self.h;
        let mut y = if self.hermite {
            let (s2, s3) = (s * s, s * s * s);
            let (c1, c2, c3) = (s - 2.0 * s2 + s3, 3.0 * s2 - 2.0 * s3, s3 - s2);
            let d = self.k1.scaled(self.h * c1).add_scaled(&self.k2, self.h * c2).add_scaled(&self.k3, self.h * c3);
            self.y0.retract(&d, 0.0)
        } else {
            let den = 1.0 - 2.0 * ROS23_D;
            let (a, b) = (s * (1.0 - s) / den, s * (s - 2.0 * ROS23_D) / den);
            self.y0.retract(&self.k1.scaled(self.h * a).add_scaled(&self.k2, self.h * b), 0.0)
        };
        y.time = t;
        y
    }
}
