//! FMI 3.0 Co-Simulation export: the C ABI over the common [`fmu`](crate::fmu) instance, the
//! sibling of [`fmi2`](crate::fmi2) (same instance, same variable table and value references,
//! same results to the bit), and the FMI 3.0 modelDescription.xml.
//!
//! What this FMU is in FMI 3.0 terms: Co-Simulation only, `hasEventMode = false` (contact
//! switches are located inside a step, as in FMI 2.0), no early return, no intermediate
//! update, no clocks, no structural parameters. A discarded step is rolled back (FMI 3.0's
//! fmi3Discard means "the FMU is in the same state as before the call").
//!
//! - [`description`]: modelDescription.xml (FMI 3.0 schema) from the table.
//! - [`abi`]: the C types; [`ffi`]: every function of `fmi3Functions.h`, those of interfaces
//!   this FMU does not offer logging an error and returning fmi3Error.

pub mod abi;
pub mod description;
pub mod ffi;

pub use description::model_description_xml;
