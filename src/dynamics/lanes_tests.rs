//! The lanes sweep ([`crate::sweep_lanes`]) against this reference sweep, to the bit: along the
//! default walk and at random states of a robot whose legs differ, with both lane backends. In
//! their own file so that `dynamics.rs` holds only the sweep.

use super::*;
use crate::{Params, Simulation};

use crate::test_support::uniform;

/// The lanes sweep as this CPU runs it (the AVX2 clone where the CPU has AVX2), after
/// checking that both backends outside the clone (`wide`'s f64x4, the baseline; [`A4`]
/// compiled for the baseline) give its bits too.
///
/// [`A4`]: crate::sweep_lanes::A4
fn lanes(
    model: &Model,
    base: &BaseState,
    joints: &[JointMotion; 3],
    modes: Option<&[ContactMode; 3]>,
    bookkeeping: bool,
) -> DynamicsResult {
    let d = if bookkeeping {
        crate::sweep_lanes::evaluate_with_bookkeeping(model, base, joints, modes)
    } else {
        crate::sweep_lanes::evaluate_rates(model, base, joints, modes)
    };
    // Debug prints each f64 exactly (shortest round trip, signed zeros and NaN included).
    for (k, e) in crate::sweep_lanes::evaluate_both_backends(model, base, joints, modes, bookkeeping).iter().enumerate()
    {
        assert_eq!(format!("{d:?}"), format!("{e:?}"), "backend {k} differs from the dispatched sweep");
    }
    d
}

/// The energies, the centre of mass and the momenta agree to the bit (both NaN without
/// bookkeeping).
fn assert_same_bookkeeping(a: &DynamicsResult, b: &DynamicsResult, bookkeeping: bool, label: &str) {
    let bits = |d: &DynamicsResult| {
        let mut v = vec![d.kinetic_energy, d.potential_energy];
        v.extend(d.com.iter().chain(&d.momentum_linear).chain(&d.momentum_angular));
        v.iter().map(|x| if x.is_nan() { u64::MAX } else { x.to_bits() }).collect::<Vec<_>>()
    };
    assert_eq!(bits(a), bits(b), "{label}");
    assert_eq!(a.kinetic_energy.is_finite(), bookkeeping, "{label}");
}

/// The legs-side-by-side sweep reproduces the leg-by-leg reference to the bit, for the
/// integrators and with the outputs' bookkeeping: on the states of a default cycle every
/// 20 ms (stance, swings, touchdowns), with each foot's natural branch and with every foot
/// held pressing, and with random platform twists on top.
#[test]
fn the_lanes_sweep_is_the_reference_sweep_to_the_bit() {
    let p = Params::default();
    let mut sim = Simulation::new(&p).unwrap();
    let mut rnd = uniform(0x2545_f491_4f6c_dd1d);
    let mut checked = 0;
    for k in 1..=230 {
        let t = k as f64 * 0.02;
        sim.advance_to(t).unwrap();
        let pres = sim.input.evaluate(&sim.model, t).unwrap();
        let mut base = sim.state.base;
        if k % 2 == 0 {
            base.twist.w += Vector3::new(rnd(), rnd(), rnd());
            base.twist.v += Vector3::new(rnd(), rnd(), rnd()) * 0.1;
        }
        let pressing = [ContactMode::Pressing; 3];
        for (modes, book) in [(None, false), (Some(&pressing), false), (None, true), (Some(&pressing), true)] {
            let a = lanes(&sim.model, &base, &pres.legs, modes, book);
            let b = evaluate_reference(&sim.model, &base, &pres.legs, book, modes, false);
            assert_same_bookkeeping(&a, &b, book, &format!("t {t}"));
            assert_eq!(a.base_acc, b.base_acc, "t {t}");
            assert_eq!(a.tau, b.tau, "t {t}");
            assert_eq!(a.composite, b.composite, "t {t}");
            assert_eq!(
                (a.power_actuators, a.power_contact, a.contact_energy),
                (b.power_actuators, b.power_contact, b.contact_energy),
                "t {t}"
            );
            for i in 0..3 {
                let (fa, fb) = (&a.feet[i], &b.feet[i]);
                assert_eq!(
                    (fa.point, fa.vel, fa.point_in_base, fa.contact),
                    (fb.point, fb.vel, fb.point_in_base, fb.contact),
                    "t {t} foot {}",
                    i + 1
                );
            }
            checked += 1;
        }
    }
    assert_eq!(checked, 920);
}

/// The same on random states and joint motions of a robot whose legs differ at a joint (one
/// leg's middle link twisted, so that joint's lanes take both branches of the inertia
/// transform), each foot on a random branch of the law.
#[test]
fn the_lanes_sweep_is_the_reference_sweep_with_legs_that_differ() {
    // The IK's structure makes every leg's twists alike, so Params cannot say this: the
    // model's constants are changed under it (both sweeps read the same ones).
    let mut model = Model::new(&Params::default()).unwrap();
    let twist = |l: &mut crate::model::LinkModel, a: f64| (l.twist_sin, l.twist_cos) = a.sin_cos();
    twist(&mut model.legs[1].links[2], 0.3);
    twist(&mut model.legs[2].links[1], 1.2);
    model.lanes = crate::sweep_lanes::LegLanes::new(&model.legs);
    assert!(!model.lanes.plain(2) && !model.lanes.plain(1) && model.lanes.plain(0));
    let mut rnd = uniform(0x9e37_79b9_7f4a_7c15);
    let all = [ContactMode::Free, ContactMode::Pressing, ContactMode::Clamped];
    for _ in 0..200 {
        let joints: [JointMotion; 3] = std::array::from_fn(|_| JointMotion {
            q: [rnd() * 2.0, rnd() * 2.0, rnd() * 2.0],
            qd: [rnd() * 4.0, rnd() * 4.0, rnd() * 4.0],
            qdd: [rnd() * 40.0, rnd() * 40.0, rnd() * 40.0],
            sin_cos: None,
        });
        let base = BaseState {
            pos: Vector3::new(rnd() * 0.1, rnd() * 0.1, 0.1 + rnd() * 0.1),
            rot: nalgebra::UnitQuaternion::from_euler_angles(rnd(), rnd(), rnd() * 6.0),
            twist: Motion { w: Vector3::new(rnd(), rnd(), rnd()), v: Vector3::new(rnd(), rnd(), rnd()) },
        };
        let modes: [ContactMode; 3] = std::array::from_fn(|_| all[((rnd() + 0.5) * 2.999) as usize]);
        for (m, book) in [(None, false), (Some(&modes), false), (None, true), (Some(&modes), true)] {
            let a = lanes(&model, &base, &joints, m, book);
            let b = evaluate_reference(&model, &base, &joints, book, m, false);
            assert_same_bookkeeping(&a, &b, book, "random state");
            assert_eq!((a.base_acc, a.tau, a.composite), (b.base_acc, b.tau, b.composite));
            assert_eq!(
                (a.power_actuators, a.power_contact, a.contact_energy),
                (b.power_actuators, b.power_contact, b.contact_energy)
            );
            assert_eq!(a.feet.map(|f| (f.point, f.vel, f.contact)), b.feet.map(|f| (f.point, f.vel, f.contact)));
        }
    }
}
