//! The tract backend: pure Rust (Cargo feature `tract`, on by default).

use std::collections::HashMap;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::sync::{Arc, Mutex};

use tract_onnx::prelude::tract_linalg::multithread::Executor;
use tract_onnx::prelude::{
    tvec, Datum, Framework, InferenceFact, InferenceModelExt, RunOptions, TValue, Tensor,
    TractError, TypedModel, TypedSimpleState,
};
use tract_onnx::tract_core::ops::gru_seq::GruSeq;
use tract_onnx::tract_core::ops::scan::Scan;

use super::{guarded_run, panic_message, BackendKind, Network};
use crate::error::{Error, Result};
use crate::model::ModelInfo;

/// A network run by tract.
///
/// At load the graph gets concrete batch-1 input facts (tract's fast convolution path needs
/// a concrete batch; a symbolic one is about 10x slower), is optimised once
/// (`into_optimized`), planned once and given one `TypedSimpleState` that lives as long as
/// the network. Keeping the state is tract 0.23's cheapest supported way to run a plan
/// repeatedly: the matrix-product ops keep their packing scratch space and output-store
/// memos per state session (`OptMatMul`'s thread-local `MMM_SCRATCH`, keyed by the state's
/// `SessionId`), so they are made on the first run only (on each calling thread: call from
/// one thread to keep them warm). The input tensor is kept too and refilled in place (its
/// `Arc` is unique again once a run returns, so `Arc::make_mut` does not copy). A kept
/// state would also keep a recurrent op's hidden state from run to run (tract's streaming
/// semantics); the load turns that off (see `independent_runs`), so every run depends on
/// its input alone.
///
/// What tract still allocates per run: every op's output is a fresh tensor (tract 0.23 has
/// no CPU arena and no API to hand an op a caller-owned output), plus small bookkeeping.
/// Measured with a counting global allocator (`allocations_per_run` in `tests/parity.rs`,
/// tract 0.23.10, one thread, after 3 warm-up runs, identical on every run, nothing kept):
///
/// | model | allocations per run | bytes allocated per run |
/// |---|---|---|
/// | `pvhpose-x1.onnx` | 319 | 14.8 MB |
/// | `pvhpose-x2.onnx` | 356 | 24.5 MB |
/// | `pvhpose-x4.onnx` | 375 | 55.0 MB |
/// | `pvhpose-lstm.onnx` (2x128, 5 steps) | 136 | 0.1 MB |
///
/// The count is fixed by the graph, not the data; the bytes are the intermediate
/// activations, which the system allocator serves again from its free lists, so this costs
/// little next to the convolutions (tens to hundreds of ms per frame).
///
/// Threads: [`super::BackendOptions::threads`] > 1 runs the matrix products on a rayon pool
/// through tract's `RunOptions::executor`, which tract installs for this plan's runs only
/// (`multithread_tract_scope`, a thread-local override), so it is *not* the process-wide
/// `tract_linalg::multithread::set_default_executor` and two networks may use different
/// counts. Pools are shared between networks of the same thread count. Measured gain on 2
/// cores: 1.2-1.4x.
pub struct TractNetwork {
    info: ModelInfo,
    state: TypedSimpleState,
    input: Arc<Tensor>,
}

impl std::fmt::Debug for TractNetwork {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("TractNetwork")
            .field("info", &self.info)
            .finish_non_exhaustive()
    }
}

impl TractNetwork {
    pub(crate) fn new(info: ModelInfo, bytes: &[u8], threads: usize) -> Result<TractNetwork> {
        let origin = info.origin().to_owned();
        let build = || -> Result<TractNetwork> {
            let fail = |stage: &str| {
                let origin = origin.clone();
                let stage = stage.to_owned();
                move |e: TractError| backend_error(&origin, format!("{stage}: {e:#}"))
            };
            // Value info is only a hint, and a symbolic batch in it (dynamo exports) would
            // clash with the concrete input fact set below.
            let onnx = tract_onnx::onnx().with_ignore_value_info(true);
            let proto = onnx
                .proto_model_for_read(&mut &bytes[..])
                .map_err(fail("could not decode the ONNX protobuf"))?;
            let mut model = onnx
                .model_for_proto_model(&proto)
                .map_err(fail("could not translate the ONNX graph"))?;
            drop(proto);
            let fact =
                InferenceFact::dt_shape(f32::datum_type(), info.input().shape().iter().copied());
            model
                .set_input_fact(0, fact)
                .map_err(fail("could not set the input shape"))?;
            let mut typed = model
                .into_typed()
                .map_err(fail("could not type the graph"))?;
            independent_runs(&mut typed);
            let typed = typed
                .into_optimized()
                .map_err(fail("could not optimise the graph"))?;
            // The graph's declared output shapes were checked against the metadata; check
            // that tract computes the same, so that a run can never write a wrong size.
            for (spec, &g) in info.outputs().iter().zip(info.graph_outputs()) {
                let fact = typed
                    .output_fact(g)
                    .map_err(fail("could not read the output shapes"))?;
                let shape = fact.shape.as_concrete().map(|s| s.to_vec());
                if fact.datum_type != f32::datum_type() || shape.as_deref() != Some(spec.shape()) {
                    return Err(backend_error(
                        &origin,
                        format!(
                            "tract computes output `{}` as {:?} {:?}; the metadata declares f32 {:?}",
                            spec.name(),
                            fact.datum_type,
                            fact.shape,
                            spec.shape()
                        ),
                    ));
                }
            }
            let options = RunOptions {
                executor: Some(executor(threads, &origin)?),
                ..RunOptions::default()
            };
            let plan = typed
                .into_runnable_with_options(&options)
                .map_err(fail("could not plan the graph"))?;
            let state = plan.spawn().map_err(fail("could not make a run state"))?;
            let input = Tensor::zero::<f32>(info.input().shape())
                .map_err(fail("could not allocate the input"))?;
            Ok(TractNetwork {
                info: info.clone(),
                state,
                input: Arc::new(input),
            })
        };
        // tract is not meant to panic on a graph it cannot handle, but a panic must not cross
        // into the caller whatever the file holds: the last line of defence.
        catch_unwind(AssertUnwindSafe(build)).unwrap_or_else(|p| {
            Err(backend_error(
                &origin,
                format!(
                    "tract panicked while loading the model: {}",
                    panic_message(&*p)
                ),
            ))
        })
    }

    fn run_inner(&mut self, input: &[f32], outputs: &mut [&mut [f32]]) -> Result<()> {
        let origin = self.info.origin();
        let fail = |e: TractError| backend_error(origin, format!("run failed: {e:#}"));
        // Unique once the previous run returned, so this refills in place.
        Arc::make_mut(&mut self.input)
            .try_as_plain_ram_mut()
            .and_then(|mut v| v.as_slice_mut::<f32>().map(|s| s.copy_from_slice(input)))
            .map_err(fail)?;
        let values = self
            .state
            .run(tvec!(TValue::from_const(Arc::clone(&self.input))))
            .map_err(fail)?;
        for ((dst, spec), &g) in outputs
            .iter_mut()
            .zip(self.info.outputs())
            .zip(self.info.graph_outputs())
        {
            let value = values.get(g).ok_or_else(|| {
                backend_error(
                    origin,
                    format!("tract returned no output {g} (`{}`)", spec.name()),
                )
            })?;
            let view = value.try_as_plain_ram().map_err(fail)?;
            let src = view.as_slice::<f32>().map_err(fail)?;
            if src.len() != dst.len() {
                return Err(backend_error(
                    origin,
                    format!(
                        "tract returned {} values for output `{}`; expected {}",
                        src.len(),
                        spec.name(),
                        dst.len()
                    ),
                ));
            }
            dst.copy_from_slice(src);
        }
        Ok(())
    }
}

impl Network for TractNetwork {
    fn info(&self) -> &ModelInfo {
        &self.info
    }

    fn backend(&self) -> BackendKind {
        BackendKind::Tract
    }

    fn run(&mut self, input: &[f32], outputs: &mut [&mut [f32]]) -> Result<()> {
        guarded_run(
            "tract",
            self,
            |n| &n.info,
            input,
            outputs,
            TractNetwork::run_inner,
        )
    }
}

fn backend_error(origin: &str, problem: String) -> Error {
    Error::Backend {
        backend: "tract",
        origin: origin.to_owned(),
        problem,
    }
}

/// Makes every run independent of the previous one. tract imports a recurrent ONNX op (the
/// LSTM) as a `Scan` (a GRU possibly as a fused `GruSeq`) that by default carries its hidden
/// state from one run of a state to the next: tract's streaming semantics, where each run is
/// the next chunk of one sequence. pvhpose's windows are independent (each holds its own
/// lookback), so a kept state would make a run depend on the previous frame's window:
/// measured on the shipped LSTM, the second of two golden windows came out 5.4 cm off
/// PyTorch before this. `reset_every_turn` re-seeds the state from the graph's initial
/// state on every run, as onnxruntime does.
fn independent_runs(model: &mut TypedModel) {
    for node in model.nodes_mut() {
        if let Some(scan) = node.op_as_mut::<Scan>() {
            scan.reset_every_turn = true;
            independent_runs(&mut scan.body);
        } else if let Some(gru) = node.op_as_mut::<GruSeq>() {
            gru.reset_every_turn = true;
        }
    }
}

/// One rayon pool per thread count, shared by every tract network of the process. Built
/// here rather than with `Executor::multithread`, which panics when the pool cannot be made.
fn executor(threads: usize, origin: &str) -> Result<Executor> {
    if threads <= 1 {
        return Ok(Executor::SingleThread);
    }
    static POOLS: Mutex<Option<HashMap<usize, Executor>>> = Mutex::new(None);
    let mut pools = POOLS.lock().unwrap_or_else(|e| e.into_inner());
    let pools = pools.get_or_insert_with(HashMap::new);
    if let Some(e) = pools.get(&threads) {
        return Ok(e.clone());
    }
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .thread_name(|i| format!("pvhpose-tract-{i}"))
        .build()
        .map_err(|e| {
            backend_error(
                origin,
                format!("could not start a pool of {threads} threads: {e}; expected the system to allow it"),
            )
        })?;
    let e = Executor::MultiThread(Arc::new(pool));
    pools.insert(threads, e.clone());
    Ok(e)
}
