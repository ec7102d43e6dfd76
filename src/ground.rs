//! The ground: its shape ([`Terrain`], from `terrain.*`) and its contact law with the law's
//! coefficients ([`Ground`], built from `contact.*`), acting at each wheel rim's contact point
//! (the lowest rim point on flat ground, the deepest on a terrain: [`Ground::rim_contact`]), and
//! the branch of the law each foot is on ([`Branch`], [`Feet`]). This is the only place that matches on the law: the
//! dynamics, the integrators' switch location and Jacobian, the settling and the gait's
//! sinkage plan all ask a `Ground`. It is apart from the robot's [`crate::model::Model`] so that
//! a study (or an FMU's retune) changes a coefficient without rebuilding the robot, and so that
//! a terrain or a wheel-axis law has one home.
//!
//! The paper's viscoelastic law (after Villumsen 2010) and two laws to compare it with
//! (`contact.law`):
//!
//!   z > 0:  F = 0
//!   paper:          Ft = -C v_t (C = diag(c1, c2)),  Fz = -c1 zdot - k z
//!   paper_coulomb:  Fz as the paper's, Ft the paper's scaled back to |Ft| <= mu Fz
//!   hunt_crossley:  Fz = k delta^n (1 + 3/2 alpha delta_dot), delta = -z;  Ft as paper_coulomb
//!
//! in world axes, with (xdot, ydot, zdot) the velocity of the material point of the (braked)
//! wheel at the contact point and z its height above the ground. The no-adhesion switch (on
//! by default) clamps Fz >= 0; the paper's law leaves the tangential terms as the paper has them
//! (so the ground drags a wheel it no longer carries), the bounded laws' vanish with Fz.
//!
//! Why the bound is a scaling of the viscous force and not a smoothed one (mu Fz v/sqrt(v^2 +
//! eps^2), say): below the bound it is the paper's force to the bit, so with mu large enough to
//! never bind `paper_coulomb` is `paper` exactly, and at the bound it is continuous in the state
//! (a kink, not a jump: the integrator steps over it without locating it).

use crate::params::{ContactLaw, ContactParams, TangentAxes, TerrainParams};

mod map_contact;
mod rim;
mod surface;
mod terrain;
pub use terrain::{NEWTON_MAX, RIM_SAMPLES, RimContact, THETA_TOL, Terrain};

/// The speed scale eps of the rolling resistance's smooth sign v / sqrt(v^2 + eps^2), m/s:
/// a millimetre a second, far below any rolling speed of interest (there the force is C_rr N
/// to 5e-7 relative at 1 m/s) and far above the integrator's velocity errors.
pub const ROLLING_EPS: f64 = 1e-3;
use nalgebra::Matrix3;
use nalgebra::Vector3;

/// The wheel's own tangent axes for the (world, unit) axle: the rolling direction on the ground
/// (the axle x up, so that a positive spin rolls the wheel forward) and the lateral one (the
/// axle projected on the ground plane); None for a wheel lying flat (axle within 1e-12 of
/// vertical), which has no rolling direction.
pub fn wheel_frame(axle: &Vector3<f64>) -> Option<(Vector3<f64>, Vector3<f64>)> {
    // libm's hypot, not the platform's: the wheel axes feed every run's outputs, which are to
    // be the same bits on every platform.
    let n = crate::math::hypot(axle.x, axle.y);
    if n < 1e-12 {
        return None;
    }
    let lat = Vector3::new(axle.x / n, axle.y / n, 0.0);
    Some((Vector3::new(lat.y, -lat.x, 0.0), lat))
}

/// The spin rate (about the axle, positive rolling forward along [`wheel_frame`]'s rolling
/// direction) at which a freely rolling wheel with the (world, unit) axle `axle` and radius `r`
/// rolls without slip at its contact point: its material velocity there along the rolling
/// direction vanishes. `vel` is that velocity without spin (a free wheel is braked in the
/// dynamics: the massless-wheel limit), and the spin adds qd4 axle x (P - C) with
/// P - C = -r d (d the rim's downward direction in the wheel plane), so
/// qd4 = vel . e / (r (axle x d) . e). 0 for a wheel lying flat or a point foot.
pub fn free_rolling_rate(axle: &Vector3<f64>, vel: &Vector3<f64>, r: f64) -> f64 {
    let Some((long, _)) = wheel_frame(axle) else { return 0.0 };
    let down = Vector3::z() - axle * axle.z;
    let n = down.norm();
    let lever = r * axle.cross(&(down / n)).dot(&long);
    if r == 0.0 || lever.abs() < 1e-15 { 0.0 } else { vel.dot(&long) / lever }
}

/// Lowest point of a wheel of radius r with centre `c` and unit axis `axis` (world): the rim
/// point whose in-plane direction points most downward. For a vertical axis every rim point is
/// equally low and the centre's projection is returned.
pub fn lowest_rim_point(c: &Vector3<f64>, axis: &Vector3<f64>, r: f64) -> Vector3<f64> {
    let down_in_plane = Vector3::z() - axis * axis.z;
    let n = down_in_plane.norm();
    if r == 0.0 || n < 1e-12 { *c } else { c - down_in_plane * (r / n) }
}

/// [`lowest_rim_point`] with the surface's unit `normal` for the vertical: the rim point
/// deepest into the plane with that normal. The same operations as it for normal = z.
pub fn lowest_rim_point_along(c: &Vector3<f64>, axis: &Vector3<f64>, r: f64, normal: &Vector3<f64>) -> Vector3<f64> {
    let down_in_plane = normal - axis * axis.dot(normal);
    let n = down_in_plane.norm();
    if r == 0.0 || n < 1e-12 { *c } else { c - down_in_plane * (r / n) }
}

/// Result of the law at one foot.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ContactForce {
    pub force: Vector3<f64>,
    /// Height above the ground (negative = penetration), m.
    pub height: f64,
    pub active: bool,
    /// The no-adhesion clamp removed a pulling normal force.
    pub clamped: bool,
    /// On the sliding branch: the share lambda of the tangential law that holds the rim point
    /// on the ground (see [`Branch::Sliding`]).
    pub sliding: Option<f64>,
}

/// The branch of the law a foot is on. The integrator may hold a foot on the branch it started
/// a step on (the law's smooth extension past its switching surface) and locate the switch
/// instead of stepping across the jump.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Branch {
    /// Above the ground: no force.
    #[default]
    Free,
    /// The full law.
    Pressing,
    /// Below the ground with the normal force clamped to zero (no adhesion).
    Clamped,
    /// Resting on the ground (height and its rate zero): Filippov's solution of the law on its
    /// switching surface z = 0. Above it the wheel feels nothing, below it the full tangential
    /// damping; where the first lets the rim point fall and the second lifts it, the motion
    /// stays on z = 0 under the convex combination lambda F_t, lambda in [0, 1] chosen so that
    /// the point's vertical acceleration vanishes. The normal force is zero there (the law's
    /// -c1 zdot - k z at z = zdot = 0). Integrating either side instead chatters: the wheel
    /// bounces at femtometre heights, thousands of steps per landing or liftoff.
    /// [`Ground::force`] gives the full tangential force (lambda = 1); the dynamics scales it.
    Sliding,
}

/// Which branch of the law each of the three feet is on in an evaluation.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Feet {
    /// Each foot on the branch its height and velocity put it on.
    #[default]
    Natural,
    /// The law as a trajectory meets it: natural, except feet resting on the ground, which are
    /// on the sliding branch (the dynamics' resting feet, `dynamics/sliding.rs`).
    Resting,
    /// Every foot held on the given branch (the integrators hold the feet on the branches a step
    /// started on and locate the switches); feet on [`Branch::Sliding`] get the share lambda of
    /// their tangential force that keeps them on the ground.
    Held([Branch; 3]),
}

impl Feet {
    /// No foot touches, wherever it is: the planner's inverse dynamics of a motion without the
    /// ground, whose platform acceleration is the free one.
    pub const AIRBORNE: Feet = Feet::Held([Branch::Free; 3]);

    /// How the run's trajectory meets the law: [`Feet::Resting`] when resting wheels slide
    /// (`solver.sliding` with ROS34PW2), the plain law otherwise. The choice is made here once
    /// per run ([`crate::scene::Scene::trajectory_feet`]); the outputs and the integrator's
    /// step starts both read it, so they cannot disagree.
    pub fn for_trajectory(solver: &crate::params::SolverParams) -> Feet {
        if solver.slides() { Feet::Resting } else { Feet::Natural }
    }

    /// Whether some foot is held on the sliding branch (the dynamics then mix evaluations).
    pub fn holds_sliding(&self) -> bool {
        matches!(self, Feet::Held(b) if b.contains(&Branch::Sliding))
    }
}

impl ContactForce {
    pub fn branch(&self) -> Branch {
        if self.sliding.is_some() {
            return Branch::Sliding;
        }
        match (self.active, self.clamped) {
            (false, _) => Branch::Free,
            (true, false) => Branch::Pressing,
            (true, true) => Branch::Clamped,
        }
    }
}

/// The ground under the robot: its shape (the plane at `height` unless `terrain.kind` says
/// otherwise, [`Terrain`]) with the contact law and its coefficients (`contact.*`). `Copy`, so
/// a planner may make a variant of it (none does today).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Ground {
    law: ContactParams,
    /// Per foot: the wheel rolls freely (the driving mode's passive rear wheel), so the ground
    /// puts no force along its rolling direction: the limit of a massless wheel on a
    /// frictionless axle, which spins at whatever rate rolls it (its spin energy is left out).
    /// The law acts in the wheel's axes on such a foot whatever `contact.tangent_axes` says.
    free_rolling: [bool; 3],
    terrain: Terrain,
}

impl Ground {
    /// The flat ground with this law.
    pub fn new(contact: &ContactParams) -> Ground {
        Ground { law: *contact, free_rolling: [false; 3], terrain: Terrain::Flat }
    }

    /// The ground with this law and shape (validated parameters).
    pub fn with_terrain(contact: &ContactParams, terrain: &TerrainParams) -> Ground {
        Ground { law: *contact, free_rolling: [false; 3], terrain: Terrain::new(terrain, contact.ground_height) }
    }

    /// The same ground with the feet `free` rolling freely (see [`Ground::free_rolling`]).
    pub fn with_free_rolling(self, free: [bool; 3]) -> Ground {
        Ground { free_rolling: free, ..self }
    }

    /// Which feet roll freely.
    pub fn free_rolling(&self) -> [bool; 3] {
        self.free_rolling
    }

    /// The ground's shape.
    pub fn terrain(&self) -> &Terrain {
        &self.terrain
    }

    /// Whether the ground is the flat plane, on which every function keeps its code of before
    /// the terrain (and so its bits).
    pub fn is_flat(&self) -> bool {
        matches!(self.terrain, Terrain::Flat)
    }

    /// The coefficients, as the parameters give them (k, c1, c2, mu, ...).
    pub fn coefficients(&self) -> &ContactParams {
        &self.law
    }

    /// Height of the ground plane, m.
    pub fn height(&self) -> f64 {
        self.law.ground_height
    }

    /// The axes of the tangential law for a wheel with the (world, unit) axle `axle`: None for
    /// the paper's world x, y; else the rolling direction on the ground (the axle x up, so that
    /// a positive spin rolls the wheel forward) and the lateral one (the axle projected on the
    /// ground plane). A wheel lying flat (axle within 1e-12 of vertical) has no rolling
    /// direction and keeps the world axes.
    pub fn tangent_frame(&self, axle: &Vector3<f64>) -> Option<(Vector3<f64>, Vector3<f64>)> {
        if self.law.tangent_axes == TangentAxes::World {
            return None;
        }
        wheel_frame(axle)
    }

    /// The rolling resistance on a wheel with the (world, unit) axle `axle`, centre velocity
    /// `hub_vel` and normal force `fz`: -C_rr max(fz, 0) e_long s(v), along the rolling
    /// direction e_long (the axle x up on the ground plane), with v = hub_vel . e_long and
    /// s(v) = v / sqrt(v^2 + eps^2), eps = [`ROLLING_EPS`]: the sign of v made smooth, so that
    /// the force is continuous through a stop and the integrator's steps see no jump. Zero with
    /// C_rr = 0 and for a wheel lying flat.
    pub fn rolling_resistance(&self, axle: &Vector3<f64>, hub_vel: &Vector3<f64>, fz: f64) -> Vector3<f64> {
        let crr = self.law.rolling_resistance;
        let n = crate::math::hypot(axle.x, axle.y);
        if crr == 0.0 || fz <= 0.0 || n < 1e-12 {
            return Vector3::zeros();
        }
        let e = Vector3::new(axle.y / n, -axle.x / n, 0.0);
        let v = hub_vel.dot(&e);
        e * (-crr * fz * v / (v * v + ROLLING_EPS * ROLLING_EPS).sqrt())
    }

    /// The law at a rim point (world) moving with `vel` (the material velocity of the rim point,
    /// spin included), on a wheel with the (world, unit) axle `axle`, on its own branch
    /// (`branch = None`) or held on a given one.
    pub fn force(
        &self,
        point: &Vector3<f64>,
        vel: &Vector3<f64>,
        axle: &Vector3<f64>,
        branch: Option<Branch>,
    ) -> ContactForce {
        self.law_at(point, vel, axle, branch, false)
    }

    fn law_at(
        &self,
        point: &Vector3<f64>,
        vel: &Vector3<f64>,
        axle: &Vector3<f64>,
        branch: Option<Branch>,
        free: bool,
    ) -> ContactForce {
        let c = &self.law;
        let z = point.z - c.ground_height;
        if branch == Some(Branch::Free) || (branch.is_none() && z > 0.0) {
            return ContactForce { height: z, ..Default::default() };
        }
        let mut fz = self.unclamped_normal(z, vel.z);
        let mut clamped = false;
        if matches!(branch, Some(Branch::Clamped | Branch::Sliding)) || (branch.is_none() && c.no_adhesion && fz < 0.0)
        {
            fz = 0.0;
            clamped = true;
        }
        let frame = if free { wheel_frame(axle) } else { self.tangent_frame(axle) };
        let (vx, vy) = match &frame {
            None => (vel.x, vel.y),
            Some((long, lat)) => (vel.dot(long), vel.dot(lat)),
        };
        let c_long = if free && frame.is_some() { 0.0 } else { c.c1 };
        let mut force = Vector3::new(-c_long * vx, -c.c2 * vy, fz);
        if self.bounded() {
            // std's hypot, as the frozen reference profiles of the bounded laws were made with (an ulp
            // here moves a walk's torques by 1e-4 N.m); the platform's libm, so win64 and
            // aarch64 may differ in the last bits on these laws (docs/platforms.md).
            let (t, bound) = (force.x.hypot(force.y), c.mu * fz.max(0.0));
            if t > bound {
                let s = bound / t;
                force.x *= s;
                force.y *= s;
            }
        }
        if let Some((long, lat)) = &frame {
            force = Vector3::new(long.x * force.x + lat.x * force.y, long.y * force.x + lat.y * force.y, fz);
        }
        ContactForce { force, height: z, active: true, clamped, sliding: None }
    }

    /// The law at a rim contact on the ground's surface: on flat ground [`Ground::force`] at
    /// its point; on a terrain the same law along the contact's normal and tangent axes
    /// ([`Ground::surface_axes`]), the height the signed distance along the normal and its rate
    /// the velocity's normal component.
    pub fn force_at(
        &self,
        rim: &RimContact,
        vel: &Vector3<f64>,
        axle: &Vector3<f64>,
        branch: Option<Branch>,
    ) -> ContactForce {
        self.contact_law(rim, vel, axle, branch, false)
    }

    /// [`Self::force_at`] on foot `i` (0-based): a freely rolling wheel
    /// ([`Ground::free_rolling`]) feels no force along its rolling direction.
    pub fn foot_force(
        &self,
        i: usize,
        rim: &RimContact,
        vel: &Vector3<f64>,
        axle: &Vector3<f64>,
        branch: Option<Branch>,
    ) -> ContactForce {
        self.contact_law(rim, vel, axle, branch, self.free_rolling[i])
    }

    fn contact_law(
        &self,
        rim: &RimContact,
        vel: &Vector3<f64>,
        axle: &Vector3<f64>,
        branch: Option<Branch>,
        free: bool,
    ) -> ContactForce {
        if self.is_flat() {
            return self.law_at(&rim.point, vel, axle, branch, free);
        }
        let z = rim.height;
        if branch == Some(Branch::Free) || (branch.is_none() && z > 0.0) {
            return ContactForce { height: z, ..Default::default() };
        }
        let held_clamped = matches!(branch, Some(Branch::Clamped | Branch::Sliding));
        self.force_on_surface(free, rim, vel, axle, held_clamped, branch.is_none())
    }

    /// Whether the tangential force is bounded by friction (every law but the paper's own).
    fn bounded(&self) -> bool {
        self.law.law != ContactLaw::Paper
    }

    /// The normal force before the no-adhesion clamp, and the clamp's switching function (its
    /// zero is where the clamp engages or releases). Hunt–Crossley's extension above the ground
    /// (a foot held on the pressing branch over a step that lifts it) is zero: the law is
    /// continuous there.
    pub fn unclamped_normal(&self, z: f64, zdot: f64) -> f64 {
        let c = &self.law;
        match c.law {
            ContactLaw::Paper | ContactLaw::PaperCoulomb => -c.c1 * zdot - c.k * z,
            ContactLaw::HuntCrossley => {
                let delta = (-z).max(0.0);
                c.k * delta.powf(c.exponent) * (1.0 - 1.5 * c.hc_damping * zdot)
            }
        }
    }

    /// Whether an active foot's unclamped normal force is within `margin` (m) of the clamp's
    /// switching surface, measured as a penetration: |Fz| / k for the paper's laws, and for
    /// Hunt–Crossley over its stiffness scale k delta^(n-1), which is delta |1 + 3/2 alpha
    /// delta_dot| (|Fz| against k alone would call every foot under a few newtons grazing on a
    /// stiff Hunt–Crossley ground, k in N/m^1.5, and hand its steps to the lower-order method).
    pub fn near_clamp(&self, z: f64, zdot: f64, margin: f64) -> bool {
        let c = &self.law;
        let f = self.unclamped_normal(z, zdot).abs();
        match c.law {
            ContactLaw::Paper | ContactLaw::PaperCoulomb => f < c.k * margin,
            ContactLaw::HuntCrossley => {
                let delta = (-z).max(0.0);
                let scale = if c.exponent == 1.0 { c.k } else { c.k * delta.powf(c.exponent - 1.0) };
                f < scale * margin
            }
        }
    }

    /// Energy stored in the ground under a foot at height z (< 0 pressing): the potential of the
    /// law's elastic part, k z^2 / 2 or k delta^(n+1) / (n+1).
    pub fn stored_energy(&self, z: f64) -> f64 {
        let c = &self.law;
        match c.law {
            ContactLaw::Paper | ContactLaw::PaperCoulomb => 0.5 * c.k * z * z,
            ContactLaw::HuntCrossley => {
                let delta = (-z).max(0.0);
                c.k * delta.powf(c.exponent + 1.0) / (c.exponent + 1.0)
            }
        }
    }

    /// The static penetration under a vertical load (k delta^n = load), m.
    pub fn static_penetration(&self, load: f64) -> f64 {
        if self.law.k <= 0.0 { 0.0 } else { self.law.static_sinkage(load) }
    }

    /// Each foot's sinkage under a third of `weight`: the settling's Newton start. (The paper's
    /// laws as weight / (3 k), not via [`static_penetration`](Self::static_penetration), whose
    /// (weight / 3) / k rounds differently and would move the settled start in its last bits.)
    pub fn settling_sinkage(&self, weight: f64) -> f64 {
        match self.law.law {
            ContactLaw::HuntCrossley => self.static_penetration(weight / 3.0),
            ContactLaw::Paper | ContactLaw::PaperCoulomb => weight / (3.0 * self.law.k),
        }
    }

    /// The vertical velocity -d' of a foot sinking under the planned vertical loads `loads[k]`
    /// at t0 + k dt, from the law itself, for the planner to lower the foot with it (without it the body sinks
    /// and tilts as the load moves between the feet: 0.7 mm in a swing on k = 1e4 ground, which
    /// lands the swing foot early). The paper's laws: c1 d' + k d = F from the equilibrium at
    /// the first load on, integrated by implicit Euler in ten substeps per interval (the
    /// ground's time constant c1 / k can be far below dt). Hunt–Crossley's damping vanishes with
    /// the penetration, so there is no time constant to follow: the static sinkage (k d^n = F)
    /// and its central-difference rate. Only where the ground [`sinks`](Self::sinks); empty for
    /// no loads. `start`: the paper's laws' sinkage at the first load (m, > 0 pressing), where
    /// it is known (a foot anchored where it was measured on soft ground); None: the
    /// equilibrium under the first load.
    pub fn sinking_velocities(&self, loads: &[f64], dt: f64, start: Option<f64>) -> Vec<f64> {
        let c = &self.law;
        let Some(n) = loads.len().checked_sub(1) else { return Vec::new() };
        let mut rate = vec![0.0; n + 1];
        match c.law {
            ContactLaw::HuntCrossley => {
                let d: Vec<f64> = loads.iter().map(|&f| self.static_penetration(f)).collect();
                for k in 0..=n {
                    let (a, b) = (k.saturating_sub(1), (k + 1).min(n));
                    rate[k] = if b > a { -(d[b] - d[a]) / (dt * (b - a) as f64) } else { 0.0 };
                }
            }
            ContactLaw::Paper | ContactLaw::PaperCoulomb => {
                let tau = c.c1 / c.k;
                let mut d = start.unwrap_or(loads[0] / c.k);
                let sub = 10;
                let h = dt / sub as f64;
                for k in 0..=n {
                    if k > 0 {
                        for s in 1..=sub {
                            let f = loads[k - 1] + (loads[k] - loads[k - 1]) * (s as f64 / sub as f64);
                            d = (d + h * f / c.c1) / (1.0 + h / tau);
                        }
                    }
                    rate[k] = -(loads[k] - c.k * d) / c.c1;
                }
            }
        }
        rate
    }

    /// Whether a loaded foot sinks in over time (k and c1 both positive): otherwise the planner
    /// keeps its feet at their anchor height.
    pub fn sinks(&self) -> bool {
        self.law.k > 0.0 && self.law.c1 > 0.0
    }

    /// How the force of an active foot responds to the rim point's velocity and height, for the
    /// integrator's Jacobian: D = -dF/dv (world, 3x3) and kz = -dF/dz. The paper's law gives
    /// D = diag(c1, c2, c1) and kz = (0, 0, k), the clamp removing the z terms; the bound, where
    /// it binds, makes Ft = -mu Fz u with u = C v_t / |C v_t|, whose derivative is the bound
    /// times the projection off u (d u / dv_t = (I - u u^T) C / |C v_t|) plus mu u times Fz's
    /// own. `share` scales the tangential damping (a sliding foot's lambda).
    /// With the wheel's tangent axes the same in those axes, turned to the world's (the axes'
    /// own turning with the wheel is left out, as a W-method allows).
    pub fn force_jacobian(
        &self,
        f: &ContactForce,
        vel: &Vector3<f64>,
        axle: &Vector3<f64>,
        share: f64,
    ) -> (Matrix3<f64>, Vector3<f64>) {
        self.jacobian_in_frame(self.tangent_frame(axle), self.law.c1, f, vel, share)
    }

    /// [`Self::force_jacobian`] on the flat ground for a freely rolling wheel (`free`) or not.
    pub(super) fn flat_jacobian(
        &self,
        free: bool,
        f: &ContactForce,
        vel: &Vector3<f64>,
        axle: &Vector3<f64>,
        share: f64,
    ) -> (Matrix3<f64>, Vector3<f64>) {
        if !free {
            return self.force_jacobian(f, vel, axle, share);
        }
        let frame = wheel_frame(axle);
        let c_long = if frame.is_some() { 0.0 } else { self.law.c1 };
        self.jacobian_in_frame(frame, c_long, f, vel, share)
    }

    fn jacobian_in_frame(
        &self,
        frame: Option<(Vector3<f64>, Vector3<f64>)>,
        c_long: f64,
        f: &ContactForce,
        vel: &Vector3<f64>,
        share: f64,
    ) -> (Matrix3<f64>, Vector3<f64>) {
        match frame {
            None => self.force_jacobian_in(f, vel, share, c_long),
            Some((long, lat)) => {
                let r = Matrix3::from_columns(&[long, lat, Vector3::z()]);
                let mut local = *f;
                local.force = r.transpose() * f.force;
                let (d, kz) = self.force_jacobian_in(&local, &(r.transpose() * vel), share, c_long);
                (r * d * r.transpose(), r * kz)
            }
        }
    }

    /// [`Self::force_jacobian`] in the law's own axes (force and velocity given in them), with
    /// the damping `c_long` along the first axis (c1, or 0 for a freely rolling wheel).
    pub(super) fn force_jacobian_in(
        &self,
        f: &ContactForce,
        vel: &Vector3<f64>,
        share: f64,
        c_long: f64,
    ) -> (Matrix3<f64>, Vector3<f64>) {
        let c = &self.law;
        let zscale = if f.clamped { 0.0 } else { 1.0 };
        let (dzz, kzz) = match c.law {
            ContactLaw::Paper | ContactLaw::PaperCoulomb => (c.c1 * zscale, c.k * zscale),
            ContactLaw::HuntCrossley => {
                let delta = (-f.height).max(0.0);
                let n = c.exponent;
                let dn = delta.powf(n);
                let dn1 = if n == 1.0 { 1.0 } else { delta.powf(n - 1.0) };
                (zscale * 1.5 * c.hc_damping * c.k * dn, zscale * n * c.k * dn1 * (1.0 - 1.5 * c.hc_damping * vel.z))
            }
        };
        let mut d = Matrix3::zeros();
        let mut kz = Vector3::zeros();
        d[(0, 0)] = c_long * share;
        d[(1, 1)] = c.c2 * share;
        d[(2, 2)] = dzz;
        kz[2] = kzz;
        if self.bounded() {
            let (cx, cy) = (c_long * vel.x, c.c2 * vel.y);
            let t = cx.hypot(cy);
            let fz = f.force.z.max(0.0);
            let bound = c.mu * fz;
            if t > bound {
                // Bound binding: Ft = -bound u.
                let (ux, uy) = (cx / t, cy / t);
                let p = [[1.0 - ux * ux, -ux * uy], [-uy * ux, 1.0 - uy * uy]];
                let s = bound / t;
                d[(0, 0)] = s * p[0][0] * c_long;
                d[(0, 1)] = s * p[0][1] * c.c2;
                d[(1, 0)] = s * p[1][0] * c_long;
                d[(1, 1)] = s * p[1][1] * c.c2;
                if fz > 0.0 {
                    // dFt/dvz = -mu u dFz/dvz = mu u dzz, so D_tz = -mu u dzz; likewise for z.
                    d[(0, 2)] = -c.mu * ux * dzz;
                    d[(1, 2)] = -c.mu * uy * dzz;
                    kz[0] = -c.mu * ux * kzz;
                    kz[1] = -c.mu * uy * kzz;
                }
            }
        }
        (d, kz)
    }
}
