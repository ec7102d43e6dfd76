//! Creep of the loaded feet: the sliding velocity and the load each stance foot needs for its
//! share of the ground force the planned motion asks (the ground pushes only by viscous
//! sliding). Separate because it is a field the rolling feet sample, with its own inverse
//! dynamics and memo, independent of how the paths are built.

use super::paths::Path;
use super::{BodyMotion, PointMotion};
use crate::dynamics::{self, BaseState};
use crate::error::Result;
use crate::ground::Feet;
use crate::scene::Scene;
use crate::spatial::Motion;
use nalgebra::{UnitQuaternion, Vector3};

/// Creep of loaded feet under the paper's viscous tangential law: a foot's rim pushes on the
/// ground only by sliding, F = -C v (C = diag(c1, c2)), so a plan whose stance feet only roll
/// asks for horizontal forces the ground cannot give; the body then lags its plan by the
/// creep, and on two feet that lag tips the robot (0.1-0.2 deg per swing at c = 800 N s/m,
/// against 0.02 deg with ten times the damping). The plan lets each loaded foot slide at the
/// speed that gives its share of the horizontal ground force and yaw moment the planned
/// motion needs (inverse dynamics of the plan, shares by weighted least norm).
pub(super) struct CreepField<'a> {
    pub(super) scene: &'a Scene,
    pub(super) body: &'a Path,
    pub(super) feet: &'a [Path; 3],
    /// Share weight of each foot at a time (0: carries no horizontal force).
    pub(super) weights: &'a dyn Fn(f64) -> [f64; 3],
    /// The feet that carry load at a time.
    pub(super) on_ground: &'a dyn Fn(f64) -> [bool; 3],
    /// The loads are held from this time on (the swing foot's touchdown: the plan does not know
    /// how fast the landed foot takes its share, the next shift's replan measures it).
    pub(super) hold_loads_after: f64,
    /// Shares already computed, by the bits of t: each stance foot's rolling path asks for the
    /// same times, once for its sliding velocity and once for its load (an inverse dynamics of
    /// the whole robot each).
    pub(super) memo: std::cell::RefCell<Memo>,
}

/// The memo of [`CreepField`]: keyed by the bits of t, which are already well spread, so the
/// key is hashed by one multiply instead of SipHash (about 150 instructions a lookup).
pub(super) type Memo = std::collections::HashMap<u64, Shares, std::hash::BuildHasherDefault<TimeBitsHasher>>;

/// Hasher of a time's bits: Fibonacci hashing (the golden-ratio multiply) of the one u64.
#[derive(Default)]
pub(super) struct TimeBitsHasher(u64);

impl std::hash::Hasher for TimeBitsHasher {
    fn finish(&self) -> u64 {
        self.0
    }
    fn write(&mut self, bytes: &[u8]) {
        for &b in bytes {
            self.0 = (self.0.rotate_left(8) ^ b as u64).wrapping_mul(0x9E37_79B9_7F4A_7C15);
        }
    }
    fn write_u64(&mut self, v: u64) {
        self.0 = (self.0 ^ v).wrapping_mul(0x9E37_79B9_7F4A_7C15);
    }
}

/// Horizontal force and vertical load of each foot.
type Shares = ([Vector3<f64>; 3], [f64; 3]);

impl CreepField<'_> {
    /// [`shares_at`](Self::shares_at), computed once per t.
    fn shares(&self, t: f64) -> Result<Shares> {
        if let Some(s) = self.memo.borrow().get(&t.to_bits()) {
            return Ok(*s);
        }
        let s = self.shares_at(t)?;
        self.memo.borrow_mut().insert(t.to_bits(), s);
        Ok(s)
    }

    /// The ground forces the planned motion needs at t, shared among the feet: horizontal by
    /// weighted least norm (`weights`), vertical from the force and the two horizontal moments
    /// (determinate on three feet, least squares on two).
    fn shares_at(&self, t: f64) -> Result<Shares> {
        let p = &self.scene.params;
        let body = self.body.eval(t);
        let feet: [PointMotion; 3] = std::array::from_fn(|i| self.feet[i].eval(t));
        let bm = BodyMotion { origin: body, ..Default::default() };
        let legs =
            crate::leg_motion::legs_motion(&self.scene.model, &bm, &feet, p.gait.knee, t, crate::ik::Angles::Computed)?;
        let base = BaseState {
            pos: body.pos,
            rot: UnitQuaternion::identity(),
            twist: Motion { w: Vector3::zeros(), v: body.vel },
        };
        // Only the platform's acceleration and composite inertia are read: the rates-only
        // sweep (the same bits as the full one; not an integrator evaluation, so outside the
        // step's evaluation budget).
        let airborne = dynamics::Options { feet: Feet::AIRBORNE, ..dynamics::Options::RATES };
        let d = dynamics::evaluate(&self.scene.model, &self.scene.ground, &base, &legs, &airborne);
        let wrench = d.composite.apply(&Motion { w: -d.base_acc.w, v: body.acc - d.base_acc.v });
        let w = (self.weights)(t);
        // F_i = w_i (l + mu J r_i), J r = z x r; sum F_i = F, sum (r_i x F_i).z = M.
        let jr = |r: Vector3<f64>| Vector3::new(-r.y, r.x, 0.0);
        let r3: [Vector3<f64>; 3] = std::array::from_fn(|i| feet[i].pos - body.pos);
        let r: [Vector3<f64>; 3] = std::array::from_fn(|i| Vector3::new(r3[i].x, r3[i].y, 0.0));
        let (mut sw, mut swj, mut swr2) = (0.0, Vector3::zeros(), 0.0);
        for i in 0..3 {
            sw += w[i];
            swj += jr(r[i]) * w[i];
            swr2 += w[i] * r[i].norm_squared();
        }
        let mut fh = [Vector3::zeros(); 3];
        if sw > 0.0 {
            let a = nalgebra::Matrix3::new(sw, 0.0, swj.x, 0.0, sw, swj.y, swj.x, swj.y, swr2);
            let rhs = Vector3::new(wrench.f.x, wrench.f.y, wrench.n.z);
            if let Some(x) = a.lu().solve(&rhs) {
                let (l, mu) = (Vector3::new(x.x, x.y, 0.0), x.z);
                fh = std::array::from_fn(|i| (l + jr(r[i]) * mu) * w[i]);
            }
        }
        // Vertical: sum Fz_i = f.z and sum r_i x (Fz_i z) = n - sum r_i x Fh_i (x, y parts).
        let on = (self.on_ground)(t);
        let mut rest = wrench.n;
        for i in 0..3 {
            rest -= r3[i].cross(&fh[i]);
        }
        let idx: Vec<usize> = (0..3).filter(|&i| on[i]).collect();
        let mut fz = [0.0; 3];
        // Normal equations of the 3 x n system (n feet on the ground), in fixed sizes: the
        // same products and LU as with dynamic matrices, without their heap.
        let col = |i: usize| Vector3::new(1.0, r3[i].y, -r3[i].x);
        let b = Vector3::new(wrench.f.z, rest.x, rest.y);
        match idx.len() {
            3 => {
                let a = nalgebra::Matrix3::from_columns(&[col(idx[0]), col(idx[1]), col(idx[2])]);
                if let Some(x) = (a.transpose() * a).lu().solve(&(a.transpose() * b)) {
                    for (c, &i) in idx.iter().enumerate() {
                        fz[i] = x[c];
                    }
                }
            }
            2 => {
                let a = nalgebra::Matrix3x2::from_columns(&[col(idx[0]), col(idx[1])]);
                if let Some(x) = (a.transpose() * a).lu().solve(&(a.transpose() * b)) {
                    for (c, &i) in idx.iter().enumerate() {
                        fz[i] = x[c];
                    }
                }
            }
            1 => {
                let a = col(idx[0]);
                let ata = nalgebra::Matrix1::new(a.dot(&a));
                if let Some(x) = ata.lu().solve(&nalgebra::Vector1::new(a.dot(&b))) {
                    fz[idx[0]] = x[0];
                }
            }
            _ => {}
        }
        Ok((fh, fz))
    }

    /// Horizontal sliding velocity of each foot's rim at t that gives the foot its share
    /// under F = -C v.
    pub(super) fn at(&self, t: f64) -> Result<[Vector3<f64>; 3]> {
        let c = self.scene.ground.coefficients();
        let (fh, _) = self.shares(t)?;
        Ok(std::array::from_fn(|i| {
            let vx = if c.c1 > 0.0 { -fh[i].x / c.c1 } else { 0.0 };
            let vy = if c.c2 > 0.0 { -fh[i].y / c.c2 } else { 0.0 };
            Vector3::new(vx, vy, 0.0)
        }))
    }

    /// Vertical load of each foot at t.
    pub(super) fn load(&self, t: f64) -> Result<[f64; 3]> {
        Ok(self.shares(t.min(self.hold_loads_after))?.1)
    }
}
