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
