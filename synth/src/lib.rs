//! # pvhpose-synth
//!
//! The data engine: real motion capture drives real body shapes, virtual camera rigs
//! film them, and the SDK's own PVH code turns the mattes into training samples.
//! Depends on `pvhpose`, never the other way round.
//!
//! Motion comes in through:
//!
//! - [`bvh`]: a BVH reader (any channel order, end sites, typed errors with line numbers)
//!   with forward kinematics to world positions in metres, z up;
//! - [`retarget`]: the mapping of each supported source skeleton (Bandai-Namco, the CMU
//!   database in its 3dsMax, MotionBuilder and Daz namings, DeepMimic's humanoid) onto
//!   pvhpose's canonical 26-joint skeleton ([`pvhpose::skeleton`]), including the
//!   DeepMimic JSON reader and its forward kinematics.
//!
//! ```no_run
//! use pvhpose_synth::bvh::{Bvh, Units};
//! use pvhpose_synth::retarget;
//!
//! let bvh = Bvh::from_path("walk.bvh")?;
//! let motion = retarget::retarget_bvh(&bvh, Units::Centimetres)?;
//! println!("{} frames at {} fps, family {:?}", motion.frames.len(), motion.fps(), motion.family);
//! # Ok::<(), pvhpose_synth::Error>(())
//! ```
//!
//! Library code returns [`Error`] on bad input and never panics on it.

#![deny(missing_docs)]

pub mod augment;
pub mod body;
pub mod bvh;
pub mod dataset;
pub mod faults;
pub mod library;
pub mod makehuman;
pub mod mesh_raster;
pub mod props;
pub mod retarget;
pub mod rigs;
pub mod rng;
pub mod sample;
pub mod shard;
pub mod silhouette;
pub mod subject;

use std::path::PathBuf;

/// Result with the crate's [`Error`].
pub type Result<T, E = Error> = std::result::Result<T, E>;

/// Everything that can go wrong while reading and retargeting motion. Every message says
/// where (file and line where there is one), what was found and what was expected.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// The text is not what the format expects at this point (a misspelt keyword, a
    /// malformed number, a missing brace...).
    #[error("{file}: line {line}: {message}")]
    Syntax {
        /// The file (or `<memory>`).
        file: String,
        /// 1-based line number.
        line: usize,
        /// What was found and what was expected.
        message: String,
    },
    /// The file ends before the format says it should.
    #[error("{file}: line {line}: truncated file: {message}")]
    Truncated {
        /// The file (or `<memory>`).
        file: String,
        /// The last line read (1-based).
        line: usize,
        /// What was still expected.
        message: String,
    },
    /// A BVH `CHANNELS` entry that is not one of the six BVH channel names.
    #[error(
        "{file}: line {line}: joint `{joint}`: unknown channel `{channel}`; expected one of \
         Xposition Yposition Zposition Xrotation Yrotation Zrotation"
    )]
    UnknownChannel {
        /// The file (or `<memory>`).
        file: String,
        /// 1-based line number.
        line: usize,
        /// The joint whose `CHANNELS` line it is.
        joint: String,
        /// The channel name as written.
        channel: String,
    },
    /// A motion frame with the wrong number of values.
    #[error(
        "{file}: line {line}: frame {frame} has {got} values, expected {expected} (one per \
         channel declared in the HIERARCHY)"
    )]
    FrameLength {
        /// The file (or `<memory>`).
        file: String,
        /// 1-based line number.
        line: usize,
        /// 0-based frame index.
        frame: usize,
        /// Values found on the line.
        got: usize,
        /// Channels in the hierarchy.
        expected: usize,
    },
    /// The skeleton lacks a joint that the mapping onto the canonical skeleton needs.
    #[error(
        "{file}: skeleton `{family}` has no joint `{joint}`, needed for canonical joint \
         `{needed_for}`"
    )]
    MissingJoint {
        /// The file (or `<memory>`).
        file: String,
        /// The skeleton family it was mapped as.
        family: String,
        /// The source joint name (or names, `a` or `b`) that was looked for.
        joint: String,
        /// The canonical joint that needs it.
        needed_for: String,
    },
    /// The joint names match none of the supported skeleton families.
    #[error("{file}: {message}")]
    UnknownSkeleton {
        /// The file (or `<memory>`).
        file: String,
        /// The names found and the families tried.
        message: String,
    },
    /// An argument outside its documented range.
    #[error("invalid `{name}`: {problem}")]
    InvalidArgument {
        /// The argument's name as documented.
        name: &'static str,
        /// What was wrong, and what was expected.
        problem: String,
    },
    /// The SDK refused something (a camera, a grid, a matte...).
    #[error(transparent)]
    Sdk(#[from] pvhpose::Error),
    /// Reading a file failed.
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
    pub(crate) fn syntax(file: &str, line: usize, message: impl Into<String>) -> Self {
        Error::Syntax {
            file: file.to_owned(),
            line,
            message: message.into(),
        }
    }

    pub(crate) fn truncated(file: &str, line: usize, message: impl Into<String>) -> Self {
        Error::Truncated {
            file: file.to_owned(),
            line,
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
