//! The C types of `fmi3PlatformTypes.h` / `fmi3FunctionTypes.h` that the exports use.
//!
//! Declared here, not taken from fmi-sys at run time, for the reason `fmi2/abi.rs` gives (no
//! extra symbols in the cdylib). One deliberate difference from the headers' Rust binding:
//! `fmi3Boolean` and `fmi3Clock` are `u8`, not `bool`. The C type is `bool`, one byte with the
//! same ABI, but a host can hand over any byte, and a Rust `bool` holding 2 is undefined
//! behaviour; as bytes, a value other than 0 or 1 is refused by name instead.
//! `ffi/abi_checks.rs` checks the rest against fmi-sys at compile time.

#![allow(non_camel_case_types, non_upper_case_globals, non_snake_case)]

use std::ffi::{c_char, c_uint, c_void};

pub type fmi3Instance = *mut c_void;
pub type fmi3InstanceEnvironment = *mut c_void;
pub type fmi3FMUState = *mut c_void;
pub type fmi3ValueReference = u32;
pub type fmi3Float32 = f32;
pub type fmi3Float64 = f64;
pub type fmi3Int8 = i8;
pub type fmi3UInt8 = u8;
pub type fmi3Int16 = i16;
pub type fmi3UInt16 = u16;
pub type fmi3Int32 = i32;
pub type fmi3UInt32 = u32;
pub type fmi3Int64 = i64;
pub type fmi3UInt64 = u64;
/// C `bool`, read as its byte (module docs).
pub type fmi3Boolean = u8;
pub type fmi3Char = c_char;
pub type fmi3String = *const fmi3Char;
pub type fmi3Byte = u8;
pub type fmi3Binary = *const fmi3Byte;
/// C `bool`, read as its byte (module docs).
pub type fmi3Clock = u8;
pub type fmi3Status = c_uint;
pub type fmi3DependencyKind = c_uint;
pub type fmi3IntervalQualifier = c_uint;

pub const fmi3OK: fmi3Status = 0;
pub const fmi3Warning: fmi3Status = 1;
pub const fmi3Discard: fmi3Status = 2;
pub const fmi3Error: fmi3Status = 3;
pub const fmi3Fatal: fmi3Status = 4;

/// Not variadic, unlike FMI 2.0's logger: the message is text, not a format.
pub type fmi3LogMessageCallback =
    Option<unsafe extern "C" fn(fmi3InstanceEnvironment, fmi3Status, fmi3String, fmi3String)>;
pub type fmi3IntermediateUpdateCallback = Option<
    unsafe extern "C" fn(
        fmi3InstanceEnvironment,
        fmi3Float64,
        fmi3Boolean,
        fmi3Boolean,
        fmi3Boolean,
        fmi3Boolean,
        *mut fmi3Boolean,
        *mut fmi3Float64,
    ),
>;
pub type fmi3ClockUpdateCallback = Option<unsafe extern "C" fn(fmi3InstanceEnvironment)>;
pub type fmi3LockPreemptionCallback = Option<unsafe extern "C" fn()>;
pub type fmi3UnlockPreemptionCallback = Option<unsafe extern "C" fn()>;
