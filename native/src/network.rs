//! A planned graph, its buffers and its threads: what a run needs, all made at load.

use crate::error::{self, Error};
use crate::graph::{self, Binary, Operand, Plan, Step, Unary};
use crate::kernels::{Isa, Kernels};
use crate::ops;
use crate::pb;
use crate::workers::Workers;

/// How to load a network.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Options {
    /// Threads for a run, the caller's included (at least 1; 0 is taken as 1).
    pub threads: usize,
    /// The kernels; None: [`Isa::selected`] (the `PVHPOSE_KERNEL` override, else the best
    /// this CPU runs).
    pub kernel: Option<Isa>,
}

/// A tensor as the caller declares it: its name (for messages) and shape.
#[derive(Clone, Copy, Debug)]
pub struct Declared<'a> {
    /// The tensor's name.
    pub name: &'a str,
    /// Its shape (batch 1).
    pub shape: &'a [usize],
}

/// A network run by the native executor. Thread-safety: `Send`, not shared (`run` takes
/// `&mut self`); its worker threads are its own and stop when it is dropped.
pub struct Network {
    plan: Plan,
    buffers: Vec<Vec<f32>>,
    /// Convolution scratch shared by the layers: packed input, tile grid.
    packed: Vec<f32>,
    grid: Vec<f32>,
    workers: Workers,
    /// Per step: the graph output it writes straight into, if any.
    direct: Vec<Option<usize>>,
}

impl std::fmt::Debug for Network {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Network")
            .field("steps", &self.plan.steps.len())
            .field("kernels", &self.plan.kernels.isa())
            .field("workers", &self.workers)
            .finish_non_exhaustive()
    }
}

/// `model`'s graph planned for `input`, its outputs `outputs` (graph output index, declared
/// tensor) in the order a run returns them, on `kernels`.
fn plan_checked(
    model: &pb::ModelProto,
    input: Declared<'_>,
    outputs: &[(usize, Declared<'_>)],
    kernels: &'static Kernels,
) -> Result<Plan, Error> {
    let graph = model.graph.as_ref().ok_or(Error::NoGraph)?;
    let indices: Vec<usize> = outputs.iter().map(|(i, _)| *i).collect();
    // Every size is checked while planning; a panic must still not cross into the
    // caller whatever the file holds: the last line of defence.
    let planned = std::panic::catch_unwind(|| graph::plan(graph, input.shape, &indices, kernels))
        .unwrap_or_else(|p| Err(format!("planning panicked: {}", panic_message(&*p))));
    let plan = planned.map_err(error::graph)?;
    // The plan's sizes must be the declared ones, so that a run never writes a wrong size.
    let sized = |buf: usize, spec: &Declared<'_>, what: &'static str| {
        if plan.buffers[buf] == spec.shape.iter().product::<usize>() {
            Ok(())
        } else {
            Err(Error::Size {
                what,
                name: spec.name.to_owned(),
                computed: plan.buffers[buf],
                declared: spec.shape.to_vec(),
            })
        }
    };
    sized(plan.input, &input, "input")?;
    for (&b, (_, spec)) in plan.outputs.iter().zip(outputs) {
        sized(b, spec, "output")?;
    }
    Ok(plan)
}

/// Multiply-adds of one run of `model` for `input`, computing its graph outputs `outputs`
/// (convolutions, fully connected layers, LSTMs; everything else is a small fraction):
/// what a benchmark divides by its time. Errors as [`Network::new`]'s planning.
pub fn multiply_adds(
    model: &pb::ModelProto,
    input: &[usize],
    outputs: &[usize],
) -> Result<u64, Error> {
    let graph = model.graph.as_ref().ok_or(Error::NoGraph)?;
    // The portable kernels run everywhere; the count does not depend on them.
    let kernels = Kernels::for_isa(Isa::Portable)?;
    let plan = graph::plan(graph, input, outputs, kernels).map_err(error::graph)?;
    Ok(plan.multiply_adds())
}

impl Network {
    /// Plans `model`'s graph for `input` (shapes folded, Relu fused into its Conv, one buffer per
    /// value), checks the sizes it computes against `input` and `outputs` (graph output
    /// index, declared tensor; in the order [`Network::run`] fills them), and makes every
    /// buffer and thread a run needs.
    pub fn new(
        model: &pb::ModelProto,
        input: Declared<'_>,
        outputs: &[(usize, Declared<'_>)],
        options: &Options,
    ) -> Result<Network, Error> {
        let isa = match options.kernel {
            Some(isa) => isa,
            None => Isa::selected().map_err(Clone::clone)?,
        };
        let kernels = Kernels::for_isa(isa)?;
        let plan = plan_checked(model, input, outputs, kernels)?;
        let (mut np, mut ng) = (0, 0);
        for s in &plan.steps {
            if let Step::Conv { conv, .. } = s {
                let (p, g) = conv.scratch();
                np = np.max(p);
                ng = ng.max(g);
            }
        }
        let threads = options.threads.max(1);
        let workers = Workers::new(threads).map_err(|source| Error::Threads { threads, source })?;
        let direct = direct_outputs(&plan);
        Ok(Network {
            direct,
            buffers: plan.buffers.iter().map(|&n| vec![0.0; n]).collect(),
            plan,
            packed: vec![0.0; np],
            grid: vec![0.0; ng],
            workers,
        })
    }

    /// The kernels it runs on.
    pub fn isa(&self) -> Isa {
        self.plan.kernels.isa()
    }

    /// Multiply-adds of one run (see [`multiply_adds`]).
    pub fn multiply_adds(&self) -> u64 {
        self.plan.multiply_adds()
    }

    /// Runs the network once: reads `input`, overwrites every buffer in `outputs` (one per
    /// declared output, in order). Allocates nothing. A wrong number or length of buffers
    /// is an [`Error::Length`], and nothing is written then.
    pub fn run(&mut self, input: &[f32], outputs: &mut [&mut [f32]]) -> Result<(), Error> {
        // Checked without allocating; the messages are made on the error path only.
        let expected = self.plan.buffers[self.plan.input];
        if input.len() != expected {
            return Err(Error::Length {
                what: "input".into(),
                expected,
                got: input.len(),
            });
        }
        if outputs.len() != self.plan.outputs.len() {
            return Err(Error::Outputs {
                expected: self.plan.outputs.len(),
                got: outputs.len(),
            });
        }
        for (k, (o, &b)) in outputs.iter().zip(&self.plan.outputs).enumerate() {
            if o.len() != self.plan.buffers[b] {
                return Err(Error::Length {
                    what: format!("output #{k}"),
                    expected: self.plan.buffers[b],
                    got: o.len(),
                });
            }
        }
        self.compute(input, outputs);
        Ok(())
    }

    /// Threads a run uses, the caller's included.
    pub fn threads(&self) -> usize {
        self.workers.threads()
    }

    fn compute(&mut self, input: &[f32], outputs: &mut [&mut [f32]]) {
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
            kernels: self.plan.kernels,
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
    }
}

/// What a convolution needs besides its buffers.
struct Scratch<'a> {
    packed: &'a mut [f32],
    grid: &'a mut [f32],
    workers: &'a Workers,
    kernels: &'static Kernels,
}

/// One step (all but the LSTM) from `bufs` into `out`.
fn run_step(step: &Step, bufs: &[Vec<f32>], out: &mut [f32], s: &mut Scratch<'_>) {
    match step {
        Step::Conv { conv, input, .. } => {
            conv.run(&bufs[*input], out, s.packed, s.grid, s.workers);
        }
        Step::Unary { op, input, .. } => match op {
            Unary::Relu => ops::relu(&bufs[*input], out),
            Unary::Sigmoid => s.kernels.sigmoid(&bufs[*input], out),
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

/// A panic's message, for the error that replaces a panic caught while planning.
fn panic_message(p: &(dyn std::any::Any + Send)) -> String {
    p.downcast_ref::<&str>()
        .map(|s| (*s).to_owned())
        .or_else(|| p.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "(no message)".to_owned())
}
