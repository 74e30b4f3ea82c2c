//! Running pvhpose's networks: one small trait, three backends.
//!
//! - [`BackendKind::Native`]: pvhpose's own executor ([`NativeNetwork`], the
//!   `pvhpose-native` crate), pure Rust, always built in; every buffer is made at load, so
//!   a run allocates nothing. It runs the ops pvhpose's networks are made of and refuses
//!   any other graph at load. The default where it has vector kernels for the CPU
//!   (x86-64 with AVX2 + FMA or AVX-512; see [`BackendKind::for_this_cpu`]).
//! - [`BackendKind::Tract`] (Cargo feature `tract`, on by default): tract, pure Rust; any
//!   ONNX graph tract supports (e.g. the paper profile's ConvTranspose), at the cost of fresh
//!   tensors per op.
//!   The default elsewhere (e.g. aarch64, where tract has NEON kernels and the native
//!   executor only its portable loops).
//! - [`BackendKind::Ort`] (Cargo feature `ort`): onnxruntime, loaded at run time from a shared
//!   library the integrator names ([`BackendOptions::ort_library`] or `ORT_DYLIB_PATH`), so
//!   that nothing is downloaded at build time and nothing links to it. Faster on the
//!   autoencoders (see `shared/notes/tract-ort-measured.md`).
//!
//! [`load`] reads a model once: its metadata is validated into a
//! [`ModelInfo`] before a backend sees it, then the backend builds
//! everything a run needs. [`Network::run`] is shaped for the engine's per-frame loop: the
//! caller owns the input and output buffers (flat, row-major, f32) and reuses them, and the
//! network keeps its own state between runs; how much each backend still allocates per run is
//! measured and documented on [`NativeNetwork`] (nothing), `TractNetwork` and `OrtNetwork`.
//!
//! ```no_run
//! use pvhpose::backend::{self, BackendOptions};
//! use pvhpose::model::{POSE_OUTPUT, VOLUME_OUTPUT};
//! # fn main() -> pvhpose::Result<()> {
//! let mut net = backend::load(std::path::Path::new("onnx/pvhpose-x1.onnx"), &BackendOptions::default())?;
//! net.info().expect_autoencoder(1, 32, 2.2)?;
//! let pvh = vec![0.0f32; net.info().input().len()];
//! let mut pose = vec![0.0f32; net.info().outputs()[POSE_OUTPUT].len()];
//! let mut volume = vec![0.0f32; net.info().outputs()[VOLUME_OUTPUT].len()];
//! for _frame in 0..10 {
//!     net.run(&pvh, &mut [&mut pose, &mut volume])?;
//! }
//! # Ok(()) }
//! ```

use std::path::{Path, PathBuf};

use crate::error::{Error, Result};
use crate::model::{self, ModelInfo};

mod native;
#[cfg(feature = "ort")]
mod ort;
#[cfg(feature = "tract")]
mod tract;

pub use self::native::{Isa, NativeNetwork};
#[cfg(feature = "ort")]
pub use self::ort::OrtNetwork;
#[cfg(feature = "tract")]
pub use self::tract::TractNetwork;

/// The most threads a network may be given: far beyond any CPU this runs on, low enough to
/// catch a garbage value before it reaches a thread-pool constructor.
pub const MAX_THREADS: usize = 1024;

/// A loaded network, ready to run frame after frame.
///
/// Buffers are flat f32, row-major, batch 1: `input` holds [`ModelInfo::input`]'s values and
/// `outputs` one buffer per [`ModelInfo::outputs`] entry, in that order (the pose first,
/// then an autoencoder's volume). Lengths are checked on every run and a mismatch is an
/// [`Error::TensorLength`] (or [`Error::InvalidArgument`] for the number of buffers); nothing
/// is written then.
pub trait Network: Send {
    /// The model's validated metadata.
    fn info(&self) -> &ModelInfo;

    /// Which backend runs it.
    fn backend(&self) -> BackendKind;

    /// Runs the network once: reads `input`, overwrites every buffer in `outputs`.
    fn run(&mut self, input: &[f32], outputs: &mut [&mut [f32]]) -> Result<()>;
}

/// Which library runs the networks. `Default` is [`BackendKind::for_this_cpu`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum BackendKind {
    /// tract: pure Rust, always available, runs any ONNX graph it supports.
    Tract,
    /// onnxruntime, loaded at run time (needs the Cargo feature `ort`).
    Ort,
    /// pvhpose's own executor ([`NativeNetwork`]): pure Rust, nothing allocated per run,
    /// for the ops pvhpose's networks use (any other graph is refused at load). The
    /// default on CPUs it has vector kernels for: there the fastest of the three on the
    /// shipped models (see the README's measurements) and the only one with no heap
    /// allocation per frame. Selectable on any CPU (its portable kernels run everywhere).
    Native,
}

impl Default for BackendKind {
    fn default() -> Self {
        BackendKind::for_this_cpu()
    }
}

impl BackendKind {
    /// The default backend for the CPU this runs on, the one source of that default (the
    /// engine's and the C ABI's): [`BackendKind::Native`] where it has vector kernels for
    /// the CPU ([`Isa::detected`] is AVX2 + FMA or AVX-512), else [`BackendKind::Tract`],
    /// whose own kernels (NEON on aarch64, ...) beat the native executor's portable loops.
    /// Native everywhere when built without the `tract` feature. `PVHPOSE_KERNEL` does not
    /// change it: that chooses among the native kernels.
    pub fn for_this_cpu() -> BackendKind {
        if Isa::detected().is_vector() || !cfg!(feature = "tract") {
            BackendKind::Native
        } else {
            BackendKind::Tract
        }
    }

    /// `tract`, `ort` or `native`.
    pub fn as_str(self) -> &'static str {
        match self {
            BackendKind::Tract => "tract",
            BackendKind::Ort => "ort",
            BackendKind::Native => "native",
        }
    }
}

impl std::fmt::Display for BackendKind {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}

/// How to load a network.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct BackendOptions {
    /// Which backend (default: [`BackendKind::for_this_cpu`]).
    pub kind: BackendKind,
    /// Threads for one network's run (tract: its matrix products; onnxruntime: intra-op
    /// threads, with one inter-op thread). 0 means one per available core.
    pub threads: usize,
    /// The onnxruntime shared library (`libonnxruntime.so.1.31.1`, ...), for
    /// [`BackendKind::Ort`]; when None, the `ORT_DYLIB_PATH` environment variable is used.
    /// A process loads one onnxruntime library, the first one a network is loaded with.
    pub ort_library: Option<PathBuf>,
}

/// Where a model comes from.
#[derive(Clone, Copy, Debug)]
pub enum ModelSource<'a> {
    /// An ONNX file.
    Path(&'a Path),
    /// An ONNX file in memory (e.g. [`crate::bundled`]), with a name for error messages.
    Bytes {
        /// The file's bytes.
        bytes: &'a [u8],
        /// What to call it in messages, e.g. `bundled pvhpose-x1.onnx`.
        name: &'a str,
    },
}

impl<'a> From<&'a Path> for ModelSource<'a> {
    fn from(p: &'a Path) -> Self {
        ModelSource::Path(p)
    }
}

impl<'a> From<&'a PathBuf> for ModelSource<'a> {
    fn from(p: &'a PathBuf) -> Self {
        ModelSource::Path(p)
    }
}

impl<'a> From<&'a [u8]> for ModelSource<'a> {
    fn from(bytes: &'a [u8]) -> Self {
        ModelSource::Bytes {
            bytes,
            name: "<memory>",
        }
    }
}

/// Reads, validates and prepares a network: after this, [`Network::run`] only computes.
///
/// Errors: [`Error::Io`] for an unreadable file; [`Error::InvalidModel`] for anything that is
/// not a valid pvhpose model (not ONNX, damaged, no or inconsistent metadata);
/// [`Error::Backend`] when the backend cannot build it (or `ort` is not compiled in);
/// [`Error::OrtLibrary`] when onnxruntime cannot be loaded; [`Error::InvalidArgument`] for
/// a thread count above [`MAX_THREADS`].
pub fn load<'a>(
    source: impl Into<ModelSource<'a>>,
    options: &BackendOptions,
) -> Result<Box<dyn Network>> {
    let (bytes, origin) = read(source.into())?;
    let bytes = &bytes[..];
    let threads = resolve_threads(options.threads)?;
    let (info, proto) = model::decode(bytes, &origin)?;
    match options.kind {
        #[cfg(feature = "tract")]
        BackendKind::Tract => {
            drop(proto); // tract decodes the bytes into its own messages
            Ok(Box::new(TractNetwork::new(info, bytes, threads)?))
        }
        #[cfg(not(feature = "tract"))]
        BackendKind::Tract => Err(Error::Backend {
            backend: "tract",
            origin,
            problem: "this pvhpose was built without the tract backend (Cargo feature \
                      `tract`; capi/install.sh without --no-tract); use the native backend \
                      (BackendKind::Native, PVH_BACKEND_NATIVE)"
                .into(),
        }),
        BackendKind::Native => Ok(Box::new(NativeNetwork::new(info, proto, threads)?)),
        #[cfg(feature = "ort")]
        BackendKind::Ort => {
            drop(proto); // onnxruntime parses the bytes itself; free the copy of the weights
            Ok(Box::new(OrtNetwork::new(
                info,
                bytes,
                threads,
                options.ort_library.as_deref(),
            )?))
        }
        #[cfg(not(feature = "ort"))]
        BackendKind::Ort => Err(Error::Backend {
            backend: "ort",
            origin,
            problem: "this pvhpose was built without the `ort` Cargo feature; rebuild with \
                      `--features ort`, or use BackendKind::Tract"
                .into(),
        }),
    }
}

/// Multiply-adds of one run of a model (its convolutions, fully connected layers and
/// LSTMs, counted on the graph as the native executor plans it; the model files do not
/// carry the count): what `pvhpose bench` and the benches divide by a run's time.
///
/// Errors: as [`load`]'s for reading and validating the model, and [`Error::Backend`] for
/// a graph the native executor does not run (the count is its plan's).
pub fn multiply_adds<'a>(source: impl Into<ModelSource<'a>>) -> Result<u64> {
    let (bytes, origin) = read(source.into())?;
    let bytes = &bytes[..];
    let (info, proto) = model::decode(bytes, &origin)?;
    native::multiply_adds(&info, &proto)
}

/// A model's bytes (read from its file, or borrowed) and what to call it in messages.
fn read(source: ModelSource<'_>) -> Result<(std::borrow::Cow<'_, [u8]>, String)> {
    match source {
        ModelSource::Path(p) => {
            let bytes = crate::files::read(p, crate::files::Limit::Model)?;
            Ok((bytes.into(), p.display().to_string()))
        }
        ModelSource::Bytes { bytes, name } => Ok((bytes.into(), name.to_owned())),
    }
}

/// 0 -> one per available core; anything above [`MAX_THREADS`] is refused.
fn resolve_threads(threads: usize) -> Result<usize> {
    match threads {
        0 => Ok(std::thread::available_parallelism().map_or(1, |n| n.get())),
        n if n <= MAX_THREADS => Ok(n),
        n => Err(Error::arg(
            "threads",
            format!("{n} threads; expected 0 (one per core) to {MAX_THREADS}"),
        )),
    }
}

/// The checks every backend makes before touching a buffer.
pub(crate) fn check_buffers(info: &ModelInfo, input: &[f32], outputs: &[&mut [f32]]) -> Result<()> {
    let len_error = |what: &str, spec: &model::TensorSpec, got: usize| Error::TensorLength {
        origin: info.origin().to_owned(),
        tensor: format!("{what} {spec}"),
        expected: spec.len(),
        got,
    };
    if input.len() != info.input().len() {
        return Err(len_error("input", info.input(), input.len()));
    }
    if outputs.len() != info.outputs().len() {
        let want: Vec<String> = info.outputs().iter().map(|o| o.to_string()).collect();
        return Err(Error::arg(
            "outputs",
            format!(
                "{} output buffers; model {} has {} outputs, expected one buffer each in this order: {}",
                outputs.len(),
                info.origin(),
                want.len(),
                want.join(", ")
            ),
        ));
    }
    for (buf, spec) in outputs.iter().zip(info.outputs()) {
        if buf.len() != spec.len() {
            return Err(len_error("output", spec, buf.len()));
        }
    }
    Ok(())
}

/// A backend's own run of its model: input in, outputs filled.
pub(crate) type RunFn<T> = fn(&mut T, &[f32], &mut [&mut [f32]]) -> Result<()>;

/// A backend's run: the buffers checked against the model, then `run` with any panic
/// inside the runtime turned into [`Error::Backend`] (the model's origin is read only on
/// that path, so nothing is copied per run).
pub(crate) fn guarded_run<T>(
    backend: &'static str,
    net: &mut T,
    info: fn(&T) -> &ModelInfo,
    input: &[f32],
    outputs: &mut [&mut [f32]],
    run: RunFn<T>,
) -> Result<()> {
    check_buffers(info(net), input, outputs)?;
    let r = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| run(net, input, outputs)));
    r.unwrap_or_else(|p| {
        Err(Error::Backend {
            backend,
            origin: info(net).origin().to_owned(),
            problem: format!(
                "{backend} panicked while running the model: {}",
                panic_message(&*p)
            ),
        })
    })?;
    check_finite(info(net), outputs)
}

/// Every output value finite, else [`Error::NonFinite`] naming the first bad one: one
/// pass over the outputs (a 128^3 volume is 2 M values, well under a millisecond).
fn check_finite(info: &ModelInfo, outputs: &[&mut [f32]]) -> Result<()> {
    for (buf, spec) in outputs.iter().zip(info.outputs()) {
        if buf.iter().all(|v| v.is_finite()) {
            continue;
        }
        if let Some((index, &value)) = buf.iter().enumerate().find(|(_, v)| !v.is_finite()) {
            return Err(Error::NonFinite {
                origin: info.origin().to_owned(),
                tensor: format!("output {spec}"),
                index,
                value,
            });
        }
    }
    Ok(())
}

/// A panic's message, for the errors that replace panics caught in a backend.
pub(crate) fn panic_message(p: &(dyn std::any::Any + Send)) -> String {
    p.downcast_ref::<&str>()
        .map(|s| (*s).to_owned())
        .or_else(|| p.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "(no message)".to_owned())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_default_backend_is_native_only_where_it_has_vector_kernels() {
        let want = if Isa::detected().is_vector() || !cfg!(feature = "tract") {
            BackendKind::Native
        } else {
            BackendKind::Tract
        };
        assert_eq!(BackendKind::default(), want);
        assert_eq!(BackendOptions::default().kind, want);
        #[cfg(all(target_arch = "x86_64", feature = "tract"))]
        assert_eq!(
            want == BackendKind::Native,
            std::arch::is_x86_feature_detected!("avx2")
                && std::arch::is_x86_feature_detected!("fma")
        );
        #[cfg(all(not(target_arch = "x86_64"), feature = "tract"))]
        assert_eq!(want, BackendKind::Tract);
    }
}
