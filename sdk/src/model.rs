//! What a network file says about itself, read and checked before any backend sees it.
//!
//! pvhpose's ONNX files are self-describing: `onnx/train/export.py` (autoencoders) and
//! `onnx/train/lstm.py` (the temporal model) write `metadata_props` with keys `pvhpose.*`.
//! [`ModelInfo`] parses them and checks them against themselves (grid sizes against the
//! declared scale, the joint list against [`crate::skeleton::JOINTS`]) and against the graph
//! (input and output names, shapes and element types), so that a backend only ever loads a
//! model whose tensors it can size from the metadata alone, and so that the engine can ask
//! for the model it needs ([`ModelInfo::expect_autoencoder`], [`ModelInfo::expect_lstm`])
//! and get an error that names both sides when it is the wrong one.
//!
//! The protobuf is decoded with prost into `pvhpose_native::pb` (ONNX's messages), once per
//! load: the native backend plans from it; tract and onnxruntime read the bytes themselves.
//!
//! # Keys read (format 1)
//!
//! | key | autoencoder | LSTM |
//! |---|---|---|
//! | `pvhpose.format_version` | `1` | `1` |
//! | `pvhpose.profile` | `rt` or `paper` | `lstm` |
//! | `pvhpose.scale` | 1, 2 or 4 | - |
//! | `pvhpose.input_res`, `pvhpose.output_res` | input and volume grid sizes | - |
//! | `pvhpose.edge_m` | the box edge the model was trained on | optional |
//! | `pvhpose.lookback` | - | poses in the input window |
//! | `pvhpose.pose_scale_m` | the pose output is in units of this many metres | same, for input and output |
//! | `pvhpose.joints` | comma-separated, must equal [`crate::skeleton::JOINTS`] | same |
//! | `pvhpose.input_name` | graph input name (default `pvh`) | default `poses` |
//! | `pvhpose.size_cue` | optional, `ln_box_factor` (rt only): the input has a second channel holding ln(box edge / `edge_m`) in every voxel | - |
//!
//! Optional and kept for reports: `pvhpose.stage`, `pvhpose.git_commit`,
//! `pvhpose.training_data`, `pvhpose.frame`; every property, pvhpose's or not, is kept in
//! [`ModelInfo::props`].

use std::collections::BTreeMap;
use std::fmt;
use std::path::Path;

use prost::Message as _;
use pvhpose_native::pb;

use crate::error::{Error, Result};
use crate::skeleton::{JOINTS, POSE_DIM};

/// The metadata format this library reads (`pvhpose.format_version`).
pub const FORMAT_VERSION: &str = "1";

/// Index of the pose among a network's outputs ([`ModelInfo::outputs`]), for every model kind.
pub const POSE_OUTPUT: usize = 0;

/// Index of the volume among an autoencoder's outputs ([`ModelInfo::outputs`]).
pub const VOLUME_OUTPUT: usize = 1;

/// The input grid of the real-time profile: the PVH itself.
const PVH_RES: usize = 32;

/// Which family of network a file holds (`pvhpose.profile`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum Profile {
    /// The compact autoencoder that reads the 32^3 PVH directly (`rt`).
    Rt,
    /// The paper's autoencoder, which reads the PVH tricubic up-sampled to the output grid (`paper`).
    Paper,
    /// The temporal model that smooths a window of poses (`lstm`).
    Lstm,
}

impl Profile {
    /// The name used in the metadata.
    pub fn as_str(self) -> &'static str {
        match self {
            Profile::Rt => "rt",
            Profile::Paper => "paper",
            Profile::Lstm => "lstm",
        }
    }
}

impl fmt::Display for Profile {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}

/// What a network computes, with the sizes its tensors derive from.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ModelKind {
    /// PVH in, pose and up-scaled volume out.
    Autoencoder {
        /// Volume up-scaling: 1, 2 or 4.
        scale: u32,
        /// Input grid size (32 for `rt`, `32 * scale` for `paper`).
        input_res: usize,
        /// Output volume grid size, `32 * scale`.
        output_res: usize,
    },
    /// A window of poses in, the smoothed newest pose out.
    Lstm {
        /// Poses in the window, oldest first.
        lookback: usize,
    },
}

/// One input or output tensor: its graph name and shape (batch 1, row-major, f32).
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct TensorSpec {
    name: String,
    shape: Vec<usize>,
}

impl TensorSpec {
    /// The tensor's name in the ONNX graph.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// Its shape, batch first (always 1).
    pub fn shape(&self) -> &[usize] {
        &self.shape
    }

    /// Number of f32 values: the length of the flat buffer a backend reads or writes.
    pub fn len(&self) -> usize {
        self.shape.iter().product()
    }

    /// Whether the tensor holds no values (never true for a validated model).
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

impl fmt::Display for TensorSpec {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "`{}` {:?}", self.name, self.shape)
    }
}

/// A model's validated description. Only [`ModelInfo::from_bytes`] / [`ModelInfo::from_path`]
/// (and the backends, which call them) make one, so holding one means the checks passed.
#[derive(Clone, Debug)]
pub struct ModelInfo {
    origin: String,
    format_version: String,
    profile: Profile,
    kind: ModelKind,
    pose_scale_m: f32,
    edge_m: Option<f32>,
    joints: Vec<String>,
    stage: Option<String>,
    git_commit: Option<String>,
    training_data: Option<String>,
    input: TensorSpec,
    size_cue: bool,
    outputs: Vec<TensorSpec>,
    /// `outputs[i]` is the graph's output number `graph_outputs[i]`.
    graph_outputs: Vec<usize>,
    props: BTreeMap<String, String>,
}

impl ModelInfo {
    /// Reads and validates the metadata of an ONNX file held in memory. `origin` names it in
    /// error messages (a path, `bundled pvhpose-x1.onnx`, ...).
    pub fn from_bytes(bytes: &[u8], origin: &str) -> Result<ModelInfo> {
        decode(bytes, origin).map(|(info, _)| info)
    }

    /// Reads and validates the metadata of an ONNX file.
    pub fn from_path(path: impl AsRef<Path>) -> Result<ModelInfo> {
        let path = path.as_ref();
        let bytes = crate::files::read(path, crate::files::Limit::Model)?;
        ModelInfo::from_bytes(&bytes, &path.display().to_string())
    }

    /// Where the model came from, as given when it was read.
    pub fn origin(&self) -> &str {
        &self.origin
    }

    /// `pvhpose.format_version` (always [`FORMAT_VERSION`] once validated).
    pub fn format_version(&self) -> &str {
        &self.format_version
    }

    /// Which family of network this is.
    pub fn profile(&self) -> Profile {
        self.profile
    }

    /// What it computes, with its sizes.
    pub fn kind(&self) -> ModelKind {
        self.kind
    }

    /// Metres per pose unit: the network's poses are joint positions divided by this.
    pub fn pose_scale_m(&self) -> f32 {
        self.pose_scale_m
    }

    /// The edge of the cubic box the autoencoder was trained on, metres (None for an LSTM
    /// that does not declare one).
    pub fn edge_m(&self) -> Option<f32> {
        self.edge_m
    }

    /// The joint names, in output order (equal to [`crate::skeleton::JOINTS`]).
    pub fn joints(&self) -> &[String] {
        &self.joints
    }

    /// `pvhpose.stage` (`untrained`, `joint`, `lstm`...), if declared.
    pub fn stage(&self) -> Option<&str> {
        self.stage.as_deref()
    }

    /// The commit of the training code that made the model, if declared.
    pub fn git_commit(&self) -> Option<&str> {
        self.git_commit.as_deref()
    }

    /// The training data description (JSON as written by the exporter), if declared.
    pub fn training_data(&self) -> Option<&str> {
        self.training_data.as_deref()
    }

    /// The network's one input.
    pub fn input(&self) -> &TensorSpec {
        &self.input
    }

    /// Whether the input carries the size cue (`pvhpose.size_cue`): after the PVH, a second
    /// channel holding [`size_cue`] of the box in every voxel. A child boxed to an adult's
    /// size looks like an adult to the network; the cue says by how much the box shrank.
    pub fn size_cue(&self) -> bool {
        self.size_cue
    }

    /// The network's outputs in pvhpose's order: the pose ([`POSE_OUTPUT`]), then for an
    /// autoencoder the volume ([`VOLUME_OUTPUT`]), whatever their order in the graph.
    pub fn outputs(&self) -> &[TensorSpec] {
        &self.outputs
    }

    /// Every metadata property of the file, pvhpose's and any other, as written.
    pub fn props(&self) -> &BTreeMap<String, String> {
        &self.props
    }

    /// One metadata property, e.g. `prop("pvhpose.val_mpjpe_mm")`.
    pub fn prop(&self, key: &str) -> Option<&str> {
        self.props.get(key).map(String::as_str)
    }

    pub(crate) fn graph_outputs(&self) -> &[usize] {
        &self.graph_outputs
    }

    /// Checks that this is an autoencoder with the given volume scale, reading an
    /// `input_res`^3 grid, trained on a box of `edge_m` metres (within 1 mm).
    pub fn expect_autoencoder(&self, scale: u32, input_res: usize, edge_m: f32) -> Result<()> {
        let ModelKind::Autoencoder {
            scale: s,
            input_res: r,
            ..
        } = self.kind
        else {
            return Err(self.mismatch(format!(
                "it is an {} model; expected an autoencoder (profile rt or paper) of scale {scale}",
                self.profile
            )));
        };
        if s != scale {
            return Err(self.mismatch(format!(
                "its volume scale is x{s} ({} profile); expected x{scale}",
                self.profile
            )));
        }
        if r != input_res {
            return Err(self.mismatch(format!("it reads a {r}^3 grid; expected {input_res}^3")));
        }
        let model_edge = self.edge_m.unwrap_or(f32::NAN);
        let same_edge = (model_edge - edge_m).abs() <= 1e-3; // false for NaN
        if !same_edge {
            return Err(self.mismatch(format!(
                "it was trained on a {model_edge} m box (pvhpose.edge_m); expected {edge_m} m"
            )));
        }
        Ok(())
    }

    /// Checks that this is a temporal model reading windows of `lookback` poses.
    pub fn expect_lstm(&self, lookback: usize) -> Result<()> {
        match self.kind {
            ModelKind::Lstm { lookback: l } if l == lookback => Ok(()),
            ModelKind::Lstm { lookback: l } => Err(self.mismatch(format!(
                "it reads windows of {l} poses; expected {lookback}"
            ))),
            ModelKind::Autoencoder { scale, .. } => Err(self.mismatch(format!(
                "it is an autoencoder (profile {}, x{scale}); expected an lstm model",
                self.profile
            ))),
        }
    }

    fn mismatch(&self, problem: String) -> Error {
        Error::ModelMismatch {
            origin: self.origin.clone(),
            problem,
        }
    }
}

fn invalid(origin: &str, problem: impl Into<String>) -> Error {
    Error::InvalidModel {
        origin: origin.to_owned(),
        problem: problem.into(),
    }
}

/// ONNX IR versions pvhpose reads: 3 (ONNX 1.0) to 12; its exporters write 8.
pub const IR_VERSIONS: std::ops::RangeInclusive<i64> = 3..=12;
/// Versions of the default operator set (`ai.onnx`) pvhpose reads; its exporters write 17.
pub const OPSET_VERSIONS: std::ops::RangeInclusive<i64> = 7..=23;

/// The IR version and the default operator set's version, which every backend relies on
/// to read the ops as ONNX defines them.
fn check_versions(proto: &pb::ModelProto, origin: &str) -> Result<()> {
    if !IR_VERSIONS.contains(&proto.ir_version) {
        return Err(invalid(
            origin,
            format!(
                "ONNX IR version {}; expected {} to {}",
                proto.ir_version,
                IR_VERSIONS.start(),
                IR_VERSIONS.end()
            ),
        ));
    }
    let default: Vec<i64> = proto
        .opset_import
        .iter()
        .filter(|o| o.domain.is_empty() || o.domain == "ai.onnx")
        .map(|o| o.version)
        .collect();
    match default[..] {
        [v] if OPSET_VERSIONS.contains(&v) => Ok(()),
        [v] => Err(invalid(
            origin,
            format!(
                "default operator set (ai.onnx) version {v}; expected {} to {}",
                OPSET_VERSIONS.start(),
                OPSET_VERSIONS.end()
            ),
        )),
        _ => Err(invalid(
            origin,
            format!(
                "{} imports of the default operator set (ai.onnx); expected exactly one",
                default.len()
            ),
        )),
    }
}

/// Refuses NaN and infinite weights (initialisers and Constant nodes, f32 and f64): a
/// model with one would give NaN poses on every frame. A scan of the file's weights
/// once, at load.
fn check_weights(graph: &pb::GraphProto, origin: &str) -> Result<()> {
    use pb::tensor_proto::DataType;
    let constants = graph.node.iter().flat_map(|n| {
        n.attribute
            .iter()
            .filter_map(|a| a.t.as_ref().map(|t| (n.name.as_str(), t)))
    });
    let tensors = graph
        .initializer
        .iter()
        .map(|t| (t.name.as_str(), t))
        .chain(constants);
    for (name, t) in tensors {
        let bad = if t.data_type == DataType::Float as i32 {
            let raw = t
                .raw_data
                .chunks_exact(4)
                .map(|c| f32::from_le_bytes([c[0], c[1], c[2], c[3]]) as f64);
            raw.chain(t.float_data.iter().map(|&v| v as f64))
                .enumerate()
                .find(|(_, v)| !v.is_finite())
        } else if t.data_type == DataType::Double as i32 {
            let raw = t
                .raw_data
                .chunks_exact(8)
                .map(|c| f64::from_le_bytes([c[0], c[1], c[2], c[3], c[4], c[5], c[6], c[7]]));
            raw.chain(t.double_data.iter().copied())
                .enumerate()
                .find(|(_, v)| !v.is_finite())
        } else {
            None
        };
        if let Some((i, v)) = bad {
            return Err(invalid(
                origin,
                format!(
                    "weight tensor `{name}` holds {v} at index {i}; expected finite weights \
                     (the file is damaged, or training diverged)"
                ),
            ));
        }
    }
    Ok(())
}

/// Decodes the protobuf and validates its metadata against itself and the graph. The
/// backends keep the decoded proto to build their networks from.
pub(crate) fn decode(bytes: &[u8], origin: &str) -> Result<(ModelInfo, pb::ModelProto)> {
    if bytes.is_empty() {
        return Err(invalid(origin, "the file is empty; expected an ONNX model"));
    }
    let proto = pb::ModelProto::decode(bytes).map_err(|e| {
            invalid(
                origin,
                format!("not an ONNX model: protobuf decoding failed ({e:#}); expected an ONNX file as written by onnx/train/export.py"),
            )
        })?;
    let info = validate(&proto, origin)?;
    Ok((info, proto))
}

fn validate(proto: &pb::ModelProto, origin: &str) -> Result<ModelInfo> {
    let graph = proto.graph.as_ref().ok_or_else(|| {
        invalid(
            origin,
            "not an ONNX model: it decodes as protobuf but has no graph; expected an ONNX file",
        )
    })?;
    check_versions(proto, origin)?;
    let mut props = BTreeMap::new();
    for p in &proto.metadata_props {
        if props.insert(p.key.clone(), p.value.clone()).is_some() {
            return Err(invalid(
                origin,
                format!(
                    "metadata key `{}` appears more than once; expected each key once (which \
                     one is meant is unknowable)",
                    p.key
                ),
            ));
        }
    }
    check_weights(graph, origin)?;
    if !props.keys().any(|k| k.starts_with("pvhpose.")) {
        let keys: Vec<&str> = props.keys().map(String::as_str).collect();
        return Err(invalid(
            origin,
            format!(
                "an ONNX model without pvhpose metadata (no `pvhpose.*` metadata_props; it has {keys:?}); \
                 expected a model exported by onnx/train/export.py or onnx/train/lstm.py"
            ),
        ));
    }
    let meta = Meta {
        props: &props,
        origin,
    };

    let format_version = meta.required("format_version", "\"1\"")?.to_owned();
    if format_version != FORMAT_VERSION {
        return Err(invalid(
            origin,
            format!("metadata format_version is `{format_version}`; this pvhpose reads format {FORMAT_VERSION}"),
        ));
    }
    let profile = match meta.required("profile", "rt, paper or lstm")? {
        "rt" => Profile::Rt,
        "paper" => Profile::Paper,
        "lstm" => Profile::Lstm,
        other => {
            return Err(invalid(
                origin,
                format!("metadata `pvhpose.profile` is `{other}`; expected rt, paper or lstm"),
            ))
        }
    };

    let joints: Vec<String> = meta
        .required("joints", "pvhpose's 26 joint names, comma-separated")?
        .split(',')
        .map(|s| s.trim().to_owned())
        .collect();
    if joints.len() != JOINTS.len() {
        return Err(invalid(
            origin,
            format!(
                "metadata `pvhpose.joints` lists {} joints; expected pvhpose's {}: {}",
                joints.len(),
                JOINTS.len(),
                JOINTS.join(",")
            ),
        ));
    }
    if let Some((i, (got, want))) = joints
        .iter()
        .zip(JOINTS.iter())
        .enumerate()
        .find(|(_, (g, w))| g.as_str() != **w)
    {
        return Err(invalid(
            origin,
            format!(
                "metadata `pvhpose.joints` differs from pvhpose's skeleton at joint {i}: the model has `{got}`, \
                 expected `{want}` (the skeleton is {})",
                JOINTS.join(",")
            ),
        ));
    }

    let pose_scale_m = meta.positive("pose_scale_m")?;
    let edge_m = match meta.get("edge_m") {
        Some(_) => Some(meta.positive("edge_m")?),
        None => None,
    };

    let (kind, default_input, input_shape, outputs) = match profile {
        Profile::Rt | Profile::Paper => {
            let scale = meta.count("scale")?;
            if ![1, 2, 4].contains(&scale) {
                return Err(invalid(
                    origin,
                    format!("metadata `pvhpose.scale` is {scale}; expected 1, 2 or 4"),
                ));
            }
            let want_in = if profile == Profile::Paper {
                PVH_RES * scale
            } else {
                PVH_RES
            };
            let want_out = PVH_RES * scale;
            let input_res = meta.count("input_res")?;
            let output_res = meta.count("output_res")?;
            if input_res != want_in {
                return Err(invalid(
                    origin,
                    format!(
                        "metadata `pvhpose.input_res` is {input_res}; a {profile} model of scale {scale} reads {want_in}^3"
                    ),
                ));
            }
            if output_res != want_out {
                return Err(invalid(
                    origin,
                    format!(
                        "metadata `pvhpose.output_res` is {output_res}; scale {scale} gives {want_out}^3 (32 x scale)"
                    ),
                ));
            }
            if edge_m.is_none() {
                return Err(invalid(
                    origin,
                    "metadata `pvhpose.edge_m` is missing; expected the training box edge in metres, e.g. 2.2",
                ));
            }
            let channels = match meta.get("size_cue") {
                None => 1,
                Some(SIZE_CUE) if profile == Profile::Rt => 2,
                Some(SIZE_CUE) => {
                    return Err(invalid(
                        origin,
                        format!(
                        "metadata `pvhpose.size_cue` on a {profile} model; only rt models read it"
                    ),
                    ))
                }
                Some(other) => {
                    return Err(invalid(
                        origin,
                        format!("metadata `pvhpose.size_cue` is `{other}`; expected `{SIZE_CUE}`"),
                    ))
                }
            };
            let kind = ModelKind::Autoencoder {
                scale: scale as u32,
                input_res,
                output_res,
            };
            let outputs = vec![
                spec("pose", &[1, POSE_DIM]),
                spec("volume", &[1, 1, output_res, output_res, output_res]),
            ];
            (
                kind,
                "pvh",
                vec![1, channels, input_res, input_res, input_res],
                outputs,
            )
        }
        Profile::Lstm => {
            let lookback = meta.count("lookback")?;
            let kind = ModelKind::Lstm { lookback };
            (
                kind,
                "poses",
                vec![1, lookback, POSE_DIM],
                vec![spec("pose", &[1, POSE_DIM])],
            )
        }
    };
    let input_name = meta.get("input_name").unwrap_or(default_input);
    let input = spec(input_name, &input_shape);

    // The graph must say the same. Initializers may be listed as inputs (IR < 4): skip them.
    let initializers: std::collections::HashSet<&str> =
        graph.initializer.iter().map(|t| t.name.as_str()).collect();
    let graph_inputs: Vec<&pb::ValueInfoProto> = graph
        .input
        .iter()
        .filter(|i| !initializers.contains(i.name.as_str()))
        .collect();
    let names =
        |v: &[&pb::ValueInfoProto]| -> Vec<String> { v.iter().map(|i| i.name.clone()).collect() };
    if graph_inputs.len() != 1 || graph_inputs[0].name != input.name {
        return Err(invalid(
            origin,
            format!(
                "the graph's inputs are {:?}; the metadata declares one input {input}",
                names(&graph_inputs[..])
            ),
        ));
    }
    check_value(origin, "input", graph_inputs[0], &input)?;

    let graph_out: Vec<&pb::ValueInfoProto> = graph.output.iter().collect();
    let want_names: Vec<&str> = outputs.iter().map(|o| o.name.as_str()).collect();
    let mut graph_outputs = Vec::with_capacity(outputs.len());
    for o in &outputs {
        let ix = graph_out.iter().position(|g| g.name == o.name);
        match ix {
            Some(ix) if graph_out.len() == outputs.len() => {
                check_value(origin, "output", graph_out[ix], o)?;
                graph_outputs.push(ix);
            }
            _ => {
                return Err(invalid(
                    origin,
                    format!(
                    "the graph's outputs are {:?}; a {profile} model has exactly {want_names:?}",
                    names(&graph_out[..])
                ),
                ))
            }
        }
    }

    Ok(ModelInfo {
        origin: origin.to_owned(),
        format_version,
        profile,
        kind,
        pose_scale_m,
        edge_m,
        joints,
        stage: meta.get("stage").map(str::to_owned),
        git_commit: meta.get("git_commit").map(str::to_owned),
        training_data: meta.get("training_data").map(str::to_owned),
        // checked above: only an rt autoencoder's may be present
        size_cue: matches!(kind, ModelKind::Autoencoder { .. }) && meta.get("size_cue").is_some(),
        input,
        outputs,
        graph_outputs,
        props,
    })
}

/// The value of `pvhpose.size_cue` this library reads.
const SIZE_CUE: &str = "ln_box_factor";

/// The size cue of a box of edge `edge` metres for a model trained on `model_edge` metres:
/// ln(edge / model_edge), 0 for the model's own box, negative for a small person's.
pub fn size_cue(edge: f64, model_edge: f64) -> f32 {
    (edge / model_edge).ln() as f32
}

fn spec(name: &str, shape: &[usize]) -> TensorSpec {
    TensorSpec {
        name: name.to_owned(),
        shape: shape.to_vec(),
    }
}

/// The graph's declaration of a tensor must be f32 with the shape the metadata implies. A
/// symbolic first (batch) dimension is accepted: the backends run batch 1.
fn check_value(origin: &str, what: &str, v: &pb::ValueInfoProto, want: &TensorSpec) -> Result<()> {
    use pb::tensor_shape_proto::dimension::Value as Dim;
    use pb::type_proto::Value as Type;
    let bad = |found: String| {
        invalid(
            origin,
            format!(
                "graph {what} `{}` is {found}; the metadata implies f32 {:?}",
                v.name, want.shape
            ),
        )
    };
    let Some(Type::TensorType(t)) = v.r#type.as_ref().and_then(|t| t.value.as_ref()) else {
        return Err(bad("not a tensor".into()));
    };
    if t.elem_type != pb::tensor_proto::DataType::Float as i32 {
        return Err(bad(format!(
            "of ONNX element type {}, not float",
            t.elem_type
        )));
    }
    let Some(shape) = t.shape.as_ref() else {
        return Err(bad("of unknown shape".into()));
    };
    let dims: Vec<String> = shape
        .dim
        .iter()
        .map(|d| match &d.value {
            Some(Dim::DimValue(n)) => n.to_string(),
            Some(Dim::DimParam(s)) => s.clone(),
            None => "?".into(),
        })
        .collect();
    let fits = shape.dim.len() == want.shape.len()
        && shape
            .dim
            .iter()
            .zip(&want.shape)
            .enumerate()
            .all(|(i, (d, &w))| match &d.value {
                Some(Dim::DimValue(n)) => usize::try_from(*n).is_ok_and(|n| n == w),
                Some(Dim::DimParam(_)) | None => i == 0 && w == 1,
            });
    if fits {
        Ok(())
    } else {
        Err(bad(format!("of shape [{}]", dims.join(", "))))
    }
}

/// Typed access to `pvhpose.*` keys, with errors that name the key and what it should hold.
struct Meta<'a> {
    props: &'a BTreeMap<String, String>,
    origin: &'a str,
}

impl<'a> Meta<'a> {
    fn get(&self, key: &str) -> Option<&'a str> {
        self.props
            .get(&format!("pvhpose.{key}"))
            .map(String::as_str)
    }

    fn required(&self, key: &str, expected: &str) -> Result<&'a str> {
        self.get(key).ok_or_else(|| {
            invalid(
                self.origin,
                format!("metadata `pvhpose.{key}` is missing; expected {expected}"),
            )
        })
    }

    fn count(&self, key: &str) -> Result<usize> {
        let s = self.required(key, "a positive integer")?;
        match s.trim().parse::<usize>() {
            Ok(n) if n > 0 => Ok(n),
            _ => Err(invalid(
                self.origin,
                format!("metadata `pvhpose.{key}` is `{s}`; expected a positive integer"),
            )),
        }
    }

    fn positive(&self, key: &str) -> Result<f32> {
        let s = self.required(key, "a positive number of metres")?;
        match s.trim().parse::<f32>() {
            Ok(x) if x.is_finite() && x > 0.0 => Ok(x),
            _ => Err(invalid(
                self.origin,
                format!("metadata `pvhpose.{key}` is `{s}`; expected a positive number of metres"),
            )),
        }
    }
}
