//! The native backend: pvhpose's own executor for its own graphs, in Rust, with every
//! buffer made at load so that a run allocates nothing on the heap.
//!
//! Why a third backend: tract gives every op a fresh output tensor (hundreds of heap
//! allocations and 15-55 MB per autoencoder run, see [`super::TractNetwork`]) and has no
//! API to hand it caller-owned buffers, and onnxruntime needs a C++ library. pvhpose's
//! networks use a dozen ONNX ops at fixed shapes, so this translates the graph once
//! ([`graph::plan`]: shapes folded, Relu fused into its Conv, one buffer per value) and a
//! run only computes, with the convolutions on a direct tile kernel (AVX2 + FMA where the
//! CPU has them, portable Rust otherwise) spread over a team of threads started at load.
//! A graph with any other op or attribute is refused at load with its name (use tract).
//! Parity with PyTorch, tract and onnxruntime is tested on the golden pairs like theirs.

mod conv;
mod graph;
mod ops;

use self::graph::{Binary, Operand, Plan, Step, Unary};
use super::{guarded_run, BackendKind, Network};
use crate::error::{Error, Result};
use crate::model::ModelInfo;
use crate::workers::Workers;

/// A network run by the native executor. Thread-safety: `Send`, not shared (`run` takes
/// `&mut self`); its worker threads are its own and stop when it is dropped.
pub struct NativeNetwork {
    info: ModelInfo,
    plan: Plan,
    buffers: Vec<Vec<f32>>,
    /// Convolution scratch shared by the layers: packed input, tile grid.
    packed: Vec<f32>,
    grid: Vec<f32>,
    workers: Workers,
    /// Per step: the graph output it writes straight into, if any.
    direct: Vec<Option<usize>>,
}

impl std::fmt::Debug for NativeNetwork {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("NativeNetwork")
            .field("info", &self.info)
            .field("steps", &self.plan.steps.len())
            .field("workers", &self.workers)
            .finish_non_exhaustive()
    }
}

fn backend_error(origin: &str, problem: String) -> Error {
    Error::Backend {
        backend: "native",
        origin: origin.to_owned(),
        problem,
    }
}

impl NativeNetwork {
    pub(crate) fn new(
        info: ModelInfo,
        proto: tract_onnx::pb::ModelProto,
        threads: usize,
    ) -> Result<NativeNetwork> {
        let origin = info.origin().to_owned();
        let graph = proto
            .graph
            .as_ref()
            .ok_or_else(|| backend_error(&origin, "the model has no graph".into()))?;
        // Every size is checked while planning; a panic must still not cross into the
        // caller whatever the file holds: the last line of defence.
        let planned = std::panic::catch_unwind(|| {
            graph::plan(graph, info.input().shape(), info.graph_outputs())
        })
        .unwrap_or_else(|p| Err(format!("planning panicked: {}", super::panic_message(&*p))));
        let plan =
            planned.map_err(|e| backend_error(&origin, format!("cannot run this graph: {e}")))?;
        drop(proto);
        // The plan's sizes must be the metadata's, so that a run never writes a wrong size.
        let sized = |buf: usize, spec: &crate::model::TensorSpec, what: &str| {
            if plan.buffers[buf] == spec.len() {
                Ok(())
            } else {
                Err(backend_error(
                    &origin,
                    format!(
                        "the graph computes {} values for {what} `{}`; the metadata declares {:?}",
                        plan.buffers[buf],
                        spec.name(),
                        spec.shape()
                    ),
                ))
            }
        };
        sized(plan.input, info.input(), "input")?;
        for (&b, spec) in plan.outputs.iter().zip(info.outputs()) {
            sized(b, spec, "output")?;
        }
        let (mut np, mut ng) = (0, 0);
        for s in &plan.steps {
            if let Step::Conv { conv, .. } = s {
                let (p, g) = conv.scratch();
                np = np.max(p);
                ng = ng.max(g);
            }
        }
        let workers = Workers::new(threads).map_err(|e| {
            backend_error(&origin, format!("could not start {threads} threads: {e}"))
        })?;
        let direct = direct_outputs(&plan);
        Ok(NativeNetwork {
            direct,
            buffers: plan.buffers.iter().map(|&n| vec![0.0; n]).collect(),
            info,
            plan,
            packed: vec![0.0; np],
            grid: vec![0.0; ng],
            workers,
        })
    }

    /// Threads a run uses, the caller's included.
    pub fn threads(&self) -> usize {
        self.workers.threads()
    }

    fn compute(&mut self, input: &[f32], outputs: &mut [&mut [f32]]) -> Result<()> {
        // A run that panicked (caught by the guard) may have left a buffer taken out:
        // restore it, so that the network stays usable (this allocates on that path only).
        for (b, &n) in self.buffers.iter_mut().zip(&self.plan.buffers) {
            if b.len() != n {
                *b = vec![0.0; n];
            }
        }
        self.buffers[self.plan.input].copy_from_slice(input);
        let mut scratch = Scratch {
            packed: &mut self.packed,
            grid: &mut self.grid,
            workers: &self.workers,
        };
        for (step, direct) in self.plan.steps.iter_mut().zip(&self.direct) {
            if let Step::Lstm {
                lstm,
                input,
                outputs: outs,
            } = step
            {
                let mut taken: [Vec<f32>; 3] = Default::default();
                for (t, o) in taken.iter_mut().zip(outs.iter()) {
                    if let Some(o) = o {
                        *t = std::mem::take(&mut self.buffers[*o]);
                    }
                }
                let [y, yh, yc] = &mut taken;
                lstm.run(&self.buffers[*input], some(y), some(yh), some(yc));
                for (t, o) in taken.into_iter().zip(outs.iter()) {
                    if let Some(o) = o {
                        self.buffers[*o] = t;
                    }
                }
                continue;
            }
            let Some(o) = step.output() else { continue };
            match direct {
                // A graph output no later step reads is written straight into the
                // caller's buffer (the x4 volume is 8 MB: no copy).
                Some(k) => run_step(step, &self.buffers, outputs[*k], &mut scratch),
                None => {
                    // Taken out of the list (an empty Vec is left: no allocation) so that
                    // the inputs can be borrowed beside it.
                    let mut out = std::mem::take(&mut self.buffers[o]);
                    run_step(step, &self.buffers, &mut out, &mut scratch);
                    self.buffers[o] = out;
                }
            }
        }
        for (k, (dst, &b)) in outputs.iter_mut().zip(&self.plan.outputs).enumerate() {
            if !self.direct.contains(&Some(k)) {
                dst.copy_from_slice(&self.buffers[b]);
            }
        }
        Ok(())
    }
}

/// What a convolution needs besides its buffers.
struct Scratch<'a> {
    packed: &'a mut [f32],
    grid: &'a mut [f32],
    workers: &'a Workers,
}

/// One step (all but the LSTM) from `bufs` into `out`.
fn run_step(step: &Step, bufs: &[Vec<f32>], out: &mut [f32], s: &mut Scratch<'_>) {
    match step {
        Step::Conv { conv, input, .. } => {
            conv.run(&bufs[*input], out, s.packed, s.grid, s.workers);
        }
        Step::Unary { op, input, .. } => match op {
            Unary::Relu => ops::relu(&bufs[*input], out),
            Unary::Sigmoid => ops::sigmoid(&bufs[*input], out),
        },
        Step::Binary { op, a, b, .. } => {
            let a = &bufs[*a];
            let f = match op {
                Binary::Add => |x: f32, y: f32| x + y,
                Binary::Mul => |x: f32, y: f32| x * y,
            };
            match b {
                Operand::Buf(b) => {
                    for ((o, &x), &y) in out.iter_mut().zip(a).zip(&bufs[*b]) {
                        *o = f(x, y);
                    }
                }
                Operand::Const(c) => {
                    for ((o, &x), &y) in out.iter_mut().zip(a).zip(c) {
                        *o = f(x, y);
                    }
                }
                Operand::Scalar(y) => {
                    for (o, &x) in out.iter_mut().zip(a) {
                        *o = f(x, *y);
                    }
                }
            }
        }
        Step::Gemm { gemm, input, .. } => gemm.run(&bufs[*input], out),
        Step::Transpose {
            transpose, input, ..
        } => transpose.run(&bufs[*input], out),
        Step::Gather {
            input,
            outer,
            axis_len,
            inner,
            index,
            ..
        } => {
            let x = &bufs[*input];
            for o in 0..*outer {
                out[o * inner..][..*inner]
                    .copy_from_slice(&x[(o * axis_len + index) * inner..][..*inner]);
            }
        }
        Step::Lstm { .. } => {}
    }
}

/// Per step, the graph output `k` it may write straight into: its buffer is output `k`,
/// no other output and not the input, and no later step reads it.
fn direct_outputs(plan: &Plan) -> Vec<Option<usize>> {
    plan.steps
        .iter()
        .enumerate()
        .map(|(i, step)| {
            let o = step.output()?;
            let mut ks = plan.outputs.iter().enumerate().filter(|(_, &b)| b == o);
            let (k, _) = ks.next()?;
            let later = plan.steps[i + 1..].iter().any(|s| s.reads(o));
            (ks.next().is_none() && o != plan.input && !later).then_some(k)
        })
        .collect()
}

/// A taken-out output buffer, or None where the graph does not use that output.
fn some(v: &mut [f32]) -> Option<&mut [f32]> {
    (!v.is_empty()).then_some(v)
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
