//! One function per ONNX op: each reads its node's inputs from the builder, checks every
//! attribute it does not read is absent, and either folds the node into a constant (shape
//! arithmetic) or adds one step over buffers of known size.

use crate::pb;

use super::shapes::{
    broadcast_dims, broadcast_shape, concat, elements, expand, gather, reshape, squeeze, unsqueeze,
};
use super::{
    buf_input, constant, f32_const, i64_const, with_shape, Attrs, Binary, Builder, Known, Operand,
    Step, Unary,
};
use crate::conv::Conv3d;
use crate::ops::{Gemm, Lstm, Transpose};

type NodeResult = Result<(), String>;

/// The op of `node` (any but Conv, which [`conv`] builds with the Relu it may absorb).
pub(super) fn node(b: &mut Builder, node: &pb::NodeProto) -> NodeResult {
    if !node.domain.is_empty() && node.domain != "ai.onnx" {
        return Err(format!("domain `{}` is not supported", node.domain));
    }
    let a = Attrs(node);
    match node.op_type.as_str() {
        "Constant" => constant_node(b, node),
        "Identity" => identity(b, node),
        "Shape" => shape_of(b, node, &a),
        "Reshape" => reshape_node(b, node, &a),
        "Flatten" => flatten(b, node, &a),
        "Squeeze" => squeeze_node(b, node, &a, squeeze),
        "Unsqueeze" => squeeze_node(b, node, &a, unsqueeze),
        "Concat" => concat_node(b, node, &a),
        "Expand" => expand_node(b, node),
        "Gather" => gather_node(b, node, &a),
        "Relu" => unary(b, node, Unary::Relu),
        "Sigmoid" => unary(b, node, Unary::Sigmoid),
        "Add" => binary(b, node, Binary::Add),
        "Mul" => binary(b, node, Binary::Mul),
        "Gemm" => gemm(b, node, &a),
        "Transpose" => transpose(b, node, &a),
        "LSTM" => lstm(b, node, &a),
        other => Err(format!(
            "op `{other}` is not supported by the native executor (it runs Conv, Relu, \
             Sigmoid, Add, Mul, Gemm, Transpose, Reshape, Flatten, Squeeze, Unsqueeze, \
             Gather, LSTM and shape arithmetic); use the tract backend"
        )),
    }
}

/// Conv, with `relu` (the Relu node that is its only reader) fused into its store.
pub(super) fn conv(
    b: &mut Builder,
    node: &pb::NodeProto,
    relu: Option<&pb::NodeProto>,
) -> NodeResult {
    let (input, in_shape) = match b.get(node, 0)? {
        Known::Buf { buf, shape } => (*buf, shape.clone()),
        _ => return Err("a constant input is not supported".into()),
    };
    let (w_shape, w) = f32_const(b.get(node, 1)?, "weights")?;
    let bias = match b.opt(node, 2)? {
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
    // Optional in ONNX; when given it must be what the weights say (tract refuses a
    // contradiction too).
    let kernel = a.ints("kernel_shape")?;
    if !kernel.is_empty() {
        let from_weights: Vec<i64> = w_shape.iter().skip(2).map(|&d| d as i64).collect();
        if kernel != from_weights {
            return Err(format!(
                "kernel_shape {kernel:?} contradicts the weights' {from_weights:?} \
                 (weights {w_shape:?})"
            ));
        }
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
        b.kernels,
    )?;
    let output = b.out(relu.unwrap_or(node), 0, conv.output_shape())?;
    b.steps.push(Step::Conv {
        conv: Box::new(conv),
        input,
        output,
    });
    Ok(())
}

fn constant_node(b: &mut Builder, node: &pb::NodeProto) -> NodeResult {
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
    b.set(node, 0, v)
}

fn identity(b: &mut Builder, node: &pb::NodeProto) -> NodeResult {
    let v = b.get(node, 0)?.clone();
    b.set(node, 0, v)
}

fn shape_of(b: &mut Builder, node: &pb::NodeProto, a: &Attrs) -> NodeResult {
    a.only(&["start", "end"])?;
    let shape = b.get(node, 0)?.shape().to_vec();
    let r = shape.len() as i64;
    let clamp = |v: i64| (if v < 0 { v + r } else { v }).clamp(0, r) as usize;
    let (s, e) = (clamp(a.int("start", 0)?), clamp(a.int("end", r)?));
    let data: Vec<i64> = shape[s..e.max(s)].iter().map(|&d| d as i64).collect();
    b.set(
        node,
        0,
        Known::I64 {
            shape: vec![data.len()],
            data,
        },
    )
}

fn reshape_node(b: &mut Builder, node: &pb::NodeProto, a: &Attrs) -> NodeResult {
    a.only(&["allowzero"])?;
    let src = b.get(node, 0)?.clone();
    let (_, spec) = i64_const(b.get(node, 1)?, "shape")?;
    let shape = reshape(src.shape(), spec, a.int("allowzero", 0)? != 0)?;
    b.set(node, 0, with_shape(src, shape))
}

fn flatten(b: &mut Builder, node: &pb::NodeProto, a: &Attrs) -> NodeResult {
    a.only(&["axis"])?;
    let src = b.get(node, 0)?.clone();
    let r = src.shape().len() as i64;
    let axis = a.int("axis", 1)?;
    let axis = if axis < 0 { axis + r } else { axis };
    if !(0..=r).contains(&axis) {
        return Err(format!("axis {axis} out of range for rank {r}"));
    }
    let (lo, hi) = src.shape().split_at(axis as usize);
    let shape = vec![lo.iter().product(), hi.iter().product()];
    b.set(node, 0, with_shape(src, shape))
}

/// How Squeeze or Unsqueeze turns an input shape and its axes into the output shape.
type AxesReshape = fn(&[usize], &[i64]) -> Result<Vec<usize>, String>;

/// Squeeze or Unsqueeze (`reshape` says which), axes from the input (opset 13) or the
/// attribute (older).
fn squeeze_node(
    b: &mut Builder,
    node: &pb::NodeProto,
    a: &Attrs,
    reshape: AxesReshape,
) -> NodeResult {
    let src = b.get(node, 0)?.clone();
    let axes: Vec<i64> = match b.opt(node, 1)? {
        Some(k) => i64_const(k, "axes")?.1.to_vec(),
        None => a.ints("axes")?,
    };
    let shape = reshape(src.shape(), &axes)?;
    b.set(node, 0, with_shape(src, shape))
}

fn concat_node(b: &mut Builder, node: &pb::NodeProto, a: &Attrs) -> NodeResult {
    let axis = a.int("axis", 0)?;
    let parts: Vec<Known> = (0..node.input.len())
        .map(|i| b.get(node, i).cloned())
        .collect::<Result<_, _>>()?;
    b.set(node, 0, concat(&parts, axis)?)
}

fn expand_node(b: &mut Builder, node: &pb::NodeProto) -> NodeResult {
    let src = b.get(node, 0)?.clone();
    let (_, spec) = i64_const(b.get(node, 1)?, "shape")?;
    let spec = spec.to_vec();
    let (shape, data) = match &src {
        Known::F32 { shape, data } => (shape, data),
        _ => return Err("only a constant f32 input can be expanded".into()),
    };
    let out = broadcast_shape(shape, &spec)?;
    let data = expand(data, shape, &out);
    b.set(node, 0, Known::F32 { shape: out, data })
}

/// Constant indices into a constant (folded) or into a run-time buffer (one index: a step).
fn gather_node(b: &mut Builder, node: &pb::NodeProto, a: &Attrs) -> NodeResult {
    a.only(&["axis"])?;
    let src = b.get(node, 0)?.clone();
    let (ishape, idx) = i64_const(b.get(node, 1)?, "indices")?;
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
    elements(&out)?;
    let outer: usize = shape[..axis].iter().product();
    let inner: usize = shape[axis + 1..].iter().product();
    match src {
        Known::Buf { buf, .. } => {
            if idx.len() != 1 {
                return Err("a run-time gather must take a single index".into());
            }
            let output = b.out(node, 0, out)?;
            b.steps.push(Step::Gather {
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
            b.set(node, 0, Known::I64 { shape: out, data })
        }
        Known::F32 { data, .. } => {
            let data = gather(&data, outer, len, inner, &idx);
            b.set(node, 0, Known::F32 { shape: out, data })
        }
    }
}

fn unary(b: &mut Builder, node: &pb::NodeProto, op: Unary) -> NodeResult {
    let (input, shape) = buf_input(b.get(node, 0)?)?;
    let output = b.out(node, 0, shape)?;
    b.steps.push(Step::Unary { op, input, output });
    Ok(())
}

/// Add or Mul of a run-time buffer and a buffer of its shape, a scalar, or a constant
/// that broadcasts to its shape.
fn binary(b: &mut Builder, node: &pb::NodeProto, op: Binary) -> NodeResult {
    let (x, y) = (b.get(node, 0)?.clone(), b.get(node, 1)?.clone());
    // Both operands commute: put the run-time buffer first.
    let (x, y) = match (&x, &y) {
        (Known::Buf { .. }, _) => (x, y),
        (_, Known::Buf { .. }) => (y, x),
        _ => return Err("both operands are constants".into()),
    };
    let (a_buf, shape) = buf_input(&x)?;
    let operand = match y {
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
    let output = b.out(node, 0, shape)?;
    b.steps.push(Step::Binary {
        op,
        a: a_buf,
        b: operand,
        output,
    });
    Ok(())
}

fn gemm(b: &mut Builder, node: &pb::NodeProto, a: &Attrs) -> NodeResult {
    a.only(&["alpha", "beta", "transA", "transB"])?;
    if a.int("transA", 0)? != 0 {
        return Err("transA = 1 is not supported".into());
    }
    let (input, shape) = buf_input(b.get(node, 0)?)?;
    let (w_shape, w) = f32_const(b.get(node, 1)?, "B")?;
    let c = match b.opt(node, 2)? {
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
        b.kernels,
    )?;
    let output = b.out(node, 0, vec![gemm.m, gemm.n])?;
    b.steps.push(Step::Gemm {
        gemm: Box::new(gemm),
        input,
        output,
    });
    Ok(())
}

fn transpose(b: &mut Builder, node: &pb::NodeProto, a: &Attrs) -> NodeResult {
    a.only(&["perm"])?;
    let (input, shape) = buf_input(b.get(node, 0)?)?;
    let perm = a.ints("perm")?;
    let perm: Vec<usize> = if perm.is_empty() {
        (0..shape.len()).rev().collect()
    } else {
        perm.iter().map(|&p| p.max(0) as usize).collect()
    };
    let transpose = Transpose::new(&shape, &perm)?;
    let output = b.out(node, 0, transpose.output_shape())?;
    b.steps.push(Step::Transpose {
        transpose: Box::new(transpose),
        input,
        output,
    });
    Ok(())
}

/// A forward LSTM at batch 1 with constant weights and initial state.
fn lstm(b: &mut Builder, node: &pb::NodeProto, a: &Attrs) -> NodeResult {
    a.only(&["hidden_size", "direction", "layout"])?;
    if !matches!(a.string("direction")?.as_deref(), None | Some("forward")) {
        return Err("only direction = forward is supported".into());
    }
    if a.int("layout", 0)? != 0 {
        return Err("only layout = 0 is supported".into());
    }
    if b.opt(node, 4)?.is_some() || b.opt(node, 7)?.is_some() {
        return Err("sequence_lens and peepholes are not supported".into());
    }
    let (input, shape) = buf_input(b.get(node, 0)?)?;
    let (w_shape, w) = f32_const(b.get(node, 1)?, "W")?;
    let (r_shape, r) = f32_const(b.get(node, 2)?, "R")?;
    let optional = |i: usize, what: &str| -> Result<Option<&[f32]>, String> {
        match b.opt(node, i)? {
            Some(k) => Ok(Some(f32_const(k, what)?.1)),
            None => Ok(None),
        }
    };
    let lstm = Lstm::new(
        &shape,
        w_shape,
        w,
        r_shape,
        r,
        optional(3, "B")?,
        optional(5, "initial_h")?,
        optional(6, "initial_c")?,
        a.int("hidden_size", 0)?,
        b.kernels,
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
            outputs[i] = Some(b.out(node, i, s)?);
        }
    }
    b.steps.push(Step::Lstm {
        lstm: Box::new(lstm),
        input,
        outputs,
    });
    Ok(())
}
