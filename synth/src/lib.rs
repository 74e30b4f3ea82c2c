//! # pvhpose-synth
//!
//! The data engine: real motion capture drives real body shapes, virtual camera rigs
//! film them, and the SDK's own PVH code turns the mattes into training samples.
//! Depends on `pvhpose`, never the other way round.

#![deny(missing_docs)]
