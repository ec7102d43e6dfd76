//! FMI 2.0 Co-Simulation export: the C ABI over the common [`fmu`](crate::fmu) instance (the
//! only `unsafe` code of the crate lives in [`ffi`] and in its FMI 3.0 sibling's), and the
//! FMI 2.0 modelDescription.xml.
//!
//! - [`resource_uri`]: the resource location fmi2Instantiate is given (a URI), as a directory.
//! - [`description`]: modelDescription.xml from the table.
//! - [`abi`]: the C types, checked against the standard headers; [`ffi`]: the exported C functions
//!   (the FMU-state and the Co-Simulation ones in its submodules).

pub mod abi;
pub mod description;
pub mod ffi;
pub mod resource_uri;

pub use description::{MODEL_IDENTIFIER, model_description_xml};
