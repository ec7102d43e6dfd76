//! A hostile host (issue 17), in child processes of this binary so that a crash or a hang fails
//! a test rather than ending the run: random legal and illegal call sequences checked against an
//! independent copy of the standard's table and a model of the instance, and randomly damaged
//! states (with and without a recomputed checksum) from instances in every state.

use crate::fmu_state::{Layout, reseal};
use crate::host::*;
use fmi_sys::fmi2::*;
use std::ptr::{null, null_mut};
use triwheel::fmu::variables::{Base, Table};

/// The instance as the host's model sees it: the state of the standard's table and what the
/// host has done that decides the next results.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Expected {
    /// I, N, C, F, T or E as in `wrong_states_are_refused_per_the_standard_table`.
    mode: char,
    time: f64,
    terminated: bool,
    /// RK4 with 1e-7 s steps: a 1 s step is over the cap (fmi2Discard before any work).
    rk4: bool,
    /// wheel.radius = 0.2: fmi2ExitInitializationMode fails (rule between parameters).
    bad: bool,
}

impl Expected {
    fn fresh() -> Expected {
        Expected { mode: 'I', time: 0.0, terminated: false, rk4: false, bad: false }
    }
}

/// The standard's table (section 4.2.4) for the calls the random host makes, written out
/// independently of the FMU's: the states each may be called in.
fn legal_in(call: &str) -> &'static str {
    match call {
        "SetupExperiment" | "EnterInitializationMode" => "I",
        "ExitInitializationMode" => "N",
        "DoStep" => "C",
        "Terminate" => "CF",
        "Reset"
        | "SetDebugLogging"
        | "GetFMUstate"
        | "SetFMUstate"
        | "FreeFMUstate"
        | "SerializeFMUstate"
        | "DeSerializeFMUstate" => "INCFTE",
        "GetReal" | "GetDirectionalDerivative" => "NCFTE",
        "SetReal(input or tunable)" | "SetInteger(input)" => "INC",
        "SetReal(fixed)" | "SetInteger(fixed)" => "IN",
        "GetStatus" => "CFT",
        "CancelStep" => "",
        _ => panic!("{call}"),
    }
}

/// Random legal and illegal FMI calls on a few instances, each result compared with the
/// standard's table and the host's model of the instance (`Expected`): an illegal call is
/// fmi2Error and changes nothing; a legal one does what the standard says; no output is NaN
/// after an OK; FMU states restore the model they were taken in.
#[test]
#[ignore = "spawned by hostile_host_random_call_sequences"]
fn hostile_random_sequences_child() {
    use rand::{Rng, SeedableRng};
    let Ok(n) = std::env::var("TRIWHEEL_HOSTILE_CALLS") else { return };
    let n: usize = n.parse().unwrap();
    let (b, dir) = load("hostile");
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(17);
    let (calls, refused, mut instances) = (std::cell::Cell::new(0usize), std::cell::Cell::new(0usize), 0usize);
    let out_vrs: Vec<u32> = Table::new().outputs().filter(|v| v.base == Base::Real).map(|v| v.vr).collect();
    while calls.get() < n {
        instances += 1;
        let name = format!("hostile-{instances}");
        let inst = Inst::new(&b, &dir, &name);
        let mut e = Expected::fresh();
        let mut saved: Vec<(fmi2FMUstate, Expected)> = Vec::new();
        for _ in 0..rng.random_range(50..400) {
            let action = rng.random_range(0..21);
            let call = |name: &str, status: fmi2Status, want_if_legal: fmi2Status, e: &Expected| -> bool {
                calls.set(calls.get() + 1);
                let legal = legal_in(name).contains(e.mode);
                if !legal {
                    refused.set(refused.get() + 1);
                }
                let want = if legal { want_if_legal } else { ERROR };
                assert_eq!(status, want, "call {}: {name} in {e:?}: {:?}", calls.get(), messages(&inst.name).last());
                legal
            };
            match action {
                0 => {
                    if call("SetupExperiment", inst.setup(None), OK, &e) {
                        e.time = 0.0;
                    }
                }
                1 => {
                    if call("EnterInitializationMode", inst.enter(), OK, &e) {
                        e.mode = 'N';
                    }
                }
                2 => {
                    let want = if e.bad { ERROR } else { OK };
                    if call("ExitInitializationMode", inst.exit(), want, &e) {
                        e.mode = if e.bad { 'E' } else { 'C' };
                    }
                }
                3..=5 => {
                    let h = if e.rk4 { 1.0 } else { 1e-3 };
                    let want = if e.rk4 { DISCARD } else { OK };
                    if call("DoStep", inst.step(e.time, h), want, &e) {
                        if e.rk4 {
                            e.mode = 'F';
                            e.terminated = true;
                        } else {
                            e.time += h;
                        }
                    }
                }
                6 => {
                    // A communication point that is not the current time: refused in any state.
                    calls.set(calls.get() + 1);
                    assert_eq!(inst.step(e.time + 0.5, 1e-3), ERROR);
                }
                7 => {
                    if call("Terminate", unsafe { b.fmi2Terminate(inst.c) }, OK, &e) {
                        e.mode = 'T';
                    }
                }
                8 => {
                    if call("Reset", unsafe { b.fmi2Reset(inst.c) }, OK, &e) {
                        e = Expected::fresh();
                    }
                }
                9 => {
                    // Outputs: computable once the parameters are valid, and then finite.
                    let mut v = vec![f64::NAN; out_vrs.len()];
                    let st = unsafe { b.fmi2GetReal(inst.c, out_vrs.as_ptr(), out_vrs.len(), v.as_mut_ptr()) };
                    let want = if e.bad { ERROR } else { OK };
                    if call("GetReal", st, want, &e) && st == OK {
                        assert!(v.iter().all(|x| x.is_finite()), "call {}: NaN after OK in {e:?}", calls.get());
                        if "CFT".contains(e.mode) {
                            assert_eq!(inst.get_real("time"), e.time, "{e:?}");
                        }
                    }
                }
                10 => {
                    let k = [1.2e5, 0.8e5][rng.random_range(0..2)];
                    call("SetReal(input or tunable)", inst.set_real("contact.k", k), OK, &e);
                    calls.set(calls.get() + 1);
                    assert_eq!(inst.set_real("contact.k", 1e13), ERROR, "out of range in {e:?}");
                }
                11 => {
                    call("SetReal(fixed)", inst.set_real("platform.mass", 3.1), OK, &e);
                }
                12 => {
                    if rng.random_range(0..4) == 0 {
                        if call("SetReal(fixed)", inst.set_real("wheel.radius", 0.2), OK, &e) {
                            e.bad = true;
                        }
                    } else if call("SetInteger(fixed)", inst.set_int("solver.method", 2), OK, &e) {
                        call("SetReal(fixed)", inst.set_real("solver.fixed_step", 1e-7), OK, &e);
                        e.rk4 = true;
                    }
                }
                13 => {
                    let mut s: fmi2FMUstate = null_mut();
                    if call("GetFMUstate", unsafe { b.fmi2GetFMUstate(inst.c, &mut s) }, OK, &e) {
                        saved.push((s, e));
                    }
                    if saved.len() > 4 {
                        let (mut s, _) = saved.remove(0);
                        call("FreeFMUstate", unsafe { b.fmi2FreeFMUstate(inst.c, &mut s) }, OK, &e);
                    }
                }
                14 | 15 if !saved.is_empty() => {
                    let k = rng.random_range(0..saved.len());
                    let (s, se) = saved[k];
                    if action == 15 {
                        // Through bytes, into a new state of this instance.
                        let bytes = inst.serialize(s);
                        calls.set(calls.get() + 2);
                        let mut s2: fmi2FMUstate = null_mut();
                        call(
                            "DeSerializeFMUstate",
                            unsafe { b.fmi2DeSerializeFMUstate(inst.c, bytes.as_ptr(), bytes.len(), &mut s2) },
                            OK,
                            &e,
                        );
                        saved.push((s2, se));
                    }
                    if call("SetFMUstate", unsafe { b.fmi2SetFMUstate(inst.c, s) }, OK, &e) {
                        e = se;
                    }
                }
                16 => {
                    call("CancelStep", unsafe { b.fmi2CancelStep(inst.c) }, ERROR, &e);
                }
                17 => {
                    let mut x = -1;
                    if call(
                        "GetStatus",
                        unsafe { b.fmi2GetBooleanStatus(inst.c, fmi2StatusKind_fmi2Terminated, &mut x) },
                        OK,
                        &e,
                    ) {
                        assert_eq!(x, e.terminated as i32, "{e:?}");
                    }
                    let mut t = f64::NAN;
                    if call(
                        "GetStatus",
                        unsafe { b.fmi2GetRealStatus(inst.c, fmi2StatusKind_fmi2LastSuccessfulTime, &mut t) },
                        OK,
                        &e,
                    ) {
                        assert_eq!(t, e.time, "{e:?}");
                    }
                }
                18 => {
                    call(
                        "SetDebugLogging",
                        unsafe { b.fmi2SetDebugLogging(inst.c, rng.random_range(0..2), 0, null()) },
                        OK,
                        &e,
                    );
                }
                20 => {
                    // The inputs of the driving mode. The discrete input.mode: any of its three
                    // values is legal where an input may be set (a drive asked of the walk waits for the walk's end); a
                    // fourth is refused, in any state.
                    call("SetInteger(input)", inst.set_int("input.mode", rng.random_range(0..3)), OK, &e);
                    calls.set(calls.get() + 1);
                    assert_eq!(inst.set_int("input.mode", 3), ERROR, "input.mode = 3 in {e:?}");
                    // The drive targets likewise: a rate within its range is legal where inputs
                    // are (a walk reads none of it), a steering angle of 100 rad never is.
                    call("SetReal(input or tunable)", inst.set_real("input.leg[2].wheel.rate", 5.0), OK, &e);
                    calls.set(calls.get() + 1);
                    assert_eq!(inst.set_real("input.leg[3].steer", 100.0), ERROR, "steer = 100 rad in {e:?}");
                }
                _ => {
                    call(
                        "GetDirectionalDerivative",
                        unsafe { b.fmi2GetDirectionalDerivative(inst.c, null(), 0, null(), 0, null(), null_mut()) },
                        ERROR,
                        &e,
                    );
                }
            }
        }
        // Freed in whatever state it is in, with its states still alive (freed with it).
        drop(inst);
    }
    println!("HOSTILE CALLS {} REFUSED {} INSTANCES {instances}", calls.get(), refused.get());
}

#[test]
fn hostile_host_random_call_sequences() {
    let out = run_child(
        "hostile::hostile_random_sequences_child",
        ("TRIWHEEL_HOSTILE_CALLS", "20000"),
        std::time::Duration::from_secs(900),
    );
    let at = out.find("HOSTILE CALLS").unwrap_or_else(|| panic!("{out}"));
    let line = out[at..].lines().next().unwrap();
    let nums: Vec<usize> = line.split_whitespace().filter_map(|w| w.parse().ok()).collect();
    assert!(nums[0] >= 10_000 && nums[1] >= 1000, "{line}");
}

/// States from instances in every state a state can be taken in (instantiated, initialising,
/// walking, mid-swing with RK4 and with external joint targets, failed, terminated, error),
/// damaged at random: a changed byte without a new checksum must be refused; one with a
/// recomputed checksum may be accepted only as a state the instance can go on from (its next
/// step returns, an OK step has finite outputs, Reset works), and a refused one changes nothing.
#[test]
#[ignore = "spawned by hostile_host_corrupted_and_crafted_states"]
fn hostile_states_child() {
    use rand::{Rng, SeedableRng};
    let Ok(n) = std::env::var("TRIWHEEL_HOSTILE_STATES") else { return };
    let n: usize = n.parse().unwrap();
    let (b, dir) = load("hostile-states");
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(1017);
    // Sources: (set-up, steps of 1 ms to take).
    type Source = (char, usize, fn(&Inst));
    let sources: Vec<Source> = vec![
        ('I', 0, |_| {}),
        ('N', 0, |_| {}),
        ('C', 1, |_| {}),
        ('C', 900, |_| {}),
        ('C', 3, |i| {
            assert_eq!(i.set_int("solver.method", 2), OK);
        }),
        ('C', 3, |i| {
            assert_eq!(i.set_int("input.source", 2), OK);
            assert_eq!(i.set_real("input.leg[1].q[2]", 0.1), OK);
        }),
        ('F', 0, |_| {}),
        ('T', 0, |_| {}),
        ('E', 0, |_| {}),
    ];
    let mut states = Vec::new();
    for (k, (mode, steps, setup)) in sources.iter().enumerate() {
        let inst = Inst::new(&b, &dir, &format!("source-{k}"));
        setup(&inst);
        drive_to(&inst, *mode);
        for j in 0..*steps {
            assert_eq!(inst.step(j as f64 * 1e-3, 1e-3), OK);
        }
        states.push(inst.state_bytes());
    }
    let target = Inst::new(&b, &dir, "target");
    target.init();
    let probe = |inst: &Inst| -> Vec<f64> { inst.outputs() };
    let reference = probe(&target);
    let (mut accepted, mut refused_sealed, mut refused_unsealed) = (0, 0, 0);
    for it in 0..n {
        let src = &states[it % states.len()];
        let mut bytes = src.clone();
        let l = Layout::of(&bytes);
        let sealed = it % 2 == 1;
        // Mostly the payload (where a crafted state does its damage), sometimes the header.
        let pos = if rng.random_range(0..8) == 0 {
            rng.random_range(0..bytes.len() - 8)
        } else {
            rng.random_range(l.payload..bytes.len() - 8)
        };
        let old = bytes[pos];
        let mut new = rng.random::<u8>();
        if new == old {
            new ^= 1 << rng.random_range(0..8);
        }
        bytes[pos] = new;
        if sealed {
            reseal(&mut bytes);
        }
        let st = target.try_restore(&bytes);
        if !sealed {
            assert_eq!(st, ERROR, "iteration {it}: a changed byte at {pos} without a new checksum was accepted");
            refused_unsealed += 1;
        } else if st == OK {
            accepted += 1;
            // Whatever it is, the instance goes on: its next step returns with a status, an OK
            // step has finite outputs, and Reset brings it back.
            let mut t = f64::NAN;
            let has_time =
                unsafe { b.fmi2GetRealStatus(target.c, fmi2StatusKind_fmi2LastSuccessfulTime, &mut t) } == OK;
            if has_time {
                let s = target.step(t, 1e-3);
                assert!([OK, DISCARD, ERROR].contains(&s), "iteration {it}: status {s}");
                if s == OK {
                    assert!(target.outputs().iter().all(|v| v.is_finite()), "iteration {it}: NaN after an OK step");
                }
            }
            assert_eq!(unsafe { b.fmi2Reset(target.c) }, OK, "iteration {it}");
            target.init();
        } else {
            assert_eq!(st, ERROR);
            refused_sealed += 1;
            // Unchanged: the same outputs as before.
            assert_bitwise(&[probe(&target)], std::slice::from_ref(&reference));
        }
    }
    println!("HOSTILE STATES {n} ACCEPTED {accepted} REFUSED {refused_sealed} UNSEALED {refused_unsealed}");
}

#[test]
fn hostile_host_corrupted_and_crafted_states() {
    let out = run_child(
        "hostile::hostile_states_child",
        ("TRIWHEEL_HOSTILE_STATES", "10000"),
        std::time::Duration::from_secs(900),
    );
    let at = out.find("HOSTILE STATES").unwrap_or_else(|| panic!("{out}"));
    let line = out[at..].lines().next().unwrap();
    let nums: Vec<usize> = line.split_whitespace().filter_map(|w| w.parse().ok()).collect();
    // Both outcomes of a sealed change occur (else the damage missed what matters), and every
    // unsealed one was counted.
    assert!(nums[0] == 10_000 && nums[1] > 0 && nums[2] > 0 && nums[3] == 5000, "{line}");
}
