//! The sweep's instances against each other, to the bit: the `f64` one (leg by leg) and the
//! lanes one on every path of `cpu_dispatch` this CPU can run (the baseline and the AVX2 clone
//! where the CPU has it), with both lane backends outside the clone, for every combination of
//! the compile-time switches. Along the
//! default walk and at random states of a robot whose legs differ. In their own file so that
//! `dynamics.rs` holds only the entry point.

use super::cpu_dispatch::{CpuPath, lanes, lanes_on, sliding_lanes, sliding_lanes_on};
use super::sweep::{in_lanes, leg_by_leg};
use super::*;
use crate::ground::Branch;
use crate::lanes::A4;
use crate::{Params, Simulation};
use wide::f64x4;

use crate::test_support::uniform;

/// Every instance of the sweep with these switches, compared by their Debug text (which prints
/// each f64 exactly: shortest round trip, signed zeros and NaN included); returns the
/// dispatched one.
fn instances<const B: bool, const H: bool>(
    model: &Model,
    ground: &Ground,
    base: &BaseState,
    joints: &[JointMotion; 3],
    modes: Option<&[Branch; 3]>,
    label: &str,
) -> DynamicsResult {
    let d = lanes::<B, H>(model, ground, base, joints, modes);
    let others = [
        ("f64, leg by leg", leg_by_leg::<B, H>(model, ground, base, joints, modes)),
        ("wide's f64x4 (the baseline)", in_lanes::<f64x4, B, H>(model, ground, base, joints, modes)),
        ("A4 compiled for the baseline", in_lanes::<A4, B, H>(model, ground, base, joints, modes)),
    ];
    for (name, e) in others {
        assert_eq!(format!("{d:?}"), format!("{e:?}"), "{label}: {name} differs from the dispatched sweep");
    }
    for on in CpuPath::all_available() {
        let e = lanes_on::<B, H>(on, model, ground, base, joints, modes);
        assert_eq!(
            format!("{d:?}"),
            format!("{e:?}"),
            "{label}: the {} path differs from the dispatched sweep",
            on.name()
        );
    }
    assert_eq!(d.bookkeeping.is_some(), B, "{label}");
    assert!(d.feet.iter().all(|f| f.height_acc.is_some() == H), "{label}");
    d
}

/// All four combinations of the bookkeeping and the rim heights' acceleration; the results
/// agree with each other where they overlap (the switches add work, they change nothing else).
fn all_instances(
    model: &Model,
    ground: &Ground,
    base: &BaseState,
    joints: &[JointMotion; 3],
    modes: Option<&[Branch; 3]>,
    label: &str,
) {
    let plain = instances::<false, false>(model, ground, base, joints, modes, label);
    let book = instances::<true, false>(model, ground, base, joints, modes, label);
    let height = instances::<false, true>(model, ground, base, joints, modes, label);
    let both = instances::<true, true>(model, ground, base, joints, modes, label);
    let without_extras = |d: &DynamicsResult| {
        let mut d = *d;
        d.bookkeeping = None;
        d.feet.iter_mut().for_each(|f| f.height_acc = None);
        format!("{d:?}")
    };
    let reference = without_extras(&plain);
    for d in [&book, &height, &both] {
        assert_eq!(without_extras(d), reference, "{label}");
    }
    assert_eq!(format!("{:?}", book.bookkeeping), format!("{:?}", both.bookkeeping), "{label}");
    assert_eq!(format!("{:?}", height.feet), format!("{:?}", both.feet), "{label}");
}

/// Along a default cycle every 20 ms (stance, swings, touchdowns), with each foot's natural
/// branch and with every foot held pressing, and with random platform twists on top.
#[test]
fn the_sweeps_instances_agree_to_the_bit() {
    let p = Params::default();
    let mut sim = Simulation::new(&p).unwrap();
    let mut rnd = uniform(0x2545_f491_4f6c_dd1d);
    let mut checked = 0;
    for k in 1..=230 {
        let t = k as f64 * 0.02;
        sim.advance_to(t).unwrap();
        let pres = sim.input.evaluate(&sim.scene, t).unwrap();
        let mut base = sim.state.base;
        if k % 2 == 0 {
            base.twist.w += Vector3::new(rnd(), rnd(), rnd());
            base.twist.v += Vector3::new(rnd(), rnd(), rnd()) * 0.1;
        }
        for modes in [None, Some(&[Branch::Pressing; 3])] {
            all_instances(&sim.scene.model, &sim.scene.ground, &base, &pres.legs, modes, &format!("t {t}, {modes:?}"));
            checked += 1;
        }
    }
    assert_eq!(checked, 460);
}

/// The same on random states and joint motions of a robot whose legs differ at a joint (one
/// leg's middle link twisted, so that joint's lanes take both branches of the inertia
/// transform), each foot on a random branch of the law.
#[test]
fn the_sweeps_instances_agree_with_legs_that_differ() {
    // The IK's structure makes every leg's twists alike, so Params cannot say this: the
    // model's constants are changed under it (all instances read the same ones).
    let mut model = Model::new(&Params::default()).unwrap();
    let twist = |l: &mut crate::model::LinkModel, a: f64| (l.twist_sin, l.twist_cos) = a.sin_cos();
    twist(&mut model.legs[1].links[2], 0.3);
    twist(&mut model.legs[2].links[1], 1.2);
    model.lanes = crate::model::LegLanes::new(&model.legs);
    assert_eq!(model.lanes.plain, [true, false, false]);
    let mut rnd = uniform(0x9e37_79b9_7f4a_7c15);
    let all = [Branch::Free, Branch::Pressing, Branch::Clamped];
    for n in 0..200 {
        let joints: [JointMotion; 3] = std::array::from_fn(|_| JointMotion {
            q: Some([rnd() * 2.0, rnd() * 2.0, rnd() * 2.0]),
            qd: [rnd() * 4.0, rnd() * 4.0, rnd() * 4.0],
            qdd: [rnd() * 40.0, rnd() * 40.0, rnd() * 40.0],
            sin_cos: None,
            wheel: crate::ik::WheelMotion { q: rnd(), qd: rnd() * 40.0, qdd: rnd() * 400.0 },
        });
        let base = BaseState {
            pos: Vector3::new(rnd() * 0.1, rnd() * 0.1, 0.1 + rnd() * 0.1),
            rot: nalgebra::UnitQuaternion::from_euler_angles(rnd(), rnd(), rnd() * 6.0),
            twist: Motion { w: Vector3::new(rnd(), rnd(), rnd()), v: Vector3::new(rnd(), rnd(), rnd()) },
        };
        let modes: [Branch; 3] = std::array::from_fn(|_| all[((rnd() + 0.5) * 2.999) as usize]);
        for m in [None, Some(&modes)] {
            all_instances(
                &model,
                &Ground::new(&Params::default().contact),
                &base,
                &joints,
                m,
                &format!("random state {n}, {m:?}"),
            );
        }
    }
}

/// The sliding branch's sweeps share one forward and one composite pass; each of their results
/// is the bits of a whole sweep with the same feet (the first with the sliding feet free, the
/// others with one sliding foot on its full force), with and without the bookkeeping.
#[test]
fn the_sliding_sweeps_are_whole_sweeps_to_the_bit() {
    let p = Params::default();
    let mut sim = Simulation::new(&p).unwrap();
    let mut rnd = uniform(0x51ed_270b_27e5_c3a9);
    let all = [Branch::Free, Branch::Pressing, Branch::Clamped];
    let mut checked = 0;
    for k in 1..=40 {
        let t = k as f64 * 0.1;
        sim.advance_to(t).unwrap();
        let (model, ground) = (&sim.scene.model, &sim.scene.ground);
        let pres = sim.input.evaluate(&sim.scene, t).unwrap();
        let mut base = sim.state.base;
        base.twist.w += Vector3::new(rnd(), rnd(), rnd());
        let mut free: [Branch; 3] = std::array::from_fn(|_| all[((rnd() + 0.5) * 2.999) as usize]);
        let sliding: Vec<usize> = (0..3).filter(|_| rnd() > -0.1).collect();
        for &j in &sliding {
            free[j] = Branch::Free;
        }
        let shared = sliding_lanes::<true>(model, ground, &base, &pres.legs, &free, &sliding);
        let whole = lanes::<true, true>(model, ground, &base, &pres.legs, Some(&free));
        assert_eq!(format!("{:?}", shared[0]), format!("{whole:?}"), "t {t}: the sliding feet free");
        for (c, &j) in sliding.iter().enumerate() {
            let mut m = free;
            m[j] = Branch::Sliding;
            let whole = lanes::<false, true>(model, ground, &base, &pres.legs, Some(&m));
            assert_eq!(format!("{:?}", shared[c + 1]), format!("{whole:?}"), "t {t}: foot {} on its full force", j + 1);
            checked += 1;
        }
        for on in CpuPath::all_available() {
            let other = sliding_lanes_on::<true>(on, model, ground, &base, &pres.legs, &free, &sliding);
            assert_eq!(format!("{shared:?}"), format!("{other:?}"), "t {t}: the {} path", on.name());
        }
        let plain = sliding_lanes::<false>(model, ground, &base, &pres.legs, &free, &sliding);
        assert_eq!(format!("{:?}", plain[0]), format!("{:?}", DynamicsResult { bookkeeping: None, ..shared[0] }));
    }
    assert!(checked > 40, "{checked} sliding feet checked");
}
