//! The motion library: every clip under a mocap folder, what it is (dataset, actor,
//! action, style, take), its licence, and which split it belongs to.
//!
//! # Splits
//!
//! Held-out data must be unseen in the way the paper's TotalCapture protocol means:
//! unseen takes of seen people (`test-seen`) and unseen people doing unseen things
//! (`test-unseen`). The Bandai-Namco sets name no actor and share one retargeted
//! skeleton, so for them "unseen" means unseen *styles*; body shapes come from the
//! synthetic subjects ([`crate::subject`]), which are split too.
//!
//! | dataset | train | validation | test-seen | test-unseen |
//! |---|---|---|---|---|
//! | Bandai-Namco 1 | take 1 | take 1 of `guide` | take 2 | styles `tired`, `musical` |
//! | Bandai-Namco 2 | take 1 | take 2 of odd-numbered actions | take 2 of even-numbered actions | style `elderly` |
//! | CMU | 01_01, 05_20, 60_01, 131_01, 131_02, pirouette | - | 60_05, 131_03 | actors 61 and 94 |
//! | DeepMimic | the rest | `jog` | - | `dance_b`, `spinkick`, `zombie_walk` |
//!
//! and the new motion (`shared/data/mocap-extra`), whose held-out clips go to the third
//! test split, `test-hard` (with children and large adults, augmented poses, props and
//! absent cameras: [`crate::sample::Scene::hard`], [`crate::subject::Bodies::Hard`]):
//!
//! | dataset | train | validation | test-hard |
//! |---|---|---|---|
//! | CMU karate (`cmu_martial_acrnn`, subject 135) | takes 3-7 | take 8 | takes 9, 10 |
//! | CMU iClone (`cmu_iclone_s01-07`, subjects 1-7) | the rest (05_20 too: the same take as the CMU 05_20 trained on) | [`ICLONE_VALIDATION`] | [`ICLONE_HARD`] |
//!
//! test-seen and test-unseen are unchanged, so their figures stay comparable across
//! rounds. A BVH file that no name rule knows but whose skeleton a family matches is a
//! `user` clip, in `test-unseen`; the user's [`SplitRules`] override any of these.
//!
//! Bandai-Namco 2's actions are numbered in alphabetical order from 0 over the actions
//! present in the folder.
//!
//! # Heading
//!
//! [`load`] turns every retargeted clip a quarter turn about z ([`clip_turn`]). The
//! retargeting brings a y-up file to z up with the SDK's up-axis rotation, `(x, y, z) ->
//! (z, x, y)`; before it did, the data engine used its own, `(x, -z, y)`, and the turn
//! takes the one onto the other exactly (a signed permutation of the axes, no rounding).
//! So a seed still makes the shards it made before, and the committed evaluation fixture
//! (`tests/data/eval`) still describes them. Every sample's heading is drawn uniformly
//! ([`crate::sample`]), so the turn changes no distribution, only which sample a seed
//! gives.

use std::path::{Path, PathBuf};

use nalgebra::{Rotation3, Vector3};
use serde::Serialize;

use crate::retarget::{self, Motion26};
use crate::{Error, Result};

/// A data split.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Split {
    /// For training.
    Train,
    /// For choosing when to stop training.
    Validation,
    /// Seen subjects and actors, unseen takes.
    TestSeen,
    /// Unseen actors (or styles), body shapes and clips.
    TestUnseen,
    /// What the training set does not cover: children and large adults, crouching,
    /// kneeling, sitting and lying, held-out martial-arts and dance clips, props beside
    /// the subject, absent cameras.
    TestHard,
}

impl Split {
    /// Every split.
    pub const ALL: [Split; 5] = [
        Split::Train,
        Split::Validation,
        Split::TestSeen,
        Split::TestUnseen,
        Split::TestHard,
    ];

    /// Its name: `train`, `validation`, `test-seen`, `test-unseen`, `test-hard`.
    pub fn name(self) -> &'static str {
        match self {
            Split::Train => "train",
            Split::Validation => "validation",
            Split::TestSeen => "test-seen",
            Split::TestUnseen => "test-unseen",
            Split::TestHard => "test-hard",
        }
    }

    /// A stable number for seeding.
    pub fn id(self) -> u64 {
        match self {
            Split::Train => 1,
            Split::Validation => 2,
            Split::TestSeen => 3,
            Split::TestUnseen => 4,
            Split::TestHard => 5,
        }
    }
}

impl std::str::FromStr for Split {
    type Err = Error;
    fn from_str(s: &str) -> Result<Split> {
        Split::ALL
            .into_iter()
            .find(|x| x.name() == s)
            .ok_or_else(|| {
                Error::arg(
                    "split",
                    format!(
                        "`{s}`; expected train, validation, test-seen, test-unseen or \
                         test-hard"
                    ),
                )
            })
    }
}

/// One clip of the library.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Clip {
    /// The motion folder it was found in (one of [`Sources::roots`]).
    pub root: PathBuf,
    /// Path relative to [`Clip::root`].
    pub path: PathBuf,
    /// `bandai1`, `bandai2`, `cmu`, `deepmimic`, `cmu-martial`, `cmu-iclone`, or `user`
    /// for a BVH file known by its skeleton only.
    pub dataset: String,
    /// Who performed it, as far as the dataset says (`bandai`, `cmu05`, `deepmimic`...).
    pub actor: String,
    /// What is done (`walk`, `dance`, `backflip`...).
    pub action: String,
    /// How (`normal`, `tired`...; `-` where the dataset has no styles).
    pub style: String,
    /// Take number, from 1.
    pub take: u32,
    /// The licence of the motion.
    pub licence: String,
    /// Its split.
    pub split: Split,
    /// Frames dropped from the start (the T-pose that the iClone export prepends).
    pub skip: u32,
}

const BANDAI_LICENCE: &str = "CC BY-NC 4.0 (Bandai Namco Research Motion Dataset)";
const CMU_LICENCE: &str = "CMU Graphics Lab Motion Capture Database: free for research and commercial use, with acknowledgement";
const DEEPMIMIC_LICENCE: &str = "MIT (DeepMimic)";
const USER_LICENCE: &str = "the user's own (not known to this library)";

/// BVH files that are not motion: the repository's hand-check fixture and the karate
/// set's shared skeleton.
fn not_motion(rel: &Path, stem: &str) -> bool {
    stem == "handcheck"
        || (stem == "standard"
            && rel
                .parent()
                .and_then(|p| p.file_name())
                .is_some_and(|d| d.to_string_lossy().starts_with("cmu_martial")))
}

/// Read a clip's identity from its file name, `None` for files that are not motion.
fn identify(rel: &Path) -> Option<Clip> {
    let name = rel.file_name()?.to_str()?;
    let stem = name.rsplit_once('.')?.0;
    let ext = name.rsplit_once('.')?.1;
    // Repository copies are trimmed and carry a `_60f` suffix and a dataset prefix.
    let stem = stem.strip_suffix("_60f").unwrap_or(stem);
    let clip =
        |dataset: &str, actor: String, action: &str, style: &str, take: u32, licence: &str| Clip {
            path: rel.to_path_buf(),
            dataset: dataset.into(),
            actor,
            action: action.into(),
            style: style.into(),
            take,
            licence: licence.into(),
            split: Split::Train,
            root: PathBuf::new(),
            skip: 0,
        };
    let in_folder = |prefix: &str| {
        rel.components()
            .any(|c| c.as_os_str().to_string_lossy().starts_with(prefix))
    };
    if ext == "bvh" && in_folder("cmu_martial") {
        // acRNN's karate clips (CMU subject 135), `martial_NN.bvh`.
        let take = stem.strip_prefix("martial_")?.parse().ok()?;
        return Some(clip(
            "cmu-martial",
            "cmu135".into(),
            stem,
            "-",
            take,
            CMU_LICENCE,
        ));
    }
    if ext == "bvh" && in_folder("cmu_iclone") {
        // The iClone re-export of CMU subjects 1-7, `SSS_TT.bvh`; frame 0 is an added
        // T-pose.
        let (subject, trial) = stem.split_once('_')?;
        let (subject, take): (u32, u32) = (subject.parse().ok()?, trial.parse().ok()?);
        let mut c = clip(
            "cmu-iclone",
            format!("cmu{subject:02}"),
            &format!("{subject:02}_{take:02}"),
            "-",
            take,
            CMU_LICENCE,
        );
        c.skip = 1;
        return Some(c);
    }
    if ext == "bvh" {
        for (prefix, dataset) in [
            ("dataset-1_", "bandai1"),
            ("bandai1_", "bandai1"),
            ("dataset-2_", "bandai2"),
            ("bandai2_", "bandai2"),
        ] {
            if let Some(rest) = stem.strip_prefix(prefix) {
                let parts: Vec<&str> = rest.split('_').collect();
                if parts.len() != 3 {
                    return None;
                }
                let take = parts[2].parse().ok()?;
                return Some(clip(
                    dataset,
                    "bandai".into(),
                    parts[0],
                    parts[1],
                    take,
                    BANDAI_LICENCE,
                ));
            }
        }
        if not_motion(rel, stem) {
            return None;
        }
        // CMU: `SS_TT` (subject, trial), possibly with a prefix or a suffix.
        let parts: Vec<&str> = stem.split('_').collect();
        // Trial numbers may carry a suffix (`05_20-mb`): keep their leading digits.
        let digits = |t: &str| -> String { t.chars().take_while(|c| c.is_ascii_digit()).collect() };
        let parts: Vec<String> = parts.iter().map(|p| p.to_string()).collect();
        let parts: Vec<String> = parts
            .iter()
            .enumerate()
            .map(|(i, p)| {
                if i > 0 && parts[i - 1].chars().all(|c| c.is_ascii_digit()) {
                    digits(p)
                } else {
                    p.clone()
                }
            })
            .collect();
        if let Some(w) = parts.windows(2).find(|w| {
            (1..=3).contains(&w[0].len())
                && w[1].len() == 2
                && w[0].parse::<u32>().is_ok()
                && w[1].parse::<u32>().is_ok()
        }) {
            let take = w[1].parse().ok()?;
            return Some(clip(
                "cmu",
                format!("cmu{}", w[0]),
                &format!("{}_{}", w[0], w[1]),
                "-",
                take,
                CMU_LICENCE,
            ));
        }
        if stem.contains("pirouette") {
            return Some(clip(
                "cmu",
                "cmu-pirouette".into(),
                "pirouette",
                "-",
                1,
                CMU_LICENCE,
            ));
        }
        return None;
    }
    if ext == "txt" {
        let action = stem
            .strip_prefix("deepmimic_")
            .unwrap_or(stem)
            .strip_prefix("humanoid3d_")?;
        if action == "character" {
            return None;
        }
        return Some(clip(
            "deepmimic",
            "deepmimic".into(),
            action,
            "-",
            1,
            DEEPMIMIC_LICENCE,
        ));
    }
    None
}

/// The iClone clips held out in `test-hard`: climbing, sitting and lowering to the
/// ground (01_08, 01_14), bending over to scoop (02_06), swordplay (02_09), dance with a
/// raised leg, a cartwheel-like start and a grand jete (05_05, 05_06, 05_17), a
/// basketball shot (06_14).
pub const ICLONE_HARD: &[&str] = &[
    "01_08", "01_14", "02_06", "02_09", "05_05", "05_06", "05_17", "06_14",
];
/// The iClone clips of the validation split (a run, a dance, a dribble, a slow walk).
pub const ICLONE_VALIDATION: &[&str] = &["02_03", "05_11", "06_05", "07_05"];

/// Assign splits by the rules in the module docs.
fn assign(clips: &mut [Clip]) {
    let mut actions: std::collections::BTreeMap<String, Vec<String>> = Default::default();
    for c in clips.iter() {
        actions
            .entry(c.dataset.clone())
            .or_default()
            .push(c.action.clone());
    }
    for v in actions.values_mut() {
        v.sort();
        v.dedup();
    }
    for c in clips.iter_mut() {
        let action_no = actions[&c.dataset]
            .iter()
            .position(|a| *a == c.action)
            .unwrap_or(0);
        c.split = match c.dataset.as_str() {
            "bandai1" => match () {
                _ if c.style == "tired" || c.style == "musical" => Split::TestUnseen,
                _ if c.take >= 2 => Split::TestSeen,
                _ if c.action == "guide" => Split::Validation,
                _ => Split::Train,
            },
            "bandai2" => match () {
                _ if c.style == "elderly" => Split::TestUnseen,
                _ if c.take >= 2 && !action_no.is_multiple_of(2) => Split::Validation,
                _ if c.take >= 2 => Split::TestSeen,
                _ => Split::Train,
            },
            "cmu" => match c.actor.as_str() {
                "cmu61" | "cmu94" => Split::TestUnseen,
                _ if c.action == "60_05" || c.action == "131_03" => Split::TestSeen,
                _ => Split::Train,
            },
            "deepmimic" => match c.action.as_str() {
                "dance_b" | "spinkick" | "zombie_walk" => Split::TestUnseen,
                "jog" => Split::Validation,
                _ => Split::Train,
            },
            "cmu-martial" => match c.take {
                9 | 10 => Split::TestHard,
                8 => Split::Validation,
                _ => Split::Train,
            },
            "cmu-iclone" => match c.action.as_str() {
                a if ICLONE_HARD.contains(&a) => Split::TestHard,
                a if ICLONE_VALIDATION.contains(&a) => Split::Validation,
                _ => Split::Train,
            },
            // A clip known by its skeleton only is held out unless a rule says otherwise:
            // a user's motion never enters training silently.
            _ => Split::TestUnseen,
        };
    }
}

/// A user's split rules: `PATTERN SPLIT` pairs. The first pattern that matches a clip's
/// path (relative to its motion folder, `/`-separated; a pattern without `/` is also tried
/// on the file name alone) decides the clip's split, over the library's own rules. Every
/// rule must match at least one clip (a misspelt pattern is an error, not a silent no-op).
#[derive(Clone, Debug, Default)]
pub struct SplitRules {
    rules: Vec<(String, globset::GlobMatcher, Split)>,
}

impl SplitRules {
    /// No rules: the library's own splits.
    pub fn new() -> SplitRules {
        SplitRules::default()
    }

    /// Add a rule.
    pub fn push(&mut self, pattern: &str, split: Split) -> Result<()> {
        let glob = globset::Glob::new(pattern).map_err(|e| {
            Error::arg(
                "split rule",
                format!("pattern `{pattern}`: {e}; expected a glob like `walks/*.bvh`"),
            )
        })?;
        self.rules
            .push((pattern.to_owned(), glob.compile_matcher(), split));
        Ok(())
    }

    /// A rule written `PATTERN=SPLIT` (the command line's form).
    pub fn push_arg(&mut self, arg: &str) -> Result<()> {
        let (pattern, split) = arg.rsplit_once('=').ok_or_else(|| {
            Error::arg(
                "split rule",
                format!("`{arg}`; expected PATTERN=SPLIT, like `walks/*.bvh=test-unseen`"),
            )
        })?;
        self.push(pattern.trim(), split.trim().parse()?)
    }

    /// A split file: one `PATTERN SPLIT` pair a line; blank lines and lines starting
    /// with `#` are ignored. Errors name the file and line.
    pub fn parse(text: &str, file: &str) -> Result<SplitRules> {
        let mut rules = SplitRules::new();
        for (i, line) in text.lines().enumerate() {
            let line = line.trim();
            if line.is_empty() || line.starts_with('#') {
                continue;
            }
            let fields: Vec<&str> = line.split_whitespace().collect();
            let [pattern, split] = fields[..] else {
                return Err(Error::syntax(
                    file,
                    i + 1,
                    format!("`{line}`; expected `PATTERN SPLIT`, like `walks/*.bvh test-unseen`"),
                ));
            };
            let split: Split = split
                .parse()
                .map_err(|e: Error| Error::syntax(file, i + 1, e.to_string()))?;
            rules
                .push(pattern, split)
                .map_err(|e| Error::syntax(file, i + 1, e.to_string()))?;
        }
        Ok(rules)
    }

    /// Read a split file ([`SplitRules::parse`]).
    pub fn from_path(path: &Path) -> Result<SplitRules> {
        let text = std::fs::read_to_string(path).map_err(|e| Error::io(path, e))?;
        SplitRules::parse(&text, &path.display().to_string())
    }

    /// Append `other`'s rules after these.
    pub fn extend(&mut self, other: SplitRules) {
        self.rules.extend(other.rules);
    }

    /// Whether there are no rules.
    pub fn is_empty(&self) -> bool {
        self.rules.is_empty()
    }

    /// The index of the first rule matching `rel`, and its split.
    fn find(&self, rel: &Path) -> Option<(usize, Split)> {
        let name = rel.file_name().map(Path::new);
        self.rules.iter().enumerate().find_map(|(i, (p, m, s))| {
            let hit = m.is_match(rel) || (!p.contains('/') && name.is_some_and(|n| m.is_match(n)));
            hit.then_some((i, *s))
        })
    }
}

/// Where motion comes from: one or more folders (searched recursively) and the user's
/// split rules.
#[derive(Clone, Debug, Default)]
pub struct Sources {
    /// Motion folders, each holding any of the layouts [`catalogue`] knows.
    pub roots: Vec<PathBuf>,
    /// Splits given by the user, over the library's own.
    pub rules: SplitRules,
}

/// What [`Sources::catalogue`] found.
#[derive(Clone, Debug)]
pub struct Catalogue {
    /// Every clip, sorted by folder then path, with its split.
    pub clips: Vec<Clip>,
    /// Files passed over, one line each saying why (a BVH file whose skeleton no family
    /// matches).
    pub skipped: Vec<String>,
}

impl Sources {
    /// One folder, the library's own splits.
    pub fn one(root: &Path) -> Sources {
        Sources {
            roots: vec![root.to_path_buf()],
            rules: SplitRules::new(),
        }
    }

    /// Every clip of every folder. A file is a clip when its name says which data set it
    /// comes from (the module docs), or when it is a BVH file whose skeleton a family of
    /// [`retarget::Family`] matches (dataset `user`, actor its folder, action its file
    /// name, split `test-unseen` unless a rule says otherwise).
    pub fn catalogue(&self) -> Result<Catalogue> {
        if self.roots.is_empty() {
            return Err(Error::arg(
                "mocap",
                "no motion folder given; expected at least one",
            ));
        }
        let mut clips = Vec::new();
        let mut skipped = Vec::new();
        for root in &self.roots {
            let mut found = Vec::new();
            for rel in files_under(root)? {
                let name = rel.file_name().map(|n| n.to_string_lossy().to_string());
                if let Some(mut c) = identify(&rel) {
                    c.root = root.clone();
                    found.push(c);
                    continue;
                }
                let Some(stem) = name.as_deref().and_then(|n| n.strip_suffix(".bvh")) else {
                    continue;
                };
                if not_motion(&rel, stem) {
                    continue;
                }
                match skeleton_family(&root.join(&rel)) {
                    Ok(_) => found.push(Clip {
                        root: root.clone(),
                        path: rel.clone(),
                        dataset: "user".into(),
                        actor: rel
                            .parent()
                            .and_then(|p| p.file_name())
                            .map(|d| d.to_string_lossy().to_string())
                            .unwrap_or_else(|| "user".into()),
                        action: stem.to_owned(),
                        style: "-".into(),
                        take: 1,
                        licence: USER_LICENCE.into(),
                        split: Split::TestUnseen,
                        skip: 0,
                    }),
                    Err(e) => skipped.push(format!("skipped {}: {e}", root.join(&rel).display())),
                }
            }
            if found.is_empty() {
                return Err(Error::arg(
                    "mocap",
                    format!(
                        "{} holds no motion this library knows (Bandai-Namco, CMU, DeepMimic, \
                         or BVH files of a skeleton family it retargets); expected a folder \
                         like shared/data/mocap{}",
                        root.display(),
                        if skipped.is_empty() {
                            String::new()
                        } else {
                            format!(" ({})", skipped.join("; "))
                        }
                    ),
                ));
            }
            assign(&mut found);
            clips.extend(found);
        }
        let mut used = vec![false; self.rules.rules.len()];
        for c in clips.iter_mut() {
            if let Some((i, split)) = self.rules.find(&c.path) {
                c.split = split;
                used[i] = true;
            }
        }
        if let Some(i) = used.iter().position(|u| !u) {
            return Err(Error::arg(
                "split rule",
                format!(
                    "`{}` matches no clip of {}; expected a pattern over the clips' paths \
                     relative to their folder, like `walks/*.bvh`",
                    self.rules.rules[i].0,
                    self.roots
                        .iter()
                        .map(|r| r.display().to_string())
                        .collect::<Vec<_>>()
                        .join(", ")
                ),
            ));
        }
        Ok(Catalogue { clips, skipped })
    }
}

/// Every file under `root`, relative to it, sorted.
fn files_under(root: &Path) -> Result<Vec<PathBuf>> {
    let mut files = Vec::new();
    let mut stack = vec![root.to_path_buf()];
    while let Some(dir) = stack.pop() {
        let entries = std::fs::read_dir(&dir).map_err(|e| Error::io(&dir, e))?;
        for e in entries {
            let e = e.map_err(|e| Error::io(&dir, e))?;
            let p = e.path();
            // file_type does not follow symbolic links, so a link loop cannot trap us.
            let is_dir = e.file_type().map(|t| t.is_dir()).unwrap_or(false);
            if is_dir {
                stack.push(p);
            } else if let Ok(rel) = p.strip_prefix(root) {
                files.push(rel.to_path_buf());
            }
        }
    }
    files.sort();
    Ok(files)
}

/// The skeleton family of a BVH file, read from its HIERARCHY alone.
fn skeleton_family(path: &Path) -> Result<retarget::Family> {
    let text = std::fs::read_to_string(path).map_err(|e| Error::io(path, e))?;
    let file = path.display().to_string();
    let end = text
        .match_indices("MOTION")
        .find(|(i, _)| *i == 0 || text.as_bytes()[i - 1] == b'\n')
        .map_or(text.len(), |(i, _)| i);
    let header = format!("{}\nMOTION\nFrames: 0\nFrame Time: 0.01\n", &text[..end]);
    let bvh = crate::bvh::Bvh::parse_named(&header, &file)?;
    Ok(retarget::BvhRetarget::new(&bvh)?.family())
}

/// Every clip under `root` (searched recursively), sorted by path, with the library's
/// own splits ([`Sources::catalogue`] of one folder).
pub fn catalogue(root: &Path) -> Result<Vec<Clip>> {
    Ok(Sources::one(root).catalogue()?.clips)
}

/// The quarter turn about z that [`load`] gives every clip (x -> -y, y -> x; see the
/// module docs for why), exact.
pub fn clip_turn() -> Rotation3<f32> {
    Rotation3::from_basis_unchecked(&[-Vector3::y(), Vector3::x(), Vector3::z()])
}

/// Load a clip's motion onto the canonical skeleton, turned by [`clip_turn`]. DeepMimic
/// clips need the character file (`humanoid3d_character.txt`, or the repository copy's
/// `deepmimic_humanoid3d_character.txt`), found beside the clip or one folder up.
pub fn load(clip: &Clip) -> Result<Motion26> {
    let mut motion = retarget_clip(&clip.root, clip)?;
    let skip = (clip.skip as usize).min(motion.frames.len().saturating_sub(1));
    motion.frames.drain(..skip);
    motion.times.drain(..skip);
    if let Some(&t0) = motion.times.first() {
        motion.times.iter_mut().for_each(|t| *t -= t0);
    }
    let turn = clip_turn();
    for joint in motion.frames.iter_mut().flatten() {
        *joint = (turn * Vector3::from(*joint)).into();
    }
    Ok(motion)
}

fn retarget_clip(root: &Path, clip: &Clip) -> Result<Motion26> {
    let path = root.join(&clip.path);
    if clip.dataset == "deepmimic" {
        let dir = path.parent().unwrap_or(root);
        let candidates = [
            dir.join("humanoid3d_character.txt"),
            dir.join("deepmimic_humanoid3d_character.txt"),
            dir.join("../humanoid3d_character.txt"),
        ];
        let ch = candidates.iter().find(|p| p.is_file()).ok_or_else(|| {
            Error::arg(
                "mocap",
                format!("no humanoid3d_character.txt beside {}", path.display()),
            )
        })?;
        let ch = retarget::DeepMimicCharacter::from_path(ch)?;
        let m = retarget::DeepMimicMotion::from_path(&path)?;
        return retarget::retarget_deepmimic(&ch, &m);
    }
    retarget::load_bvh(&path, None)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn id(p: &str) -> Clip {
        identify(Path::new(p)).unwrap()
    }

    /// The turn after the SDK's rotation is the mapping the data engine used before,
    /// `(x, y, z)_file -> (x, -z, y)`, bit for bit.
    #[test]
    fn clip_turn_restores_the_old_mapping() {
        let sdk = pvhpose::rig::grid_rotation_for(pvhpose::Axis::PosY).inverse();
        for p in [[1.0f64, 2.0, 3.0], [-0.37, 1.0e-3, 12.5], [0.1, -0.2, 0.3]] {
            let z_up = sdk * Vector3::from(p);
            let turned = clip_turn() * z_up.map(|v| v as f32);
            let old = [p[0], -p[2], p[1]].map(|v| v as f32);
            assert_eq!(<[f32; 3]>::from(turned), old, "{p:?}");
        }
        assert_eq!(clip_turn().matrix().determinant(), 1.0);
    }

    #[test]
    fn names_are_understood() {
        let c = id("bandai1/data/dataset-1_walk-left_sad_002.bvh");
        assert_eq!(
            (
                c.dataset.as_str(),
                c.action.as_str(),
                c.style.as_str(),
                c.take
            ),
            ("bandai1", "walk-left", "sad", 2)
        );
        let c = id("bandai1_walk_normal_001_60f.bvh");
        assert_eq!(
            (c.dataset.as_str(), c.action.as_str(), c.take),
            ("bandai1", "walk", 1)
        );
        let c = id("cmu/salsa_beemsoft/61_05_scaled.bvh");
        assert_eq!(
            (c.actor.as_str(), c.action.as_str(), c.take),
            ("cmu61", "61_05", 5)
        );
        let c = id("cmu/CreativeInquiry/05_20-mb.bvh");
        assert_eq!(
            (c.actor.as_str(), c.action.as_str(), c.take),
            ("cmu05", "05_20", 20)
        );
        let c = id("cmu_ci_05_20-mb_60f.bvh");
        assert_eq!(c.action, "05_20");
        let c = id("cmu_ci_pirouette_daz_60f.bvh");
        assert_eq!(c.actor, "cmu-pirouette");
        let c = id("deepmimic/motions/humanoid3d_backflip.txt");
        assert_eq!(
            (c.dataset.as_str(), c.action.as_str()),
            ("deepmimic", "backflip")
        );
        assert!(identify(Path::new("deepmimic/humanoid3d_character.txt")).is_none());
        assert!(identify(Path::new("bandai1/data/dataset-1_walk_normal_001.json")).is_none());
        assert!(identify(Path::new("handcheck.bvh")).is_none());
    }

    #[test]
    fn split_rules() {
        let mut clips: Vec<Clip> = [
            "dataset-1_walk_tired_001.bvh",
            "dataset-1_walk_normal_002.bvh",
            "dataset-1_guide_normal_001.bvh",
            "dataset-1_walk_normal_001.bvh",
            "cmu/94_01.bvh",
            "cmu/131_03.bvh",
            "cmu/131_01.bvh",
            "humanoid3d_zombie_walk.txt",
            "humanoid3d_jog.txt",
            "humanoid3d_walk.txt",
        ]
        .iter()
        .map(|p| id(p))
        .collect();
        assign(&mut clips);
        let got: Vec<Split> = clips.iter().map(|c| c.split).collect();
        use Split::*;
        assert_eq!(
            got,
            vec![
                TestUnseen, TestSeen, Validation, Train, TestUnseen, TestSeen, Train, TestUnseen,
                Validation, Train
            ]
        );
    }

    #[test]
    fn bad_split_name() {
        let e = "testing".parse::<Split>().unwrap_err();
        assert_eq!(
            e.to_string(),
            "invalid `split`: `testing`; expected train, validation, test-seen, test-unseen or test-hard"
        );
    }
}
