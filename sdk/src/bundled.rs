//! The shipped networks, compiled into the library (Cargo feature `bundled-models`, on by
//! default), so that an integrator needs no model files:
//! `backend::load(bundled::autoencoder(1).unwrap().source(), &options)`.
//!
//! The list is written out here rather than discovered by a `build.rs`: a build script that
//! watches a file that does not exist yet makes Cargo rebuild the crate on every command
//! (checked with Cargo 1.95: "stale: missing"), and watching `onnx/` as a folder would
//! rebuild it on every training checkpoint written under `onnx/train/runs/`. A model is
//! shipped by adding its line below; `include_bytes!` then fails the build if the file is
//! missing, so the list cannot silently drift from the files.

use crate::backend::ModelSource;
use crate::error::{Error, Result};

/// One shipped network.
#[derive(Clone, Copy, Debug)]
pub struct Bundled {
    /// The file name under `onnx/`, e.g. `pvhpose-x1.onnx`.
    pub file: &'static str,
    /// What error messages call it: `bundled pvhpose-x1.onnx`.
    pub name: &'static str,
    /// `Some(scale)` for an autoencoder, None for the LSTM.
    pub scale: Option<u32>,
    /// The ONNX file's bytes.
    pub bytes: &'static [u8],
}

impl Bundled {
    /// The model as a [`ModelSource`] for [`crate::backend::load`].
    pub fn source(&self) -> ModelSource<'static> {
        ModelSource::Bytes {
            bytes: self.bytes,
            name: self.name,
        }
    }
}

macro_rules! bundle {
    ($file:literal, $scale:expr) => {
        Bundled {
            file: $file,
            name: concat!("bundled ", $file),
            scale: $scale,
            bytes: include_bytes!(concat!("../../onnx/", $file)),
        }
    };
}

/// Every shipped network: the autoencoders by scale, then the LSTM.
pub const ALL: &[Bundled] = &[
    bundle!("pvhpose-x1.onnx", Some(1)),
    bundle!("pvhpose-x2.onnx", Some(2)),
    bundle!("pvhpose-x4.onnx", Some(4)),
    bundle!("pvhpose-lstm.onnx", None),
];

/// The shipped autoencoder of the given volume scale (1, 2 or 4), if this build has it.
pub fn autoencoder(scale: u32) -> Option<&'static Bundled> {
    ALL.iter().find(|b| b.scale == Some(scale))
}

/// The shipped temporal model, if this build has it.
pub fn lstm() -> Option<&'static Bundled> {
    ALL.iter().find(|b| b.scale.is_none())
}

/// [`autoencoder`], or an error that lists what this build ships.
pub fn expect_autoencoder(scale: u32) -> Result<&'static Bundled> {
    autoencoder(scale).ok_or_else(|| {
        Error::arg(
            "scale",
            format!(
                "this pvhpose build ships no x{scale} autoencoder (it ships {}); \
                 expected a shipped scale, or a model file given explicitly",
                shipped()
            ),
        )
    })
}

/// [`lstm`], or an error that lists what this build ships.
pub fn expect_lstm() -> Result<&'static Bundled> {
    lstm().ok_or_else(|| {
        Error::arg(
            "lstm",
            format!(
                "this pvhpose build ships no LSTM (it ships {}); expected a model file given explicitly",
                shipped()
            ),
        )
    })
}

fn shipped() -> String {
    if ALL.is_empty() {
        return "no models".into();
    }
    ALL.iter().map(|b| b.file).collect::<Vec<_>>().join(", ")
}
