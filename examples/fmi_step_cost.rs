//! One fmi3DoStep against one fmi2DoStep, side by side, from Rust over the C ABI of the built
//! library (no Python in the loop): the default cycle in 1 ms steps through each standard's
//! functions, no outputs read, rounds interleaved. Prints the per-step times and the ratio
//! (FMI 3.0 keeps the simulation before each step to roll a discarded one back).
//!
//!     cargo build --release && cargo run --release --example fmi_step_cost [ROUNDS]

#![allow(unsafe_code, clippy::undocumented_unsafe_blocks)]

use fmi_sys::{fmi2, fmi3};
use std::ffi::{CString, c_char, c_void};
use std::ptr::null;
use std::time::Instant;

const STEPS: usize = 4600;

unsafe extern "C" fn log3(_: *mut c_void, _: fmi3::fmi3Status, _: *const c_char, _: *const c_char) {}

fn main() {
    let rounds: usize = std::env::args().nth(1).and_then(|s| s.parse().ok()).unwrap_or(5);
    let exe = std::env::current_exe().unwrap();
    let so = exe.parent().and_then(|p| p.parent()).unwrap().join("libtriwheel.so");
    let lib = unsafe { libloading::Library::new(&so) }.unwrap_or_else(|e| panic!("{}: {e}", so.display()));
    let token = CString::new(triwheel::fmu::variables::Table::new().guid).unwrap();
    let name = CString::new("bench").unwrap();
    let res = CString::new("file:///tmp").unwrap();
    let (mut t2, mut t3) = (f64::INFINITY, f64::INFINITY);
    unsafe {
        let inst2: fmi2::fmi2InstantiateTYPE = *lib.get(b"fmi2Instantiate\0").unwrap();
        let setup: fmi2::fmi2SetupExperimentTYPE = *lib.get(b"fmi2SetupExperiment\0").unwrap();
        let enter2: fmi2::fmi2EnterInitializationModeTYPE = *lib.get(b"fmi2EnterInitializationMode\0").unwrap();
        let exit2: fmi2::fmi2ExitInitializationModeTYPE = *lib.get(b"fmi2ExitInitializationMode\0").unwrap();
        let step2: fmi2::fmi2DoStepTYPE = *lib.get(b"fmi2DoStep\0").unwrap();
        let free2: fmi2::fmi2FreeInstanceTYPE = *lib.get(b"fmi2FreeInstance\0").unwrap();
        let inst3: fmi3::fmi3InstantiateCoSimulationTYPE = *lib.get(b"fmi3InstantiateCoSimulation\0").unwrap();
        let enter3: fmi3::fmi3EnterInitializationModeTYPE = *lib.get(b"fmi3EnterInitializationMode\0").unwrap();
        let exit3: fmi3::fmi3ExitInitializationModeTYPE = *lib.get(b"fmi3ExitInitializationMode\0").unwrap();
        let step3: fmi3::fmi3DoStepTYPE = *lib.get(b"fmi3DoStep\0").unwrap();
        let free3: fmi3::fmi3FreeInstanceTYPE = *lib.get(b"fmi3FreeInstance\0").unwrap();
        let cb = fmi2::fmi2CallbackFunctions {
            logger: Some(fmi2::logger::callback_logger_handler),
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: std::ptr::null_mut(),
        };
        for _ in 0..rounds {
            let c =
                inst2.unwrap()(name.as_ptr(), fmi2::fmi2Type_fmi2CoSimulation, token.as_ptr(), res.as_ptr(), &cb, 0, 0);
            assert_eq!(setup.unwrap()(c, 0, 0.0, 0.0, 0, 0.0), 0);
            assert_eq!(enter2.unwrap()(c), 0);
            assert_eq!(exit2.unwrap()(c), 0);
            let t = Instant::now();
            for k in 0..STEPS {
                assert_eq!(step2.unwrap()(c, k as f64 * 1e-3, 1e-3, 1), 0);
            }
            t2 = t2.min(t.elapsed().as_secs_f64() / STEPS as f64);
            free2.unwrap()(c);
            let c = inst3.unwrap()(
                name.as_ptr(),
                token.as_ptr(),
                null(),
                false,
                false,
                false,
                false,
                null(),
                0,
                std::ptr::null_mut(),
                Some(log3),
                None,
            );
            assert_eq!(enter3.unwrap()(c, false, 0.0, 0.0, false, 0.0), 0);
            assert_eq!(exit3.unwrap()(c), 0);
            let (mut a, mut b, mut d, mut last) = (false, false, false, 0.0);
            let t = Instant::now();
            for k in 0..STEPS {
                assert_eq!(step3.unwrap()(c, k as f64 * 1e-3, 1e-3, true, &mut a, &mut b, &mut d, &mut last), 0);
            }
            t3 = t3.min(t.elapsed().as_secs_f64() / STEPS as f64);
            free3.unwrap()(c);
        }
    }
    println!("best of {rounds} interleaved rounds, default cycle in 1 ms steps, no outputs read");
    println!("fmi2DoStep {:.2} us, fmi3DoStep {:.2} us per step: ratio {:.3}", t2 * 1e6, t3 * 1e6, t3 / t2);
}
