//! # pvhpose
//!
//! 3D human pose (26 joints) and an up-scaled body volume from a sparse set of
//! calibrated cameras, after Trumble, Gilbert, Hilton & Collomosse, *Deep Autoencoder
//! for Combined Human Pose Estimation and Body Model Upscaling* (ECCV 2018).
//!
//! Data flows one way:
//!
//! ```text
//!  calibration file ──> Rig (cameras, metres, up axis)
//!  images + clean plates ──> background ──┐
//!                      mattes (MatteView) ─┴─> pvh (PvhBuilder) ──> Volume 32^3
//!                                              locate: where are the people?
//!  Volume ──> network (pose from the bottleneck, volume x1/x2/x4) ──> LSTM ──> results
//!  resample: tricubic up-sampling, the paper's baseline for volume quality
//! ```
//!
//! Units are SI everywhere (metres, seconds); cameras follow OpenCV (`x_c = R X_w + t`,
//! distortion k1 k2 p1 p2 k3); voxel grids are built in a frame whose z is the rig's up.
//! Library code returns [`Error`] on bad input and never panics on it.

#![deny(missing_docs)]

pub mod backend;
pub mod background;
#[cfg(feature = "bundled-models")]
pub mod bundled;
pub mod bvh;
pub mod calib;
pub mod camera;
pub mod engine;
pub mod error;
pub mod facing;
pub mod files;
mod fit;
pub mod front;
pub mod grid;
pub mod locate;
pub mod matte;
pub mod mesh;
pub mod model;
pub mod pvh;
pub mod quality;
pub mod resample;
pub mod rig;
pub mod skeleton;
pub mod track;
pub mod upright;
mod workers;
pub mod zoom;

pub use backend::{BackendKind, BackendOptions, ModelSource, Network};
pub use camera::{Camera, Distortion, Intrinsics, Ray};
pub use engine::{Engine, EngineOptions, Frame, Models, Person};
pub use error::{Error, Result};
pub use grid::{Grid, Volume};
pub use matte::{Matte, MatteView, PixelFormat};
pub use mesh::Mesh;
pub use model::{ModelInfo, ModelKind};
pub use pvh::{Combine, PvhBuilder, PvhOptions};
pub use rig::{Aabb, Axis, Rig, UpAxis};

/// The README's Rust example is compiled as a doctest, so it cannot drift from the API.
#[cfg(doctest)]
#[doc = include_str!("../../README.md")]
struct ReadmeDoctests;

/// The crate version, `major.minor.patch`.
pub const VERSION: &str = env!("CARGO_PKG_VERSION");
