//! FMI 2.0 Co-Simulation export (the only `unsafe` code of the crate lives in `ffi.rs`).
