//! Load time: an ONNX graph becomes a fixed list of steps over buffers of known size.
//!
//! Every shape in a pvhpose model is static (batch 1), so everything that depends only on
//! shapes and weights (the `Shape -> Gather -> Concat -> Expand` chains of an exported LSTM,
//! reshapes, flattens) is folded here, once, and a run only computes. Buffers are
//! numbered; a reshape is the same buffer under another shape. An op or attribute outside
//! the set below is refused with its name, so a graph this executor cannot run exactly is
//! never run approximately. The ops themselves are in `nodes.rs`, one function each; the
//! shape arithmetic they fold is in `shapes.rs`.

mod nodes;
mod shapes;

use std::collections::HashMap;

use crate::pb;

use crate::conv::Conv3d;
use crate::kernels::Kernels;
use crate::ops::{Gemm, Lstm, Transpose};

/// What a load-time value is: a constant, or a run-time f32 buffer.
#[derive(Clone, Debug)]
enum Known {
    F32 { shape: Vec<usize>, data: Vec<f32> },
    I64 { shape: Vec<usize>, data: Vec<i64> },
    Buf { buf: usize, shape: Vec<usize> },
}

impl Known {
    fn shape(&self) -> &[usize] {
        match self {
            Known::F32 { shape, .. } | Known::I64 { shape, .. } | Known::Buf { shape, .. } => shape,
        }
    }
}

/// The second operand of an element-wise binary step.
#[derive(Debug)]
pub(crate) enum Operand {
    Buf(usize),
    Scalar(f32),
    Const(Vec<f32>),
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Unary {
    Relu,
    Sigmoid,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Binary {
    Add,
    Mul,
}

/// One step of a run; buffers are indices into the network's buffer list.
#[derive(Debug)]
pub(crate) enum Step {
    Conv {
        conv: Box<Conv3d>,
        input: usize,
        output: usize,
    },
    Unary {
        op: Unary,
        input: usize,
        output: usize,
    },
    Binary {
        op: Binary,
        a: usize,
        b: Operand,
        output: usize,
    },
    Gemm {
        gemm: Box<Gemm>,
        input: usize,
        output: usize,
    },
    Transpose {
        transpose: Box<Transpose>,
        input: usize,
        output: usize,
    },
    /// One index along one axis: `out[o][i] = in[o][index][i]`.
    Gather {
        input: usize,
        output: usize,
        outer: usize,
        axis_len: usize,
        inner: usize,
        index: usize,
    },
    Lstm {
        lstm: Box<Lstm>,
        input: usize,
        outputs: [Option<usize>; 3],
    },
}

impl Step {
    /// The buffer it writes (the LSTM's three: None).
    pub(crate) fn output(&self) -> Option<usize> {
        match self {
            Step::Conv { output, .. }
            | Step::Unary { output, .. }
            | Step::Binary { output, .. }
            | Step::Gemm { output, .. }
            | Step::Transpose { output, .. }
            | Step::Gather { output, .. } => Some(*output),
            Step::Lstm { .. } => None,
        }
    }

    /// Whether it reads buffer `b`.
    pub(crate) fn reads(&self, b: usize) -> bool {
        match self {
            Step::Conv { input, .. }
            | Step::Unary { input, .. }
            | Step::Gemm { input, .. }
            | Step::Transpose { input, .. }
            | Step::Gather { input, .. }
            | Step::Lstm { input, .. } => *input == b,
            Step::Binary { a, b: other, .. } => {
                *a == b || matches!(other, Operand::Buf(x) if *x == b)
            }
        }
    }
}

/// The translated graph: buffer sizes, the input buffer, the steps, the output buffers.
#[derive(Debug)]
pub(crate) struct Plan {
    pub buffers: Vec<usize>,
    pub input: usize,
    pub steps: Vec<Step>,
    pub outputs: Vec<usize>,
    /// The kernels every step runs on.
    pub kernels: &'static Kernels,
}

impl Plan {
    /// Multiply-adds of one run: the convolutions', fully connected layers' and LSTMs'
    /// (everything else is a small fraction: activations, shuffles, sums).
    pub(crate) fn multiply_adds(&self) -> u64 {
        self.steps
            .iter()
            .map(|s| match s {
                Step::Conv { conv, .. } => conv.multiply_adds(),
                Step::Gemm { gemm, .. } => gemm.multiply_adds(),
                Step::Lstm { lstm, .. } => lstm.multiply_adds(),
                _ => 0,
            })
            .sum()
    }
}

/// Translates `graph` for an input of `input_shape` (the validated metadata's) into steps.
/// `outputs` are indices into `graph.output`, in the order the network returns them.
pub(crate) fn plan(
    graph: &pb::GraphProto,
    input_shape: &[usize],
    outputs: &[usize],
    kernels: &'static Kernels,
) -> Result<Plan, String> {
    let mut b = Builder {
        kernels,
        values: HashMap::new(),
        readers: HashMap::new(),
        buffers: Vec::new(),
        steps: Vec::new(),
    };
    for init in &graph.initializer {
        let v = constant(init).map_err(|e| format!("initializer `{}`: {e}", init.name))?;
        b.values.insert(init.name.clone(), v);
    }
    let inputs: Vec<&pb::ValueInfoProto> = graph
        .input
        .iter()
        .filter(|i| !b.values.contains_key(&i.name))
        .collect();
    if inputs.len() != 1 {
        return Err(format!(
            "the graph has {} run-time inputs; expected exactly one",
            inputs.len()
        ));
    }
    let input = b.buffer(input_shape)?;
    b.values.insert(
        inputs[0].name.clone(),
        Known::Buf {
            buf: input,
            shape: input_shape.to_vec(),
        },
    );
    // How many nodes read each value: a Relu may be fused into the Conv it alone reads.
    for node in &graph.node {
        for i in node.input.iter().filter(|i| !i.is_empty()) {
            *b.readers.entry(i.clone()).or_default() += 1;
        }
    }
    for o in &graph.output {
        *b.readers.entry(o.name.clone()).or_default() += 1;
    }
    // Relu nodes by the value they read.
    let relus: HashMap<&str, usize> = graph
        .node
        .iter()
        .enumerate()
        .filter(|(_, n)| n.op_type == "Relu" && n.input.len() == 1)
        .map(|(i, n)| (n.input[0].as_str(), i))
        .collect();
    let mut fused = vec![false; graph.node.len()];
    for (k, node) in graph.node.iter().enumerate() {
        if fused[k] {
            continue;
        }
        let what = || format!("node `{}` ({})", node.name, node.op_type);
        if node.op_type == "Conv" {
            // Conv then a Relu that is its only reader: one step, the Relu in the store.
            let relu = node
                .output
                .first()
                .filter(|o| b.readers.get(*o) == Some(&1))
                .and_then(|o| relus.get(o.as_str()).copied())
                .filter(|&r| r > k);
            nodes::conv(&mut b, node, relu.map(|r| &graph.node[r]))
                .map_err(|e| format!("{}: {e}", what()))?;
            if let Some(r) = relu {
                fused[r] = true;
            }
            continue;
        }
        nodes::node(&mut b, node).map_err(|e| format!("{}: {e}", what()))?;
    }
    let mut outs = Vec::with_capacity(outputs.len());
    for &g in outputs {
        let name = &graph
            .output
            .get(g)
            .ok_or_else(|| format!("graph output #{g} does not exist"))?
            .name;
        match b.values.get(name) {
            Some(Known::Buf { buf, .. }) => outs.push(*buf),
            Some(_) => return Err(format!("graph output `{name}` is a constant")),
            None => return Err(format!("graph output `{name}` is never computed")),
        }
    }
    Ok(Plan {
        buffers: b.buffers,
        input,
        steps: b.steps,
        outputs: outs,
        kernels,
    })
}

/// The graph translated so far: every value by name, the buffers and steps made.
struct Builder {
    kernels: &'static Kernels,
    values: HashMap<String, Known>,
    readers: HashMap<String, usize>,
    buffers: Vec<usize>,
    steps: Vec<Step>,
}

impl Builder {
    fn buffer(&mut self, shape: &[usize]) -> Result<usize, String> {
        self.buffers.push(shapes::elements(shape)?);
        Ok(self.buffers.len() - 1)
    }

    fn get(&self, node: &pb::NodeProto, i: usize) -> Result<&Known, String> {
        let name = node
            .input
            .get(i)
            .filter(|n| !n.is_empty())
            .ok_or_else(|| format!("input #{i} is missing"))?;
        self.values
            .get(name)
            .ok_or_else(|| format!("input `{name}` is not computed before it is read"))
    }

    fn opt(&self, node: &pb::NodeProto, i: usize) -> Result<Option<&Known>, String> {
        match node.input.get(i) {
            Some(n) if !n.is_empty() => self.get(node, i).map(Some),
            _ => Ok(None),
        }
    }

    fn set(&mut self, node: &pb::NodeProto, i: usize, v: Known) -> Result<(), String> {
        let name = node
            .output
            .get(i)
            .ok_or_else(|| format!("output #{i} is missing"))?;
        self.values.insert(name.clone(), v);
        Ok(())
    }

    /// A new run-time buffer of `shape` as the node's output `i`.
    fn out(&mut self, node: &pb::NodeProto, i: usize, shape: Vec<usize>) -> Result<usize, String> {
        let buf = self.buffer(&shape)?;
        self.set(node, i, Known::Buf { buf, shape })?;
        Ok(buf)
    }
}

fn with_shape(v: Known, shape: Vec<usize>) -> Known {
    match v {
        Known::F32 { data, .. } => Known::F32 { shape, data },
        Known::I64 { data, .. } => Known::I64 { shape, data },
        Known::Buf { buf, .. } => Known::Buf { buf, shape },
    }
}

fn buf_input(k: &Known) -> Result<(usize, Vec<usize>), String> {
    match k {
        Known::Buf { buf, shape } => Ok((*buf, shape.clone())),
        _ => Err("a constant input is not supported here".into()),
    }
}

fn f32_const<'a>(k: &'a Known, what: &str) -> Result<(&'a [usize], &'a [f32]), String> {
    match k {
        Known::F32 { shape, data } => Ok((shape, data)),
        _ => Err(format!("{what} must be a constant f32 tensor")),
    }
}

fn i64_const<'a>(k: &'a Known, what: &str) -> Result<(&'a [usize], &'a [i64]), String> {
    match k {
        Known::I64 { shape, data } => Ok((shape, data)),
        _ => Err(format!(
            "{what} must be a constant int64 tensor (all shapes are fixed at load)"
        )),
    }
}

/// A TensorProto as a constant (f32 or i64, data inline).
fn constant(t: &pb::TensorProto) -> Result<Known, String> {
    use pb::tensor_proto::DataType;
    let shape: Vec<usize> = t
        .dims
        .iter()
        .map(|&d| usize::try_from(d).map_err(|_| format!("negative dimension {d}")))
        .collect::<Result<_, _>>()?;
    let n: usize = shapes::elements(&shape)?;
    let raw = |size: usize| -> Result<Option<&[u8]>, String> {
        if t.raw_data.is_empty() {
            return Ok(None);
        }
        if t.raw_data.len() != n * size {
            return Err(format!(
                "{} bytes of raw data for {n} values of {size} bytes",
                t.raw_data.len()
            ));
        }
        Ok(Some(&t.raw_data))
    };
    let v = if t.data_type == DataType::Float as i32 {
        let data: Vec<f32> = match raw(4)? {
            Some(r) => r
                .chunks_exact(4)
                .map(|c| f32::from_le_bytes([c[0], c[1], c[2], c[3]]))
                .collect(),
            None => t.float_data.clone(),
        };
        Known::F32 { shape, data }
    } else if t.data_type == DataType::Int64 as i32 {
        let data: Vec<i64> = match raw(8)? {
            Some(r) => r
                .chunks_exact(8)
                .map(|c| i64::from_le_bytes([c[0], c[1], c[2], c[3], c[4], c[5], c[6], c[7]]))
                .collect(),
            None => t.int64_data.clone(),
        };
        Known::I64 { shape, data }
    } else {
        return Err(format!(
            "element type {} is not supported (f32 and int64 are)",
            t.data_type
        ));
    };
    let len = match &v {
        Known::F32 { data, .. } => data.len(),
        Known::I64 { data, .. } => data.len(),
        Known::Buf { .. } => 0,
    };
    if len != n {
        return Err(format!(
            "{len} values for shape {shape:?} ({n} expected); external data is not supported",
            shape = v.shape()
        ));
    }
    Ok(v)
}

/// The attributes of one node.
struct Attrs<'a>(&'a pb::NodeProto);

impl Attrs<'_> {
    fn find(&self, name: &str) -> Option<&pb::AttributeProto> {
        self.0.attribute.iter().find(|a| a.name == name)
    }

    /// Refuses any attribute not in `known`: one we do not read could change the result.
    fn only(&self, known: &[&str]) -> Result<(), String> {
        match self
            .0
            .attribute
            .iter()
            .find(|a| !known.contains(&a.name.as_str()))
        {
            Some(a) => Err(format!("attribute `{}` is not supported", a.name)),
            None => Ok(()),
        }
    }

    fn int(&self, name: &str, default: i64) -> Result<i64, String> {
        Ok(self.find(name).map_or(default, |a| a.i))
    }

    fn float(&self, name: &str, default: f32) -> Result<f32, String> {
        Ok(self.find(name).map_or(default, |a| a.f))
    }

    fn ints(&self, name: &str) -> Result<Vec<i64>, String> {
        Ok(self.find(name).map_or_else(Vec::new, |a| a.ints.clone()))
    }

    fn string(&self, name: &str) -> Result<Option<String>, String> {
        self.find(name)
            .map(|a| {
                String::from_utf8(a.s.clone())
                    .map_err(|_| format!("attribute `{name}` is not UTF-8"))
            })
            .transpose()
    }
}
