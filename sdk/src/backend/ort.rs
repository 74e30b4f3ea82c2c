//! The onnxruntime backend (Cargo feature `ort`), through the `ort` crate with
//! `load-dynamic`: onnxruntime is a shared library opened at run time, never linked or
//! downloaded at build time.

use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::{Path, PathBuf};
use std::sync::Mutex;

use ::ort::environment::Environment;
use ::ort::session::{IoBinding, Session};
use ::ort::value::Tensor;
use ::ort::LoadDynamicError;

use super::{guarded_run, panic_message, BackendKind, Network};
use crate::error::{Error, Result};
use crate::model::ModelInfo;

/// The oldest onnxruntime this backend runs on: ort 2.0.0-rc.15 is built here with its
/// `api-31` feature, i.e. against version 31 of onnxruntime's C API, which onnxruntime 1.31
/// introduced. ort itself refuses a library whose minor version is lower (its
/// `LoadDynamicError::BadVersion`), before asking it for that API (which would return null
/// and make ort panic).
pub const MIN_ONNXRUNTIME: &str = "1.31";

/// A network run by onnxruntime.
///
/// Load: the library comes from [`super::BackendOptions::ort_library`], else
/// `ORT_DYLIB_PATH`; its existence is checked before ort is called (ort panics on a library
/// it cannot find when it searches for one itself), its version by ort (at least
/// [`MIN_ONNXRUNTIME`]), and the whole load runs under `catch_unwind` as a last resort, so
/// every failure is an [`Error::OrtLibrary`] or [`Error::Backend`]. One library and one ort
/// environment serve the whole process (ort allows one environment per process, ever): the
/// first load fixes the library, and a later load naming another one is refused.
///
/// Threads: intra-op threads from the options, one inter-op thread (the graphs are
/// sequential chains; a second inter-op pool would only compete for the cores).
///
/// Buffers: the input and every output are onnxruntime tensors allocated once and bound
/// once with an `IoBinding`; a run copies the caller's input into the bound input, runs the
/// binding (onnxruntime writes into the bound outputs, no output allocation), and copies the
/// outputs to the caller's buffers. What the Rust side still allocates per run is ort's
/// bookkeeping of the returned outputs (`run_binding` wraps the bound values in a fresh
/// `SessionOutputs`): measured with a counting global allocator (`allocations_per_run` in
/// `tests/parity.rs`, onnxruntime 1.31.1, after 3 warm-up runs), 7 allocations per run for
/// an autoencoder (two outputs) and 3 for the LSTM, well under 1 kB, identical on every run.
/// onnxruntime's own C++ allocations are outside Rust's allocator and not counted.
pub struct OrtNetwork {
    info: ModelInfo,
    session: Session,
    binding: IoBinding,
    input: Tensor<f32>,
    /// Output names in [`ModelInfo::outputs`] order, to find them in a run's results.
    output_names: Vec<String>,
}

impl std::fmt::Debug for OrtNetwork {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("OrtNetwork")
            .field("info", &self.info)
            .finish_non_exhaustive()
    }
}

/// The process's one onnxruntime: where it was loaded from, and ort's environment.
struct Loaded {
    path: PathBuf,
    env: Environment,
}

static LOADED: Mutex<Option<Loaded>> = Mutex::new(None);

fn library_error(library: impl Into<String>, problem: impl Into<String>) -> Error {
    Error::OrtLibrary {
        library: library.into(),
        problem: problem.into(),
    }
}

const WHAT_LIBRARY: &str = "the onnxruntime shared library (libonnxruntime.so.1.31.1 or newer; \
     pip's onnxruntime wheel has it in onnxruntime/capi/)";

/// Loads onnxruntime once per process and returns the environment sessions are made in.
fn environment(library: Option<&Path>) -> Result<Environment> {
    let path: PathBuf = match library {
        Some(p) => p.to_owned(),
        None => match std::env::var_os("ORT_DYLIB_PATH") {
            Some(p) if !p.is_empty() => PathBuf::from(p),
            _ => {
                return Err(library_error(
                    "(none given)",
                    format!(
                        "no library named: set BackendOptions::ort_library or the ORT_DYLIB_PATH \
                         environment variable to {WHAT_LIBRARY}"
                    ),
                ))
            }
        },
    };
    let shown = path.display().to_string();
    // ort resolves a relative path against the executable's folder (with an `expect`); make
    // it absolute against the working directory, as a path argument is usually meant.
    let path = std::path::absolute(&path).map_err(|e| library_error(&shown, format!("{e}")))?;
    match std::fs::metadata(&path) {
        Ok(m) if m.is_file() => {}
        Ok(_) => {
            return Err(library_error(
                &shown,
                format!("is not a file; expected {WHAT_LIBRARY}"),
            ))
        }
        Err(e) => {
            return Err(library_error(
                &shown,
                format!("cannot be read ({e}); expected the path of {WHAT_LIBRARY}"),
            ))
        }
    }
    let canonical = std::fs::canonicalize(&path).unwrap_or_else(|_| path.clone());

    let mut loaded = LOADED.lock().unwrap_or_else(|e| e.into_inner());
    if let Some(l) = loaded.as_ref() {
        if l.path == canonical {
            return Ok(l.env.clone());
        }
        return Err(library_error(
            &shown,
            format!(
                "onnxruntime is already loaded from {} in this process, and a process can load only one; \
                 expected that same library",
                l.path.display()
            ),
        ));
    }
    let init = catch_unwind(AssertUnwindSafe(|| {
        ::ort::init_from(&canonical).map(|b| b.with_name("pvhpose").with_telemetry(false).build())
    }));
    let env = match init {
        Ok(Ok(Ok(env))) => env,
        Ok(Ok(Err(e))) => {
            return Err(library_error(
                &shown,
                format!("loaded, but ort could not create its environment: {e}; expected no other ort environment in this process"),
            ))
        }
        Ok(Err(e)) => return Err(library_error(&shown, describe_load_error(&e))),
        Err(p) => {
            return Err(library_error(
                &shown,
                format!("ort panicked while loading it: {}; expected {WHAT_LIBRARY}", panic_message(&*p)),
            ))
        }
    };
    *loaded = Some(Loaded {
        path: canonical,
        env: env.clone(),
    });
    Ok(env)
}

fn describe_load_error(e: &LoadDynamicError) -> String {
    match e {
        LoadDynamicError::Dlopen { error, .. } => {
            format!("cannot be loaded as a shared library ({error}); expected {WHAT_LIBRARY}")
        }
        LoadDynamicError::MissingApi { .. } => format!(
            "is a shared library but not onnxruntime (it does not export OrtGetApiBase); expected {WHAT_LIBRARY}"
        ),
        LoadDynamicError::InvalidVersionString => format!(
            "reports a malformed version string; expected {WHAT_LIBRARY}"
        ),
        LoadDynamicError::BadVersion { version_str, .. } => format!(
            "is onnxruntime {version_str}, too old: pvhpose's ort backend (ort 2.0.0-rc.15, C API 31) needs \
             onnxruntime {MIN_ONNXRUNTIME} or newer"
        ),
    }
}

fn backend_error(origin: &str, problem: String) -> Error {
    Error::Backend {
        backend: "ort",
        origin: origin.to_owned(),
        problem,
    }
}

impl OrtNetwork {
    pub(crate) fn new(
        info: ModelInfo,
        bytes: &[u8],
        threads: usize,
        library: Option<&Path>,
    ) -> Result<OrtNetwork> {
        let env = environment(library)?;
        let origin = info.origin().to_owned();
        let build = || -> Result<OrtNetwork> {
            let fail = |stage: &'static str| {
                let origin = origin.clone();
                move |e: String| backend_error(&origin, format!("{stage}: {e}"))
            };
            let session = Session::builder(&env)
                .map_err(|e| e.to_string())
                .and_then(|b| b.with_intra_threads(threads).map_err(|e| e.to_string()))
                .and_then(|b| b.with_inter_threads(1).map_err(|e| e.to_string()))
                // Idle intra-op threads sleep instead of spin-waiting: spinning took the
                // second core from the engine's PVH and search between network runs.
                .and_then(|b| b.with_intra_op_spinning(false).map_err(|e| e.to_string()))
                .and_then(|b| b.with_parallel_execution(false).map_err(|e| e.to_string()))
                .and_then(|mut b| b.commit_from_memory(bytes).map_err(|e| e.to_string()))
                .map_err(fail("onnxruntime could not load the model"))?;
            let names = |v: &[::ort::value::Outlet]| -> Vec<String> {
                v.iter().map(|o| o.name().to_owned()).collect()
            };
            // The same graph was validated against the metadata; check onnxruntime reads it
            // the same way (outputs are found by name, so their order does not matter).
            let want_in = vec![info.input().name().to_owned()];
            let mut want_out: Vec<String> =
                info.outputs().iter().map(|o| o.name().to_owned()).collect();
            let mut got_out = names(session.outputs());
            want_out.sort();
            got_out.sort();
            if names(session.inputs()) != want_in || got_out != want_out {
                return Err(backend_error(
                    &origin,
                    format!(
                        "onnxruntime sees inputs {:?} and outputs {:?}; the metadata declares {want_in:?} and {want_out:?}",
                        names(session.inputs()),
                        names(session.outputs())
                    ),
                ));
            }
            let alloc = session.allocator();
            let input = Tensor::<f32>::new(alloc, info.input().shape())
                .map_err(|e| e.to_string())
                .map_err(fail("could not allocate the input"))?;
            let mut binding = session
                .create_binding()
                .map_err(|e| e.to_string())
                .map_err(fail("could not create an IoBinding"))?;
            binding
                .bind_input(info.input().name(), &input)
                .map_err(|e| e.to_string())
                .map_err(fail("could not bind the input"))?;
            for spec in info.outputs() {
                let out = Tensor::<f32>::new(session.allocator(), spec.shape())
                    .map_err(|e| e.to_string())
                    .map_err(fail("could not allocate an output"))?;
                binding
                    .bind_output(spec.name(), out)
                    .map_err(|e| e.to_string())
                    .map_err(fail("could not bind an output"))?;
            }
            let output_names = info.outputs().iter().map(|o| o.name().to_owned()).collect();
            Ok(OrtNetwork {
                info: info.clone(),
                session,
                binding,
                input,
                output_names,
            })
        };
        catch_unwind(AssertUnwindSafe(build)).unwrap_or_else(|p| {
            Err(backend_error(
                &origin,
                format!(
                    "ort panicked while loading the model: {}",
                    panic_message(&*p)
                ),
            ))
        })
    }

    fn run_inner(&mut self, input: &[f32], outputs: &mut [&mut [f32]]) -> Result<()> {
        let origin = self.info.origin();
        let fail = |e: ::ort::Error| backend_error(origin, format!("run failed: {e}"));
        // The bound input is this same tensor (ort binds an owned tensor without copying it).
        let (_, data) = self.input.extract_tensor_mut();
        data.copy_from_slice(input);
        let results = self.session.run_binding(&self.binding).map_err(fail)?;
        for (dst, name) in outputs.iter_mut().zip(&self.output_names) {
            let value = results.get(name).ok_or_else(|| {
                backend_error(origin, format!("onnxruntime returned no output `{name}`"))
            })?;
            let (_, src) = value.try_extract_tensor::<f32>().map_err(fail)?;
            if src.len() != dst.len() {
                return Err(backend_error(
                    origin,
                    format!(
                        "onnxruntime returned {} values for output `{name}`; expected {}",
                        src.len(),
                        dst.len()
                    ),
                ));
            }
            dst.copy_from_slice(src);
        }
        Ok(())
    }
}

impl Network for OrtNetwork {
    fn info(&self) -> &ModelInfo {
        &self.info
    }

    fn backend(&self) -> BackendKind {
        BackendKind::Ort
    }

    fn run(&mut self, input: &[f32], outputs: &mut [&mut [f32]]) -> Result<()> {
        guarded_run(
            "ort",
            self,
            |n| &n.info,
            input,
            outputs,
            OrtNetwork::run_inner,
        )
    }
}
