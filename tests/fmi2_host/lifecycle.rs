//! The state machine: the lifecycle bit for bit against the library (with Terminate and Reset),
//! the standard's table of which call is allowed in which state, an integration failure as a
//! clean fmi2Discard, the stop time and drifting communication points, fmi2FreeInstance in every
//! state, two instances in two threads, and the cap on work per fmi2DoStep. What a host may do
//! next, and what the FMU then is, is the contract the standard fixes.

use crate::host::*;
use fmi_sys::fmi2::*;
use std::ptr::{null, null_mut};
use triwheel::Params;
use triwheel::fmu::variables::Base;

#[test]
fn lifecycle_matches_the_library_bit_for_bit() {
    let (b, dir) = load("lifecycle");
    let inst = Inst::new(&b, &dir, "lifecycle");
    inst.init();
    let dt = 1e-3;
    let n = 600;
    let fmu = inst.run(0.0, dt, n);
    let lib = direct_run(&Params::default(), dt, n);
    assert_bitwise(&fmu, &lib);
    let mut t = f64::NAN;
    assert_eq!(unsafe { b.fmi2GetRealStatus(inst.c, fmi2StatusKind_fmi2LastSuccessfulTime, &mut t) }, OK);
    assert_eq!(t, (0..n).fold(0.0, |t, _| t + dt));
    assert_eq!(inst.get_real("time"), t);
    assert_eq!(unsafe { b.fmi2Terminate(inst.c) }, OK);
    assert_eq!(inst.outputs(), *fmu.last().unwrap(), "final values readable after fmi2Terminate");
    // Reset brings back the start: the same run again.
    assert_eq!(unsafe { b.fmi2Reset(inst.c) }, OK);
    inst.init();
    assert_bitwise(&inst.run(0.0, dt, 50), &lib[..50]);
}

#[test]
fn wrong_states_are_refused_per_the_standard_table() {
    // Independent copy of the standard's table for the calls a host can make with valid
    // arguments: (call, states where allowed). I = instantiated, N = initialization mode,
    // C = step complete, F = step failed, T = terminated, E = error.
    type Call = fn(&Inst) -> fmi2Status;
    let calls: Vec<(&str, Call, &str)> = vec![
        ("SetDebugLogging", |i| unsafe { i.b.fmi2SetDebugLogging(i.c, 0, 0, null()) }, "INCFTE"),
        ("SetupExperiment", |i| i.setup(None), "I"),
        ("EnterInitializationMode", |i| i.enter(), "I"),
        ("ExitInitializationMode", |i| i.exit(), "N"),
        ("Terminate", |i| unsafe { i.b.fmi2Terminate(i.c) }, "CF"),
        ("Reset", |i| unsafe { i.b.fmi2Reset(i.c) }, "INCFTE"),
        (
            "GetReal(param)",
            |i| {
                let vr = vr_of("contact.k", Base::Real);
                let mut x = 0.0;
                unsafe { i.b.fmi2GetReal(i.c, &vr, 1, &mut x) }
            },
            "NCFTE",
        ),
        ("SetReal(input)", |i| i.set_real("input.body.x", 0.0), "INC"),
        (
            "GetFMUstate",
            |i| {
                let mut s = null_mut();
                let r = unsafe { i.b.fmi2GetFMUstate(i.c, &mut s) };
                unsafe { i.b.fmi2FreeFMUstate(i.c, &mut s) };
                r
            },
            "INCFTE",
        ),
        (
            "DoStep",
            |i| {
                let t = i.get_real_or("time", 0.0);
                i.step(t, 1e-3)
            },
            "C",
        ),
        ("CancelStep", |i| unsafe { i.b.fmi2CancelStep(i.c) }, ""),
        (
            "GetBooleanStatus",
            |i| {
                let mut x = 0;
                unsafe { i.b.fmi2GetBooleanStatus(i.c, fmi2StatusKind_fmi2Terminated, &mut x) }
            },
            "CFT",
        ),
        (
            "GetRealStatus",
            |i| {
                let mut x = 0.0;
                unsafe { i.b.fmi2GetRealStatus(i.c, fmi2StatusKind_fmi2LastSuccessfulTime, &mut x) }
            },
            "CFT",
        ),
        (
            "GetDirectionalDerivative",
            |i| unsafe { i.b.fmi2GetDirectionalDerivative(i.c, null(), 0, null(), 0, null(), null_mut()) },
            "",
        ),
        ("SetRealInputDerivatives", |i| unsafe { i.b.fmi2SetRealInputDerivatives(i.c, null(), 0, null(), null()) }, ""),
        (
            "GetRealOutputDerivatives",
            |i| unsafe { i.b.fmi2GetRealOutputDerivatives(i.c, null(), 0, null(), null_mut()) },
            "",
        ),
    ];
    let (b, dir) = load("states");
    let mut n = 0;
    for state in ['I', 'N', 'C', 'F', 'T', 'E'] {
        for (name, call, allowed) in &calls {
            n += 1;
            let iname = format!("states-{n}");
            let inst = Inst::new(&b, &dir, &iname);
            drive_to(&inst, state);
            let s = call(&inst);
            if allowed.contains(state) {
                assert_ne!(s, ERROR, "{name} in state {state} must be allowed: {:?}", messages(&iname));
            } else {
                assert_eq!(s, ERROR, "{name} in state {state} must be refused");
                assert!(
                    messages(&iname).iter().any(|m| m.contains(&format!("fmi2{}", name.split('(').next().unwrap()))),
                    "{name}: message names the function: {:?}",
                    messages(&iname)
                );
            }
        }
    }
}

#[test]
fn integration_failure_is_a_clean_discard() {
    let (b, dir) = load("discard");
    let inst = Inst::new(&b, &dir, "discard");
    drive_to(&inst, 'F');
    let mut term = 0;
    let mut last = f64::NAN;
    unsafe {
        assert_eq!(b.fmi2GetBooleanStatus(inst.c, fmi2StatusKind_fmi2Terminated, &mut term), OK);
        assert_eq!(b.fmi2GetRealStatus(inst.c, fmi2StatusKind_fmi2LastSuccessfulTime, &mut last), OK);
    }
    assert_eq!(term, 1);
    assert!(last.is_finite() && last >= 0.0);
    assert!(inst.outputs().iter().all(|v| v.is_finite()), "no NaN outputs after a failure");
    assert!(
        messages("discard").iter().any(|m| m.contains("fmi2DoStep") && m.contains("integration")),
        "{:?}",
        messages("discard")
    );
    assert_eq!(inst.step(last, 1e-3), ERROR, "no retry after the run ended");
    assert_eq!(unsafe { b.fmi2Reset(inst.c) }, OK);
    inst.init();
    assert_eq!(inst.step(0.0, 1e-3), OK);
}

#[test]
fn stop_time_and_drifting_communication_points() {
    let (b, dir) = load("stop");
    let inst = Inst::new(&b, &dir, "stop");
    assert_eq!(inst.setup(Some(0.05)), OK);
    assert_eq!(inst.enter(), OK);
    assert_eq!(inst.exit(), OK);
    // 1/60-style drift: the host's idea of t is a few ulps off ours.
    let h = 1.0 / 60.0 / 10.0;
    let mut t_host = 0.0;
    for k in 0..3 {
        let tc = if k == 0 { 0.0 } else { t_host * (1.0 + 4.0 * f64::EPSILON) };
        assert_eq!(inst.step(tc, h), OK, "{:?}", messages("stop"));
        t_host += h;
    }
    let t = inst.get_real("time");
    assert_eq!(inst.step(t + 1e-3, 1e-3), ERROR, "a skipped interval is refused");
    assert!(logged("stop", "expected currentCommunicationPoint"));
    assert_eq!(inst.step(t, 0.0), ERROR);
    assert_eq!(inst.step(t, -1e-3), ERROR);
    assert_eq!(inst.step(t, 1.0), ERROR, "past the stop time");
    assert!(logged("stop", "stop time"));
    assert_eq!(inst.step(t, 0.05 - t + 1e-13), OK, "within tolerance of the stop time");
    assert_eq!(inst.get_real("time"), 0.05);
}

#[test]
fn two_instances_in_two_threads_equal_one() {
    let (b, dir) = load("threads");
    let dt = 1e-3;
    let n = 300;
    let single = {
        let inst = Inst::new(&b, &dir, "threads-single");
        inst.init();
        inst.run(0.0, dt, n)
    };
    let b = std::sync::Arc::new(b);
    let handles: Vec<_> = (0..2)
        .map(|k| {
            let b = b.clone();
            let dir = dir.clone();
            std::thread::spawn(move || {
                let inst = Inst::new(&b, &dir, &format!("threads-{k}"));
                inst.init();
                inst.run(0.0, dt, n)
            })
        })
        .collect();
    for h in handles {
        assert_bitwise(&h.join().unwrap(), &single);
    }
}

/// Defect 1's other half and defect 9's freed instance: fmi2FreeInstance is accepted in every
/// state without complaint, and a call on a freed instance is refused instead of running.
#[test]
fn free_instance_in_every_state_and_nothing_after_it() {
    let (b, dir) = load("free");
    for (k, state) in ['I', 'N', 'C', 'F', 'T', 'E'].into_iter().enumerate() {
        let name = format!("free-{k}");
        let inst = Inst::new(&b, &dir, &name);
        drive_to(&inst, state);
        assert_eq!(unsafe { b.fmi2SetDebugLogging(inst.c, 1, 0, null()) }, OK);
        let c = inst.c;
        std::mem::forget(inst);
        unsafe { b.fmi2FreeInstance(c) };
        assert!(!messages(&name).iter().any(|m| m.contains("not allowed")), "{state}: {:?}", messages(&name));
        assert!(logged(&name, "fmi2FreeInstance (state"), "{state}: {:?}", messages(&name));
        // Freed: refused (fmi2Error, nothing logged: there is no logger any more), and a second
        // free is harmless.
        let before = messages(&name).len();
        assert_eq!(unsafe { b.fmi2DoStep(c, 0.0, 1e-3, 1) }, ERROR);
        assert_eq!(unsafe { b.fmi2Reset(c) }, ERROR);
        unsafe { b.fmi2FreeInstance(c) };
        assert_eq!(messages(&name).len(), before);
    }
}

/// Defect 4 and the cap on work per fmi2DoStep: a fixed step below 1e-7 s is refused when set;
/// RK4 steps that would exceed the cap end in fmi2Discard before any work, naming
/// solver.fixed_step; an adaptive method that would take more than the cap stops there with
/// fmi2Discard naming the cap; both leave an instance that can be reset and run again.
#[test]
fn fixed_step_bound_and_the_cap_on_work_per_step() {
    let (b, dir) = load("cap");
    let inst = Inst::new(&b, &dir, "cap-rk4");
    assert_eq!(inst.set_real("solver.fixed_step", 1e-9), ERROR);
    assert!(logged("cap-rk4", "solver.fixed_step = 1e-9: must be in [1e-7"), "{:?}", messages("cap-rk4"));
    assert_eq!(inst.set_int("solver.method", 2), OK);
    assert_eq!(inst.set_real("solver.fixed_step", 1e-7), OK);
    inst.init();
    // 1 s of 1e-7 s steps is 1e7 RK4 steps, 4e7 evaluations: over the cap of 2e6.
    assert_eq!(inst.step(0.0, 1.0), DISCARD);
    assert!(
        logged("cap-rk4", "needs 1e7 RK4 steps of solver.fixed_step = 1e-7 s, over the cap of 2000000"),
        "{:?}",
        messages("cap-rk4")
    );
    let mut terminated = 0;
    assert_eq!(unsafe { b.fmi2GetBooleanStatus(inst.c, fmi2StatusKind_fmi2Terminated, &mut terminated) }, OK);
    assert_eq!(terminated, 1);
    assert_eq!(inst.get_real("time"), 0.0);
    assert_eq!(unsafe { b.fmi2Reset(inst.c) }, OK);
    inst.init();
    assert_eq!(inst.step(0.0, 1e-3), OK);

    // Dormand-Prince held to 1e-7 s steps: 1 s would be 1e7 steps of 6 evaluations.
    let inst = Inst::new(&b, &dir, "cap-dopri");
    assert_eq!(inst.set_int("solver.method", 1), OK);
    assert_eq!(inst.set_real("solver.max_step", 1e-7), OK);
    inst.init();
    assert_eq!(inst.step(0.0, 1.0), DISCARD, "{:?}", messages("cap-dopri"));
    assert!(
        logged("cap-dopri", "over the cap of 2000000 evaluations of the dynamics per fmi2DoStep"),
        "{:?}",
        messages("cap-dopri")
    );
    assert!(logged("cap-dopri", "solver.max_step = 1e-7"), "{:?}", messages("cap-dopri"));
    let t = inst.get_real("time");
    assert_eq!(t, 0.0, "the state stays at the start of the refused step");
    let outs = inst.outputs();
    assert!(outs.iter().all(|v| v.is_finite()));
    assert_eq!(unsafe { b.fmi2Reset(inst.c) }, OK);
}
