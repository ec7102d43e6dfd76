//! The arguments of single calls: NULL pointers and empty batches, unknown value references,
//! NaN and wrong kinds (refused, and nothing taken), a wrong GUID, the forms of the resource
//! location, and the logging categories (with a message that went through printf). A host's
//! mistakes must be refused with a reason and leave the instance usable.

use crate::host::*;
use fmi_sys::fmi2::*;
use std::ffi::CString;
use std::ptr::{null, null_mut};
use triwheel::fmu::variables::Base;

#[test]
fn null_pointers_and_empty_calls() {
    let (b, dir) = load("null");
    unsafe {
        b.fmi2FreeInstance(null_mut());
        assert_eq!(b.fmi2DoStep(null_mut(), 0.0, 1e-3, 0), ERROR);
        assert_eq!(b.fmi2GetReal(null_mut(), null(), 0, null_mut()), ERROR);
        let cb = callbacks();
        let name = CString::new("null").unwrap();
        assert!(
            b.fmi2Instantiate(name.as_ptr(), fmi2Type_fmi2CoSimulation, guid().as_ptr(), null(), null(), 0, 0)
                .is_null()
        );
        assert!(b.fmi2Instantiate(null(), fmi2Type_fmi2CoSimulation, guid().as_ptr(), null(), &cb, 0, 0).is_null());
        assert!(b.fmi2Instantiate(name.as_ptr(), fmi2Type_fmi2CoSimulation, null(), null(), &cb, 0, 0).is_null());
        let empty = CString::new("  ").unwrap();
        assert!(
            b.fmi2Instantiate(empty.as_ptr(), fmi2Type_fmi2CoSimulation, guid().as_ptr(), null(), &cb, 0, 0).is_null()
        );
        let me = CString::new("null-me").unwrap();
        assert!(
            b.fmi2Instantiate(me.as_ptr(), fmi2Type_fmi2ModelExchange, guid().as_ptr(), null(), &cb, 0, 0).is_null()
        );
        assert!(logged("null-me", "CoSimulation"));
        // NULL resource location is accepted.
        let c = b.fmi2Instantiate(name.as_ptr(), fmi2Type_fmi2CoSimulation, guid().as_ptr(), null(), &cb, 0, 0);
        assert!(!c.is_null());
        b.fmi2FreeInstance(c);
    }
    let inst = Inst::new(&b, &dir, "null-inst");
    inst.init();
    unsafe {
        let vr = 1;
        let mut x = 0.0;
        assert_eq!(b.fmi2GetReal(inst.c, null(), 0, null_mut()), OK);
        assert_eq!(b.fmi2SetReal(inst.c, null(), 0, null()), OK);
        assert_eq!(b.fmi2GetInteger(inst.c, null(), 0, null_mut()), OK);
        assert_eq!(b.fmi2GetBoolean(inst.c, null(), 0, null_mut()), OK);
        assert_eq!(b.fmi2GetString(inst.c, null(), 0, null_mut()), OK);
        assert_eq!(b.fmi2SetString(inst.c, null(), 0, null()), OK);
        assert_eq!(b.fmi2GetReal(inst.c, null(), 1, &mut x), ERROR);
        assert_eq!(b.fmi2GetReal(inst.c, &vr, 1, null_mut()), ERROR);
        assert_eq!(b.fmi2SetReal(inst.c, &vr, 1, null()), ERROR);
        assert_eq!(b.fmi2GetFMUstate(inst.c, null_mut()), ERROR);
        assert_eq!(b.fmi2SetFMUstate(inst.c, null_mut()), ERROR);
        let mut s: fmi2FMUstate = null_mut();
        assert_eq!(b.fmi2FreeFMUstate(inst.c, &mut s), OK);
        assert_eq!(b.fmi2SerializedFMUstateSize(inst.c, null_mut(), null_mut()), ERROR);
        assert_eq!(b.fmi2DeSerializeFMUstate(inst.c, null(), 10, &mut s), ERROR);
        assert_eq!(b.fmi2GetRealStatus(inst.c, fmi2StatusKind_fmi2LastSuccessfulTime, null_mut()), ERROR);
        assert_eq!(b.fmi2SetDebugLogging(inst.c, 1, 1, null()), ERROR);
    }
    assert!(logged("null-inst", "is NULL"));
    assert_eq!(inst.step(0.0, 1e-3), OK, "refused calls leave the instance usable");
}

#[test]
fn bad_value_references_nan_and_wrong_kinds_are_refused_and_not_taken() {
    let (b, dir) = load("badvr");
    let inst = Inst::new(&b, &dir, "badvr");
    inst.init();
    let k = inst.get_real("contact.k");
    unsafe {
        let bad = 100_000;
        let mut x = 0.0;
        assert_eq!(b.fmi2GetReal(inst.c, &bad, 1, &mut x), ERROR);
        assert_eq!(b.fmi2SetReal(inst.c, &bad, 1, &1.0), ERROR);
        let mut s = null();
        let vr0 = 0;
        assert_eq!(b.fmi2GetString(inst.c, &vr0, 1, &mut s), ERROR);
        // A batch with one bad entry takes nothing.
        let vrs = [vr_of("contact.k", Base::Real), bad];
        assert_eq!(b.fmi2SetReal(inst.c, vrs.as_ptr(), 2, [2e5, 1.0].as_ptr()), ERROR);
    }
    assert_eq!(inst.get_real("contact.k"), k);
    for v in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        assert_eq!(inst.set_real("contact.k", v), ERROR);
        assert_eq!(inst.set_real("input.body.x", v), ERROR);
    }
    assert_eq!(inst.get_real("contact.k"), k);
    assert_eq!(inst.set_real("time", 1.0), ERROR);
    assert_eq!(inst.set_real("body.x", 1.0), ERROR);
    assert!(logged("badvr", "value reference 100000"));
    assert!(logged("badvr", "must be finite"));
    assert_eq!(inst.step(0.0, 1e-3), OK);
}

#[test]
fn wrong_guid_is_refused_with_a_reason() {
    let (b, dir) = load("guid");
    let cb = callbacks();
    let name = CString::new("guid-wrong").unwrap();
    let g = CString::new("{00000000-0000-0000-0000-000000000000}").unwrap();
    let c = unsafe {
        b.fmi2Instantiate(name.as_ptr(), fmi2Type_fmi2CoSimulation, g.as_ptr(), resource_uri(&dir).as_ptr(), &cb, 0, 0)
    };
    assert!(c.is_null());
    assert!(logged("guid-wrong", "GUID"), "{:?}", messages("guid-wrong"));
}

#[test]
fn resource_location_forms() {
    let (b, dir) = load("resources");
    let res = dir.join("resources");
    let p = res.display().to_string();
    let enc = p.replace('%', "%25").replace(' ', "%20");
    let forms = [
        format!("file://{enc}"),
        format!("file://{enc}/"),
        format!("file:{enc}"),
        format!("file://localhost{enc}"),
        format!("file:///{}", enc.trim_start_matches('/')),
    ];
    let cb = callbacks();
    for (k, f) in forms.iter().enumerate() {
        let name = CString::new(format!("res-{k}")).unwrap();
        let uri = CString::new(f.as_str()).unwrap();
        let c = unsafe {
            b.fmi2Instantiate(name.as_ptr(), fmi2Type_fmi2CoSimulation, guid().as_ptr(), uri.as_ptr(), &cb, 0, 1)
        };
        assert!(!c.is_null(), "{f}");
        assert!(
            logged(&format!("res-{k}"), &format!("resource directory {p}")),
            "{f}: {:?}",
            messages(&format!("res-{k}"))
        );
        unsafe { b.fmi2FreeInstance(c) };
    }
}

#[test]
fn logging_categories_and_escaping() {
    let (b, dir) = load("logging");
    let inst = Inst::new(&b, &dir, "logging");
    // Errors are reported with logging off; fmi2SetDebugLogging(false) silences them.
    assert_eq!(inst.set_real("contact.k", f64::NAN), ERROR);
    let n = messages("logging").len();
    assert!(n > 0);
    assert_eq!(unsafe { b.fmi2SetDebugLogging(inst.c, 0, 0, null()) }, OK);
    assert_eq!(inst.set_real("contact.k", f64::NAN), ERROR);
    assert_eq!(messages("logging").len(), n);
    let cat = CString::new("logEvents").unwrap();
    let cats = [cat.as_ptr()];
    assert_eq!(unsafe { b.fmi2SetDebugLogging(inst.c, 1, 1, cats.as_ptr()) }, OK);
    assert_eq!(inst.setup(None), OK);
    assert_eq!(inst.enter(), OK);
    assert!(logged("logging", "fmi2EnterInitializationMode"));
    let bad = CString::new("noSuchCategory").unwrap();
    let cats = [bad.as_ptr()];
    assert_eq!(unsafe { b.fmi2SetDebugLogging(inst.c, 1, 1, cats.as_ptr()) }, ERROR);
    // A message with % and # reaches the host intact (the C logger ran printf on it).
    let name = CString::new("log 100% #1").unwrap();
    let cb = callbacks();
    let g = CString::new("{wrong}").unwrap();
    let c = unsafe { b.fmi2Instantiate(name.as_ptr(), fmi2Type_fmi2CoSimulation, g.as_ptr(), null(), &cb, 0, 0) };
    assert!(c.is_null());
    assert!(messages("log 100% #1").iter().any(|m| m.contains("\"{wrong}\"")), "{:?}", messages("log 100% #1"));
    let _ = dir;
}
