//! The wheels' prescribed spin (joint 4) over time: the hook the input stage reads for every
//! source (braked today, as the walk has them), where a drive plan or a host's wheel speeds go.
//! Apart from the input stage so that the scene, which carries the plan, need not import it.

use crate::ik::{JointMotion, WheelMotion};

/// The wheels' prescribed spin (joint 4) over time, the same for every input source.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub enum WheelPlan {
    /// Every wheel braked at angle 0, as the walk has them (the default).
    #[default]
    Braked,
    /// Each wheel `i` spun up from rest at `start` to the rate `rate[i]` (rad/s) over `rise`
    /// seconds with the quintic smoothstep (rate, acceleration and jerk continuous: a C2
    /// motion, as the leg joints'), then held at that rate.
    SpinUp { rate: [f64; 3], start: f64, rise: f64 },
}

impl WheelPlan {
    /// The motion of each wheel at `t`.
    pub fn sample(&self, t: f64) -> [WheelMotion; 3] {
        match *self {
            WheelPlan::Braked => [WheelMotion::braked(0.0); 3],
            WheelPlan::SpinUp { rate, start, rise } => {
                let tau = t - start;
                // sigma(x) = 10x^3 - 15x^4 + 6x^5, its integral and derivative, in x = tau / rise.
                let (angle, share, slope) = if tau <= 0.0 {
                    (0.0, 0.0, 0.0)
                } else if tau >= rise {
                    (tau - 0.5 * rise, 1.0, 0.0)
                } else {
                    let x = tau / rise;
                    let (x2, x3) = (x * x, x * x * x);
                    (
                        rise * x2 * x2 * (2.5 - 3.0 * x + x2),
                        x3 * (10.0 - 15.0 * x + 6.0 * x2),
                        30.0 * x2 * (1.0 - x) * (1.0 - x) / rise,
                    )
                };
                rate.map(|w| WheelMotion { q: w * angle, qd: w * share, qdd: w * slope })
            }
        }
    }

    /// Sets joint 4 of `legs` to the plan at `t` (a braked plan leaves the braked default).
    pub fn apply(&self, t: f64, legs: &mut [JointMotion; 3]) {
        if *self != WheelPlan::Braked {
            for (leg, w) in legs.iter_mut().zip(self.sample(t)) {
                leg.wheel = w;
            }
        }
    }
}
