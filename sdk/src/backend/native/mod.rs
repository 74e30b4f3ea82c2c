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
        let plan = graph::plan(graph, info.input().shape(), info.graph_outputs())
            .map_err(|e| backend_error(&origin, format!("cannot run this graph: {e}")))?;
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
        Ok(NativeNetwork {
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
        for step in &mut self.plan.steps {
            let out_of = |s: &Step| match s {
                Step::Conv { output, .. }
                | Step::Unary { output, .. }
                | Step::Binary { output, .. }
                | Step::Gemm { output, .. }
                | Step::Transpose { output, .. }
                | Step::Gather { output, .. } => Some(*output),
                Step::Lstm { .. } => None,
            };
            match out_of(&*step) {
                Some(o) => {
                    // The output is taken out of the list (no allocation: an empty Vec is
                    // left) so that the inputs can be borrowed beside it.
                    let mut out = std::mem::take(&mut self.buffers[o]);
                    let bufs = &self.buffers;
                    match &*step {
                        Step::Conv { conv, input, .. } => conv.run(
                            &bufs[*input],
                            &mut out,
                            &mut self.packed,
                            &mut self.grid,
                            &self.workers,
                        ),
                        Step::Unary { op, input, .. } => match op {
                            Unary::Relu => ops::relu(&bufs[*input], &mut out),
                            Unary::Sigmoid => ops::sigmoid(&bufs[*input], &mut out),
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
                        Step::Gemm { gemm, input, .. } => gemm.run(&bufs[*input], &mut out),
                        Step::Transpose {
                            transpose, input, ..
                        } => transpose.run(&bufs[*input], &mut out),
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
                                out[o * inner..][..*inner].copy_from_slice(
                                    &x[(o * axis_len + index) * inner..][..*inner],
                                );
                            }
                        }
                        Step::Lstm { .. } => {}
                    }
                    self.buffers[o] = out;
                }
                None => {
                    if let Step::Lstm {
                        lstm,
                        input,
                        outputs,
                    } = step
                    {
                        let mut taken: [Vec<f32>; 3] = Default::default();
                        for (t, o) in taken.iter_mut().zip(outputs.iter()) {
                            if let Some(o) = o {
                                *t = std::mem::take(&mut self.buffers[*o]);
                            }
                        }
                        let [y, yh, yc] = &mut taken;
                        lstm.run(&self.buffers[*input], some(y), some(yh), some(yc));
                        for (t, o) in taken.into_iter().zip(outputs.iter()) {
                            if let Some(o) = o {
                                self.buffers[*o] = t;
                            }
                        }
                    }
                }
            }
        }
        for (dst, &b) in outputs.iter_mut().zip(&self.plan.outputs) {
            dst.copy_from_slice(&self.buffers[b]);
        }
        Ok(())
    }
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
