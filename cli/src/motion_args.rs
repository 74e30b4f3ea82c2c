//! The options that say where motion comes from, shared by `pvhpose synth` and `pvhpose
//! eval`: the folders, the user's splits of their own clips, the bodies and the scene.

use std::path::PathBuf;

use clap::Args;
use pvhpose_synth::library::{Sources, SplitRules};
use pvhpose_synth::sample::{Scene, SceneChoice};
use pvhpose_synth::subject::Bodies;

use crate::CliResult;

/// The shared defaults: the two folders of the shared data set.
pub const DEFAULT_MOCAP: [&str; 2] = ["../shared/data/mocap", "../shared/data/mocap-extra"];

#[derive(Args, Clone, Debug)]
pub struct MotionArgs {
    /// Motion-capture folders, repeatable (any layout of shared/data/mocap or
    /// mocap-extra, or a folder of BVH files of a known skeleton, whatever their names:
    /// those are test-unseen unless a split rule says otherwise). Default: both shared
    /// folders.
    #[arg(long = "mocap")]
    pub mocap: Vec<PathBuf>,
    /// A split file: one `PATTERN SPLIT` a line (`walks/*.bvh test-unseen`), over the
    /// clips' paths relative to their folder; the first match decides.
    #[arg(long)]
    pub split_file: Option<PathBuf>,
    /// A split rule, PATTERN=SPLIT (`walks/*.bvh=test-unseen`), repeatable; checked
    /// before the split file's.
    #[arg(long = "clip-split")]
    pub clip_split: Vec<String>,
    /// Bodies: seen, unseen, hard (test-hard's children and large adults) or seen-hard
    /// (training's own children and large adults); default: the split's.
    #[arg(long, value_parser = parse_bodies)]
    pub bodies: Option<Bodies>,
    /// Up to this many props beside the subject (default: test-hard 2, others 0).
    #[arg(long)]
    pub props: Option<u32>,
    /// Up to this many absent cameras a frame (default: test-hard 2, others 0).
    #[arg(long)]
    pub absent_cameras: Option<u32>,
    /// Augmented poses, `on` or `off` (default: on for test-hard only).
    #[arg(long, value_parser = parse_on_off)]
    pub augment: Option<bool>,
}

fn parse_bodies(s: &str) -> Result<Bodies, String> {
    s.parse().map_err(|e: pvhpose_synth::Error| e.to_string())
}

pub fn parse_on_off(s: &str) -> Result<bool, String> {
    match s {
        "on" => Ok(true),
        "off" => Ok(false),
        _ => Err(format!("`{s}`; expected on or off")),
    }
}

impl MotionArgs {
    /// The folders and rules; every folder must exist.
    pub fn sources(&self) -> CliResult<Sources> {
        let roots: Vec<PathBuf> = if self.mocap.is_empty() {
            DEFAULT_MOCAP.iter().map(PathBuf::from).collect()
        } else {
            self.mocap.clone()
        };
        for r in &roots {
            if !r.is_dir() {
                return Err(format!(
                    "no motion-capture folder at {}; give --mocap DIR (repeatable; the \
                     repository bundles a few clips in tests/data/mocap and \
                     tests/data/mocap-extra)",
                    r.display()
                )
                .into());
            }
        }
        let mut rules = SplitRules::new();
        for r in &self.clip_split {
            rules.push_arg(r)?;
        }
        if let Some(f) = &self.split_file {
            rules.extend(SplitRules::from_path(f)?);
        }
        Ok(Sources { roots, rules })
    }

    /// What was given of the scene; the rest is each split's own.
    pub fn staging(&self) -> SceneChoice {
        SceneChoice {
            props: self.props,
            absent_cameras: self.absent_cameras,
            augment: self.augment,
        }
    }

    /// The scene for `split`.
    pub fn scene(&self, split: pvhpose_synth::library::Split) -> Scene {
        self.staging().for_split(split)
    }
}
