//! The shipped networks (`onnx/`) through every set of kernels this CPU runs: each agrees
//! with the portable reference on the whole network, and the multiply-adds counted on the
//! plan are `onnx/train/macs.py`'s (an independent count, from ONNX shape inference).
//! Sets this CPU cannot run are named in the output (`skipped avx512: CPU lacks avx512f`).

use std::path::PathBuf;

use prost::Message as _;
use pvhpose_native::pb;
use pvhpose_native::{multiply_adds, Declared, Isa, Network, Options};

fn model(file: &str) -> pb::ModelProto {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../onnx")
        .join(file);
    let bytes = std::fs::read(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    pb::ModelProto::decode(&bytes[..]).unwrap_or_else(|e| panic!("{file}: {e}"))
}

/// A value's static shape as the exporter wrote it (batch 1 where it is symbolic).
fn shape(v: &pb::ValueInfoProto) -> Vec<usize> {
    use pb::tensor_shape_proto::dimension::Value as Dim;
    use pb::type_proto::Value;
    let Some(Value::TensorType(t)) = v.r#type.as_ref().and_then(|t| t.value.as_ref()) else {
        panic!("{}: not a tensor", v.name)
    };
    t.shape
        .as_ref()
        .map(|s| {
            s.dim
                .iter()
                .map(|d| match d.value {
                    Some(Dim::DimValue(n)) if n > 0 => n as usize,
                    _ => 1,
                })
                .collect()
        })
        .unwrap_or_default()
}

/// Every set this CPU runs; a line for each one skipped.
fn runnable() -> Vec<Isa> {
    Isa::ALL
        .into_iter()
        .filter(|isa| match isa.check() {
            Ok(()) => true,
            Err(why) => {
                // Straight to stderr, past the test harness's capture: a skipped kernel is
                // named in every run's output, not only in a failing one.
                use std::io::Write as _;
                let _ = writeln!(std::io::stderr(), "skipped {isa}: {why}");
                false
            }
        })
        .collect()
}

/// The outputs of one run of `m` on `isa`, for a fixed pseudo-random input.
fn run(m: &pb::ModelProto, isa: Isa) -> Vec<Vec<f32>> {
    let g = m.graph.as_ref().expect("a graph");
    let in_shape = shape(&g.input[0]);
    let out_shapes: Vec<Vec<usize>> = g.output.iter().map(shape).collect();
    let outputs: Vec<(usize, Declared)> = g
        .output
        .iter()
        .zip(&out_shapes)
        .enumerate()
        .map(|(i, (o, s))| {
            (
                i,
                Declared {
                    name: &o.name,
                    shape: s,
                },
            )
        })
        .collect();
    let input = Declared {
        name: &g.input[0].name,
        shape: &in_shape,
    };
    let options = Options {
        threads: 2,
        kernel: Some(isa),
    };
    let mut net = Network::new(m, input, &outputs, &options).expect("loads");
    assert_eq!(net.isa(), isa);
    let n: usize = in_shape.iter().product();
    let x: Vec<f32> = (0..n)
        .map(|i| ((i as f32) * 0.37).sin() * 0.5 + 0.5)
        .collect();
    let mut ys: Vec<Vec<f32>> = out_shapes
        .iter()
        .map(|s| vec![f32::NAN; s.iter().product()])
        .collect();
    let mut refs: Vec<&mut [f32]> = ys.iter_mut().map(|v| v.as_mut_slice()).collect();
    net.run(&x, &mut refs).expect("runs");
    // A wrong buffer is refused, not run.
    assert!(net.run(&x[1..], &mut refs).is_err());
    ys
}

#[test]
fn every_kernel_runs_the_shipped_networks_as_the_portable_one_does() {
    let isas = runnable();
    for file in [
        "pvhpose-x1.onnx",
        "pvhpose-x2.onnx",
        "pvhpose-lstm.onnx",
        "pvhpose-lstm-x1.onnx",
        "pvhpose-lstm-x2.onnx",
        "pvhpose-lstm-x4.onnx",
    ] {
        let m = model(file);
        let want = run(&m, Isa::Portable);
        for &isa in &isas[1..] {
            let got = run(&m, isa);
            for (k, (g, w)) in got.iter().zip(&want).enumerate() {
                let worst = g
                    .iter()
                    .zip(w)
                    .map(|(a, b)| (a - b).abs() / (1.0 + b.abs()))
                    .fold(0.0f32, f32::max);
                assert!(
                    worst <= 1e-4,
                    "{file} output {k}: {isa} differs from portable by {worst}"
                );
            }
            println!("{file}: {isa} agrees with portable");
        }
    }
}

#[test]
fn multiply_adds_are_those_onnx_shape_inference_counts() {
    // onnx/train/macs.py over the shipped graphs (Conv and Gemm; onnx/README.md), and the
    // LSTM's by hand: 5 steps x (512 x (78 + 128) + 512 x (128 + 128)) + its 128 -> 78 Gemm.
    // Each reads the size cue: two Gemms from its one value, 1 -> 512 and 1 -> 78.
    let lstm = 5 * (512 * (78 + 128) + 512 * (128 + 128)) + 128 * 78;
    let cases = [
        ("pvhpose-x1.onnx", 459_515_904u64 + 512 + 78),
        ("pvhpose-x2.onnx", 498_444_288 + 512 + 78),
        ("pvhpose-x4.onnx", 488_712_192 + 512 + 78),
        ("pvhpose-lstm.onnx", lstm),
        ("pvhpose-lstm-x1.onnx", lstm),
        ("pvhpose-lstm-x2.onnx", lstm),
        ("pvhpose-lstm-x4.onnx", lstm),
    ];
    for (file, want) in cases {
        let m = model(file);
        let g = m.graph.as_ref().expect("a graph");
        let outputs: Vec<usize> = (0..g.output.len()).collect();
        let got = multiply_adds(&m, &shape(&g.input[0]), &outputs).expect("plans");
        assert_eq!(got, want, "{file}");
    }
}

#[test]
fn a_graph_it_cannot_run_is_refused_by_name() {
    let mut m = model("pvhpose-lstm.onnx");
    let input = shape(&m.graph.as_ref().expect("a graph").input[0]);
    let node = m
        .graph
        .as_mut()
        .expect("a graph")
        .node
        .iter_mut()
        .find(|n| n.op_type == "Gemm")
        .expect("a Gemm");
    node.op_type = "Softmax".into();
    let err = multiply_adds(&m, &input, &[0]).unwrap_err();
    let msg = err.to_string();
    assert!(
        msg.starts_with("cannot run this graph: node")
            && msg.contains("op `Softmax` is not supported"),
        "{msg}"
    );
    m.graph = None;
    assert_eq!(
        multiply_adds(&m, &[1], &[0]).unwrap_err().to_string(),
        "the model has no graph"
    );
}
