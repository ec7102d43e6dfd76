//! A Rust FMI 2.0 host (libloading + the fmi-sys bindings of the standard headers) that loads
//! the built shared library as `binaries/linux64/TriWheel.so` of an unpacked FMU and drives
//! it through the C ABI, comparing against the library called directly.
//!
//! Run with `cargo test --release --test fmi2_host`: building this test also builds the
//! cdylib (`target/release/libtriwheel.so`), which is what gets loaded.
//!
//! One test binary, `fmi2_host`, in modules by what they check (test names are
//! `module::test`): `host` is the shared harness; the rest are the tests.

// A host calls the library's C functions and reads its pointers by nature: unsafe code
// is allowed here by name, each call under the FMI contract the test itself sets up.
#![allow(unsafe_code, clippy::undocumented_unsafe_blocks)]

mod arguments;
mod binary;
mod fmu_state;
mod height_map;
mod host;
mod hostile;
mod lifecycle;
mod values;
