//! The balance of a swing: the body path that keeps the robot on its two stance feet (a
//! linear-inverted-pendulum boundary-value problem about the stance line, legs' own dynamics
//! included) and the planned centre of mass it is aimed with. Separate because it is the one
//! solver of the plan: a grid, an inverse dynamics per node and a tridiagonal solve.

use super::paths::{Path, path_from_velocity};
use super::{BodyMotion, PointMotion, SwingWindow};
use crate::dynamics::{self, BaseState};
use crate::error::Result;
use crate::ground::Feet;
use crate::orientation::EulerZyx;
use crate::scene::Scene;
use crate::spatial::Motion;
use nalgebra::{UnitQuaternion, Vector3};

/// Grid of the balance problem over a swing.
const BALANCE_NODES: usize = 200;
/// Most corrections of the balanced path.
const BALANCE_ITERATIONS: usize = 8;
/// Each correction is taken this much larger than the pendulum model asks: the stance legs fold
/// as the body moves, so not the whole mass moves with it and a plain correction leaves about a
/// sixth of the moment (five or six corrections to 1e-3 N m); over-relaxed by 1.2, a fiftieth
/// (three). Any response between 0 and 1.6 of the model's still converges.
const BALANCE_RELAXATION: f64 = 1.2;
/// The corrections stop once the largest moment about the stance line that the last one
/// corrected is below this, N m: what is left after it is a few hundredths of it, far below
/// the 0.05 N m the swing's balance is held to.
pub(super) const BALANCE_TOLERANCE: f64 = 2e-3;
/// The same for the rounds of a replan before its last, N m. Their body path only sets where
/// the stance feet roll and creep to (the feet the last round balances against), and the last
/// round still balances to [`BALANCE_TOLERANCE`] against those feet. A corrected pass leaves
/// about a fiftieth of the moment, so this stops the early rounds a pass or two sooner (7 grid
/// passes per replan instead of 10-11, a third of the balance's cost); the default cycle's
/// events, slip, tilt and torque peaks (`walk_report`) did not move in their printed digits.
pub(super) const EARLY_ROUND_TOLERANCE: f64 = 0.1;

/// The correction of the pendulum path at the grid nodes (offset along the normal and its
/// acceleration): a replan's later rounds start from the earlier round's (their feet differ by
/// the rolling and creep, millimetres), about 1 N m from balance instead of 7, and need three or
/// four corrections to the tolerance (10-11 grid passes per replan against 18 before).
#[derive(Debug, Clone, Default)]
pub(super) struct BalanceCorrection {
    ds: Vec<f64>,
    dsa: Vec<f64>,
    /// Mean centre-of-mass height over the grid above the ground, m, from the first pass.
    height: Option<f64>,
}

/// Body path of a swing: the linear-inverted-pendulum "capture" path across the stance line
/// (distance d_min cosh(w (t - t_mid)) from it, w = sqrt(g / z_com)), corrected along the
/// line's normal so that the moment about the stance line that the planned motion, legs
/// included, asks of the ground vanishes at every grid node.
pub(super) struct SwingBody<'a> {
    pub(super) scene: &'a Scene,
    pub(super) w: SwingWindow,
    /// The feet's planned paths (the stance feet roll, the swing foot swings).
    pub(super) feet: [Path; 3],
    pub(super) body_mid: Vector3<f64>,
    pub(super) normal: Vector3<f64>,
    pub(super) d_min: f64,
    pub(super) omega: f64,
}

impl SwingBody<'_> {
    fn pendulum(&self, t: f64) -> PointMotion {
        let tau = t - 0.5 * (self.w.start + self.w.end);
        let (w, d) = (self.omega, self.d_min);
        let (sh, ch) = (crate::math::sinh(w * tau), crate::math::cosh(w * tau));
        PointMotion {
            pos: self.body_mid + self.normal * (d * (ch - 1.0)),
            vel: self.normal * (d * w * sh),
            acc: self.normal * (d * w * w * ch),
        }
    }

    pub(super) fn feet_at(&self, t: f64) -> [PointMotion; 3] {
        std::array::from_fn(|i| self.feet[i].eval(t))
    }

    /// The moment about the stance line (along `along`) of the ground wrench the planned motion
    /// needs, and, with `com_height`, the centre-of-mass height above the ground (the sweep's
    /// bookkeeping, a fifth of its cost; None without).
    fn line_moment(&self, t: f64, body: &PointMotion, com_height: bool) -> Result<(f64, Option<f64>)> {
        let feet = self.feet_at(t);
        let bm = BodyMotion { origin: *body, ..Default::default() };
        // The three legs' closed forms in lanes: the same bits as leg by leg, at half the cost.
        let legs = crate::leg_motion::legs_motion(
            &self.scene.model,
            &bm,
            &feet,
            self.scene.params.gait.knee,
            t,
            crate::ik::Angles::Computed,
        )?;
        let base = BaseState {
            pos: body.pos,
            rot: UnitQuaternion::identity(),
            twist: Motion { w: Vector3::zeros(), v: body.vel },
        };
        // With every foot off the ground the platform's acceleration is the free one; the
        // ground must supply I_c (a_planned - a_free) (level platform: body axes are world axes).
        // Without the bookkeeping the sweep gives the same bits of the acceleration and
        // composite inertia.
        let options = dynamics::Options { bookkeeping: com_height, feet: Feet::AIRBORNE };
        let d = dynamics::evaluate(&self.scene.model, &self.scene.ground, &base, &legs, &options);
        let wrench = d.composite.apply(&Motion { w: -d.base_acc.w, v: body.acc - d.base_acc.v });
        let leg = self.w.leg - 1;
        let stance: Vec<Vector3<f64>> = (0..3).filter(|&i| i != leg).map(|i| feet[i].pos).collect();
        let along = (stance[1] - stance[0]).normalize();
        let about_line = wrench.n + (body.pos - stance[0]).cross(&wrench.f);
        let ground = self.scene.ground.height();
        Ok((along.dot(&about_line), d.bookkeeping.map(|b| b.com.z - ground)))
    }

    /// Grid nodes (time, motion) of the balanced path, corrected from `warm` (the correction
    /// of an earlier round, or empty) until the moment is within `tolerance`; `warm` is left
    /// holding the correction found.
    pub(super) fn nodes(&self, warm: &mut BalanceCorrection, tolerance: f64) -> Result<Vec<(f64, PointMotion)>> {
        let n = BALANCE_NODES;
        let (t0, t1) = (self.w.start, self.w.end);
        let dt = (t1 - t0) / n as f64;
        let times: Vec<f64> = (0..=n).map(|k| t0 + dt * k as f64).collect();
        let mass = self.scene.model.total_mass;
        let g = self.scene.params.gravity;
        // sigma = along . (z x normal): the sign of the moment of a push along the normal.
        let leg = self.w.leg - 1;
        let stance: Vec<Vector3<f64>> = (0..3).filter(|&i| i != leg).map(|i| self.feet[i].eval(t0).pos).collect();
        let sigma = (stance[1] - stance[0]).normalize().dot(&Vector3::z().cross(&self.normal));
        if warm.ds.len() != n + 1 {
            *warm = BalanceCorrection { ds: vec![0.0; n + 1], dsa: vec![0.0; n + 1], height: None };
        }
        let motion = |k: usize, ds: &[f64], dsa: &[f64]| -> PointMotion {
            let v = if k == 0 {
                (-3.0 * ds[0] + 4.0 * ds[1] - ds[2]) / (2.0 * dt)
            } else if k == n {
                (3.0 * ds[n] - 4.0 * ds[n - 1] + ds[n - 2]) / (2.0 * dt)
            } else {
                (ds[k + 1] - ds[k - 1]) / (2.0 * dt)
            };
            let p = self.pendulum(times[k]);
            PointMotion {
                pos: p.pos + self.normal * ds[k],
                vel: p.vel + self.normal * v,
                acc: p.acc + self.normal * dsa[k],
            }
        };
        for _ in 0..BALANCE_ITERATIONS {
            let mut m = vec![0.0; n + 1];
            // The mean centre-of-mass height sets the pendulum's rate; the corrections move the
            // body sideways only, so it is taken once, in the first pass over the grid.
            let first = warm.height.is_none();
            let mut mean = 0.0;
            for k in 0..=n {
                let (mk, hk) = self.line_moment(times[k], &motion(k, &warm.ds, &warm.dsa), first)?;
                m[k] = mk;
                if let Some(hk) = hk {
                    mean += hk / (n + 1) as f64;
                }
            }
            let h = *warm.height.get_or_insert(mean);
            let largest = m.iter().fold(0.0f64, |a, b| a.max(b.abs()));
            // sigma m (h s'' - g s) = -M on the inner nodes, s = 0 at both ends (tridiagonal).
            let w2 = g / h.max(1e-3);
            let q: Vec<f64> = m.iter().map(|mk| -mk / (sigma * mass * h.max(1e-3))).collect();
            let (a, b) = (1.0 / (dt * dt), -2.0 / (dt * dt) - w2);
            let mut c_prime = vec![0.0; n + 1];
            let mut d_prime = vec![0.0; n + 1];
            for k in 1..n {
                let denom = b - a * c_prime[k - 1];
                c_prime[k] = a / denom;
                d_prime[k] = (q[k] - a * d_prime[k - 1]) / denom;
            }
            let mut corr = vec![0.0; n + 1];
            for k in (1..n).rev() {
                corr[k] = d_prime[k] - c_prime[k] * corr[k + 1];
            }
            for k in 0..=n {
                warm.ds[k] += BALANCE_RELAXATION * corr[k];
                warm.dsa[k] += BALANCE_RELAXATION * (w2 * corr[k] + q[k]);
            }
            if largest < tolerance {
                break;
            }
        }
        // The correction as a spline through its velocity at the nodes (the pendulum path itself
        // is exact): continuous jerk, where knots with the solved accelerations and
        // finite-difference velocities put a jerk jump at every node.
        let corr_vel: Vec<Vector3<f64>> =
            (0..=n).map(|k| motion(k, &warm.ds, &warm.dsa).vel - self.pendulum(times[k]).vel).collect();
        let corr = path_from_velocity(&times, self.normal * warm.ds[0], &corr_vel);
        Ok(corr.into_iter().map(|(t, c)| (t, self.pendulum(t) + c)).collect())
    }
}

/// Centre of mass of the whole robot with a level platform at `body` and the wheel centres
/// over the planned contact points `feet` (closed-form IK, then the paper's DH chain).
pub(super) fn planned_com(scene: &Scene, body: &Vector3<f64>, feet: &[Vector3<f64>; 3]) -> Result<Vector3<f64>> {
    let p = &scene.params;
    let a_pl = crate::dh::platform_matrix(body, &EulerZyx::default());
    let mut sum = p.platform.mass * (body + Vector3::from(p.platform.com));
    for i in 0..3 {
        let leg = &scene.model.legs[i];
        let target = feet[i] + Vector3::new(0.0, 0.0, p.wheel_radius) - body - leg.mount;
        let q = crate::ik::solve_position(leg, i + 1, &target, p.gait.knee, 0.0)?;
        let mut frame = a_pl * crate::dh::mount_matrix(&p.leg[i]);
        for j in 0..3 {
            let link = &p.leg[i].link[j];
            frame *= crate::dh::row_matrix(&link.dh, q[j]);
            let c = frame * nalgebra::Vector4::new(link.body.com[0], link.body.com[1], link.body.com[2], 1.0);
            sum += link.body.mass * c.xyz();
        }
    }
    Ok(sum / scene.model.total_mass)
}
