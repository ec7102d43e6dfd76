//! The legs' constants as the dynamics sweep and the closed-form IK read them, over the number
//! types of [`crate::lanes`]: for one leg (`f64`) or for the three side by side (the lanes,
//! built once with the model, [`LegLanes`]). Here, next to the legs they are made of, so that
//! the model imports only the number types and nothing that reads it imports back.

use super::LegModel;
use crate::lanes::algebra::{LInertia, V3};
use crate::lanes::{L, Legs};

/// Joint j's constants for a pack of legs: the parent's DH twist (cos, sin), the joint frame's
/// position in the parent and the link's inertia in the joint frame.
#[derive(Debug, Clone, Copy, Default)]
pub struct LinkConsts<T> {
    pub ca: T,
    pub sa: T,
    pub pos: V3<T>,
    pub inertia: LInertia<T>,
}

impl<T: Legs> LinkConsts<T> {
    /// Joint j of `legs`, as many legs as a `T` holds.
    pub fn of(legs: &[LegModel], j: usize) -> Self {
        debug_assert_eq!(legs.len(), T::LEGS);
        LinkConsts {
            ca: T::gather(|i| legs[i].links[j].twist_cos),
            sa: T::gather(|i| legs[i].links[j].twist_sin),
            pos: V3::gather(|i| legs[i].links[j].placement.pos),
            inertia: LInertia::gather(|i| legs[i].links[j].inertia),
        }
    }
}

/// What the closed-form IK reads of a leg: a_1..a_3, d_1 and the lateral offset e = d_2 + d_3.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct LegConsts<T> {
    pub a: [T; 3],
    pub d1: T,
    pub e: T,
}

impl<T: Legs> LegConsts<T> {
    /// The constants of `legs`, as many legs as a `T` holds.
    pub fn of(legs: &[LegModel]) -> Self {
        debug_assert_eq!(legs.len(), T::LEGS);
        LegConsts {
            a: std::array::from_fn(|k| T::gather(|i| legs[i].a[k])),
            d1: T::gather(|i| legs[i].d[0]),
            e: T::gather(|i| legs[i].d[1] + legs[i].d[2]),
        }
    }
}

/// The model's three legs as lanes, built once with the model (packing them at every
/// evaluation would cost a few percent of it).
#[derive(Debug, Clone, Default)]
pub struct LegLanes {
    /// Per joint.
    pub links: [LinkConsts<L>; 3],
    /// Per joint: no leg has a twist there (the mount, and the DH rows with alpha = 0), so every
    /// instance of the sweep skips that joint's x rotation alike.
    pub plain: [bool; 3],
    /// The closed-form IK's leg constants (see [`crate::ik::rates_core`]).
    pub ik: LegConsts<L>,
}

impl LegLanes {
    pub fn new(legs: &[LegModel; 3]) -> LegLanes {
        LegLanes {
            links: std::array::from_fn(|j| LinkConsts::of(legs, j)),
            plain: std::array::from_fn(|j| {
                legs.iter().all(|l| l.links[j].twist_sin == 0.0 && l.links[j].twist_cos == 1.0)
            }),
            ik: LegConsts::of(legs),
        }
    }
}
