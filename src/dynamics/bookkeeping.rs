//! The outputs' bookkeeping terms of the sweep ([`super::sweep`]): the energies, the centre of
//! mass and the momenta, summed in a fixed order (the platform, then leg by leg and link by
//! link) so that every instance of the sweep gives the same bits.

use super::Bookkeeping;
use crate::lanes::Legs;
use crate::lanes::algebra::{LForce, LInertia, LMotion, M3, V3};
use crate::model::Model;
use crate::spatial::{Motion, Placement};
use nalgebra::Vector3;

/// The outputs' bookkeeping as the sweep sums it: kinetic and potential energy, the
/// mass-weighted centre and the world momenta, the platform's share first, then leg by leg and
/// link by link.
#[derive(Debug, Clone, Copy, Default)]
pub(super) struct Sums {
    pub(super) kinetic: f64,
    pub(super) potential: f64,
    pub(super) mass_com: Vector3<f64>,
    pub(super) lin_mom: Vector3<f64>,
    pub(super) ang_mom: Vector3<f64>,
}

impl Sums {
    /// The platform's share, at its world placement and body twist.
    pub(super) fn platform(model: &Model, base_world: &Placement, v0: &Motion) -> Self {
        let i0 = &model.platform_inertia;
        let h0 = i0.apply(v0);
        let com0 = base_world.point_to_parent(&i0.com());
        let hw = base_world.force_to_parent(&h0);
        let mut b = Sums {
            kinetic: 0.5 * v0.dot(&h0),
            potential: -i0.mass * model.gravity.dot(&com0),
            mass_com: i0.mass * com0,
            ..Default::default()
        };
        b.lin_mom += hw.f;
        b.ang_mom += hw.n;
        b
    }

    pub(super) fn report(&self, total_mass: f64) -> Bookkeeping {
        Bookkeeping {
            kinetic_energy: self.kinetic,
            potential_energy: self.potential,
            com: self.mass_com / total_mass,
            momentum_linear: self.lin_mom,
            momentum_angular: self.ang_mom,
        }
    }
}

/// One link's terms of the outputs' bookkeeping per leg of a pack.
#[derive(Debug, Clone, Copy, Default)]
pub(super) struct LinkTerms<T> {
    pub(super) kinetic: T,
    pub(super) potential: T,
    pub(super) mass_com: V3<T>,
    pub(super) lin_mom: V3<T>,
    pub(super) ang_mom: V3<T>,
}

impl<T: Legs> LinkTerms<T> {
    /// Link terms at velocity `v` with momentum `iv` = I v, world pose (`rot`, `pos`): 0.5 v.(I v),
    /// the centre h / m in world axes, I v in world axes.
    #[inline(always)]
    pub(super) fn of(
        inertia: &LInertia<T>,
        v: &LMotion<T>,
        iv: &LForce<T>,
        rot: &M3<T>,
        pos: &V3<T>,
        g: &Vector3<f64>,
    ) -> Self {
        let m = inertia.mass;
        let com = V3 { x: inertia.h.x / m, y: inertia.h.y / m, z: inertia.h.z / m };
        let com_w = *pos + rot.mul(&com);
        let ff = rot.mul(&iv.f);
        LinkTerms {
            kinetic: T::splat(0.5) * (v.w.dot(&iv.n) + v.v.dot(&iv.f)),
            potential: m * V3::splat(g).dot(&com_w),
            mass_com: com_w.scale(m),
            lin_mom: ff,
            ang_mom: rot.mul(&iv.n) + pos.cross(&ff),
        }
    }
}
