//! The library side of the `pvhpose` tool: what its commands compute, callable in-process
//! (the integration tests run the evaluation through it).

pub mod clip;
pub mod decode;
pub mod eval;
pub mod metrics;
pub mod paths;
pub mod scene;
