//! Load time: an ONNX graph becomes a fixed list of steps over buffers of known size.
//!
//! Every shape in a pvhpose model is static (batch 1), so everything that depends only on
//! shapes and weights (the `Shape -> Gather -> Concat -> Expand` chains of an exported LSTM,
//! reshapes, flattens) is folded here, once, and a run only computes. Buffers are
//! numbered; a reshape is the same buffer under another shape. An op or attribute outside
//! the set below is refused with its name, so a graph this executor cannot run exactly is
//! never run approximately.

use std::collections::HashMap;

use tract_onnx::pb;

use super::conv::Conv3d;
use super::ops::{Gemm, Lstm, Transpose};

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
pub(super) enum Operand {
    Buf(usize),
    Scalar(f32),
    Const(Vec<f32>),
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum Unary {
    Relu,
    Sigmoid,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum Binary {
    Add,
    Mul,
}

/// One step of a run; buffers are indices into the network's buffer list.
#[derive(Debug)]
pub(super) enum Step {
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
    pub(super) fn output(&self) -> Option<usize> {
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
    pub(super) fn reads(&self, b: usize) -> bool {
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
pub(super) struct Plan {
    pub buffers: Vec<usize>,
    pub input: usize,
    pub steps: Vec<Step>,
    pub outputs: Vec<usize>,
}

/// Translates `graph` for an input of `input_shape` (the validated metadata's) into steps.
/// `outputs` are indices into `graph.output`, in the order the network returns them.
pub(super) fn plan(
    graph: &pb::GraphProto,
    input_shape: &[usize],
    outputs: &[usize],
) -> Result<Plan, String> {
    let mut b = Builder::default();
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
    let input = b.buffer(input_shape);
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
            b.conv(node, relu.map(|r| &graph.node[r]))
                .map_err(|e| format!("{}: {e}", what()))?;
            if let Some(r) = relu {
                fused[r] = true;
            }
            continue;
        }
        b.node(node).map_err(|e| format!("{}: {e}", what()))?;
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
    })
}

#[derive(Default)]
struct Builder {
    values: HashMap<String, Known>,
    readers: HashMap<String, usize>,
    buffers: Vec<usize>,
    steps: Vec<Step>,
}

impl Builder {
    fn buffer(&mut self, shape: &[usize]) -> usize {
        self.buffers.push(shape.iter().product());
        self.buffers.len() - 1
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
        let buf = self.buffer(&shape);
        self.set(node, i, Known::Buf { buf, shape })?;
        Ok(buf)
    }

    fn conv(&mut self, node: &pb::NodeProto, relu: Option<&pb::NodeProto>) -> Result<(), String> {
        let (input, in_shape) = match self.get(node, 0)? {
            Known::Buf { buf, shape } => (*buf, shape.clone()),
            _ => return Err("a constant input is not supported".into()),
        };
        let (w_shape, w) = f32_const(self.get(node, 1)?, "weights")?;
        let bias = match self.opt(node, 2)? {
            Some(k) => Some(f32_const(k, "bias")?.1.to_vec()),
            None => None,
        };
        let a = Attrs(node);
        a.only(&[
            "kernel_shape",
            "pads",
            "strides",
            "dilations",
            "group",
            "auto_pad",
        ])?;
        if a.int("group", 1)? != 1 {
            return Err("grouped convolution is not supported (group must be 1)".into());
        }
        if a.ints("dilations")?.iter().any(|&d| d != 1) {
            return Err("dilation other than 1 is not supported".into());
        }
        if !matches!(a.string("auto_pad")?.as_deref(), None | Some("NOTSET")) {
            return Err("auto_pad is not supported; export with explicit pads".into());
        }
        let strides = a.ints("strides")?;
        let pads = a.ints("pads")?;
        let conv = Conv3d::new(
            &in_shape,
            w_shape,
            w,
            bias.as_deref(),
            &strides,
            &pads,
            relu.is_some(),
        )?;
        let out_shape = conv.output_shape();
        let output = self.buffer(&out_shape);
        let name = relu.map_or(node, |r| r);
        self.set(
            name,
            0,
            Known::Buf {
                buf: output,
                shape: out_shape,
            },
        )?;
        self.steps.push(Step::Conv {
            conv: Box::new(conv),
            input,
            output,
        });
        Ok(())
    }

    fn node(&mut self, node: &pb::NodeProto) -> Result<(), String> {
        let a = Attrs(node);
        if !node.domain.is_empty() && node.domain != "ai.onnx" {
            return Err(format!("domain `{}` is not supported", node.domain));
        }
        match node.op_type.as_str() {
            "Constant" => {
                let v = match node.attribute.first() {
                    Some(at) if node.attribute.len() == 1 => match at.name.as_str() {
                        "value" => constant(at.t.as_ref().ok_or("`value` holds no tensor")?)?,
                        "value_float" => Known::F32 {
                            shape: vec![],
                            data: vec![at.f],
                        },
                        "value_floats" => Known::F32 {
                            shape: vec![at.floats.len()],
                            data: at.floats.clone(),
                        },
                        "value_int" => Known::I64 {
                            shape: vec![],
                            data: vec![at.i],
                        },
                        "value_ints" => Known::I64 {
                            shape: vec![at.ints.len()],
                            data: at.ints.clone(),
                        },
                        other => return Err(format!("attribute `{other}` is not supported")),
                    },
                    _ => return Err("expected exactly one value attribute".into()),
                };
                self.set(node, 0, v)
            }
            "Identity" => {
                let v = self.get(node, 0)?.clone();
                self.set(node, 0, v)
            }
            "Shape" => {
                a.only(&["start", "end"])?;
                let shape = self.get(node, 0)?.shape().to_vec();
                let r = shape.len() as i64;
                let clamp = |v: i64| (if v < 0 { v + r } else { v }).clamp(0, r) as usize;
                let (s, e) = (clamp(a.int("start", 0)?), clamp(a.int("end", r)?));
                let data: Vec<i64> = shape[s..e.max(s)].iter().map(|&d| d as i64).collect();
                self.set(
                    node,
                    0,
                    Known::I64 {
                        shape: vec![data.len()],
                        data,
                    },
                )
            }
            "Reshape" => {
                a.only(&["allowzero"])?;
                let src = self.get(node, 0)?.clone();
                let (_, spec) = i64_const(self.get(node, 1)?, "shape")?;
                let shape = reshape(src.shape(), spec, a.int("allowzero", 0)? != 0)?;
                self.set(node, 0, with_shape(src, shape))
            }
            "Flatten" => {
                a.only(&["axis"])?;
                let src = self.get(node, 0)?.clone();
                let r = src.shape().len() as i64;
                let axis = a.int("axis", 1)?;
                let axis = if axis < 0 { axis + r } else { axis };
                if !(0..=r).contains(&axis) {
                    return Err(format!("axis {axis} out of range for rank {r}"));
                }
                let (lo, hi) = src.shape().split_at(axis as usize);
                let shape = vec![lo.iter().product(), hi.iter().product()];
                self.set(node, 0, with_shape(src, shape))
            }
            "Squeeze" | "Unsqueeze" => {
                let src = self.get(node, 0)?.clone();
                let axes: Vec<i64> = match self.opt(node, 1)? {
                    Some(k) => i64_const(k, "axes")?.1.to_vec(),
                    None => a.ints("axes")?,
                };
                let shape = if node.op_type == "Squeeze" {
                    squeeze(src.shape(), &axes)?
                } else {
                    unsqueeze(src.shape(), &axes)?
                };
                self.set(node, 0, with_shape(src, shape))
            }
            "Concat" => {
                let axis = a.int("axis", 0)?;
                let parts: Vec<Known> = (0..node.input.len())
                    .map(|i| self.get(node, i).cloned())
                    .collect::<Result<_, _>>()?;
                self.set(node, 0, concat(&parts, axis)?)
            }
            "Expand" => {
                let src = self.get(node, 0)?.clone();
                let (_, spec) = i64_const(self.get(node, 1)?, "shape")?;
                let spec = spec.to_vec();
                let (shape, data) = match &src {
                    Known::F32 { shape, data } => (shape, data),
                    _ => return Err("only a constant f32 input can be expanded".into()),
                };
                let out = broadcast_shape(shape, &spec)?;
                let data = expand(data, shape, &out);
                self.set(node, 0, Known::F32 { shape: out, data })
            }
            "Gather" => {
                a.only(&["axis"])?;
                let src = self.get(node, 0)?.clone();
                let (ishape, idx) = i64_const(self.get(node, 1)?, "indices")?;
                let (ishape, idx) = (ishape.to_vec(), idx.to_vec());
                let shape = src.shape().to_vec();
                let r = shape.len() as i64;
                let axis = a.int("axis", 0)?;
                let axis = if axis < 0 { axis + r } else { axis };
                if !(0..r).contains(&axis) {
                    return Err(format!("axis {axis} out of range for rank {r}"));
                }
                let axis = axis as usize;
                let len = shape[axis];
                let idx: Vec<usize> = idx
                    .iter()
                    .map(|&i| {
                        let j = if i < 0 { i + len as i64 } else { i };
                        if (0..len as i64).contains(&j) {
                            Ok(j as usize)
                        } else {
                            Err(format!("index {i} out of range for a dimension of {len}"))
                        }
                    })
                    .collect::<Result<_, _>>()?;
                let mut out: Vec<usize> = shape[..axis].to_vec();
                out.extend_from_slice(&ishape);
                out.extend_from_slice(&shape[axis + 1..]);
                let outer: usize = shape[..axis].iter().product();
                let inner: usize = shape[axis + 1..].iter().product();
                match src {
                    Known::Buf { buf, .. } => {
                        if idx.len() != 1 {
                            return Err("a run-time gather must take a single index".into());
                        }
                        let output = self.out(node, 0, out)?;
                        self.steps.push(Step::Gather {
                            input: buf,
                            output,
                            outer,
                            axis_len: len,
                            inner,
                            index: idx[0],
                        });
                        Ok(())
                    }
                    Known::I64 { data, .. } => {
                        let data = gather(&data, outer, len, inner, &idx);
                        self.set(node, 0, Known::I64 { shape: out, data })
                    }
                    Known::F32 { data, .. } => {
                        let data = gather(&data, outer, len, inner, &idx);
                        self.set(node, 0, Known::F32 { shape: out, data })
                    }
                }
            }
            "Relu" | "Sigmoid" => {
                let (input, shape) = buf_input(self.get(node, 0)?)?;
                let op = if node.op_type == "Relu" {
                    Unary::Relu
                } else {
                    Unary::Sigmoid
                };
                let output = self.out(node, 0, shape)?;
                self.steps.push(Step::Unary { op, input, output });
                Ok(())
            }
            "Add" | "Mul" => {
                let op = if node.op_type == "Add" {
                    Binary::Add
                } else {
                    Binary::Mul
                };
                let (x, y) = (self.get(node, 0)?.clone(), self.get(node, 1)?.clone());
                // Both operands commute: put the run-time buffer first.
                let (x, y) = match (&x, &y) {
                    (Known::Buf { .. }, _) => (x, y),
                    (_, Known::Buf { .. }) => (y, x),
                    _ => return Err("both operands are constants".into()),
                };
                let (a_buf, shape) = buf_input(&x)?;
                let b = match y {
                    Known::Buf { buf, shape: s } if s == shape => Operand::Buf(buf),
                    Known::F32 { data, .. } if data.len() == 1 => Operand::Scalar(data[0]),
                    Known::F32 { data, shape: s }
                        if broadcast_dims(&s, &shape).ok().as_deref() == Some(&shape[..]) =>
                    {
                        Operand::Const(expand(&data, &s, &shape))
                    }
                    other => {
                        return Err(format!(
                            "operand shapes {:?} and {:?}: only equal shapes or a constant broadcast to the first are supported",
                            shape,
                            other.shape()
                        ))
                    }
                };
                let output = self.out(node, 0, shape)?;
                self.steps.push(Step::Binary {
                    op,
                    a: a_buf,
                    b,
                    output,
                });
                Ok(())
            }
            "Gemm" => {
                a.only(&["alpha", "beta", "transA", "transB"])?;
                if a.int("transA", 0)? != 0 {
                    return Err("transA = 1 is not supported".into());
                }
                let (input, shape) = buf_input(self.get(node, 0)?)?;
                let (w_shape, w) = f32_const(self.get(node, 1)?, "B")?;
                let c = match self.opt(node, 2)? {
                    Some(k) => Some(f32_const(k, "C")?.1.to_vec()),
                    None => None,
                };
                let gemm = Gemm::new(
                    &shape,
                    w_shape,
                    w,
                    c,
                    a.float("alpha", 1.0)?,
                    a.float("beta", 1.0)?,
                    a.int("transB", 0)? != 0,
                )?;
                let output = self.out(node, 0, vec![gemm.m, gemm.n])?;
                self.steps.push(Step::Gemm {
                    gemm: Box::new(gemm),
                    input,
                    output,
                });
                Ok(())
            }
            "Transpose" => {
                a.only(&["perm"])?;
                let (input, shape) = buf_input(self.get(node, 0)?)?;
                let perm = a.ints("perm")?;
                let perm: Vec<usize> = if perm.is_empty() {
                    (0..shape.len()).rev().collect()
                } else {
                    perm.iter().map(|&p| p.max(0) as usize).collect()
                };
                let transpose = Transpose::new(&shape, &perm)?;
                let output = self.out(node, 0, transpose.output_shape())?;
                self.steps.push(Step::Transpose {
                    transpose: Box::new(transpose),
                    input,
                    output,
                });
                Ok(())
            }
            "LSTM" => {
                a.only(&["hidden_size", "direction", "layout"])?;
                if !matches!(a.string("direction")?.as_deref(), None | Some("forward")) {
                    return Err("only direction = forward is supported".into());
                }
                if a.int("layout", 0)? != 0 {
                    return Err("only layout = 0 is supported".into());
                }
                if self.opt(node, 4)?.is_some() || self.opt(node, 7)?.is_some() {
                    return Err("sequence_lens and peepholes are not supported".into());
                }
                let (input, shape) = buf_input(self.get(node, 0)?)?;
                let (w_shape, w) = f32_const(self.get(node, 1)?, "W")?;
                let (r_shape, r) = f32_const(self.get(node, 2)?, "R")?;
                let bias = match self.opt(node, 3)? {
                    Some(k) => Some(f32_const(k, "B")?.1),
                    None => None,
                };
                let h0 = match self.opt(node, 5)? {
                    Some(k) => Some(f32_const(k, "initial_h")?.1),
                    None => None,
                };
                let c0 = match self.opt(node, 6)? {
                    Some(k) => Some(f32_const(k, "initial_c")?.1),
                    None => None,
                };
                let lstm = Lstm::new(
                    &shape,
                    w_shape,
                    w,
                    r_shape,
                    r,
                    bias,
                    h0,
                    c0,
                    a.int("hidden_size", 0)?,
                )?;
                let (seq, hidden) = (lstm.seq, lstm.hidden);
                let shapes = [
                    vec![seq, 1, 1, hidden],
                    vec![1, 1, hidden],
                    vec![1, 1, hidden],
                ];
                let mut outputs = [None; 3];
                for (i, s) in shapes.into_iter().enumerate() {
                    if node.output.get(i).is_some_and(|o| !o.is_empty()) {
                        outputs[i] = Some(self.out(node, i, s)?);
                    }
                }
                self.steps.push(Step::Lstm {
                    lstm: Box::new(lstm),
                    input,
                    outputs,
                });
                Ok(())
            }
            other => Err(format!(
                "op `{other}` is not supported by the native executor (it runs Conv, Relu, \
                 Sigmoid, Add, Mul, Gemm, Transpose, Reshape, Flatten, Squeeze, Unsqueeze, \
                 Gather, LSTM and shape arithmetic); use the tract backend"
            )),
        }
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
    let n: usize = shape.iter().product();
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

fn reshape(src: &[usize], spec: &[i64], allowzero: bool) -> Result<Vec<usize>, String> {
    let n: usize = src.iter().product();
    let mut out = Vec::with_capacity(spec.len());
    let mut infer = None;
    for (i, &d) in spec.iter().enumerate() {
        match d {
            -1 if infer.is_none() => {
                infer = Some(i);
                out.push(1);
            }
            0 if !allowzero => out
                .push(*src.get(i).ok_or_else(|| {
                    format!("0 at position {i} copies a dimension {src:?} lacks")
                })?),
            d if d >= 0 => out.push(d as usize),
            d => return Err(format!("reshape to {spec:?}: bad dimension {d}")),
        }
    }
    let known: usize = out.iter().product();
    if let Some(i) = infer {
        if known == 0 || !n.is_multiple_of(known) {
            return Err(format!("cannot reshape {src:?} to {spec:?}"));
        }
        out[i] = n / known;
    }
    if out.iter().product::<usize>() != n {
        return Err(format!("cannot reshape {src:?} ({n} values) to {spec:?}"));
    }
    Ok(out)
}

fn norm_axes(axes: &[i64], rank: usize) -> Result<Vec<usize>, String> {
    axes.iter()
        .map(|&a| {
            let b = if a < 0 { a + rank as i64 } else { a };
            if (0..rank as i64).contains(&b) {
                Ok(b as usize)
            } else {
                Err(format!("axis {a} out of range for rank {rank}"))
            }
        })
        .collect()
}

fn squeeze(shape: &[usize], axes: &[i64]) -> Result<Vec<usize>, String> {
    let axes = if axes.is_empty() {
        (0..shape.len()).filter(|&i| shape[i] == 1).collect()
    } else {
        norm_axes(axes, shape.len())?
    };
    if let Some(&a) = axes.iter().find(|&&a| shape[a] != 1) {
        return Err(format!("cannot squeeze axis {a} of {shape:?}"));
    }
    Ok((0..shape.len())
        .filter(|i| !axes.contains(i))
        .map(|i| shape[i])
        .collect())
}

fn unsqueeze(shape: &[usize], axes: &[i64]) -> Result<Vec<usize>, String> {
    let rank = shape.len() + axes.len();
    let axes = norm_axes(axes, rank)?;
    let mut src = shape.iter();
    (0..rank)
        .map(|i| {
            if axes.contains(&i) {
                Ok(1)
            } else {
                src.next().copied().ok_or_else(|| "bad axes".to_owned())
            }
        })
        .collect()
}

fn concat(parts: &[Known], axis: i64) -> Result<Known, String> {
    // Only what shape arithmetic needs: 1-D int64 (or f32) constants.
    let mut ints = Vec::new();
    let mut floats = Vec::new();
    for p in parts {
        match p {
            Known::I64 { shape, data } if shape.len() == 1 => ints.extend_from_slice(data),
            Known::F32 { shape, data } if shape.len() == 1 => floats.extend_from_slice(data),
            _ => {
                return Err(format!(
                    "only 1-D constants can be concatenated (axis {axis}); got {:?}",
                    p.shape()
                ))
            }
        }
    }
    match (ints.is_empty(), floats.is_empty()) {
        (false, true) => Ok(Known::I64 {
            shape: vec![ints.len()],
            data: ints,
        }),
        (true, _) => Ok(Known::F32 {
            shape: vec![floats.len()],
            data: floats,
        }),
        _ => Err("mixed element types".into()),
    }
}

/// Numpy broadcasting of two shapes.
fn broadcast_shape(a: &[usize], b: &[i64]) -> Result<Vec<usize>, String> {
    broadcast_dims(a, &b.iter().map(|&d| d.max(0) as usize).collect::<Vec<_>>())
}

fn broadcast_dims(a: &[usize], b: &[usize]) -> Result<Vec<usize>, String> {
    let r = a.len().max(b.len());
    (0..r)
        .map(|i| {
            let x = if i + a.len() >= r {
                a[i + a.len() - r]
            } else {
                1
            };
            let y = if i + b.len() >= r {
                b[i + b.len() - r]
            } else {
                1
            };
            match (x, y) {
                (x, y) if x == y => Ok(x),
                (1, y) => Ok(y),
                (x, 1) => Ok(x),
                _ => Err(format!("shapes {a:?} and {b:?} do not broadcast")),
            }
        })
        .collect()
}

/// `data` of `shape` broadcast to `out` (small constants only).
fn expand(data: &[f32], shape: &[usize], out: &[usize]) -> Vec<f32> {
    let r = out.len();
    let pad = r - shape.len();
    let dims: Vec<usize> = (0..r)
        .map(|i| if i < pad { 1 } else { shape[i - pad] })
        .collect();
    let mut strides = vec![0usize; r];
    let mut s = 1;
    for i in (0..r).rev() {
        strides[i] = if dims[i] == 1 { 0 } else { s };
        s *= dims[i];
    }
    let n: usize = out.iter().product();
    let mut v = Vec::with_capacity(n);
    let mut idx = vec![0usize; r];
    for _ in 0..n {
        v.push(data[idx.iter().zip(&strides).map(|(i, s)| i * s).sum::<usize>()]);
        for d in (0..r).rev() {
            idx[d] += 1;
            if idx[d] < out[d] {
                break;
            }
            idx[d] = 0;
        }
    }
    v
}

fn gather<T: Copy>(data: &[T], outer: usize, len: usize, inner: usize, idx: &[usize]) -> Vec<T> {
    let mut v = Vec::with_capacity(outer * idx.len() * inner);
    for o in 0..outer {
        for &i in idx {
            let s = (o * len + i) * inner;
            v.extend_from_slice(&data[s..s + inner]);
        }
    }
    v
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reshape_infers_and_copies() {
        assert_eq!(
            reshape(&[1, 32, 4, 4, 4], &[1, -1], false).unwrap(),
            vec![1, 2048]
        );
        assert_eq!(reshape(&[2, 3, 4], &[0, 12], false).unwrap(), vec![2, 12]);
        assert!(reshape(&[2, 3], &[4, -1], false).is_err());
        assert!(reshape(&[2, 3], &[-1, -1], false).is_err());
    }

    #[test]
    fn squeeze_unsqueeze_broadcast_expand() {
        assert_eq!(squeeze(&[5, 1, 1, 128], &[1]).unwrap(), vec![5, 1, 128]);
        assert!(squeeze(&[5, 2], &[1]).is_err());
        assert_eq!(unsqueeze(&[3], &[0]).unwrap(), vec![1, 3]);
        assert_eq!(broadcast_dims(&[1, 1, 3], &[2, 1]).unwrap(), vec![1, 2, 3]);
        assert!(broadcast_dims(&[2], &[3]).is_err());
        assert_eq!(
            expand(&[1.0, 2.0], &[2, 1], &[2, 3]),
            vec![1.0, 1.0, 1.0, 2.0, 2.0, 2.0]
        );
        assert_eq!(gather(&[1, 2, 3, 4, 5, 6], 2, 3, 1, &[2]), vec![3, 6]);
    }
}
