//! pvhpose's own network executor: an ONNX graph of the ops pvhpose's networks are made
//! of, planned once, then run with every buffer made at load, so that a run allocates
//! nothing on the heap.
//!
//! Why an executor of its own: tract gives every op a fresh output tensor (hundreds of heap
//! allocations and 15-55 MB per autoencoder run) and has no API to hand it caller-owned
//! buffers, and onnxruntime needs a C++ library. pvhpose's networks use a dozen ONNX ops at
//! fixed shapes, so the graph is translated once (`graph`: shapes folded, Relu fused into
//! its Conv, one buffer per value) and a run only computes, with the convolutions on a
//! direct tile kernel spread over a team of threads started at load ([`Workers`]). A graph
//! with any other op or attribute is refused at load with its name (use tract).
//!
//! The kernels ([`Isa`]) are picked in one place for the whole process: the best this CPU
//! has (AVX-512, AVX2 + FMA, or portable Rust), or the set `PVHPOSE_KERNEL` names. The SDK
//! (`pvhpose`) runs this crate behind its `Network` trait; parity with PyTorch, tract and
//! onnxruntime is tested there on the golden pairs.

mod conv;
mod error;
mod graph;
mod kernels;
mod network;
mod ops;
pub mod pb;
mod workers;

pub use error::{Error, KernelError};
pub use kernels::{Isa, KERNEL_VAR};
pub use network::{multiply_adds, Declared, Network, Options};
pub use workers::Workers;
