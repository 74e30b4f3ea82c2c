//! The native backend: the [`Network`] trait over `pvhpose-native`, pvhpose's own executor
//! for its own graphs (every buffer made at load, so a run allocates nothing on the heap;
//! the kernels for this CPU, see [`pvhpose_native::Isa`]). This file only adapts: the
//! model's metadata into what the executor is told to compute, its errors into
//! [`Error::Backend`].

use pvhpose_native::Declared;

use super::{guarded_run, BackendKind, Network};
use crate::error::{Error, Result};
use crate::model::{ModelInfo, TensorSpec};

pub use pvhpose_native::Isa;

/// A network run by the native executor. Thread-safety: `Send`, not shared (`run` takes
/// `&mut self`); its worker threads are its own and stop when it is dropped.
#[derive(Debug)]
pub struct NativeNetwork {
    info: ModelInfo,
    net: pvhpose_native::Network,
}

/// The executor's error as the SDK's, with the model it came from.
fn backend_error(origin: &str, e: pvhpose_native::Error) -> Error {
    Error::Backend {
        backend: "native",
        origin: origin.to_owned(),
        problem: e.to_string(),
    }
}

/// A tensor of the metadata as the executor is told of it.
fn declared(s: &TensorSpec) -> Declared<'_> {
    Declared {
        name: s.name(),
        shape: s.shape(),
    }
}

impl NativeNetwork {
    pub(crate) fn new(
        info: ModelInfo,
        proto: pvhpose_native::pb::ModelProto,
        threads: usize,
    ) -> Result<NativeNetwork> {
        let options = pvhpose_native::Options {
            threads,
            kernel: None,
        };
        // What the metadata says the graph reads and computes, in the order a run returns it.
        let outputs: Vec<(usize, Declared<'_>)> = info
            .graph_outputs()
            .iter()
            .zip(info.outputs())
            .map(|(&g, s)| (g, declared(s)))
            .collect();
        let net = pvhpose_native::Network::new(&proto, declared(info.input()), &outputs, &options)
            .map_err(|e| backend_error(info.origin(), e))?;
        Ok(NativeNetwork { info, net })
    }

    /// Threads a run uses, the caller's included.
    pub fn threads(&self) -> usize {
        self.net.threads()
    }

    /// The kernels it runs on (the `PVHPOSE_KERNEL` override, else the best this CPU has).
    pub fn isa(&self) -> Isa {
        self.net.isa()
    }

    /// Multiply-adds of one run (convolutions, fully connected layers, LSTMs).
    pub fn multiply_adds(&self) -> u64 {
        self.net.multiply_adds()
    }

    fn compute(&mut self, input: &[f32], outputs: &mut [&mut [f32]]) -> Result<()> {
        let NativeNetwork { info, net } = self;
        net.run(input, outputs)
            .map_err(|e| backend_error(info.origin(), e))
    }
}

/// Multiply-adds of one run of a decoded model, counted on its planned graph.
pub(crate) fn multiply_adds(
    info: &ModelInfo,
    proto: &pvhpose_native::pb::ModelProto,
) -> Result<u64> {
    pvhpose_native::multiply_adds(proto, info.input().shape(), info.graph_outputs())
        .map_err(|e| backend_error(info.origin(), e))
}

impl Network for NativeNetwork {
    fn info(&self) -> &ModelInfo {
        &self.info
    }

    fn backend(&self) -> BackendKind {
        BackendKind::Native
    }

    fn run(&mut self, input: &[f32], outputs: &mut [&mut [f32]]) -> Result<()> {
        guarded_run(
            "native",
            self,
            |n| &n.info,
            input,
            outputs,
            NativeNetwork::compute,
        )
    }
}
