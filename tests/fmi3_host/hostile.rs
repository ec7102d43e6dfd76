//! A hostile FMI 3.0 host: random legal and illegal call sequences (20,000 calls over fresh
//! instances, random start and stop times), each result checked against an independent copy
//! of the standard's state table for this FMU and a model of the instance: an illegal call is
//! fmi3Error and changes nothing, a legal one does what the standard says, no output is NaN
//! after an OK, and an FMU state restores the model it was taken in.

use super::*;
use rand::{Rng, SeedableRng};

/// The host's model of the instance: its state (I Instantiated, N InitializationMode, S Step
/// Mode, T Terminated), time and stop time.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Expected {
    mode: char,
    time: f64,
    stop: Option<f64>,
}

/// The states each call is legal in, written from the standard (FMI 3.0, sections 2.3 and
/// 4.2, Co-Simulation without event mode), independently of the FMU's table.
fn legal_in(call: &str) -> &'static str {
    match call {
        "EnterInitializationMode" => "I",
        "ExitInitializationMode" => "N",
        "DoStep" | "Terminate" => "S",
        "Reset" | "GetFMUState" | "SetFMUState" => "INST",
        "GetFloat64" => "NST",
        "SetFloat64(input)" => "INS",
        "SetFloat64(fixed)" => "IN",
        // No event mode and no structural parameters: never legal here.
        "EnterEventMode" | "EnterConfigurationMode" => "",
        _ => panic!("{call}"),
    }
}

#[test]
fn random_call_sequences_follow_the_state_table() {
    let f = Fmu::load();
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(31);
    let outs = real_outputs();
    let (input, fixed, time_vr) = (vr("input.body.x"), vr("platform.mass"), vr("time"));
    let (mut calls, mut refused, mut instances) = (0usize, 0usize, 0usize);
    let starts = [0.0, -1.0, 1.0, 4.6, 1024.0];
    while calls < 20_000 {
        instances += 1;
        let c = f.new_instance(10_000 + instances, &token(), false, None);
        assert!(!c.is_null());
        let mut e = Expected { mode: 'I', time: 0.0, stop: None };
        let mut saved: Vec<(sys::fmi3FMUState, Expected)> = Vec::new();
        for _ in 0..rng.random_range(50..300) {
            let action = rng.random_range(0..12);
            let name = [
                "EnterInitializationMode",
                "ExitInitializationMode",
                "DoStep",
                "DoStep",
                "Terminate",
                "Reset",
                "GetFloat64",
                "SetFloat64(input)",
                "SetFloat64(fixed)",
                "GetFMUState",
                "SetFMUState",
                if rng.random_bool(0.5) { "EnterEventMode" } else { "EnterConfigurationMode" },
            ][action];
            let legal = legal_in(name).contains(e.mode);
            calls += 1;
            // SAFETY: (whole block) `c` is live; arrays have the lengths given; states are
            // this instance's own.
            let (status, next) = unsafe {
                match name {
                    "EnterInitializationMode" => {
                        let t0 = starts[rng.random_range(0..starts.len())];
                        let stop = rng.random_bool(0.3).then_some(t0 + 0.02);
                        let s = f.enter_init.unwrap()(c, false, 0.0, t0, stop.is_some(), stop.unwrap_or(0.0));
                        (s, Expected { mode: 'N', time: t0, stop })
                    }
                    "ExitInitializationMode" => (f.exit_init.unwrap()(c), Expected { mode: 'S', ..e }),
                    "DoStep" => {
                        let h = [1e-3, 2.0f64.powi(-9), 7e-3][rng.random_range(0..3)];
                        let wrong = rng.random_bool(0.1);
                        let tc = if wrong { e.time + 0.5 } else { e.time };
                        let (s, term, _) = f.step(c, tc, h);
                        let past_stop = e.stop.is_some_and(|stop| e.time + h > stop + 1e-9);
                        if legal && (wrong || past_stop) {
                            assert_eq!(s, ERROR, "DoStep from {tc} by {h} (time {}, stop {:?})", e.time, e.stop);
                            refused += 1;
                            continue;
                        }
                        assert!(!term || s != OK);
                        (s, Expected { time: e.time + h, ..e })
                    }
                    "Terminate" => (f.terminate.unwrap()(c), Expected { mode: 'T', ..e }),
                    "Reset" => (f.reset.unwrap()(c), Expected { mode: 'I', time: 0.0, stop: None }),
                    "GetFloat64" => {
                        let (s, v) = f.get(c, &outs);
                        if s == OK {
                            assert!(v.iter().all(|x| x.is_finite()), "a NaN after OK");
                            let (_, t) = f.get(c, &[time_vr]);
                            assert!(
                                (t[0] - e.time).abs() <= 1e-9 * (1.0 + e.time.abs()),
                                "time {} vs {}",
                                t[0],
                                e.time
                            );
                        }
                        (s, e)
                    }
                    "SetFloat64(input)" => {
                        let x = rng.random_range(-0.01..0.01);
                        (f.set_f64.unwrap()(c, &input, 1, &x, 1), e)
                    }
                    "SetFloat64(fixed)" => (f.set_f64.unwrap()(c, &fixed, 1, &4.0, 1), e),
                    "GetFMUState" => {
                        let mut st: sys::fmi3FMUState = null_mut();
                        let s = f.get_state.unwrap()(c, &mut st);
                        if s == OK {
                            saved.push((st, e));
                        }
                        (s, e)
                    }
                    "SetFMUState" => match saved.last().copied() {
                        Some((st, at)) => (f.set_state.unwrap()(c, st), at),
                        None => continue,
                    },
                    "EnterEventMode" => (f.enter_event_mode.unwrap()(c), e),
                    "EnterConfigurationMode" => {
                        let enter: unsafe extern "C" fn(sys::fmi3Instance) -> sys::fmi3Status =
                            *f._lib.get(b"fmi3EnterConfigurationMode\0").unwrap();
                        (enter(c), e)
                    }
                    _ => unreachable!(),
                }
            };
            if legal {
                assert_eq!(status, OK, "{name} in {} (instance {instances}, call {calls})", e.mode);
                e = next;
            } else {
                assert_eq!(status, ERROR, "{name} in {} must be refused", e.mode);
                refused += 1;
            }
        }
        for (mut st, _) in saved {
            // SAFETY: this instance's own states, each freed once.
            assert_eq!(unsafe { f.free_state.unwrap()(c, &mut st) }, OK);
        }
        // SAFETY: freed once.
        unsafe { f.free.unwrap()(c) };
    }
    assert!(refused > calls / 10, "the sequences must exercise refusals: {refused} of {calls}");
}
