//! One error type for the whole crate. Every message says what was wrong and what was
//! expected, so that an integrator can fix their input from the message alone.

use std::path::PathBuf;

/// Result with the crate's [`Error`].
pub type Result<T, E = Error> = std::result::Result<T, E>;

/// Everything that can go wrong in pvhpose. Library code never panics on caller input:
/// it returns one of these.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// A camera's parameters are unusable (non-finite, non-positive focal length, a
    /// rotation that is not orthonormal, an absurd image size...).
    #[error("camera `{camera}`: {field}: {problem}")]
    InvalidCamera {
        /// The camera's name.
        camera: String,
        /// The offending field, e.g. `R`, `fx`, `width`.
        field: &'static str,
        /// What was wrong, and what was expected.
        problem: String,
    },
    /// A rig as a whole is unusable (no cameras, duplicate names, a bad up axis...).
    #[error("rig: {0}")]
    InvalidRig(String),
    /// A calibration file could not be read as the format it claims to be.
    #[error("calibration {path}: {message}")]
    Calibration {
        /// The file (or `<memory>`).
        path: PathBuf,
        /// Where in the file, what was found, what was expected.
        message: String,
    },
    /// A matte does not fit its camera, or holds values that are not probabilities.
    #[error("matte for camera `{camera}`: {problem}")]
    InvalidMatte {
        /// The camera the matte belongs to.
        camera: String,
        /// What was wrong, and what was expected.
        problem: String,
    },
    /// The number of mattes (or images) does not match the rig.
    #[error("expected {expected} mattes (one per rig camera, in rig order), got {got}")]
    MatteCount {
        /// Cameras in the rig.
        expected: usize,
        /// Mattes given.
        got: usize,
    },
    /// An image or clean plate for background subtraction is unusable.
    #[error("image for camera `{camera}`: {problem}")]
    InvalidImage {
        /// The camera the image belongs to.
        camera: String,
        /// What was wrong, and what was expected.
        problem: String,
    },
    /// A voxel grid description or volume is unusable.
    #[error("grid: {0}")]
    InvalidGrid(String),
    /// Any other argument outside its documented range.
    #[error("invalid `{name}`: {problem}")]
    InvalidArgument {
        /// The argument's name as documented.
        name: &'static str,
        /// What was wrong, and what was expected.
        problem: String,
    },
    /// A network file is unusable: not ONNX, damaged, without pvhpose's metadata, or with
    /// metadata that contradicts itself or the graph.
    #[error("model {origin}: {problem}")]
    InvalidModel {
        /// Where the model came from: its path, `bundled pvhpose-x1.onnx`, or `<memory>`.
        origin: String,
        /// What was wrong, and what was expected.
        problem: String,
    },
    /// A valid model that is not the one the caller needs (another kind, scale, grid size or
    /// box edge).
    #[error("model {origin} does not fit: {problem}")]
    ModelMismatch {
        /// Where the model came from.
        origin: String,
        /// What the model has, and what was expected.
        problem: String,
    },
    /// A network backend could not load or run a model that passed validation, or is not
    /// built into this library.
    #[error("{backend} backend, model {origin}: {problem}")]
    Backend {
        /// `tract`, `ort` or `native`.
        backend: &'static str,
        /// Where the model came from.
        origin: String,
        /// What failed, and what was expected.
        problem: String,
    },
    /// The onnxruntime shared library is not given, missing, not a library, or too old.
    #[error("onnxruntime library {library}: {problem}")]
    OrtLibrary {
        /// The path tried, or how it was looked for when none was given.
        library: String,
        /// What was wrong, and what was expected.
        problem: String,
    },
    /// A network gave NaN or infinity (a broken input or a model that passed its checks
    /// and still diverges); the outputs are not used.
    #[error("model {origin}: {tensor} holds {value} at index {index}; expected finite values")]
    NonFinite {
        /// Where the model came from.
        origin: String,
        /// Which output, with its name and shape.
        tensor: String,
        /// The first non-finite value's index in the flat buffer.
        index: usize,
        /// The value (NaN, inf or -inf).
        value: f32,
    },
    /// A buffer handed to a network has the wrong number of values.
    #[error("model {origin}: {tensor}: expected {expected} f32 values, got {got}")]
    TensorLength {
        /// Where the model came from.
        origin: String,
        /// Which tensor, with its name and shape, e.g. ``input `pvh` [1, 1, 32, 32, 32]``.
        tensor: String,
        /// Values the model's tensor holds.
        expected: usize,
        /// Values in the buffer given.
        got: usize,
    },
    /// Reading or writing a file failed.
    #[error("{path}: {source}")]
    Io {
        /// The file.
        path: PathBuf,
        /// The operating system's error.
        #[source]
        source: std::io::Error,
    },
}

impl Error {
    pub(crate) fn camera(camera: &str, field: &'static str, problem: impl Into<String>) -> Self {
        Error::InvalidCamera {
            camera: camera.to_owned(),
            field,
            problem: problem.into(),
        }
    }

    pub(crate) fn calib(path: impl Into<PathBuf>, message: impl Into<String>) -> Self {
        Error::Calibration {
            path: path.into(),
            message: message.into(),
        }
    }

    pub(crate) fn arg(name: &'static str, problem: impl Into<String>) -> Self {
        Error::InvalidArgument {
            name,
            problem: problem.into(),
        }
    }

    pub(crate) fn io(path: impl Into<PathBuf>, source: std::io::Error) -> Self {
        Error::Io {
            path: path.into(),
            source,
        }
    }
}
