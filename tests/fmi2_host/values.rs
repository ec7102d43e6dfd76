//! Parameters and inputs: the fixed and tunable parameters' rules (at the set and at
//! fmi2ExitInitializationMode, a retune equal to the library's), pose-target inputs bit for bit
//! against the library, and Booleans, inputs and failed initialisations naming the culprit. The
//! values a host sets are the model's, so the FMU must take exactly the valid ones.

use crate::host::*;
use fmi_sys::fmi2::*;
use triwheel::fmu::variables::Base;
use triwheel::{Params, Simulation};

#[test]
fn parameter_rules() {
    let (b, dir) = load("params");
    // Out of its fixed range: refused at the set, naming the variable, the value and the range.
    let inst = Inst::new(&b, &dir, "params-invalid");
    assert_eq!(inst.set_real("leg[2].link[3].mass", -1.0), ERROR);
    assert!(
        logged("params-invalid", "leg[2].link[3].mass = -1.0: must be in [1e-3, 1e3]"),
        "{:?}",
        messages("params-invalid")
    );
    // In range, but breaking a rule between parameters: refused at fmi2ExitInitializationMode
    // by name.
    assert_eq!(inst.set_real("leg[2].link[3].dh.a", 0.02), OK);
    assert_eq!(inst.setup(None), OK);
    assert_eq!(inst.enter(), OK);
    assert_eq!(inst.exit(), ERROR);
    assert!(
        logged(
            "params-invalid",
            "wheel.radius` = 0.03: must be below the lower link's length leg[2].link[3].dh.a = 0.02 m"
        ),
        "{:?}",
        messages("params-invalid")
    );
    assert_eq!(unsafe { b.fmi2Reset(inst.c) }, OK);
    inst.init();
    // Out-of-range integers are refused at the set.
    assert_eq!(inst.set_int("gait.leg_order[1]", 7), ERROR);
    drop(inst);

    let inst = Inst::new(&b, &dir, "params-run");
    inst.init();
    // Fixed after init: refused. Tunable: taken, and invalid tunable values refused.
    assert_eq!(inst.set_real("leg[1].link[1].mass", 1.0), ERROR);
    assert_eq!(inst.set_int("input.source", 1), ERROR);
    assert!(logged("params-run", "fixed parameter"));
    assert_eq!(inst.set_real("contact.k", -5.0), ERROR);
    assert!(logged("params-run", "contact.k"));
    let base = inst.run(0.0, 1e-3, 100);
    assert_eq!(inst.set_real("contact.k", 2e5), OK);
    assert_eq!(inst.get_real("contact.k"), 2e5);
    let after = inst.run(0.1, 1e-3, 100);
    let fmu: Vec<Vec<f64>> = base.into_iter().chain(after).collect();
    let mut out;
    // The direct library run with the same retune at the same time (the FMU's times are
    // 0.1 + k dt after the first 100 steps).
    let mut sim2 = Simulation::new(&Params::default()).unwrap();
    let mut lib2 = Vec::new();
    let mut t: f64 = 0.0;
    for k in 0..200 {
        if k == 100 {
            let mut p = *sim2.params();
            p.contact.k = 2e5;
            sim2.retune(&p).unwrap();
            t = 0.1;
        }
        t += 1e-3;
        sim2.advance_to(t.max(sim2.time())).unwrap();
        out = all_outputs(&sim2);
        lib2.push(out.clone());
    }
    assert_bitwise(&fmu, &lib2);
}

#[test]
fn pose_target_inputs_match_the_library() {
    let (b, dir) = load("pose");
    let inst = Inst::new(&b, &dir, "pose");
    assert_eq!(inst.set_int("input.source", 1), OK);
    inst.init();
    let dt = 2e-3;
    let mut p = Params::default();
    p.input.source = triwheel::params::InputSource::PoseTargets;
    let mut sim = Simulation::new(&p).unwrap();
    let z0 = sim.input.filter().unwrap().u[2];
    assert_eq!(inst.get_real("input.body.z"), z0);
    let mut t = 0.0;
    let mut out;
    for k in 0..150 {
        if k == 20 {
            assert_eq!(inst.set_real("input.body.z", z0 + 0.01), OK);
            assert_eq!(inst.set_real("input.body.roll", 0.05), OK);
            sim.input.set_target(2, z0 + 0.01, t).unwrap();
            sim.input.set_target(3, 0.05, t).unwrap();
        }
        assert_eq!(inst.step(t, dt), OK, "{:?}", messages("pose"));
        t += dt;
        sim.advance_to(t).unwrap();
        out = all_outputs(&sim);
        assert_bitwise(&[inst.outputs()], &[out.clone()]);
    }
    // Joint-angle inputs have no effect in this source (and are still settable).
    assert_eq!(inst.set_real("input.leg[1].q[2]", 0.3), OK);
    assert_eq!(inst.step(t, dt), OK);
    t += dt;
    sim.advance_to(t).unwrap();
    out = all_outputs(&sim);
    assert_bitwise(&[inst.outputs()], &[out]);
}

/// Defect 6's Booleans and inputs: an fmi2Boolean other than 0 or 1, and inputs far out of
/// range, are refused at the set, naming the variable and the rule; a cross-parameter rule
/// fails fmi2ExitInitializationMode naming the parameter.
#[test]
fn booleans_inputs_and_init_failures_name_the_culprit() {
    let (b, dir) = load("culprit");
    let inst = Inst::new(&b, &dir, "culprit");
    let vr = vr_of("solver.settle", Base::Boolean);
    for v in [2, -1] {
        assert_eq!(unsafe { b.fmi2SetBoolean(inst.c, &vr, 1, &v) }, ERROR);
    }
    assert!(logged("culprit", "solver.settle = 2: an fmi2Boolean must be 0"), "{:?}", messages("culprit"));
    assert_eq!(inst.set_real("input.body.x", 1e5), ERROR);
    assert_eq!(inst.set_real("input.leg[1].q[2]", 1e30), ERROR);
    assert!(logged("culprit", "input.leg[1].q[2] = 1e30: must be in"), "{:?}", messages("culprit"));
    // Ground that cannot carry the robot (issue 33): refused at exit-init naming the parameter,
    // where it was a warning and the walk failed a second later naming none; the instance can be
    // reset and run. Mid-run the same tunable change is refused at the set and the run goes on.
    assert_eq!(inst.set_real("contact.k", 0.0), OK);
    assert_eq!(inst.setup(None), OK);
    assert_eq!(inst.enter(), OK);
    assert_eq!(inst.exit(), ERROR);
    assert!(logged("culprit", "contact.k` = 0: the ground cannot carry the robot"), "{:?}", messages("culprit"));
    assert_eq!(unsafe { b.fmi2Reset(inst.c) }, OK);
    inst.init();
    assert_eq!(inst.step(0.0, 1e-2), OK);
    assert_eq!(inst.set_real("contact.c1", 0.0), ERROR);
    assert!(logged("culprit", "contact.c1` = 0: the ground cannot carry the robot"), "{:?}", messages("culprit"));
    assert_eq!(inst.get_real("contact.c1"), 800.0);
    assert_eq!(inst.step(1e-2, 1e-2), OK);
    // A soft ground still carries it, with the warning about centimetres of sinkage.
    let inst = Inst::new(&b, &dir, "culprit-soft");
    assert_eq!(inst.set_real("contact.k", 900.0), OK);
    assert_eq!(inst.setup(None), OK);
    assert_eq!(inst.enter(), OK);
    assert_eq!(inst.exit(), fmi2Status_fmi2Warning);
    assert!(logged("culprit-soft", "below 1e3 N/m the feet sink"), "{:?}", messages("culprit-soft"));
    // A gait the legs cannot reach: the failure names the parameters it comes from.
    let inst = Inst::new(&b, &dir, "culprit-reach");
    assert_eq!(inst.set_real("gait.stance_radius", 0.9), OK);
    assert_eq!(inst.setup(None), OK);
    assert_eq!(inst.enter(), OK);
    assert_eq!(inst.exit(), ERROR);
    assert!(logged("culprit-reach", "gait.stance_radius"), "{:?}", messages("culprit-reach"));
    // A pose target in range but out of the legs' reach: the step that fails names the inputs.
    let inst = Inst::new(&b, &dir, "culprit-input");
    assert_eq!(inst.set_int("input.source", 1), OK);
    assert_eq!(inst.set_real("input.body.z", 50.0), OK);
    inst.init();
    let mut t = 0.0;
    let status = loop {
        let s = inst.step(t, 1e-2);
        if s != OK || t > 5.0 {
            break s;
        }
        t += 1e-2;
    };
    assert_eq!(status, ERROR, "{:?}", messages("culprit-input"));
    assert!(
        logged("culprit-input", "cannot reach target") && logged("culprit-input", "input.body.{x,y,z,roll,pitch,yaw}"),
        "{:?}",
        messages("culprit-input")
    );
}
