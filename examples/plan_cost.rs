//! Where the planning's wall time goes: the initial plan and each replan of the open-loop walk
//! (the plans a robot that follows them exactly would get), timed one by one (best of `REPS`
//! runs), with a checksum of every plan's numbers so that a change that should keep the plans
//! can be checked bit for bit.
//! `cargo run --release --example plan_cost -- [CYCLES] [NAME=VALUE ...]`
use std::time::Instant;
use triwheel::Params;
use triwheel::gait::{Gait, Measured};
use triwheel::scene::Scene;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let mut p = Params::default();
    p.gait.cycles = args.first().map(|s| s.parse().expect("cycles")).unwrap_or(1);
    for a in args.iter().skip(1) {
        let (n, v) = a.split_once('=').expect("NAME=VALUE");
        p.set_by_name(n, v).expect("parameter");
    }
    let reps: usize = std::env::var("REPS").ok().map(|s| s.parse().expect("REPS")).unwrap_or(5);
    let scene = Scene::new(&p).expect("scene");
    let mut best: Vec<f64> = Vec::new();
    let mut times: Vec<f64> = Vec::new();
    let mut sum = 0u64;
    for rep in 0..reps {
        let t0 = Instant::now();
        let mut g = Gait::new(&scene).expect("gait");
        let mut lap = vec![t0.elapsed().as_secs_f64()];
        let mut at = vec![0.0];
        let mut hash = 0u64;
        let mut mix = |g: &Gait| {
            for x in g.to_f64s() {
                hash = hash.rotate_left(5) ^ x.to_bits();
                hash = hash.wrapping_mul(0x100000001b3);
            }
        };
        mix(&g);
        while let Some(t) = g.next_replan(&p) {
            let s = g.sample(t);
            let m = Measured {
                feet: s.feet.map(|f| f.pos),
                feet_vel: s.feet.map(|f| f.vel),
                body: s.body.origin.pos,
                body_vel: s.body.origin.vel,
                ..Default::default()
            };
            let t1 = Instant::now();
            g.replan(&scene, t, &m).expect("replan");
            lap.push(t1.elapsed().as_secs_f64());
            at.push(t);
            mix(&g);
        }
        if rep == 0 {
            best = lap;
            times = at;
            sum = hash;
        } else {
            assert_eq!(sum, hash, "the plans differ between runs");
            for (b, l) in best.iter_mut().zip(lap) {
                *b = b.min(l);
            }
        }
    }
    for (t, b) in times.iter().zip(&best) {
        println!("replan at {t:7.3} s  {:7.3} ms", b * 1e3);
    }
    println!("total {:.2} ms (best of {reps} per plan), checksum {sum:016x}", best.iter().sum::<f64>() * 1e3);
}
