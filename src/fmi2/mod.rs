//! The FMI 2.0 Co-Simulation layer: a thin shell around the FMI-free [`crate::model`], in
//! the split of the Modelica Reference-FMUs (`model.c` vs `fmi2Functions.c`).
//!
//! * [`vars`]: the one variable table (names, value references, types, causality,
//!   variability, units, start values, ranges) and the value-reference dispatch;
//! * [`xml`]: `modelDescription.xml` and `documentation/index.html`, generated from it;
//! * [`machine`]: the FMI 2.0 state machine as a table of allowed-state masks per function;
//! * [`api`]: every `fmi2*` entry point of the CS interface (`extern "C"`, panics caught);
//! * [`instance`]: one instance's data (global: only the registry of live instances in
//!   [`api`]), logging through the master's callback;
//! * [`snapshot`]: FMU states and their versioned, checksummed byte serialization;
//! * [`package`]: resources, configuration and the `.fmu` zip; [`elf`]: the check that the
//!   binary it ships is an FMU shared object.
//!
//! See `docs/fmu.md` for the behaviour a master can rely on.

pub mod api;
pub mod elf;
pub mod ffi;
pub mod instance;
pub mod laws;
pub mod machine;
pub mod package;
pub mod resources;
pub mod snapshot;
pub mod vars;
pub mod xml;

/// `modelIdentifier` (and the name of the shared library inside the FMU).
pub const MODEL_IDENTIFIER: &str = "TrackSettlement";

/// The log categories of modelDescription.xml (name, description).
pub const LOG_CATEGORIES: [(&str, &str); 6] = [
    (
        "logEvents",
        "Passages completed, speed changes, FMU states saved and restored (debug)",
    ),
    (
        "logStatusWarning",
        "Warnings, e.g. a law used outside its validity range",
    ),
    (
        "logStatusDiscard",
        "A step was discarded: a settlement law failed at some sleepers, or a wheel lost contact for long",
    ),
    (
        "logStatusError",
        "Errors: bad parameter values, illegal call sequences, numerical failure",
    ),
    (
        "logStatusFatal",
        "Fatal errors: the instance cannot continue",
    ),
    ("logAll", "All of the above"),
];
