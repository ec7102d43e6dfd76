//! Criterion benchmarks: one dynamics evaluation (the RNEA sweep, the platform solve and three
//! contacts), the input stage (gait plan + closed-form IK, with angles for the outputs and
//! without for a right-hand side), one output evaluation, one right-hand side (the input
//! memoized at a repeated time), and the default 4.6 s walking cycle at several contact
//! stiffnesses. Figures go to docs/performance.md.

use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;
use triwheel::dynamics::{self, Options};
use triwheel::integrator::System;
use triwheel::{Params, Simulation};

fn bench(c: &mut Criterion) {
    let p = Params::default();
    let mut sim = Simulation::new(&p).unwrap();
    sim.advance_to(0.5).unwrap();
    let pres = sim.input.evaluate(&sim.scene, 0.5).unwrap();
    c.bench_function("dynamics_evaluation", |b| {
        b.iter(|| {
            dynamics::evaluate(
                black_box(&sim.scene.model),
                black_box(&sim.scene.ground),
                black_box(&sim.state.base),
                black_box(&pres.legs),
                &Options::OUTPUTS,
            )
        })
    });
    c.bench_function("dynamics_evaluation_rates_only", |b| {
        b.iter(|| {
            dynamics::evaluate(
                black_box(&sim.scene.model),
                black_box(&sim.scene.ground),
                black_box(&sim.state.base),
                black_box(&pres.legs),
                &Options::RATES,
            )
        })
    });
    c.bench_function("prescribed_motion_gait_ik", |b| {
        b.iter(|| sim.input.evaluate(black_box(&sim.scene), black_box(0.5)).unwrap())
    });
    // What a right-hand side asks of the input stage: no angles, the three legs' IK in lanes.
    c.bench_function("prescribed_motion_for_rhs", |b| {
        b.iter(|| sim.input.evaluate_rates(black_box(&sim.scene), black_box(0.5)).unwrap())
    });
    // What a host reading the outputs after a step pays: prescribed motion with angles,
    // dynamics with the bookkeeping, the output vector and its finiteness check.
    let mut out = Vec::new();
    c.bench_function("outputs_evaluation", |b| {
        b.iter(|| black_box(&sim).outputs(triwheel::outputs::OutputSet::All, &mut out).unwrap())
    });
    let sys = System::new(&sim.scene, &sim.input);
    c.bench_function("rhs_full", |b| b.iter(|| sys.rate(black_box(&sim.state), &Options::RATES).unwrap()));
    let mut g = c.benchmark_group("cycle");
    g.sample_size(10);
    for k in [1e3, 1e5, 1e8] {
        let mut q = p;
        q.contact.k = k;
        let cdamp = 2.0 * (k * 1.7f64).sqrt();
        q.contact.c1 = cdamp;
        q.contact.c2 = cdamp;
        for dt in [1e-3f64, 1e-2] {
            g.bench_function(format!("default_cycle_k{k:e}_out{dt:e}"), |b| {
                b.iter(|| {
                    let mut s = Simulation::new(&q).unwrap();
                    let n = (4.6 / dt).round() as usize;
                    for i in 1..=n {
                        s.advance_to(i as f64 * dt).unwrap();
                    }
                    black_box(s.state)
                })
            });
        }
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
