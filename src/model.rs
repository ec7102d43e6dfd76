//! The immutable model built once from validated [`Params`]: the DH table turned into joint
//! placements and the link inertias re-expressed in the frames that turn with each joint.
//! Nothing in it changes after [`Model::new`] (no cells, no caches filled by evaluations): the
//! run's mutable parts (the state, the integrator, the evaluation budget of an fmi2DoStep)
//! live in [`crate::simulation::Simulation`].
//!
//! Standard DH puts link j's frame at its distal end, rotated by theta_j about z_{j-1}. The
//! dynamics wants each body's frame to contain its own joint axis as local z, so we use the
//! "joint frame" J_j = frame_{j-1} * Rz(theta_j). Then frame_j = J_j * Tz(d_j) Tx(a_j) Rx(alpha_j),
//! the placement of J_{j+1} in J_j is that fixed transform, and a link's COM and inertia
//! given in frame_j (eq. (2)'s p_Ci, J_Ci) map into J_j once, here. Getting this frame wrong is
//! the classic DH-dynamics bug; the Pinocchio cross-check in `validation/` is built from
//! the raw DH table to catch it.

use crate::error::Result;
use crate::math;
use crate::orientation::rot_x;
use crate::params::Params;
use crate::spatial::{Placement, RigidInertia};
use nalgebra::{Matrix3, Vector3};

pub mod lanes;

pub use lanes::{LegConsts, LegLanes, LinkConsts};

#[derive(Debug, Clone)]
pub struct LinkModel {
    /// Placement of this joint frame J_j in the parent body frame (platform or J_{j-1}),
    /// before the joint rotation Rz(theta_j).
    pub placement: Placement,
    /// The same rotation, Rx(alpha_{j-1}), by its cosine and sine (1, 0 at the mount), for
    /// [`crate::lanes::algebra::LJoint`].
    pub twist_cos: f64,
    pub twist_sin: f64,
    pub theta_offset: f64,
    /// Inertia in J_j coordinates.
    pub inertia: RigidInertia,
}

#[derive(Debug, Clone)]
pub struct LegModel {
    pub links: [LinkModel; 3],
    /// Wheel centre (distal frame of link 3) in J_3 coordinates.
    pub wheel_centre: Vector3<f64>,
    /// Wheel axis (z of the distal frame of link 3) in J_3 coordinates: joint 4's axis.
    pub wheel_axis: Vector3<f64>,
    /// The wheel disc (joint 4's body) in J_3 coordinates, a part of `links[2].inertia`, which
    /// stays the lower link with its wheel: the sweep adds only what the spin changes, so a
    /// braked wheel is the rigid link of before to the bit.
    pub disc: RigidInertia,
    /// The disc's inertia about its axle, kg m^2 (joint 4's inertia: tau4 = I_axial u . alpha).
    pub disc_axial: f64,
    pub mount: Vector3<f64>,
    /// Link lengths (a_1, a_2, a_3), offsets d and theta offsets, for the closed-form IK.
    pub a: [f64; 3],
    pub d: [f64; 3],
    /// (sin, cos) of each DH row's twist alpha_j, for the rotation-only chain of the planner's
    /// rolling feet ([`crate::dh::row_rotation_with`]), which would otherwise take them anew at
    /// every call (a sixth of its cost).
    pub row_twists: [(f64, f64); 3],
}

/// The robot and nothing else (as Pinocchio's `Model`): the tree's placements and inertias,
/// gravity, the wheel. The ground is a [`crate::ground::Ground`] and the run's settings stay in
/// [`Params`]; [`crate::scene::Scene`] holds the three, so a change of the ground or of the gait
/// does not rebuild the robot.
#[derive(Debug, Clone)]
pub struct Model {
    pub platform_inertia: RigidInertia,
    pub legs: [LegModel; 3],
    pub gravity: Vector3<f64>,
    /// The magnitude g of `gravity` (= (0, 0, -g)), m/s^2.
    pub g: f64,
    pub total_mass: f64,
    /// Wheel radius r_w, m (0: a point foot).
    pub wheel_radius: f64,
    /// The legs' constants side by side, for the sweep and the IK in lanes: `legs` laid out
    /// by quantity, built once with the rest (constants, not a cache that evaluations fill).
    pub lanes: LegLanes,
}

/// `Model` holds constants only, so it is `Sync` and one model can serve many threads: a `Cell`
/// inside it again (an evaluation cache, a budget) fails this at compile time.
const _: () = {
    const fn constants_only<T: Sync>() {}
    constants_only::<Model>()
};

fn distal_offset(d: f64, a: f64, alpha: f64) -> Placement {
    Placement { rot: rot_x(alpha), pos: Vector3::new(a, 0.0, d) }
}

impl Model {
    pub fn new(params: &Params) -> Result<Self> {
        params.validate()?;
        let p = params;
        let body_inertia = |b: &crate::params::MassProps, frame: &Placement| -> RigidInertia {
            RigidInertia::from_com(b.mass, Vector3::from(b.com), b.inertia.matrix()).to_parent(frame)
        };
        let legs = std::array::from_fn(|i| {
            let leg = &p.leg[i];
            let links: [LinkModel; 3] = std::array::from_fn(|j| {
                let dh = &leg.link[j].dh;
                let (placement, (twist_sin, twist_cos)) = if j == 0 {
                    (Placement { rot: Matrix3::identity(), pos: Vector3::from(leg.mount) }, (0.0, 1.0))
                } else {
                    let prev = &leg.link[j - 1].dh;
                    (distal_offset(prev.d, prev.a, prev.alpha), math::sin_cos(prev.alpha))
                };
                LinkModel {
                    placement,
                    twist_cos,
                    twist_sin,
                    theta_offset: dh.theta_offset,
                    inertia: body_inertia(&leg.link[j].body, &distal_offset(dh.d, dh.a, dh.alpha)),
                }
            });
            let last = distal_offset(leg.link[2].dh.d, leg.link[2].dh.a, leg.link[2].dh.alpha);
            let w = &p.wheel;
            let disc = RigidInertia::from_com(
                w.mass,
                Vector3::zeros(),
                Matrix3::from_diagonal(&Vector3::new(w.diametral, w.diametral, w.axial)),
            )
            .to_parent(&last);
            LegModel {
                links,
                wheel_centre: last.pos,
                wheel_axis: last.rot * Vector3::z(),
                disc,
                disc_axial: w.axial,
                mount: Vector3::from(leg.mount),
                a: std::array::from_fn(|j| leg.link[j].dh.a),
                d: std::array::from_fn(|j| leg.link[j].dh.d),
                row_twists: std::array::from_fn(|j| math::sin_cos(leg.link[j].dh.alpha)),
            }
        });
        let lanes = LegLanes::new(&legs);
        Ok(Model {
            lanes,
            platform_inertia: RigidInertia::from_com(
                p.platform.mass,
                Vector3::from(p.platform.com),
                p.platform.inertia.matrix(),
            ),
            legs,
            gravity: Vector3::new(0.0, 0.0, -p.gravity),
            g: p.gravity,
            total_mass: p.total_mass(),
            wheel_radius: p.wheel_radius,
        })
    }
}
