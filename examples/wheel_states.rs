//! States with spinning wheels for the Pinocchio check of the wheel joint
//! (`validation/test_pinocchio_wheels.py`): random platform poses and twists, random motions of
//! the nine leg joints and of the three wheels (joint 4), each with the ground force TriWheel's
//! law gives at the rim point, and TriWheel's torques (joints 1-3 and 4) and platform
//! acceleration. Also the robot's parameters in the split the check builds: each link 3 without
//! its wheel (`link3_without_wheel`) and the wheel disc as a body of its own.
//!
//! `cargo run --release --example wheel_states > states.json`

use nalgebra::{UnitQuaternion, Vector3};
use serde_json::json;
use triwheel::dynamics::{BaseState, Options, evaluate};
use triwheel::ik::{JointMotion, WheelMotion};
use triwheel::params::Params;
use triwheel::spatial::Motion;

fn main() {
    let p = Params::default();
    let model = triwheel::model::Model::new(&p).unwrap();
    let ground = triwheel::ground::Ground::new(&p.contact);
    // xorshift64, so the states need no dependency and are the same on every run.
    let mut s = 0x9e37_79b9_7f4a_7c15u64;
    let mut rnd = move || {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        (s >> 11) as f64 / (1u64 << 53) as f64 - 0.5
    };
    let legs: Vec<_> = (0..3)
        .map(|i| {
            let leg = &p.leg[i];
            let links: Vec<_> = (0..3)
                .map(|j| {
                    let l = &leg.link[j];
                    let body = if j == 2 { p.link3_without_wheel(i) } else { l.body };
                    json!({
                        "dh": [l.dh.theta_offset, l.dh.d, l.dh.a, l.dh.alpha],
                        "mass": body.mass, "com": body.com, "inertia": body.inertia.matrix().as_slice(),
                    })
                })
                .collect();
            json!({ "mount": leg.mount, "links": links })
        })
        .collect();
    let mut states = Vec::new();
    for _ in 0..40 {
        let joints: [JointMotion; 3] = std::array::from_fn(|_| JointMotion {
            q: Some([rnd() * 0.6, 0.44 + rnd() * 0.4, -2.64 + rnd() * 0.4]),
            qd: [rnd() * 4.0, rnd() * 4.0, rnd() * 4.0],
            qdd: [rnd() * 40.0, rnd() * 40.0, rnd() * 40.0],
            sin_cos: None,
            wheel: WheelMotion { q: rnd() * 6.0, qd: rnd() * 60.0, qdd: rnd() * 600.0 },
        });
        // Low enough that some wheels press on the ground, some not.
        let base = BaseState {
            pos: Vector3::new(rnd() * 0.1, rnd() * 0.1, 0.085 + rnd() * 0.05),
            rot: UnitQuaternion::from_euler_angles(rnd() * 0.3, rnd() * 0.3, rnd() * 6.0),
            twist: Motion { w: Vector3::new(rnd(), rnd(), rnd()), v: Vector3::new(rnd(), rnd(), rnd()) * 0.5 },
        };
        let d = evaluate(&model, &ground, &base, &joints, &Options::RATES);
        let q = base.rot.quaternion();
        states.push(json!({
            "position": base.pos.as_slice(),
            "quaternion_xyzw": [q.i, q.j, q.k, q.w],
            "twist_body": [base.twist.v.x, base.twist.v.y, base.twist.v.z, base.twist.w.x, base.twist.w.y, base.twist.w.z],
            "q": joints.map(|m| m.angles()), "qd": joints.map(|m| m.qd), "qdd": joints.map(|m| m.qdd),
            "wheel": joints.map(|m| [m.wheel.q, m.wheel.qd, m.wheel.qdd]),
            "point": d.feet.map(|f| [f.point.x, f.point.y, f.point.z]),
            "force": d.feet.map(|f| [f.contact.force.x, f.contact.force.y, f.contact.force.z]),
            "active": d.feet.map(|f| f.contact.active),
            "tau": d.tau, "tau_wheel": d.tau_wheel,
            "base_acc": [d.base_acc.v.x, d.base_acc.v.y, d.base_acc.v.z, d.base_acc.w.x, d.base_acc.w.y, d.base_acc.w.z],
        }));
    }
    let out = json!({
        "gravity": p.gravity,
        "platform": { "mass": p.platform.mass, "com": p.platform.com, "inertia": p.platform.inertia.matrix().as_slice() },
        "legs": legs,
        "wheel": { "mass": p.wheel.mass, "axial": p.wheel.axial, "diametral": p.wheel.diametral },
        "states": states,
    });
    println!("{}", serde_json::to_string_pretty(&out).unwrap());
}
