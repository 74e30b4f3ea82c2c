//! A BVH (Biovision hierarchy) reader with forward kinematics.
//!
//! # What is read
//!
//! - `HIERARCHY` with one or more `ROOT`s, nested `JOINT`s and `End Site`s, each with an
//!   `OFFSET` and (not for end sites) an optional `CHANNELS n ...` line. Channels may come
//!   in any number (0 to 6) and any order: `Xposition Yposition Zposition Zrotation
//!   Xrotation Yrotation`, `Zrotation Yrotation Xrotation`, rotation-only joints... Channel
//!   names are matched case-insensitively. Braces may sit on their own lines or at the end
//!   of the `JOINT` line; a joint name is everything between `JOINT` and `{`.
//! - `MOTION`, `Frames: n`, `Frame Time: t` (seconds), then exactly `n` frame lines, each
//!   with one value per declared channel, in declaration order. Blank lines are ignored.
//!
//! Errors ([`crate::Error`]) carry the file and 1-based line: a truncated file
//! ([`Error::Truncated`]), a malformed number or keyword ([`Error::Syntax`]), a frame with
//! the wrong number of values ([`Error::FrameLength`]), an unknown channel
//! ([`Error::UnknownChannel`]). Nothing in here panics on bad input.
//!
//! # Kinematics
//!
//! Rotation channels are in degrees and compose in the order they are listed, as
//! intrinsic rotations: `CHANNELS 3 Zrotation Xrotation Yrotation` gives the joint's local
//! rotation `R = Rz(z) * Rx(x) * Ry(y)`, acting on column vectors of the joint's frame.
//! A joint's local translation is its `OFFSET`, except that each position channel
//! **replaces** the corresponding offset component (the Bandai-Namco files write the offset
//! again in every joint's position channels: adding them would double every bone). Then,
//! with `P` the parent's world transform, `world = P * [R | t]`.
//!
//! # Units and world frame
//!
//! [`FkOptions`] scales every length to metres ([`Units`]: centimetres 0.01, CMU units
//! 0.056444 = (1/0.45) x 2.54 / 100, metres 1, ...) and takes the file's up axis (`+y`
//! for BVH) onto `+z` with the SDK's own up-axis rotation, the one that takes a rig's
//! world into its z-up grid frame ([`pvhpose::rig::grid_rotation_for`], inverted), so
//! the data engine and the SDK have one convention: for `+y` up,
//! `(x, y, z)_bvh -> (z, x, y)`. It is a proper rotation (a signed permutation of the
//! axes), so the left side of a captured body stays its left side. Positions of every
//! joint *and* every end site come out per frame in that metric z-up world.

use std::path::Path;

use nalgebra::{Point3, Rotation3, Vector3};
use pvhpose::rig::grid_rotation_for;
use pvhpose::Axis;

use crate::{Error, Result};

/// One BVH channel.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Channel {
    /// Translation along the joint's parent-frame x.
    Xposition,
    /// Translation along y.
    Yposition,
    /// Translation along z.
    Zposition,
    /// Rotation about x, degrees.
    Xrotation,
    /// Rotation about y, degrees.
    Yrotation,
    /// Rotation about z, degrees.
    Zrotation,
}

impl Channel {
    /// The channel with this BVH name (case-insensitive), e.g. `Zrotation`.
    pub fn from_name(name: &str) -> Option<Channel> {
        const ALL: [Channel; 6] = [
            Channel::Xposition,
            Channel::Yposition,
            Channel::Zposition,
            Channel::Xrotation,
            Channel::Yrotation,
            Channel::Zrotation,
        ];
        ALL.into_iter()
            .find(|c| c.name().eq_ignore_ascii_case(name))
    }

    /// The BVH name, e.g. `Zrotation`.
    pub fn name(self) -> &'static str {
        match self {
            Channel::Xposition => "Xposition",
            Channel::Yposition => "Yposition",
            Channel::Zposition => "Zposition",
            Channel::Xrotation => "Xrotation",
            Channel::Yrotation => "Yrotation",
            Channel::Zrotation => "Zrotation",
        }
    }

    /// The axis, 0 = x, 1 = y, 2 = z.
    pub fn axis(self) -> usize {
        match self {
            Channel::Xposition | Channel::Xrotation => 0,
            Channel::Yposition | Channel::Yrotation => 1,
            Channel::Zposition | Channel::Zrotation => 2,
        }
    }

    /// Whether this is a translation channel.
    pub fn is_position(self) -> bool {
        matches!(
            self,
            Channel::Xposition | Channel::Yposition | Channel::Zposition
        )
    }

    /// The rotation by `deg` degrees about this channel's axis (right-handed).
    fn rotation(self, deg: f64) -> Rotation3<f64> {
        Rotation3::from_axis_angle(&Vector3::ith_axis(self.axis()), deg.to_radians())
    }
}

/// A joint (or end site) of the hierarchy. Joints are stored parents first.
#[derive(Clone, Debug, PartialEq)]
pub struct Joint {
    /// The name as written; end sites are named `<parent>/end` (`/end2`, ... if a joint
    /// has several).
    pub name: String,
    /// Index of the parent joint; `None` for a `ROOT`.
    pub parent: Option<usize>,
    /// The `OFFSET`, in file units, in the parent's frame.
    pub offset: Vector3<f64>,
    /// The channels in declaration order (empty for end sites and channel-less joints).
    pub channels: Vec<Channel>,
    /// Index of this joint's first channel value within a frame.
    pub first_channel: usize,
    /// Whether this is an `End Site`.
    pub end_site: bool,
    /// The 1-based line where the joint is declared.
    pub line: usize,
}

/// Length units of a file, as a scale to metres.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Units {
    /// Metres (scale 1).
    Metres,
    /// Centimetres (scale 0.01): the Bandai-Namco sets, Daz exports.
    Centimetres,
    /// Millimetres (scale 0.001).
    Millimetres,
    /// Inches (scale 0.0254).
    Inches,
    /// The CMU database's units: (1/0.45) x 2.54 / 100 = 0.056444 m per unit.
    Cmu,
    /// Any other scale: metres per file unit (finite, > 0).
    Scale(f64),
}

impl Units {
    /// Metres per file unit.
    pub fn scale(self) -> f64 {
        match self {
            Units::Metres => 1.0,
            Units::Centimetres => 0.01,
            Units::Millimetres => 0.001,
            Units::Inches => 0.0254,
            Units::Cmu => (1.0 / 0.45) * 2.54 / 100.0,
            Units::Scale(s) => s,
        }
    }
}

/// How forward kinematics expresses its results.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FkOptions {
    /// Metres per file unit (see [`Units::scale`]).
    pub scale: f64,
    /// The file's up axis; it is rotated onto +z (by the inverse of
    /// [`pvhpose::rig::grid_rotation_for`]). BVH files are `+y`.
    pub up: Axis,
}

impl FkOptions {
    /// These units, with the BVH convention `+y` up.
    pub fn new(units: Units) -> FkOptions {
        FkOptions {
            scale: units.scale(),
            up: Axis::PosY,
        }
    }

    /// The same with another source up axis.
    pub fn with_up(mut self, up: Axis) -> FkOptions {
        self.up = up;
        self
    }

    /// Raw file units and axes (scale 1, `+z` "up": no rotation), for checking a file.
    pub fn raw() -> FkOptions {
        FkOptions {
            scale: 1.0,
            up: Axis::PosZ,
        }
    }

    fn check(&self) -> Result<()> {
        if !(self.scale.is_finite() && self.scale > 0.0) {
            return Err(Error::arg(
                "scale",
                format!(
                    "{}; expected a finite number of metres per file unit > 0",
                    self.scale
                ),
            ));
        }
        Ok(())
    }
}

impl Default for FkOptions {
    /// Metres, `+y` up.
    fn default() -> Self {
        FkOptions::new(Units::Metres)
    }
}

/// A joint's world transform in one frame: `position` in metres (z up, after
/// [`FkOptions`]), `rotation` taking the joint's local frame to the world.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JointPose {
    /// World position, metres.
    pub position: Point3<f64>,
    /// World orientation of the joint's frame (columns: its axes in the world).
    pub rotation: Rotation3<f64>,
}

impl Default for JointPose {
    fn default() -> Self {
        JointPose {
            position: Point3::origin(),
            rotation: Rotation3::identity(),
        }
    }
}

/// A parsed BVH file: hierarchy and motion.
#[derive(Clone, Debug)]
pub struct Bvh {
    source: String,
    joints: Vec<Joint>,
    num_channels: usize,
    frame_time: f64,
    num_frames: usize,
    values: Vec<f64>,
}

/// A token of the hierarchy with its 1-based line.
struct Tok<'a> {
    text: &'a str,
    line: usize,
}

struct Tokens<'a> {
    toks: Vec<Tok<'a>>,
    pos: usize,
    last_line: usize,
    file: &'a str,
}

impl<'a> Tokens<'a> {
    fn next(&mut self, what: &str) -> Result<&Tok<'a>> {
        match self.toks.get(self.pos) {
            Some(t) => {
                self.pos += 1;
                Ok(t)
            }
            None => Err(Error::truncated(
                self.file,
                self.last_line,
                format!("the file ends inside the HIERARCHY; expected {what}"),
            )),
        }
    }

    fn peek(&self) -> Option<&Tok<'a>> {
        self.toks.get(self.pos)
    }

    fn number(&mut self, what: &str) -> Result<f64> {
        let file = self.file;
        let t = self.next(what)?;
        parse_number(t.text).ok_or_else(|| {
            Error::syntax(
                file,
                t.line,
                format!(
                    "{what}: `{}`; expected a finite number within +-{MAX_VALUE}",
                    t.text
                ),
            )
        })
    }
}

/// Largest magnitude of any number in a BVH file (offsets in file units, positions,
/// angles in degrees): a kilometre in centimetres, thousands of turns. More is no body
/// and no motion but a damaged or hostile file, and would overflow what is computed
/// from it.
pub const MAX_VALUE: f64 = 1.0e6;

fn parse_number(s: &str) -> Option<f64> {
    s.parse::<f64>().ok().filter(|v| v.abs() <= MAX_VALUE)
}

impl Bvh {
    /// Reads and parses a BVH file. Errors name the file and line.
    pub fn from_path(path: impl AsRef<Path>) -> Result<Bvh> {
        let path = path.as_ref();
        let bytes = pvhpose::files::read(path, pvhpose::files::Limit::Motion)?;
        let text = String::from_utf8_lossy(&bytes);
        Bvh::parse_named(&text, &path.display().to_string())
    }

    /// Parses BVH text; errors name the file as `<memory>`.
    pub fn parse(text: &str) -> Result<Bvh> {
        Bvh::parse_named(text, "<memory>")
    }

    /// Parses BVH text; errors name the file as `name`.
    pub fn parse_named(text: &str, name: &str) -> Result<Bvh> {
        // Split at the line that starts with MOTION.
        let mut toks = Vec::new();
        let mut motion_line = None;
        let mut last_line = 0;
        let mut lines = text.lines().enumerate();
        for (i, line) in lines.by_ref() {
            let ln = i + 1;
            last_line = ln;
            let mut it = line.split_ascii_whitespace().peekable();
            if it.peek() == Some(&"MOTION") {
                motion_line = Some(ln);
                break;
            }
            for t in it {
                toks.push(Tok { text: t, line: ln });
            }
        }
        let mut tk = Tokens {
            toks,
            pos: 0,
            last_line,
            file: name,
        };
        let joints = parse_hierarchy(&mut tk)?;
        if let Some(t) = tk.peek() {
            return Err(Error::syntax(
                name,
                t.line,
                format!(
                    "unexpected `{}` after the last ROOT; expected `ROOT` or `MOTION`",
                    t.text
                ),
            ));
        }
        let Some(motion_line) = motion_line else {
            return Err(Error::truncated(
                name,
                last_line,
                "no MOTION section after the HIERARCHY",
            ));
        };
        let num_channels = joints.iter().map(|j| j.channels.len()).sum::<usize>();

        // Frames: n / Frame Time: t, on the next non-blank lines.
        let mut header = Vec::new();
        let mut header_line = motion_line;
        while header.len() < 2 {
            let Some((i, line)) = lines.next() else {
                let what = if header.is_empty() {
                    "`Frames: n`"
                } else {
                    "`Frame Time: t`"
                };
                return Err(Error::truncated(
                    name,
                    header_line,
                    format!("the MOTION section ends before {what}"),
                ));
            };
            header_line = i + 1;
            if line.trim().is_empty() {
                continue;
            }
            header.push((i + 1, line));
        }
        let (fl, frames_text) = header[0];
        let num_frames = match frames_text.trim().strip_prefix("Frames:") {
            Some(v) => v.trim().parse::<usize>().map_err(|_| {
                Error::syntax(
                    name,
                    fl,
                    format!(
                        "`Frames:` must be followed by a whole number of frames, found `{}`",
                        v.trim()
                    ),
                )
            })?,
            None => {
                return Err(Error::syntax(
                    name,
                    fl,
                    format!(
                        "expected `Frames: n` after MOTION, found `{}`",
                        frames_text.trim()
                    ),
                ))
            }
        };
        let (tl, time_text) = header[1];
        let rest = time_text.trim().strip_prefix("Frame").map(str::trim_start);
        let frame_time = match rest.and_then(|r| r.strip_prefix("Time:")) {
            Some(v) => match parse_number(v.trim()) {
                Some(t) if (1e-4..=10.0).contains(&t) => t,
                _ => {
                    return Err(Error::syntax(
                        name,
                        tl,
                        format!(
                            "`Frame Time:` must be 0.0001 to 10 seconds, found `{}`",
                            v.trim()
                        ),
                    ))
                }
            },
            None => {
                return Err(Error::syntax(
                    name,
                    tl,
                    format!(
                        "expected `Frame Time: t` after `Frames:`, found `{}`",
                        time_text.trim()
                    ),
                ))
            }
        };

        if num_channels == 0 && num_frames > 0 {
            return Err(Error::syntax(
                name,
                tl,
                format!(
                    "`Frames: {num_frames}` but the HIERARCHY declares no CHANNELS; expected \
                     at least the root's channels"
                ),
            ));
        }
        let mut values = Vec::with_capacity(
            num_frames
                .saturating_mul(num_channels)
                // Never more than the text can hold (two bytes per value at least).
                .min(text.len() / 2 + 1),
        );
        let mut frame = 0usize;
        let mut last = tl;
        if num_channels > 0 {
            for (i, line) in lines {
                let ln = i + 1;
                let before = values.len();
                let mut got = 0usize;
                for t in line.split_ascii_whitespace() {
                    got += 1;
                    if got > num_channels {
                        continue;
                    }
                    match parse_number(t) {
                        Some(v) => values.push(v),
                        None => {
                            return Err(Error::syntax(
                                name,
                                ln,
                                format!(
                                    "frame {frame}, value {got} (channel {} of joint `{}`): `{t}`; expected a finite number within +-{MAX_VALUE}",
                                    channel_name(&joints, got - 1),
                                    channel_joint(&joints, got - 1)
                                ),
                            ))
                        }
                    }
                }
                if got == 0 {
                    continue;
                }
                last = ln;
                if frame >= num_frames {
                    return Err(Error::syntax(
                        name,
                        ln,
                        format!("more frame lines than the {num_frames} declared by `Frames:`"),
                    ));
                }
                if got != num_channels {
                    values.truncate(before);
                    return Err(Error::FrameLength {
                        file: name.to_owned(),
                        line: ln,
                        frame,
                        got,
                        expected: num_channels,
                    });
                }
                frame += 1;
            }
            if frame < num_frames {
                return Err(Error::truncated(
                    name,
                    last,
                    format!(
                        "`Frames: {num_frames}` declared but the file ends after {frame} frame lines"
                    ),
                ));
            }
        }
        Ok(Bvh {
            source: name.to_owned(),
            joints,
            num_channels,
            frame_time,
            num_frames,
            values,
        })
    }

    /// The file name used in error messages (`<memory>` for parsed text).
    pub fn source(&self) -> &str {
        &self.source
    }

    /// All joints and end sites, parents first.
    pub fn joints(&self) -> &[Joint] {
        &self.joints
    }

    /// The joint (or end site) names, in joint order.
    pub fn joint_names(&self) -> Vec<&str> {
        self.joints.iter().map(|j| j.name.as_str()).collect()
    }

    /// Index of the first joint with this exact name.
    pub fn find(&self, name: &str) -> Option<usize> {
        self.joints.iter().position(|j| j.name == name)
    }

    /// The joints' `OFFSET`s, in file units and file axes.
    pub fn offsets(&self) -> Vec<Vector3<f64>> {
        self.joints.iter().map(|j| j.offset).collect()
    }

    /// The first end site below joint `joint`, if any.
    pub fn end_site_of(&self, joint: usize) -> Option<usize> {
        self.joints
            .iter()
            .position(|j| j.end_site && j.parent == Some(joint))
    }

    /// Total channels, i.e. values per frame.
    pub fn num_channels(&self) -> usize {
        self.num_channels
    }

    /// Number of frames.
    pub fn num_frames(&self) -> usize {
        self.num_frames
    }

    /// Seconds per frame (`Frame Time`).
    pub fn frame_time(&self) -> f64 {
        self.frame_time
    }

    /// Frames per second, `1 / Frame Time`.
    pub fn fps(&self) -> f64 {
        1.0 / self.frame_time
    }

    /// The raw channel values of frame `frame` (file units, degrees), or `None` if out of
    /// range.
    pub fn frame(&self, frame: usize) -> Option<&[f64]> {
        if frame >= self.num_frames {
            return None;
        }
        let c = self.num_channels;
        self.values.get(frame * c..(frame + 1) * c)
    }

    /// Forward kinematics of one frame into `out` (resized to one entry per joint and end
    /// site). Allocation-free when `out` already has the right length.
    pub fn fk_into(&self, frame: usize, opts: &FkOptions, out: &mut Vec<JointPose>) -> Result<()> {
        opts.check()?;
        let Some(vals) = self.frame(frame) else {
            return Err(Error::arg(
                "frame",
                format!(
                    "{frame} is out of range; `{}` has {} frames",
                    self.source, self.num_frames
                ),
            ));
        };
        let world = grid_rotation_for(opts.up).inverse();
        out.resize(self.joints.len(), JointPose::default());
        for (i, j) in self.joints.iter().enumerate() {
            let mut t = j.offset;
            let mut r = Rotation3::identity();
            for (k, c) in j.channels.iter().enumerate() {
                let v = vals[j.first_channel + k];
                if c.is_position() {
                    t[c.axis()] = v;
                } else {
                    r *= c.rotation(v);
                }
            }
            let (pp, pr) = match j.parent {
                Some(p) => (out[p].position, out[p].rotation),
                None => (Point3::origin(), world),
            };
            out[i] = JointPose {
                position: pp + pr * (t * opts.scale),
                rotation: pr * r,
            };
        }
        Ok(())
    }

    /// World positions (metres, z up) of every joint and end site in frame `frame`.
    pub fn positions(&self, frame: usize, opts: &FkOptions) -> Result<Vec<Point3<f64>>> {
        let mut poses = Vec::with_capacity(self.joints.len());
        self.fk_into(frame, opts, &mut poses)?;
        Ok(poses.into_iter().map(|p| p.position).collect())
    }

    /// World positions of every joint in every frame, frame-major:
    /// `out[f * joints().len() + j]`.
    pub fn all_positions(&self, opts: &FkOptions) -> Result<Vec<Point3<f64>>> {
        let n = self.joints.len();
        let mut out = Vec::with_capacity(n * self.num_frames);
        let mut poses = Vec::with_capacity(n);
        for f in 0..self.num_frames {
            self.fk_into(f, opts, &mut poses)?;
            out.extend(poses.iter().map(|p| p.position));
        }
        Ok(out)
    }
}

fn channel_joint(joints: &[Joint], index: usize) -> &str {
    joints
        .iter()
        .find(|j| index >= j.first_channel && index < j.first_channel + j.channels.len())
        .map(|j| j.name.as_str())
        .unwrap_or("?")
}

fn channel_name(joints: &[Joint], index: usize) -> &'static str {
    joints
        .iter()
        .find(|j| index >= j.first_channel && index < j.first_channel + j.channels.len())
        .and_then(|j| j.channels.get(index - j.first_channel))
        .map(|c| c.name())
        .unwrap_or("?")
}

fn parse_hierarchy(tk: &mut Tokens<'_>) -> Result<Vec<Joint>> {
    let file = tk.file;
    let first = tk.next("`HIERARCHY`")?;
    if first.text != "HIERARCHY" {
        return Err(Error::syntax(
            file,
            first.line,
            format!(
                "expected `HIERARCHY` at the start of a BVH file, found `{}`",
                first.text
            ),
        ));
    }
    let mut joints: Vec<Joint> = Vec::new();
    let mut channels = 0usize;
    // Stack of open joints (index into `joints`).
    let mut stack: Vec<usize> = Vec::new();
    loop {
        let Some(t) = tk.peek() else {
            if let Some(&open) = stack.last() {
                return Err(Error::truncated(
                    file,
                    tk.last_line,
                    format!(
                        "the file ends inside the HIERARCHY: joint `{}` (line {}) is not closed with `}}`",
                        joints[open].name, joints[open].line
                    ),
                ));
            }
            if joints.is_empty() {
                return Err(Error::truncated(
                    file,
                    tk.last_line,
                    "the HIERARCHY has no ROOT joint",
                ));
            }
            return Ok(joints);
        };
        let (text, line) = (t.text, t.line);
        match text {
            "ROOT" | "JOINT" | "End" => {
                if text == "ROOT" && !stack.is_empty() {
                    return Err(Error::syntax(
                        file,
                        line,
                        "`ROOT` inside another joint; expected `JOINT`, `End Site` or `}`",
                    ));
                }
                if text != "ROOT" && stack.is_empty() {
                    return Err(Error::syntax(
                        file,
                        line,
                        format!("`{text}` outside any joint; expected `ROOT` or `MOTION`"),
                    ));
                }
                tk.pos += 1;
                let parent = stack.last().copied();
                let mut name_parts = Vec::new();
                loop {
                    let n = tk.next("a joint name followed by `{`")?;
                    if n.text == "{" {
                        break;
                    }
                    if let Some(stripped) = n.text.strip_suffix('{') {
                        if !stripped.is_empty() {
                            name_parts.push(stripped);
                        }
                        break;
                    }
                    if n.line != line {
                        return Err(Error::syntax(
                            file,
                            n.line,
                            format!(
                                "expected `{{` to open `{text} {}` (line {line}), found `{}`",
                                name_parts.join(" "),
                                n.text
                            ),
                        ));
                    }
                    name_parts.push(n.text);
                }
                let end_site = text == "End";
                let name = if end_site {
                    if name_parts != ["Site"] {
                        return Err(Error::syntax(
                            file,
                            line,
                            format!("expected `End Site`, found `End {}`", name_parts.join(" ")),
                        ));
                    }
                    let p = parent.unwrap_or(0);
                    let k = joints
                        .iter()
                        .filter(|j| j.end_site && j.parent == Some(p))
                        .count();
                    let base = &joints[p].name;
                    if k == 0 {
                        format!("{base}/end")
                    } else {
                        format!("{base}/end{}", k + 1)
                    }
                } else {
                    if name_parts.is_empty() {
                        return Err(Error::syntax(
                            file,
                            line,
                            format!("`{text}` without a name; expected `{text} <name> {{`"),
                        ));
                    }
                    let name = name_parts.join(" ");
                    if let Some(other) = joints.iter().find(|j| !j.end_site && j.name == name) {
                        return Err(Error::syntax(
                            file,
                            line,
                            format!(
                                "joint name `{name}` is used twice (lines {} and {line}); expected unique names",
                                other.line
                            ),
                        ));
                    }
                    name
                };
                if let Some(p) = parent {
                    if joints[p].end_site {
                        return Err(Error::syntax(
                            file,
                            line,
                            format!("`{text}` inside an End Site; an End Site holds only `OFFSET`"),
                        ));
                    }
                }
                joints.push(Joint {
                    name,
                    parent,
                    offset: Vector3::zeros(),
                    channels: Vec::new(),
                    first_channel: channels,
                    end_site,
                    line,
                });
                stack.push(joints.len() - 1);
                // Body: OFFSET and CHANNELS, in either order, before children.
                let mut have_offset = false;
                while let Some(b) = tk.peek() {
                    let (bt, bl) = (b.text, b.line);
                    let cur = joints.len() - 1;
                    match bt {
                        "OFFSET" => {
                            tk.pos += 1;
                            let what = format!("OFFSET of `{}`", joints[cur].name);
                            let x = tk.number(&what)?;
                            let y = tk.number(&what)?;
                            let z = tk.number(&what)?;
                            joints[cur].offset = Vector3::new(x, y, z);
                            have_offset = true;
                        }
                        "CHANNELS" => {
                            tk.pos += 1;
                            if end_site {
                                return Err(Error::syntax(
                                    file,
                                    bl,
                                    format!(
                                        "`CHANNELS` in End Site of `{}`; an End Site holds only `OFFSET`",
                                        joints[cur].name
                                    ),
                                ));
                            }
                            if !joints[cur].channels.is_empty() {
                                return Err(Error::syntax(
                                    file,
                                    bl,
                                    format!(
                                        "second `CHANNELS` line for joint `{}`",
                                        joints[cur].name
                                    ),
                                ));
                            }
                            let nt = tk.next("the number of channels")?;
                            let n = nt.text.parse::<usize>().ok().filter(|n| *n <= 6);
                            let Some(n) = n else {
                                return Err(Error::syntax(
                                    file,
                                    nt.line,
                                    format!(
                                        "CHANNELS of `{}`: expected a channel count 0 to 6, found `{}`",
                                        joints[cur].name, nt.text
                                    ),
                                ));
                            };
                            let mut chans = Vec::with_capacity(n);
                            for _ in 0..n {
                                let c = tk.next("a channel name")?;
                                match Channel::from_name(c.text) {
                                    Some(ch) if chans.contains(&ch) => {
                                        return Err(Error::syntax(
                                            file,
                                            c.line,
                                            format!(
                                                "joint `{}`: channel `{}` listed twice",
                                                joints[cur].name, c.text
                                            ),
                                        ))
                                    }
                                    Some(ch) => chans.push(ch),
                                    None => {
                                        return Err(Error::UnknownChannel {
                                            file: file.to_owned(),
                                            line: c.line,
                                            joint: joints[cur].name.clone(),
                                            channel: c.text.to_owned(),
                                        })
                                    }
                                }
                            }
                            channels += n;
                            joints[cur].channels = chans;
                        }
                        _ => break,
                    }
                }
                if !have_offset {
                    let cur = joints.len() - 1;
                    let found = tk.peek().map(|t| t.text).unwrap_or("the end of the file");
                    return Err(Error::syntax(
                        file,
                        tk.peek().map(|t| t.line).unwrap_or(tk.last_line),
                        format!(
                            "`{}` (line {line}) has no OFFSET; expected `OFFSET x y z`, found `{found}`",
                            joints[cur].name
                        ),
                    ));
                }
            }
            "}" => {
                tk.pos += 1;
                if stack.pop().is_none() {
                    return Err(Error::syntax(file, line, "`}` without a matching `{`"));
                }
            }
            other => {
                let expected = if stack.is_empty() {
                    "`ROOT` or `MOTION`"
                } else {
                    "`JOINT`, `End Site` or `}`"
                };
                return Err(Error::syntax(
                    file,
                    line,
                    format!("unexpected `{other}`; expected {expected}"),
                ));
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The channel rotations are the textbook right-handed ones, `Rz(90)` taking x to y.
    #[test]
    fn channel_rotations_are_right_handed() {
        let cases = [
            (Channel::Xrotation, Vector3::y(), Vector3::z()),
            (Channel::Yrotation, Vector3::z(), Vector3::x()),
            (Channel::Zrotation, Vector3::x(), Vector3::y()),
        ];
        for (c, from, to) in cases {
            assert!((c.rotation(90.0) * from - to).norm() < 1e-15, "{c:?}");
            assert_eq!(c.rotation(0.0), Rotation3::identity());
        }
    }

    /// A `+y` file is brought to z up as the SDK takes a `+y`-up rig's world into its
    /// grid frame: `(x, y, z) -> (z, x, y)`.
    #[test]
    fn y_up_files_use_the_sdk_rotation() {
        let text = "HIERARCHY\nROOT r\n{\n OFFSET 1 2 3\n CHANNELS 1 Xrotation\n}\n\
                    MOTION\nFrames: 1\nFrame Time: 0.5\n0\n";
        let bvh = Bvh::parse(text).expect("parse");
        let p = bvh
            .positions(0, &FkOptions::new(Units::Metres))
            .expect("fk");
        assert_eq!(p, [Point3::new(3.0, 1.0, 2.0)]);
        let raw = bvh.positions(0, &FkOptions::raw()).expect("fk");
        assert_eq!(raw, [Point3::new(1.0, 2.0, 3.0)]);
    }

    #[test]
    fn cmu_scale() {
        assert!((Units::Cmu.scale() - 0.056444).abs() < 1e-6);
    }
}
