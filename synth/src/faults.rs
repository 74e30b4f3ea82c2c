//! Segmentation faults for rendered soft mattes: the ways a real person-segmentation
//! network or background subtractor gets a matte wrong, applied to a clean rendered
//! matte (see [`crate::silhouette`]) so that training data looks like real mattes.
//!
//! Each fault is drawn from the caller's seeded [`Rng`] with the probabilities and
//! sizes of a [`FaultProfile`]; [`apply`] changes the matte in place and returns the
//! [`AppliedFaults`] it actually applied, for the sample's metadata.
//!
//! # Conventions
//!
//! - A matte is `width * height` f32 coverages in [0, 1], row-major, as
//!   [`crate::silhouette::render`] writes it. Pixel `(x, y)` has its centre at the
//!   pixel coordinates `(x, y)` (the convention of [`pvhpose::Camera`]).
//! - Sizes of geometric faults are fractions of the projected body height in this view,
//!   [`FaultContext::body_height_px`], so a hole in a far-away person is as large,
//!   relative to the body, as one in a person close by.
//! - Probabilities are per camera image unless a field says otherwise. Probabilities
//!   outside [0, 1] are clamped, NaN counts as 0; no input makes [`apply`] panic.
//!
//! # Order of application
//!
//! 1. geometric faults, in this order: missing extremities, holes, shadow, false
//!    positives (each drawn on the matte as it is after the previous ones);
//! 2. blur;
//! 3. noise;
//! 4. the whole-view overrides: a dropped camera (all 1.0) replaces everything, a
//!    mis-exposed view floods most of the image over what is there.
//!
//! A dropped camera's decision is drawn first and, when it fires, nothing else is done
//! (nothing else would survive), so its [`AppliedFaults`] is [`AppliedFaults::DROP_CAMERA`]
//! alone.
//!
//! # Cost
//!
//! Shapes touch only their bounding boxes; blur is separable (direct taps for radii up
//! to 8 px, running sums beyond); noise is one draw per pixel from eight interleaved
//! xorshift32 lanes seeded from the caller's generator (shifts and xors only, so it
//! vectorises). The `realistic` profile takes well under a
//! millisecond on a 480x270 image, and nothing allocates once `scratch` is warm.

use rand::RngExt;
use serde::{Deserialize, Serialize};

use crate::rng::Rng;

/// The most holes or false-positive blobs one image gets, whatever a profile's count.
pub const MAX_COUNT: u32 = 64;

/// How often and how strongly each fault happens. All probabilities are per camera
/// image unless noted; see each field for what real failure it models and its units.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct FaultProfile {
    /// Sensor and network noise: standard deviation (matte units, 0..1) of zero-mean,
    /// nearly Gaussian noise (a sum of four uniforms) added to every pixel, after which
    /// values are clamped to [0, 1] (so the background gains a faint positive haze).
    /// 0 = off.
    pub noise_sigma: f32,
    /// Soft edges and motion blur: radius in pixels of a box blur (window `2r + 1`
    /// pixels square, image edges replicated). 0 = off. Radii above the image's larger
    /// side are treated as that side.
    pub blur_radius: u32,
    /// Clothing that matches the background: `(probability, max count)`. When it fires,
    /// 1 to `max count` elliptical holes are punched at random points inside the
    /// silhouette (coverage > 0.5), each with semi-axes of 2-6 % of the body height and
    /// a depth of 70-100 % (the coverage is multiplied by `1 - depth`). Counts above
    /// [`MAX_COUNT`] are treated as it.
    pub holes: (f32, u32),
    /// Thin parts lost by segmentation (fingers, feet against the floor, hair):
    /// probability *per extremity* of [`FaultContext::extremities`] that a disc of
    /// radius 3.5-7 % of the body height around it is erased to 0.
    pub missing_extremity: f32,
    /// A cast shadow segmented as foreground: probability of one soft blob at the feet
    /// ([`FaultContext::feet`]), elongated along the image x axis (half-length 12-22 %
    /// of the body height, at least the feet's spread), 2.5-5 % high, centred a little
    /// below the feet (on the floor side, image +y) and shifted sideways; its peak
    /// value is 0.3-0.7, fading smoothly to 0 at its rim.
    pub shadow: f32,
    /// Moving background, reflections, other people: `(probability, max count)`. When
    /// it fires, 1 to `max count` soft elliptical blobs (semi-axes 2-8 % of the body
    /// height, at least 1.5 px, peak value 0.35-0.95) appear centred on background
    /// pixels (coverage < 0.05). Counts above [`MAX_COUNT`] are treated as it.
    pub false_positives: (f32, u32),
    /// A dead or unusable camera: probability that the matte is replaced by all 1.0
    /// (certainly foreground), which carves nothing from a visual hull; this is what an
    /// integrator passes for a camera it cannot segment.
    pub drop_camera: f32,
    /// A mis-exposed view (the background plate no longer matches): probability that
    /// the matte floods, every pixel outside a band of 0-30 % along one image side
    /// being raised to at least a smooth level of 0.6-1.0.
    pub misexposed: f32,
}

impl Default for FaultProfile {
    /// [`FaultProfile::none`].
    fn default() -> Self {
        FaultProfile::none()
    }
}

impl FaultProfile {
    /// The preset names [`FaultProfile::by_name`] knows.
    pub const NAMES: [&'static str; 3] = ["none", "realistic", "harsh"];

    /// No faults: [`apply`] leaves the matte unchanged, bit for bit.
    pub fn none() -> Self {
        FaultProfile {
            noise_sigma: 0.0,
            blur_radius: 0,
            holes: (0.0, 0),
            missing_extremity: 0.0,
            shadow: 0.0,
            false_positives: (0.0, 0),
            drop_camera: 0.0,
            misexposed: 0.0,
        }
    }

    /// What a good segmentation network gives on a real studio capture: noise 0.03,
    /// blur radius 1 px, holes (0.3, up to 2), missing extremity 0.08 per extremity,
    /// shadow 0.3, false positives (0.25, up to 2), dropped camera 0.02, mis-exposed
    /// 0.02.
    pub fn realistic() -> Self {
        FaultProfile {
            noise_sigma: 0.03,
            blur_radius: 1,
            holes: (0.3, 2),
            missing_extremity: 0.08,
            shadow: 0.3,
            false_positives: (0.25, 2),
            drop_camera: 0.02,
            misexposed: 0.02,
        }
    }

    /// A bad day (cluttered scene, poor light), for robustness training and stress
    /// tests: noise 0.08, blur radius 2 px, holes (0.6, up to 4), missing extremity
    /// 0.25 per extremity, shadow 0.6, false positives (0.6, up to 4), dropped camera
    /// 0.08, mis-exposed 0.08.
    pub fn harsh() -> Self {
        FaultProfile {
            noise_sigma: 0.08,
            blur_radius: 2,
            holes: (0.6, 4),
            missing_extremity: 0.25,
            shadow: 0.6,
            false_positives: (0.6, 4),
            drop_camera: 0.08,
            misexposed: 0.08,
        }
    }

    /// The preset called `name` (`none`, `realistic` or `harsh`, ASCII case
    /// ignored), or `None`.
    pub fn by_name(name: &str) -> Option<Self> {
        let name = name.trim();
        if name.eq_ignore_ascii_case("none") {
            Some(Self::none())
        } else if name.eq_ignore_ascii_case("realistic") {
            Some(Self::realistic())
        } else if name.eq_ignore_ascii_case("harsh") {
            Some(Self::harsh())
        } else {
            None
        }
    }
}

/// What [`apply`] needs to know about the view beyond the matte.
#[derive(Clone, Copy, Debug)]
pub struct FaultContext<'a> {
    /// Image width, pixels.
    pub width: u32,
    /// Image height, pixels.
    pub height: u32,
    /// Projected pixel positions of the extremities (hands, feet, head top) in this
    /// view; points that are not finite are skipped, points outside the image only
    /// touch the part of their disc that falls inside it.
    pub extremities: &'a [[f32; 2]],
    /// Projected pixel positions of the feet (where a shadow goes); non-finite points
    /// are skipped, and with none left there is no shadow.
    pub feet: &'a [[f32; 2]],
    /// Projected body height in this view, pixels; sizes holes, discs, shadows and
    /// false positives. Not finite or not positive: half the image height is used;
    /// values above four times the image's larger side are capped there.
    pub body_height_px: f32,
}

/// Which faults [`apply`] applied to one matte, as a bit set (for metadata).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct AppliedFaults {
    /// The union of the `AppliedFaults::*` bit constants.
    pub bits: u16,
}

impl AppliedFaults {
    /// At least one extremity disc was erased (and touched the image).
    pub const MISSING_EXTREMITY: u16 = 1 << 0;
    /// At least one hole was punched.
    pub const HOLES: u16 = 1 << 1;
    /// A shadow blob was drawn.
    pub const SHADOW: u16 = 1 << 2;
    /// At least one false-positive blob was drawn.
    pub const FALSE_POSITIVES: u16 = 1 << 3;
    /// The matte was blurred.
    pub const BLUR: u16 = 1 << 4;
    /// Noise was added.
    pub const NOISE: u16 = 1 << 5;
    /// The camera was dropped (matte all 1.0); no other bit is then set.
    pub const DROP_CAMERA: u16 = 1 << 6;
    /// The view was mis-exposed (flooded).
    pub const MISEXPOSED: u16 = 1 << 7;

    /// Every bit with its name (the [`FaultProfile`] field it comes from), in the order
    /// of application.
    pub const ALL: [(u16, &'static str); 8] = [
        (Self::MISSING_EXTREMITY, "missing_extremity"),
        (Self::HOLES, "holes"),
        (Self::SHADOW, "shadow"),
        (Self::FALSE_POSITIVES, "false_positives"),
        (Self::BLUR, "blur"),
        (Self::NOISE, "noise"),
        (Self::DROP_CAMERA, "drop_camera"),
        (Self::MISEXPOSED, "misexposed"),
    ];

    /// True when every bit of `bit` is set.
    pub fn contains(self, bit: u16) -> bool {
        self.bits & bit == bit
    }

    /// True when nothing was applied.
    pub fn is_empty(self) -> bool {
        self.bits == 0
    }

    /// The names of the applied faults, in the order of [`AppliedFaults::ALL`].
    pub fn names(self) -> Vec<&'static str> {
        Self::ALL
            .iter()
            .filter(|(bit, _)| self.bits & bit != 0)
            .map(|(_, name)| *name)
            .collect()
    }
}

/// Apply `profile`'s faults to `matte` (`ctx.width * ctx.height` coverages, row-major)
/// in place, drawing every random choice from `rng`, and return what was applied.
/// `scratch` is working memory, reused across calls (it grows to `width * (height + 1)`
/// values the first time blur is used and never allocates again for images no
/// larger).
///
/// A matte whose length is not `width * height` (or an empty image) is left untouched
/// and [`AppliedFaults::default`] is returned. See the [module documentation](self) for
/// the order of application.
pub fn apply(
    profile: &FaultProfile,
    rng: &mut Rng,
    ctx: &FaultContext,
    matte: &mut [f32],
    scratch: &mut Vec<f32>,
) -> AppliedFaults {
    draw(profile, rng, ctx, matte, scratch, None)
}

/// As [`apply`], also recording into `log` (cleared first) what was drawn, so that
/// [`FaultLog::replay`] can put the same faults on the same view rendered at another
/// resolution. The matte and `rng` end exactly as [`apply`] leaves them.
pub fn apply_logged(
    profile: &FaultProfile,
    rng: &mut Rng,
    ctx: &FaultContext,
    matte: &mut [f32],
    scratch: &mut Vec<f32>,
    log: &mut FaultLog,
) -> AppliedFaults {
    log.ops.clear();
    log.width = ctx.width;
    log.height = ctx.height;
    draw(profile, rng, ctx, matte, scratch, Some(log))
}

/// The faults one [`apply_logged`] call drew on one view, in the order drawn: what the
/// native PVH needs to see the same faults on the same view filmed at the camera's
/// full resolution (the paper's reference is built from the cameras' own images).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct FaultLog {
    width: u32,
    height: u32,
    ops: Vec<Op>,
}

impl FaultLog {
    /// The size of the image the faults were drawn on (0 x 0 before any).
    pub fn size(&self) -> (u32, u32) {
        (self.width, self.height)
    }

    /// Whether nothing was drawn.
    pub fn is_empty(&self) -> bool {
        self.ops.is_empty()
    }

    /// Put the logged faults on `matte`, the same view rendered at `width x height`
    /// (pixel centres mapped as [`pvhpose::Camera::resized_to`] maps them): shapes move
    /// and grow with the image, the blur radius grows with it (at least 1 px), noise
    /// keeps its level per pixel (drawn afresh from the logged seeds), a flood keeps its
    /// share of the image, a dropped camera stays dropped. At the logged size the
    /// result is bit-identical to what [`apply_logged`] made. A matte whose length is
    /// not `width * height`, or an empty log, is left untouched.
    pub fn replay(&self, width: u32, height: u32, matte: &mut [f32], scratch: &mut Vec<f32>) {
        let (w, h) = (width as usize, height as usize);
        if self.width == 0 || self.height == 0 || w.checked_mul(h) != Some(matte.len()) || w == 0 {
            return;
        }
        let sx = width as f32 / self.width as f32;
        let sy = height as f32 / self.height as f32;
        let img = Image { w, h };
        for op in &self.ops {
            exec(&op.scaled(sx, sy), img, matte, scratch);
        }
    }
}

/// One drawn fault, ready to draw (see [`apply`] for what each is).
#[derive(Clone, Copy, Debug, PartialEq)]
enum Op {
    /// The matte replaced by all 1.0.
    Drop,
    /// A hard-edged ellipse multiplied by `1 - depth` (missing extremity: depth 1; hole).
    Erase { e: Ellipse, depth: f32 },
    /// A soft shadow blob of peak `value` (smoothstep to its rim).
    Shadow { e: Ellipse, value: f32 },
    /// A false-positive blob of peak `value` (flat top, soft outer quarter).
    Blob { e: Ellipse, value: f32 },
    /// Box blur of radius `r` px.
    Blur { r: usize },
    /// Noise of `sigma` from the eight xorshift lanes `lanes`.
    Noise { sigma: f32, lanes: [u32; 8] },
    /// Mis-exposure ([`flood`]).
    Flood(FloodDraw),
}

impl Op {
    /// The same fault on the image scaled by `sx`, `sy` (1, 1: itself).
    fn scaled(&self, sx: f32, sy: f32) -> Op {
        if sx == 1.0 && sy == 1.0 {
            return *self;
        }
        match *self {
            Op::Erase { e, depth } => Op::Erase {
                e: e.scaled(sx, sy),
                depth,
            },
            Op::Shadow { e, value } => Op::Shadow {
                e: e.scaled(sx, sy),
                value,
            },
            Op::Blob { e, value } => Op::Blob {
                e: e.scaled(sx, sy),
                value,
            },
            Op::Blur { r } => Op::Blur {
                r: ((r as f32 * 0.5 * (sx + sy)).round() as usize).max(1),
            },
            op => op,
        }
    }
}

/// Draw `op` on `matte`; whether it touched the image.
fn exec(op: &Op, img: Image, matte: &mut [f32], scratch: &mut Vec<f32>) -> bool {
    match op {
        Op::Drop => {
            matte.fill(1.0);
            true
        }
        Op::Erase { e, depth } => img.for_ellipse(matte, e, 1.0, |m, q| {
            *m *= 1.0 - depth * e.hard_coverage(q);
        }),
        Op::Shadow { e, value } => img.for_ellipse(matte, e, 0.0, |m, q| {
            let t = 1.0 - q;
            if t > 0.0 {
                let g = t * t * (3.0 - 2.0 * t);
                *m += (1.0 - *m) * value * g;
            }
        }),
        Op::Blob { e, value } => img.for_ellipse(matte, e, 1.0, |m, q| {
            // Flat top, soft rim over the outer quarter of the radius.
            let g = ((1.0 - q.sqrt()) * 4.0).clamp(0.0, 1.0);
            *m += (1.0 - *m) * value * g;
        }),
        Op::Blur { r } => {
            box_blur(matte, img.w, img.h, (*r).min(img.w.max(img.h)), scratch);
            true
        }
        Op::Noise { sigma, lanes } => {
            add_noise(matte, *sigma, *lanes);
            true
        }
        Op::Flood(f) => {
            flood(matte, img, f);
            true
        }
    }
}

fn draw(
    profile: &FaultProfile,
    rng: &mut Rng,
    ctx: &FaultContext,
    matte: &mut [f32],
    scratch: &mut Vec<f32>,
    mut log: Option<&mut FaultLog>,
) -> AppliedFaults {
    let (w, h) = (ctx.width as usize, ctx.height as usize);
    match w.checked_mul(h) {
        Some(n) if n == matte.len() && n > 0 => {}
        _ => return AppliedFaults::default(),
    }
    let img = Image { w, h };
    let mut run = |op: Op, matte: &mut [f32], scratch: &mut Vec<f32>| {
        if let Some(l) = log.as_deref_mut() {
            l.ops.push(op);
        }
        exec(&op, img, matte, scratch)
    };
    let mut bits = 0u16;

    if chance(rng, profile.drop_camera) {
        run(Op::Drop, matte, scratch);
        return AppliedFaults {
            bits: AppliedFaults::DROP_CAMERA,
        };
    }

    let body_h = if ctx.body_height_px.is_finite() && ctx.body_height_px > 0.0 {
        ctx.body_height_px.min(4.0 * w.max(h) as f32)
    } else {
        h as f32 * 0.5
    };

    // Missing extremities: a hard-edged disc erased to 0 around each chosen extremity.
    let p = profile.missing_extremity;
    for e in ctx.extremities {
        if !chance(rng, p) {
            continue;
        }
        let r = body_h * uniform(rng, 0.035, 0.07);
        if !finite2(e) {
            continue;
        }
        let disc = Ellipse::new(e[0], e[1], r, r, 0.0);
        if run(
            Op::Erase {
                e: disc,
                depth: 1.0,
            },
            matte,
            scratch,
        ) {
            bits |= AppliedFaults::MISSING_EXTREMITY;
        }
    }

    // Holes inside the silhouette.
    let (p, max) = profile.holes;
    if max > 0 && chance(rng, p) {
        let count = rng.random_range(1..=max.min(MAX_COUNT));
        let mut region = None;
        for _ in 0..count {
            let a = body_h * uniform(rng, 0.02, 0.06);
            let b = body_h * uniform(rng, 0.02, 0.06);
            let angle = uniform(rng, 0.0, std::f32::consts::PI);
            let depth = uniform(rng, 0.7, 1.0);
            let region = *region.get_or_insert_with(|| img.body_region(ctx, body_h));
            let Some((cx, cy)) = img.find_inside(matte, rng, region) else {
                continue;
            };
            let hole = Ellipse::new(cx, cy, a, b, angle);
            if run(Op::Erase { e: hole, depth }, matte, scratch) {
                bits |= AppliedFaults::HOLES;
            }
        }
    }

    // Shadow at the feet.
    if chance(rng, profile.shadow) {
        let half = body_h * uniform(rng, 0.12, 0.22);
        let b = body_h * uniform(rng, 0.025, 0.05);
        let angle = uniform(rng, -0.25, 0.25);
        let shift_x = uniform(rng, -0.4, 0.4);
        let shift_y = uniform(rng, 0.2, 0.8);
        let value = uniform(rng, 0.3, 0.7);
        let (mut sx, mut sy, mut n) = (0.0f32, 0.0f32, 0u32);
        for f in ctx.feet.iter().filter(|f| finite2(f)) {
            sx += f[0];
            sy += f[1];
            n += 1;
        }
        if n > 0 {
            let (mx, my) = (sx / n as f32, sy / n as f32);
            let spread = ctx
                .feet
                .iter()
                .filter(|f| finite2(f))
                .fold(0.0f32, |s, f| s.max((f[0] - mx).abs()));
            let a = half.max(spread + 0.05 * body_h);
            let blob = Ellipse::new(mx + shift_x * a, my + shift_y * b, a, b, angle);
            if run(Op::Shadow { e: blob, value }, matte, scratch) {
                bits |= AppliedFaults::SHADOW;
            }
        }
    }

    // False positives on the background.
    let (p, max) = profile.false_positives;
    if max > 0 && chance(rng, p) {
        let count = rng.random_range(1..=max.min(MAX_COUNT));
        for _ in 0..count {
            let a = (body_h * uniform(rng, 0.02, 0.08)).max(1.5);
            let b = (body_h * uniform(rng, 0.02, 0.08)).max(1.5);
            let angle = uniform(rng, 0.0, std::f32::consts::PI);
            let value = uniform(rng, 0.35, 0.95);
            let Some((cx, cy)) = img.find_background(matte, rng) else {
                continue;
            };
            let blob = Ellipse::new(cx, cy, a, b, angle);
            if run(Op::Blob { e: blob, value }, matte, scratch) {
                bits |= AppliedFaults::FALSE_POSITIVES;
            }
        }
    }

    if profile.blur_radius > 0 {
        let r = (profile.blur_radius as usize).min(w.max(h));
        run(Op::Blur { r }, matte, scratch);
        bits |= AppliedFaults::BLUR;
    }

    let sigma = profile.noise_sigma;
    if sigma.is_finite() && sigma > 0.0 {
        let lanes = noise_lanes(rng);
        run(Op::Noise { sigma, lanes }, matte, scratch);
        bits |= AppliedFaults::NOISE;
    }

    if chance(rng, profile.misexposed) {
        run(Op::Flood(FloodDraw::new(rng)), matte, scratch);
        bits |= AppliedFaults::MISEXPOSED;
    }

    AppliedFaults { bits }
}

/// True with probability `p` (clamped to [0, 1], NaN = 0). Always draws one value, so
/// the stream does not depend on `p`.
fn chance(rng: &mut Rng, p: f32) -> bool {
    let u: f32 = rng.random();
    let p = if p.is_nan() { 0.0 } else { p.clamp(0.0, 1.0) };
    u < p
}

/// Uniform in `[lo, hi)`.
fn uniform(rng: &mut Rng, lo: f32, hi: f32) -> f32 {
    lo + (hi - lo) * rng.random::<f32>()
}

fn finite2(p: &[f32; 2]) -> bool {
    p[0].is_finite() && p[1].is_finite()
}

/// A rotated ellipse in pixel coordinates.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Ellipse {
    cx: f32,
    cy: f32,
    a: f32,
    b: f32,
    cos: f32,
    sin: f32,
}

impl Ellipse {
    /// Semi-axes `a` (along `angle`, radians from image +x towards +y) and `b`; both at
    /// least 0.5 px.
    fn new(cx: f32, cy: f32, a: f32, b: f32, angle: f32) -> Self {
        let fix = |v: f32| if v.is_finite() { v.max(0.5) } else { 0.5 };
        Ellipse {
            cx,
            cy,
            a: fix(a),
            b: fix(b),
            cos: angle.cos(),
            sin: angle.sin(),
        }
    }

    /// The same ellipse on the image scaled by `sx`, `sy` (pixel centres mapped as
    /// `x' = (x + 0.5) s - 0.5`; the axes grow by the mean scale, the two being equal
    /// up to rounding of the image size).
    fn scaled(&self, sx: f32, sy: f32) -> Ellipse {
        let s = 0.5 * (sx + sy);
        Ellipse {
            cx: (self.cx + 0.5) * sx - 0.5,
            cy: (self.cy + 0.5) * sy - 0.5,
            a: self.a * s,
            b: self.b * s,
            ..*self
        }
    }

    /// Anti-aliased coverage of a hard-edged ellipse at a pixel whose squared
    /// normalised radius is `q`: the distance to the rim is approximated as
    /// `(sqrt(q) - 1) * min(a, b)` pixels.
    fn hard_coverage(&self, q: f32) -> f32 {
        (0.5 - (q.sqrt() - 1.0) * self.a.min(self.b)).clamp(0.0, 1.0)
    }
}

#[derive(Clone, Copy, Debug)]
struct Image {
    w: usize,
    h: usize,
}

impl Image {
    /// Call `f(pixel, q)` for every pixel of the image within the ellipse's bounding
    /// box grown by `margin` pixels, `q` being the pixel centre's squared normalised
    /// radius (1 on the rim). Returns whether the box met the image. A non-finite
    /// centre meets nothing.
    fn for_ellipse(
        &self,
        matte: &mut [f32],
        e: &Ellipse,
        margin: f32,
        mut f: impl FnMut(&mut f32, f32),
    ) -> bool {
        if !(e.cx.is_finite() && e.cy.is_finite()) {
            return false;
        }
        let ex = ((e.a * e.cos).powi(2) + (e.b * e.sin).powi(2)).sqrt() + margin;
        let ey = ((e.a * e.sin).powi(2) + (e.b * e.cos).powi(2)).sqrt() + margin;
        let (Some((x0, x1)), Some((y0, y1))) = (
            clip(e.cx - ex, e.cx + ex, self.w),
            clip(e.cy - ey, e.cy + ey, self.h),
        ) else {
            return false;
        };
        let (ia, ib) = (1.0 / e.a, 1.0 / e.b);
        for y in y0..=y1 {
            let dy = y as f32 - e.cy;
            let row = &mut matte[y * self.w + x0..=y * self.w + x1];
            for (i, m) in row.iter_mut().enumerate() {
                let dx = (x0 + i) as f32 - e.cx;
                let u = (dx * e.cos + dy * e.sin) * ia;
                let v = (dy * e.cos - dx * e.sin) * ib;
                f(m, u * u + v * v);
            }
        }
        true
    }

    /// Where to look for silhouette pixels: the box of the finite extremities grown by
    /// 15 % of the body height, clipped to the image, or the whole image.
    fn body_region(&self, ctx: &FaultContext, body_h: f32) -> (usize, usize, usize, usize) {
        let whole = (0, self.w - 1, 0, self.h - 1);
        let (mut x0, mut x1, mut y0, mut y1) = (f32::MAX, f32::MIN, f32::MAX, f32::MIN);
        for p in ctx
            .extremities
            .iter()
            .chain(ctx.feet)
            .filter(|p| finite2(p))
        {
            x0 = x0.min(p[0]);
            x1 = x1.max(p[0]);
            y0 = y0.min(p[1]);
            y1 = y1.max(p[1]);
        }
        if x0 > x1 {
            return whole;
        }
        let g = 0.15 * body_h;
        match (clip(x0 - g, x1 + g, self.w), clip(y0 - g, y1 + g, self.h)) {
            (Some((x0, x1)), Some((y0, y1))) => (x0, x1, y0, y1),
            _ => whole,
        }
    }

    /// A random pixel with coverage > 0.5: tries in `region`, then in the box of all
    /// such pixels of the image (one scan), then gives up.
    fn find_inside(
        &self,
        matte: &[f32],
        rng: &mut Rng,
        region: (usize, usize, usize, usize),
    ) -> Option<(f32, f32)> {
        if let Some(p) = self.try_in(matte, rng, region, 48, |v| v > 0.5) {
            return Some(p);
        }
        let (mut x0, mut x1, mut y0, mut y1) = (usize::MAX, 0, usize::MAX, 0);
        for (y, row) in matte.chunks_exact(self.w).enumerate() {
            if let (Some(a), Some(b)) = (
                row.iter().position(|&v| v > 0.5),
                row.iter().rposition(|&v| v > 0.5),
            ) {
                x0 = x0.min(a);
                x1 = x1.max(b);
                y0 = y0.min(y);
                y1 = y;
            }
        }
        if x0 > x1 {
            return None;
        }
        self.try_in(matte, rng, (x0, x1, y0, y1), 48, |v| v > 0.5)
    }

    /// A random background pixel (coverage < 0.05) anywhere in the image.
    fn find_background(&self, matte: &[f32], rng: &mut Rng) -> Option<(f32, f32)> {
        let whole = (0, self.w - 1, 0, self.h - 1);
        self.try_in(matte, rng, whole, 24, |v| v < 0.05)
    }

    /// Up to `tries` uniform pixels of the inclusive box; the first that passes `ok`.
    fn try_in(
        &self,
        matte: &[f32],
        rng: &mut Rng,
        (x0, x1, y0, y1): (usize, usize, usize, usize),
        tries: u32,
        ok: impl Fn(f32) -> bool,
    ) -> Option<(f32, f32)> {
        for _ in 0..tries {
            let x = rng.random_range(x0..=x1);
            let y = rng.random_range(y0..=y1);
            if matte.get(y * self.w + x).is_some_and(|&v| ok(v)) {
                return Some((x as f32, y as f32));
            }
        }
        None
    }
}

/// The pixel indices `lo..=hi` of `[lo, hi]` (pixel centres) within `0..n`, or `None`
/// when they miss it.
fn clip(lo: f32, hi: f32, n: usize) -> Option<(usize, usize)> {
    if lo.is_nan() || hi.is_nan() || lo > hi || n == 0 {
        return None;
    }
    let lo = lo.ceil().max(0.0);
    let hi = hi.floor().min((n - 1) as f32);
    if lo > hi {
        return None;
    }
    Some((lo as usize, hi as usize))
}

/// Box blur of radius `r` (`1 <= r`), edges replicated: horizontal sums into
/// `scratch`, then vertical running sums back into `matte`.
fn box_blur(matte: &mut [f32], w: usize, h: usize, r: usize, scratch: &mut Vec<f32>) {
    let n = w * h;
    if scratch.len() < n + w {
        scratch.resize(n + w, 0.0);
    }
    let (hsum, rest) = scratch.split_at_mut(n);
    let col = &mut rest[..w];

    for (src, dst) in matte.chunks_exact(w).zip(hsum.chunks_exact_mut(w)) {
        if r <= 8 {
            row_sum_taps(src, dst, r);
        } else {
            row_sum_running(src, dst, r);
        }
    }

    let row = |y: usize| &hsum[y * w..(y + 1) * w];
    col.fill(0.0);
    for k in -(r as isize)..=(r as isize) {
        let y = k.clamp(0, h as isize - 1) as usize;
        for (c, v) in col.iter_mut().zip(row(y)) {
            *c += v;
        }
    }
    let d = (2 * r + 1) as f32;
    let inv = 1.0 / (d * d);
    for (y, out) in matte.chunks_exact_mut(w).enumerate() {
        for (o, c) in out.iter_mut().zip(col.iter()) {
            *o = (c * inv).clamp(0.0, 1.0);
        }
        let add = row((y + r + 1).min(h - 1));
        let sub = row(y.saturating_sub(r));
        for ((c, a), s) in col.iter_mut().zip(add).zip(sub) {
            *c += a - s;
        }
    }
}

/// `dst[i] = sum of src[clamp(i + k)]` for `k` in `-r..=r`, one vectorisable pass per
/// tap pair.
fn row_sum_taps(src: &[f32], dst: &mut [f32], r: usize) {
    let w = src.len();
    dst.copy_from_slice(src);
    let last = w - 1;
    for k in 1..=r {
        let edge = |dst: &mut [f32], i: usize| {
            dst[i] += src[i.saturating_sub(k)] + src[(i + k).min(last)];
        };
        if w > 2 * k {
            for ((d, a), b) in dst[k..w - k]
                .iter_mut()
                .zip(&src[..w - 2 * k])
                .zip(&src[2 * k..])
            {
                *d += a + b;
            }
            for i in (0..k).chain(w - k..w) {
                edge(dst, i);
            }
        } else {
            for i in 0..w {
                edge(dst, i);
            }
        }
    }
}

/// Same sums as [`row_sum_taps`] with a running sum (cost independent of `r`).
fn row_sum_running(src: &[f32], dst: &mut [f32], r: usize) {
    let last = src.len() - 1;
    let mut s = src[0] * (r + 1) as f32;
    for j in 1..=r {
        s += src[j.min(last)];
    }
    for (i, d) in dst.iter_mut().enumerate() {
        *d = s;
        s += src[(i + r + 1).min(last)] - src[i.saturating_sub(r)];
    }
}

/// Lanes of [`add_noise`].
const NOISE_LANES: usize = 8;

/// The seeds of [`add_noise`]'s lanes, drawn from `rng`.
fn noise_lanes(rng: &mut Rng) -> [u32; NOISE_LANES] {
    let mut state = [0u32; NOISE_LANES];
    for s in &mut state {
        // Any nonzero state is a full-period xorshift32.
        *s = rng.random::<u32>() | 1;
    }
    state
}

/// Add noise of standard deviation `sigma` to every pixel and clamp to [0, 1].
///
/// The generator is eight xorshift32 lanes seeded from `rng` (shifts and xors only, so
/// the loop vectorises): each pixel takes one lane's next value and sums its four
/// bytes (Irwin-Hall of four uniforms: mean 510, standard deviation
/// `sqrt(4 * (256^2 - 1) / 12)` = 147.8), centred and scaled to `sigma`.
fn add_noise(matte: &mut [f32], sigma: f32, lanes: [u32; NOISE_LANES]) {
    const MEAN: f32 = 510.0;
    let scale = sigma / 147.800_54;
    let mut state = lanes;
    let step = |x: &mut u32| {
        *x ^= *x << 13;
        *x ^= *x >> 17;
        *x ^= *x << 5;
        let h = *x;
        ((h & 0xff) + ((h >> 8) & 0xff) + ((h >> 16) & 0xff) + (h >> 24)) as f32 - MEAN
    };
    let mut chunks = matte.chunks_exact_mut(NOISE_LANES);
    for chunk in &mut chunks {
        for (m, x) in chunk.iter_mut().zip(state.iter_mut()) {
            *m = (*m + step(x) * scale).clamp(0.0, 1.0);
        }
    }
    for (m, x) in chunks.into_remainder().iter_mut().zip(state.iter_mut()) {
        *m = (*m + step(x) * scale).clamp(0.0, 1.0);
    }
}

/// A mis-exposure's draw, in shares of the image (so it holds at any resolution).
#[derive(Clone, Copy, Debug, PartialEq)]
struct FloodDraw {
    level: f32,
    gx: f32,
    gy: f32,
    side: u32,
    band: f32,
}

impl FloodDraw {
    fn new(rng: &mut Rng) -> FloodDraw {
        let level = uniform(rng, 0.65, 0.95);
        let gx = uniform(rng, -0.15, 0.15);
        let gy = uniform(rng, -0.15, 0.15);
        let side = rng.random_range(0..4u32);
        let band = uniform(rng, 0.0, 0.3);
        FloodDraw {
            level,
            gx,
            gy,
            side,
            band,
        }
    }
}

/// Flood the image (mis-exposure): outside a band of 0-30 % along a random side, every
/// pixel is raised to at least a level of 0.6-1.0 that varies linearly across the
/// image.
fn flood(matte: &mut [f32], img: Image, f: &FloodDraw) {
    let FloodDraw {
        level,
        gx,
        gy,
        side,
        band,
    } = *f;
    let (w, h) = (img.w as f32, img.h as f32);
    // The flooded box is `bx..ex` by `by..ey`: the image less the band on `side`
    // (0 left, 1 top, 2 right, 3 bottom).
    let (bx, by) = match side {
        0 => ((band * w) as usize, 0),
        1 => (0, (band * h) as usize),
        _ => (0, 0),
    };
    let (ex, ey) = match side {
        2 => (img.w - (band * w) as usize, img.h),
        3 => (img.w, img.h - (band * h) as usize),
        _ => (img.w, img.h),
    };
    for (y, row) in matte.chunks_exact_mut(img.w).enumerate() {
        if y < by || y >= ey {
            continue;
        }
        let base = level + gy * (y as f32 / h - 0.5);
        for (x, m) in row.iter_mut().enumerate().take(ex).skip(bx) {
            let v = (base + gx * (x as f32 / w - 0.5)).clamp(0.6, 1.0);
            *m = m.max(v);
        }
    }
}
