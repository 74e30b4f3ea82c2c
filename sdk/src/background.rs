//! Background subtraction: an RGB image and a clean plate (the same camera, empty
//! scene) in, a soft matte (foreground probability per pixel) out, as the paper does
//! for its outdoor footage: a per-pixel difference in HSV through a soft threshold.
//!
//! # Method
//!
//! 1. **Clean plate model.** [`CleanPlate::new`] converts the plate to HSV once and
//!    keeps hue, saturation and value per pixel, so that each frame only converts the
//!    image.
//! 2. **Exposure compensation** (optional, [`BackgroundOptions::exposure_compensation`]).
//!    On a regular subsample of pixels (every [`BackgroundOptions::exposure_step`]-th
//!    pixel in x and y, skipping plate pixels that are nearly black and pixels that
//!    may be clipped) the ratio of image value to plate value is taken; its median is
//!    the global exposure gain `g` (clamped to [[`MIN_EXPOSURE_GAIN`],
//!    [`MAX_EXPOSURE_GAIN`]]). The median ignores the foreground as long as it covers
//!    less than half of the usable samples. The image's value is divided by `g` before
//!    differencing; hue and saturation do not change under a global gain.
//! 3. **Per-pixel distance** between image `(h, s, v)` and plate `(h', s', v')`, hue in
//!    turns, `s` and `v` in `[0, 1]`:
//!
//!    ```text
//!    d = hue_weight * min(s, s') * 2 * circ(h - h')
//!      + saturation_weight * |s - s'|
//!      + value_weight * |v / g - v'|
//!    ```
//!
//!    where `circ` is the circular distance on the hue circle (`0..=0.5` turns, so the
//!    hue term lies in `0..=hue_weight`). Hue is scaled by the smaller saturation
//!    because hue means nothing for grey pixels; the value term is weighted lower so
//!    that shadows and lighting changes, which mostly change value, count less than
//!    changes of colour. `d` is capped at `lo + hi`, which maps to 1 either way.
//! 4. **Spatial smoothing** (optional, [`BackgroundOptions::smoothing_radius`]): a box
//!    filter of radius `r` (a `(2r+1)^2` window, shrunk at the borders) over `d`, which
//!    suppresses JPEG block noise and isolated pixels. Thanks to the cap, a strongly
//!    different pixel counts no more than a just-certain one, so an edge stays where
//!    the window is half covered (no dilation) and foreground thinner than about `r`
//!    pixels fades.
//! 5. **Soft threshold**: the matte is `smoothstep(lo, hi, d)`: 0 at or below
//!    [`BackgroundOptions::lo`], 1 at or above [`BackgroundOptions::hi`], a cubic ramp
//!    between.
//!
//! # Cost
//!
//! [`BackgroundSubtractor`] owns all scratch memory (a few rows) and reuses it: once it
//! has seen an image of the largest size it will get, a call allocates nothing. One
//! subtractor can serve every camera in turn; use one per thread to run cameras in
//! parallel. A [`CleanPlate`] takes 5 bytes per pixel (10 MB at 1920x1080).
//!
//! One 1920x1080 frame takes about 4.5 ms on one core with the defaults (x86-64 with
//! AVX2, which is detected at run time and used when present; about 10 ms with the
//! baseline SSE2 code), 3 ms without smoothing. Results do not depend on the code path.
//!
//! # Bad clean plates
//!
//! The method needs a plate that shows the same scene as the image up to a global
//! exposure change. A plate of another scene cannot be rescued: for example Panoptic
//! 150821_dance1 views 00_08 and 00_29, whose frame 0 is a uniform green stand-in image
//! rather than an under-exposed plate, differ from the image in hue and saturation
//! almost everywhere, so their matte is 1 almost everywhere, which a product-of-views
//! visual hull treats as a view that carves nothing.
//! [`BackgroundStats::foreground_fraction`] well above the subject's share of the image
//! (say above 0.5) flags such a view.
//!
//! # Example
//!
//! ```
//! use pvhpose::background::{BackgroundOptions, BackgroundSubtractor, CleanPlate, RgbImage};
//! # fn main() -> pvhpose::Result<()> {
//! let (w, h) = (64usize, 48usize);
//! let plate_px = vec![200u8; w * h * 3];
//! let mut image_px = plate_px.clone();
//! for y in 10..30 {
//!     for x in 20..40 {
//!         image_px[3 * (y * w + x)..][..3].copy_from_slice(&[250, 20, 20]); // red square
//!     }
//! }
//! let plate = CleanPlate::new("cam0", RgbImage::packed(&plate_px, w as u32, h as u32))?;
//! let mut sub = BackgroundSubtractor::new(BackgroundOptions::default())?;
//! let mut matte = vec![0.0f32; w * h]; // reuse this buffer frame after frame
//! let image = RgbImage::packed(&image_px, w as u32, h as u32);
//! let stats = sub.subtract(&plate, image, &mut matte)?;
//! assert!(matte[20 * w + 30] > 0.99 && matte[0] == 0.0);
//! assert!((stats.foreground_fraction - 400.0 / (64.0 * 48.0)).abs() < 0.01);
//! # Ok(())
//! # }
//! ```

use crate::error::{Error, Result};
use crate::matte::Matte;

/// The smallest exposure gain (image value / plate value) that compensation applies;
/// estimates below it are clamped.
pub const MIN_EXPOSURE_GAIN: f32 = 0.25;
/// The largest exposure gain that compensation applies; estimates above it are clamped.
pub const MAX_EXPOSURE_GAIN: f32 = 4.0;
/// Plate pixels darker than this value (in `[0, 1]`) are not used to estimate the
/// exposure gain: their ratio is dominated by noise.
const EXPOSURE_MIN_PLATE_VALUE: f32 = 0.06;
/// Plate or image pixels at or above this value are not used to estimate the exposure
/// gain: they may be clipped.
const EXPOSURE_MAX_VALUE: f32 = 0.97;
/// The largest accepted smoothing radius.
pub const MAX_SMOOTHING_RADIUS: u32 = 32;

/// A borrowed, interleaved 8-bit RGB image (`R G B R G B ...`), rows `stride` bytes
/// apart. Construction does not check anything; [`CleanPlate::new`] and
/// [`BackgroundSubtractor::subtract`] check the buffer and report problems with the
/// camera's name.
#[derive(Clone, Copy, Debug)]
pub struct RgbImage<'a> {
    data: &'a [u8],
    width: u32,
    height: u32,
    stride: usize,
}

impl<'a> RgbImage<'a> {
    /// An image of `width x height` pixels whose rows start `stride` bytes apart
    /// (`stride >= 3 * width`; the bytes after each row's `3 * width` are never read).
    pub fn new(data: &'a [u8], width: u32, height: u32, stride: usize) -> Self {
        RgbImage {
            data,
            width,
            height,
            stride,
        }
    }

    /// A tightly packed image (`stride = 3 * width`).
    pub fn packed(data: &'a [u8], width: u32, height: u32) -> Self {
        let stride = (width as usize).saturating_mul(3);
        RgbImage::new(data, width, height, stride)
    }

    /// Width in pixels.
    pub fn width(&self) -> u32 {
        self.width
    }

    /// Height in pixels.
    pub fn height(&self) -> u32 {
        self.height
    }

    /// Distance between rows in bytes.
    pub fn stride(&self) -> usize {
        self.stride
    }

    /// Check that the buffer holds every row. `role` ("image", "clean plate") goes
    /// into the message.
    fn check(&self, camera: &str, role: &str) -> Result<()> {
        let bad = |problem: String| Error::InvalidImage {
            camera: camera.to_owned(),
            problem: format!("{role}: {problem}"),
        };
        if self.width == 0 || self.height == 0 {
            return Err(bad(format!(
                "{}x{} pixels; expected a non-empty image",
                self.width, self.height
            )));
        }
        let row = (self.width as usize).checked_mul(3).ok_or_else(|| {
            bad(format!(
                "{} pixels per row overflows the address space",
                self.width
            ))
        })?;
        if self.stride < row {
            return Err(bad(format!(
                "row stride of {} bytes is less than 3 x width = {row} bytes; expected \
                 stride >= {row} (interleaved RGB, 3 bytes per pixel)",
                self.stride
            )));
        }
        let need = (self.height as usize - 1)
            .checked_mul(self.stride)
            .and_then(|v| v.checked_add(row))
            .ok_or_else(|| {
                bad(format!(
                    "stride {} x {} rows overflows the address space",
                    self.stride, self.height
                ))
            })?;
        if self.data.len() < need {
            return Err(bad(format!(
                "buffer of {} bytes is too small for {}x{} RGB8 pixels with a row stride \
                 of {} bytes; expected at least {need} bytes",
                self.data.len(),
                self.width,
                self.height,
                self.stride
            )));
        }
        Ok(())
    }

    /// Row `y` as `3 * width` bytes. `check` must have passed.
    #[inline]
    fn row(&self, y: usize) -> &'a [u8] {
        let start = y * self.stride;
        &self.data[start..start + 3 * self.width as usize]
    }
}

/// Parameters of background subtraction, with the defaults of
/// [`BackgroundOptions::default`].
///
/// The defaults were tuned on CMU Panoptic Studio HD frames (an indoor dome: white
/// walls, a grey floor, a dancer in dark clothes; 1920x1080 and 480x270 copies). There
/// the static background stays below a distance of about 0.05 after smoothing, the
/// dancer's soft shadow on the floor reaches about 0.07-0.1 and the dark clothes 0.2
/// to 0.4 (most of the contrast is in value, the scene being nearly grey). With
/// `lo = 0.10, hi = 0.20` the shadow stays out and the body has no holes except where
/// it is dark on a dark background; `lo = 0.07` lets the shadow in, `lo = 0.15` opens
/// holes in the body, and a value weight of 1 brings the shadow back.
#[derive(Clone, Debug, PartialEq)]
pub struct BackgroundOptions {
    /// Weight of the hue difference. The hue term is
    /// `hue_weight * min(s, s') * 2 * circ(h - h')`, so it reaches `hue_weight` only
    /// for fully saturated opposite hues. Default 1.0: a saturated colour change is as
    /// decisive as a full saturation change.
    pub hue_weight: f32,
    /// Weight of the absolute saturation difference `|s - s'|` (skin, coloured clothes
    /// on a grey background). Default 1.0.
    pub saturation_weight: f32,
    /// Weight of the absolute value difference `|v / g - v'|` (after exposure
    /// compensation by the gain `g`). Half the colour weights, so that shadows and
    /// lighting changes count less, yet dark clothes on a light background
    /// (a value difference of 0.4 or more) are certain foreground. Default 0.5.
    pub value_weight: f32,
    /// Distances at or below `lo` give a matte of 0 (`lo >= 0`). Default 0.10, about
    /// twice the static background's distance (JPEG noise, slight lighting changes).
    pub lo: f32,
    /// Distances at or above `hi` give a matte of 1 (`hi > lo`). Default 0.20.
    pub hi: f32,
    /// Estimate a global exposure gain (median ratio of image to plate value over a
    /// subsample) and divide it out before differencing. Costs about 0.2 ms per
    /// 1920x1080 frame. Default true.
    pub exposure_compensation: bool,
    /// Sampling step in pixels, in x and y, for the exposure estimate (at least 1).
    /// Default 8 (about 32,000 samples on a 1920x1080 image, 2,000 at 480x270).
    pub exposure_step: u32,
    /// Radius in pixels of the box filter over the distance image (0 = no smoothing,
    /// at most [`MAX_SMOOTHING_RADIUS`]). Default 2 (a 5x5 window): removes JPEG noise
    /// and isolated pixels at 1920x1080 and keeps fingers; scale it with the image
    /// (1 or 2 at 480x270).
    pub smoothing_radius: u32,
}

impl Default for BackgroundOptions {
    fn default() -> Self {
        BackgroundOptions {
            hue_weight: 1.0,
            saturation_weight: 1.0,
            value_weight: 0.5,
            lo: 0.10,
            hi: 0.20,
            exposure_compensation: true,
            exposure_step: 8,
            smoothing_radius: 2,
        }
    }
}

impl BackgroundOptions {
    /// Check every field against its documented range.
    pub fn validate(&self) -> Result<()> {
        let weight = |name: &'static str, v: f32| {
            if v.is_finite() && v >= 0.0 {
                Ok(())
            } else {
                Err(Error::arg(
                    name,
                    format!("{v}; expected a finite weight >= 0"),
                ))
            }
        };
        weight("BackgroundOptions::hue_weight", self.hue_weight)?;
        weight(
            "BackgroundOptions::saturation_weight",
            self.saturation_weight,
        )?;
        weight("BackgroundOptions::value_weight", self.value_weight)?;
        if !(self.lo.is_finite() && self.lo >= 0.0) {
            return Err(Error::arg(
                "BackgroundOptions::lo",
                format!("{}; expected a finite distance >= 0", self.lo),
            ));
        }
        if !(self.hi.is_finite() && self.hi > self.lo) {
            return Err(Error::arg(
                "BackgroundOptions::hi",
                format!(
                    "{} with lo = {}; expected a finite distance > lo",
                    self.hi, self.lo
                ),
            ));
        }
        if self.exposure_step == 0 {
            return Err(Error::arg(
                "BackgroundOptions::exposure_step",
                "0; expected a sampling step of at least 1 pixel",
            ));
        }
        if self.smoothing_radius > MAX_SMOOTHING_RADIUS {
            return Err(Error::arg(
                "BackgroundOptions::smoothing_radius",
                format!(
                    "{}; expected at most {MAX_SMOOTHING_RADIUS} pixels",
                    self.smoothing_radius
                ),
            ));
        }
        Ok(())
    }
}

/// HSV of one pixel: hue in turns `[0, 1)`, saturation and value in `[0, 1]`. Grey
/// pixels get hue 0 and saturation 0.
#[inline(always)]
fn hsv(r: u8, g: u8, b: u8) -> (f32, f32, f32) {
    hsv_f32(r as f32, g as f32, b as f32)
}

/// [`hsv`] of channels given as floats in `0..=255`.
#[inline(always)]
fn hsv_f32(r: f32, g: f32, b: f32) -> (f32, f32, f32) {
    let max = fmax(fmax(r, g), b);
    let min = fmin(fmin(r, g), b);
    let c = max - min;
    let inv_c = if c > 0.0 { 1.0 / c } else { 0.0 };
    // Hexagonal hue in sixths of a turn, in [-1, 5).
    let h6 = if max == r {
        (g - b) * inv_c
    } else if max == g {
        2.0 + (b - r) * inv_c
    } else {
        4.0 + (r - g) * inv_c
    };
    let h = h6 * (1.0 / 6.0);
    let h = if h < 0.0 { h + 1.0 } else { h };
    let s = if max > 0.0 { c / max } else { 0.0 };
    (h, s, max * (1.0 / 255.0))
}

/// A clean plate (the camera's view of the empty scene) converted to HSV once, for
/// [`BackgroundSubtractor::subtract`]: 5 bytes per pixel (10 MB at 1920x1080).
#[derive(Clone, Debug)]
pub struct CleanPlate {
    camera: String,
    width: u32,
    height: u32,
    /// Hue in 1/65536 turns.
    hue: Vec<u16>,
    /// Saturation in 1/65535.
    sat: Vec<u16>,
    /// Value as max(R, G, B), exact.
    val: Vec<u8>,
}

/// Scale of [`CleanPlate`]'s hue.
const HUE_SCALE: f32 = 65536.0;
/// Scale of [`CleanPlate`]'s saturation.
const SAT_SCALE: f32 = 65535.0;

impl CleanPlate {
    /// Convert `plate`, the clean plate of camera `camera` (the name only goes into
    /// error messages). Fails with [`Error::InvalidImage`] if the buffer does not hold
    /// the image its size and stride describe.
    pub fn new(camera: impl Into<String>, plate: RgbImage<'_>) -> Result<CleanPlate> {
        let camera = camera.into();
        plate.check(&camera, "clean plate")?;
        let (w, h) = (plate.width as usize, plate.height as usize);
        let n = w * h; // fits: the buffer holds at least 3 * n bytes
        let mut hue = Vec::with_capacity(n);
        let mut sat = Vec::with_capacity(n);
        let mut val = Vec::with_capacity(n);
        for y in 0..h {
            for px in plate.row(y).chunks_exact(3) {
                let (ph, ps, _) = hsv(px[0], px[1], px[2]);
                // Hue 1.0 (from rounding) wraps to 0, the same hue.
                hue.push(((ph * HUE_SCALE).round() as u32 & 0xffff) as u16);
                sat.push((ps * SAT_SCALE).round() as u16);
                val.push(px[0].max(px[1]).max(px[2]));
            }
        }
        Ok(CleanPlate {
            camera,
            width: plate.width,
            height: plate.height,
            hue,
            sat,
            val,
        })
    }

    /// The camera's name, as given.
    pub fn camera(&self) -> &str {
        &self.camera
    }

    /// Width in pixels.
    pub fn width(&self) -> u32 {
        self.width
    }

    /// Height in pixels.
    pub fn height(&self) -> u32 {
        self.height
    }
}

/// Most frames [`median_plate`] takes (an odd count keeps the median a pixel value).
pub const MAX_MEDIAN_FRAMES: usize = 63;

/// A clean plate estimated from the recording itself, for users who have none: the
/// per-pixel, per-channel median of `frames` (images of one camera, all of one size,
/// best spread across the recording so that a person standing still somewhere is
/// somewhere else in most of them). Where someone stands in over half the frames, the
/// plate holds them, and the matte will miss them there. 3 to [`MAX_MEDIAN_FRAMES`]
/// frames; an error names what was wrong.
pub fn median_plate(camera: &str, frames: &[RgbImage<'_>]) -> Result<Vec<u8>> {
    let bad = |problem: String| Error::InvalidImage {
        camera: camera.to_owned(),
        problem,
    };
    if !(3..=MAX_MEDIAN_FRAMES).contains(&frames.len()) {
        return Err(bad(format!(
            "{} frames to estimate the background from; expected 3 to {MAX_MEDIAN_FRAMES}",
            frames.len()
        )));
    }
    let (w, h) = (frames[0].width, frames[0].height);
    for (i, f) in frames.iter().enumerate() {
        f.check(camera, "frame for the background")?;
        if (f.width, f.height) != (w, h) {
            return Err(bad(format!(
                "frame {i} for the background is {}x{}; expected {w}x{h} as the first",
                f.width, f.height
            )));
        }
    }
    let n = frames.len();
    let mut out = Vec::with_capacity(w as usize * h as usize * 3);
    let mut column = [0u8; MAX_MEDIAN_FRAMES];
    for y in 0..h as usize {
        let rows: smallvec::SmallVec<[&[u8]; MAX_MEDIAN_FRAMES]> =
            frames.iter().map(|f| f.row(y)).collect();
        for x in 0..3 * w as usize {
            for (c, r) in column.iter_mut().zip(&rows) {
                *c = r[x];
            }
            let col = &mut column[..n];
            let (_, m, _) = col.select_nth_unstable(n / 2);
            out.push(*m);
        }
    }
    Ok(out)
}

/// Why `image` cannot be a camera view, if it cannot: a solid colour (every pixel
/// within 2 levels of the first in each channel: a placeholder frame, a covered lens, a
/// dropped stream filled in by the recorder). Such a frame is an absent camera, not a
/// view of an empty scene: in a matte it would carve everyone away, or (white) put a
/// giant in the hull.
pub fn unusable(image: &RgbImage<'_>) -> Option<String> {
    if image.check("", "image").is_err() {
        return Some("the buffer does not hold the image".into());
    }
    let first = [image.data[0], image.data[1], image.data[2]];
    let solid = (0..image.height as usize).all(|y| {
        image
            .row(y)
            .chunks_exact(3)
            .all(|p| (0..3).all(|c| p[c].abs_diff(first[c]) <= 2))
    });
    solid.then(|| {
        format!(
            "a solid colour (RGB {}, {}, {}): a placeholder, not a view",
            first[0], first[1], first[2]
        )
    })
}

/// What one call of [`BackgroundSubtractor::subtract`] measured.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BackgroundStats {
    /// The exposure gain divided out of the image (image value / plate value, median
    /// over the subsample, clamped to [[`MIN_EXPOSURE_GAIN`], [`MAX_EXPOSURE_GAIN`]]);
    /// 1 when compensation is off or no sample was usable.
    pub exposure_gain: f32,
    /// Samples that went into the exposure estimate (0 when compensation is off).
    pub exposure_samples: usize,
    /// The mean of the matte: the (soft) fraction of the image marked foreground. Much
    /// more than the subject's share of the image (say above 0.5) means that the plate
    /// does not match the image.
    pub foreground_fraction: f32,
}

/// Reusable background subtraction with its own scratch memory. See the
/// [module documentation](self) for the method.
#[derive(Clone, Debug)]
pub struct BackgroundSubtractor {
    options: BackgroundOptions,
    scratch: Scratch,
    /// Value ratios for the exposure estimate.
    samples: Vec<f32>,
}

impl BackgroundSubtractor {
    /// A subtractor with these options (checked with [`BackgroundOptions::validate`]).
    pub fn new(options: BackgroundOptions) -> Result<Self> {
        options.validate()?;
        Ok(BackgroundSubtractor {
            options,
            scratch: Scratch::default(),
            samples: Vec::new(),
        })
    }

    /// The options in use.
    pub fn options(&self) -> &BackgroundOptions {
        &self.options
    }

    /// Compute the matte of `image` against `plate` (the same camera) into `out`,
    /// row-major and tightly packed: exactly `width * height` values in `[0, 1]`.
    ///
    /// Fails with [`Error::InvalidImage`] (naming the plate's camera) if the image's
    /// buffer does not hold its rows or if the image's size differs from the plate's,
    /// and with [`Error::InvalidMatte`] if `out` has the wrong length. Allocates only while the scratch buffers grow to
    /// a size not seen before.
    pub fn subtract(
        &mut self,
        plate: &CleanPlate,
        image: RgbImage<'_>,
        out: &mut [f32],
    ) -> Result<BackgroundStats> {
        let camera = plate.camera.as_str();
        image.check(camera, "image")?;
        if image.width != plate.width || image.height != plate.height {
            return Err(Error::InvalidImage {
                camera: camera.to_owned(),
                problem: format!(
                    "image is {}x{} pixels; expected the clean plate's {}x{}",
                    image.width, image.height, plate.width, plate.height
                ),
            });
        }
        let (w, h) = (plate.width as usize, plate.height as usize);
        if out.len() != w * h {
            return Err(Error::InvalidMatte {
                camera: camera.to_owned(),
                problem: format!(
                    "output buffer holds {} values; expected width x height = \
                     {w} x {h} = {} (one f32 per pixel, tightly packed)",
                    out.len(),
                    w * h
                ),
            });
        }

        let (gain, exposure_samples) = if self.options.exposure_compensation {
            self.exposure_gain(plate, &image)
        } else {
            (1.0, 0)
        };

        let o = &self.options;
        let params = FrameParams {
            wh: o.hue_weight * 2.0,
            ws: o.saturation_weight,
            wv: o.value_weight,
            inv_gain: 1.0 / gain,
            lo: o.lo,
            inv_range: 1.0 / (o.hi - o.lo),
            radius: o.smoothing_radius as usize,
            cap: o.lo + o.hi,
        };
        let total = run_frame(plate, &image, &params, &mut self.scratch, out);

        Ok(BackgroundStats {
            exposure_gain: gain,
            exposure_samples,
            foreground_fraction: (total / (w * h) as f64) as f32,
        })
    }

    /// [`subtract`](Self::subtract) into a new [`Matte`] (allocates the matte; use
    /// `subtract` with a reused buffer, e.g. `&mut matte.data`, in a frame loop).
    pub fn subtract_matte(
        &mut self,
        plate: &CleanPlate,
        image: RgbImage<'_>,
    ) -> Result<(Matte, BackgroundStats)> {
        // Check before allocating the output, so that a bad image gives its own error.
        image.check(&plate.camera, "image")?;
        let mut matte = Matte::zeros(plate.width, plate.height);
        let stats = self.subtract(plate, image, matte.data_mut())?;
        Ok((matte, stats))
    }

    /// Median of image value / plate value over a subsample; (gain, samples used).
    fn exposure_gain(&mut self, plate: &CleanPlate, image: &RgbImage<'_>) -> (f32, usize) {
        let step = self.options.exposure_step as usize;
        let (w, h) = (plate.width as usize, plate.height as usize);
        self.samples.clear();
        // Offset by half a step so that the samples are centred on the image.
        let mut y = step / 2 % h;
        while y < h {
            let src = image.row(y);
            let pv = &plate.val[y * w..(y + 1) * w];
            let mut x = step / 2 % w;
            while x < w {
                let p = pv[x] as f32 * (1.0 / 255.0);
                let px = &src[3 * x..3 * x + 3];
                let v = px[0].max(px[1]).max(px[2]) as f32 * (1.0 / 255.0);
                if p > EXPOSURE_MIN_PLATE_VALUE && p < EXPOSURE_MAX_VALUE && v < EXPOSURE_MAX_VALUE
                {
                    self.samples.push(v / p);
                }
                x += step;
            }
            y += step;
        }
        let n = self.samples.len();
        if n == 0 {
            return (1.0, 0);
        }
        let (_, median, _) = self.samples.select_nth_unstable_by(n / 2, f32::total_cmp);
        (median.clamp(MIN_EXPOSURE_GAIN, MAX_EXPOSURE_GAIN), n)
    }
}

/// Scratch memory of [`BackgroundSubtractor`], grown on demand and reused.
#[derive(Clone, Debug, Default)]
struct Scratch {
    /// The last `2 * radius + 2` rows of the distance image (only with smoothing).
    ring: Vec<f32>,
    /// One image row deinterleaved: R, G, B planes of `width` floats.
    rgb: Vec<f32>,
    /// Vertical window sums of `dist`, with `radius` zeros of padding on both sides.
    colsum: Vec<f32>,
    /// Horizontal window sums of one row.
    acc: Vec<f32>,
    /// 1 / (horizontal window size) per column.
    inv_nx: Vec<f32>,
}

/// Everything the per-pixel work needs, derived from the options and the gain.
#[derive(Clone, Copy, Debug)]
struct FrameParams {
    /// `2 * hue_weight` (the circular hue distance is at most half a turn).
    wh: f32,
    ws: f32,
    wv: f32,
    inv_gain: f32,
    lo: f32,
    /// `1 / (hi - lo)`.
    inv_range: f32,
    radius: usize,
    /// Distances are capped at `lo + hi` (matte 1 either way), so that under smoothing
    /// a very different pixel counts no more than a just-certain one.
    cap: f32,
}

/// `a.max(b)` for numbers that are not NaN, cheaper than `f32::max` when vectorised.
#[inline(always)]
fn fmax(a: f32, b: f32) -> f32 {
    if a > b {
        a
    } else {
        b
    }
}

/// `a.min(b)` for numbers that are not NaN.
#[inline(always)]
fn fmin(a: f32, b: f32) -> f32 {
    if a < b {
        a
    } else {
        b
    }
}

/// `3t^2 - 2t^3` of `t` clamped to [0, 1] (0 for NaN).
#[inline(always)]
fn smoothstep(t: f32) -> f32 {
    let t = fmin(fmax(t, 0.0), 1.0);
    t * t * (3.0 - 2.0 * t)
}

/// Sum of a slice in eight interleaved partial sums, so that it vectorises.
#[inline(always)]
fn sum(v: &[f32]) -> f64 {
    let mut lanes = [0.0f32; 8];
    let chunks = v.chunks_exact(8);
    let tail: f32 = chunks.remainder().iter().sum();
    for c in chunks {
        for (l, &x) in lanes.iter_mut().zip(c) {
            *l += x;
        }
    }
    lanes.iter().map(|&l| l as f64).sum::<f64>() + tail as f64
}

/// The matte of a whole frame into `out`; returns the sum of `out`. Sizes are checked
/// by the caller. Compiled for AVX2 where the process's kernels are AVX2's or AVX-512's
/// (the one choice of [`pvhpose_native::Isa::selected`], `PVHPOSE_KERNEL` included; an
/// override this CPU cannot run falls back to the detected best, and the native backend
/// reports it at load). Same results, bit for bit: only the vector width changes.
fn run_frame(
    plate: &CleanPlate,
    image: &RgbImage<'_>,
    p: &FrameParams,
    s: &mut Scratch,
    out: &mut [f32],
) -> f64 {
    #[cfg(target_arch = "x86_64")]
    {
        use pvhpose_native::Isa;
        if Isa::selected().unwrap_or_else(|_| Isa::detected()) >= Isa::Avx2 {
            // SAFETY: the AVX2 and AVX-512 sets are only selected on a CPU that has AVX2
            // (`Isa::check`); that is the only requirement of `run_frame_avx2`.
            return unsafe { run_frame_avx2(plate, image, p, s, out) };
        }
    }
    run_frame_impl(plate, image, p, s, out)
}

/// [`run_frame_impl`] compiled for AVX2.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn run_frame_avx2(
    plate: &CleanPlate,
    image: &RgbImage<'_>,
    p: &FrameParams,
    s: &mut Scratch,
    out: &mut [f32],
) -> f64 {
    run_frame_impl(plate, image, p, s, out)
}

#[inline(always)]
fn run_frame_impl(
    plate: &CleanPlate,
    image: &RgbImage<'_>,
    p: &FrameParams,
    s: &mut Scratch,
    out: &mut [f32],
) -> f64 {
    let (w, h) = (plate.width as usize, plate.height as usize);
    s.rgb.resize(3 * w, 0.0);
    let r = p.radius;
    if r == 0 {
        let mut total = 0.0f64;
        for (y, dst) in out.chunks_exact_mut(w).enumerate() {
            distance_row(plate, image, y, &mut s.rgb, p, dst);
            for v in dst.iter_mut() {
                *v = smoothstep((*v - p.lo) * p.inv_range);
            }
            total += sum(dst);
        }
        return total;
    }

    // Box filter with the distance rows in a ring of 2r + 2 rows: row y + r enters the
    // vertical window sums as row y - r - 1 leaves them, so only the image, the plate
    // and the output stream through memory.
    let slots = 2 * r + 2;
    s.ring.resize(slots * w, 0.0);
    s.colsum.clear();
    s.colsum.resize(w + 2 * r, 0.0);
    s.acc.clear();
    s.acc.resize(w, 0.0);
    s.inv_nx.clear();
    s.inv_nx.extend((0..w).map(|x| {
        let x0 = x.saturating_sub(r);
        let x1 = (x + r).min(w - 1);
        1.0 / (x1 - x0 + 1) as f32
    }));
    let Scratch {
        ring,
        rgb,
        colsum,
        acc,
        inv_nx,
    } = s;
    // Rows 0..=r (clipped to the image) are in the window of output row 0.
    for y in 0..=r.min(h - 1) {
        let slot = &mut ring[(y % slots) * w..(y % slots + 1) * w];
        distance_row(plate, image, y, rgb, p, slot);
        for (c, &d) in colsum[r..r + w].iter_mut().zip(slot.iter()) {
            *c += d;
        }
    }
    let offset = p.lo * p.inv_range;
    let mut total = 0.0f64;
    for (y, dst) in out.chunks_exact_mut(w).enumerate() {
        if y > 0 {
            if y + r < h {
                let k = (y + r) % slots;
                let slot = &mut ring[k * w..(k + 1) * w];
                distance_row(plate, image, y + r, rgb, p, slot);
                for (c, &d) in colsum[r..r + w].iter_mut().zip(slot.iter()) {
                    *c += d;
                }
            }
            if y > r {
                let k = (y - r - 1) % slots;
                for (c, &d) in colsum[r..r + w].iter_mut().zip(&ring[k * w..(k + 1) * w]) {
                    *c -= d;
                }
            }
        }
        let ny = (y + r).min(h - 1) - y.saturating_sub(r) + 1;
        let scale = p.inv_range / ny as f32;
        acc.copy_from_slice(&colsum[..w]);
        for k in 1..=2 * r {
            for (a, &c) in acc.iter_mut().zip(&colsum[k..k + w]) {
                *a += c;
            }
        }
        for ((o, &a), &inx) in dst.iter_mut().zip(acc.iter()).zip(inv_nx.iter()) {
            *o = smoothstep(a * inx * scale - offset);
        }
        total += sum(dst);
    }
    total
}

/// The distance of image row `y` to the plate's into `dst` (`width` values); `rgb` is
/// scratch of `3 * width` floats.
#[inline(always)]
fn distance_row(
    plate: &CleanPlate,
    image: &RgbImage<'_>,
    y: usize,
    rgb: &mut [f32],
    p: &FrameParams,
    dst: &mut [f32],
) {
    let n = dst.len();
    let base = y * n;
    let src = image.row(y);
    // Deinterleave into planar floats so that the arithmetic below vectorises.
    let (rr, rest) = rgb.split_at_mut(n);
    let (gg, bb) = rest.split_at_mut(n);
    let bb = &mut bb[..n];
    for (((px, r), g), b) in src
        .chunks_exact(3)
        .zip(rr.iter_mut())
        .zip(gg.iter_mut())
        .zip(bb.iter_mut())
    {
        *r = px[0] as f32;
        *g = px[1] as f32;
        *b = px[2] as f32;
    }
    let (rr, gg, bb) = (&rr[..n], &gg[..n], &bb[..n]);
    let ph = &plate.hue[base..base + n];
    let ps = &plate.sat[base..base + n];
    let pv = &plate.val[base..base + n];
    for i in 0..n {
        let (ih, is, iv) = hsv_f32(rr[i], gg[i], bb[i]);
        let (ph, ps) = (
            ph[i] as f32 * (1.0 / HUE_SCALE),
            ps[i] as f32 * (1.0 / SAT_SCALE),
        );
        let pv = pv[i] as f32 * (1.0 / 255.0);
        let dh = (ih - ph).abs();
        let dh = fmin(dh, 1.0 - dh);
        let d =
            p.wh * fmin(is, ps) * dh + p.ws * (is - ps).abs() + p.wv * (iv * p.inv_gain - pv).abs();
        dst[i] = fmin(d, p.cap);
    }
}

#[cfg(test)]
mod tests {

    #[test]
    fn median_plate_removes_what_moves_and_placeholders_are_named() {
        // Five 4x2 frames of a grey wall; a red "person" covers a different pixel in
        // each, and frame 4 is overexposed at one pixel.
        let mut frames = vec![vec![100u8; 4 * 2 * 3]; 5];
        for (i, f) in frames.iter_mut().enumerate() {
            let p = i % 4;
            f[3 * p..3 * p + 3].copy_from_slice(&[250, 10, 10]);
        }
        frames[4][3 * 6] = 255;
        let views: Vec<RgbImage> = frames.iter().map(|f| RgbImage::packed(f, 4, 2)).collect();
        let plate = median_plate("c0", &views).unwrap();
        assert_eq!(plate, vec![100u8; 24]);
        let e = median_plate("c0", &views[..2]).unwrap_err();
        assert!(e.to_string().contains("expected 3 to"), "{e}");
        let small = vec![100u8; 3];
        let mut mixed = views.clone();
        mixed[2] = RgbImage::packed(&small, 1, 1);
        let e = median_plate("c0", &mixed).unwrap_err();
        assert!(
            e.to_string()
                .contains("frame 2 for the background is 1x1; expected 4x2"),
            "{e}"
        );
        // A solid frame is unusable; one with a person in it is not.
        let solid = vec![7u8; 24];
        let why = unusable(&RgbImage::packed(&solid, 4, 2)).unwrap();
        assert!(why.contains("solid colour (RGB 7, 7, 7)"), "{why}");
        assert_eq!(unusable(&views[0]), None);
        assert!(
            unusable(&RgbImage::packed(&solid, 40, 2)).is_some(),
            "too short a buffer"
        );
    }

    use super::*;

    const W: u32 = 64;
    const H: u32 = 48;
    /// The square: x in 20..40, y in 14..34.
    const SQ: (u32, u32, u32, u32) = (20, 40, 14, 34);

    /// A textured plate: smooth greys and pastel colours, like a real background.
    fn plate_pixels() -> Vec<u8> {
        let mut px = Vec::with_capacity((W * H * 3) as usize);
        for y in 0..H {
            for x in 0..W {
                let base = 90.0 + 100.0 * x as f32 / W as f32;
                let tint = 25.0 * (y as f32 / H as f32);
                px.extend_from_slice(&[
                    (base + tint) as u8,
                    (base + 10.0) as u8,
                    (base - tint * 0.5) as u8,
                ]);
            }
        }
        px
    }

    fn in_square(x: u32, y: u32, margin: u32) -> bool {
        x >= SQ.0 + margin && x + margin < SQ.1 && y >= SQ.2 + margin && y + margin < SQ.3
    }

    fn near_square(x: u32, y: u32, margin: u32) -> bool {
        x + margin >= SQ.0 && x < SQ.1 + margin && y + margin >= SQ.2 && y < SQ.3 + margin
    }

    /// The plate with a square of `color`, then every channel scaled by `gain`.
    fn image_pixels(color: [u8; 3], gain: f32) -> Vec<u8> {
        let mut px = plate_pixels();
        for y in 0..H {
            for x in 0..W {
                let i = ((y * W + x) * 3) as usize;
                if in_square(x, y, 0) {
                    px[i..i + 3].copy_from_slice(&color);
                }
                for c in &mut px[i..i + 3] {
                    *c = (*c as f32 * gain).round().min(255.0) as u8;
                }
            }
        }
        px
    }

    /// Check the matte: > 0.9 inside the square, < 0.1 outside, `margin` pixels away
    /// from its edge (the smoothing window blurs the edge).
    fn check_square(m: &[f32], margin: u32, what: &str) {
        for y in 0..H {
            for x in 0..W {
                let v = m[(y * W + x) as usize];
                if in_square(x, y, margin) {
                    assert!(v > 0.9, "{what}: inside at ({x}, {y}): {v}");
                } else if !near_square(x, y, margin) {
                    assert!(v < 0.1, "{what}: outside at ({x}, {y}): {v}");
                }
            }
        }
    }

    fn matte(options: BackgroundOptions, image: &[u8]) -> (Vec<f32>, BackgroundStats) {
        let plate_px = plate_pixels();
        let plate = CleanPlate::new("cam0", RgbImage::packed(&plate_px, W, H)).unwrap();
        let mut sub = BackgroundSubtractor::new(options).unwrap();
        let mut out = vec![0.0; (W * H) as usize];
        let stats = sub
            .subtract(&plate, RgbImage::packed(image, W, H), &mut out)
            .unwrap();
        (out, stats)
    }

    #[test]
    fn hsv_conversion() {
        let close = |a: (f32, f32, f32), b: (f32, f32, f32)| {
            (a.0 - b.0).abs() < 1e-6 && (a.1 - b.1).abs() < 1e-6 && (a.2 - b.2).abs() < 1e-6
        };
        assert!(close(hsv(255, 0, 0), (0.0, 1.0, 1.0)));
        assert!(close(hsv(0, 255, 0), (1.0 / 3.0, 1.0, 1.0)));
        assert!(close(hsv(0, 0, 255), (2.0 / 3.0, 1.0, 1.0)));
        assert!(close(hsv(255, 0, 255), (5.0 / 6.0, 1.0, 1.0)));
        assert!(close(hsv(255, 0, 1), (1.0 - 1.0 / 1530.0, 1.0, 1.0)));
        assert!(close(hsv(0, 0, 0), (0.0, 0.0, 0.0)));
        assert!(close(hsv(51, 51, 51), (0.0, 0.0, 0.2)));
        assert!(close(hsv(200, 100, 100), (0.0, 0.5, 200.0 / 255.0)));
    }

    #[test]
    fn coloured_square() {
        let img = image_pixels([200, 40, 40], 1.0);
        let (m, stats) = matte(BackgroundOptions::default(), &img);
        check_square(&m, 2, "red square");
        let area = ((SQ.1 - SQ.0) * (SQ.3 - SQ.2)) as f32 / (W * H) as f32;
        assert!(
            (stats.foreground_fraction - area).abs() < 0.02,
            "{stats:?} vs {area}"
        );
        assert!((stats.exposure_gain - 1.0).abs() < 0.01, "{stats:?}");
        // Without smoothing the edge is sharp.
        let o = BackgroundOptions {
            smoothing_radius: 0,
            ..Default::default()
        };
        check_square(&matte(o, &img).0, 0, "red square, no smoothing");
    }

    #[test]
    fn dark_grey_square_is_found_by_value() {
        // No colour difference at all: only the value term sees it.
        let img = image_pixels([30, 30, 30], 1.0);
        check_square(
            &matte(BackgroundOptions::default(), &img).0,
            2,
            "dark square",
        );
    }

    #[test]
    fn global_brightness_change() {
        for gain in [0.55, 0.8, 1.25] {
            let img = image_pixels([200, 40, 40], gain);
            let (m, stats) = matte(BackgroundOptions::default(), &img);
            assert!(
                (stats.exposure_gain - gain).abs() < 0.03,
                "gain {gain}: {stats:?}"
            );
            check_square(&m, 2, &format!("red square, brightness x {gain}"));
        }
        // Without compensation a strong change floods the background.
        let img = image_pixels([200, 40, 40], 0.55);
        let o = BackgroundOptions {
            exposure_compensation: false,
            ..Default::default()
        };
        let (m, stats) = matte(o, &img);
        assert_eq!(stats.exposure_gain, 1.0);
        assert_eq!(stats.exposure_samples, 0);
        let right = m[(W - 1) as usize];
        assert!(right > 0.5, "uncompensated bright background: {right}");
        assert!(stats.foreground_fraction > 0.3, "{stats:?}");
    }

    #[test]
    fn strided_buffers_match_packed() {
        let img = image_pixels([40, 160, 200], 1.0);
        let (packed, _) = matte(BackgroundOptions::default(), &img);
        let stride = 3 * W as usize + 7;
        let pad = |px: &[u8]| {
            let mut v = vec![0xAB; stride * H as usize];
            for y in 0..H as usize {
                let row = 3 * W as usize;
                v[y * stride..y * stride + row].copy_from_slice(&px[y * row..(y + 1) * row]);
            }
            // The last row needs no padding.
            v.truncate(stride * (H as usize - 1) + 3 * W as usize);
            v
        };
        let (p, i) = (pad(&plate_pixels()), pad(&img));
        let plate = CleanPlate::new("cam0", RgbImage::new(&p, W, H, stride)).unwrap();
        let mut sub = BackgroundSubtractor::new(BackgroundOptions::default()).unwrap();
        let (m, _) = sub
            .subtract_matte(&plate, RgbImage::new(&i, W, H, stride))
            .unwrap();
        assert_eq!(m.width(), W);
        assert_eq!(m.height(), H);
        assert_eq!(m.data(), &packed[..]);
    }

    #[test]
    fn vector_paths_agree() {
        let plate_px = plate_pixels();
        let img = image_pixels([200, 40, 40], 0.8);
        let plate = CleanPlate::new("cam0", RgbImage::packed(&plate_px, W, H)).unwrap();
        for radius in [0, 1, 3] {
            let p = FrameParams {
                wh: 2.0,
                ws: 1.0,
                wv: 0.5,
                inv_gain: 1.0 / 0.8,
                lo: 0.1,
                inv_range: 10.0,
                radius,
                cap: 0.3,
            };
            let mut a = vec![0.0; (W * H) as usize];
            let mut b = a.clone();
            let image = RgbImage::packed(&img, W, H);
            let ta = run_frame(&plate, &image, &p, &mut Scratch::default(), &mut a);
            let tb = run_frame_impl(&plate, &image, &p, &mut Scratch::default(), &mut b);
            assert_eq!(a, b, "radius {radius}");
            assert_eq!(ta, tb);
        }
    }

    #[test]
    fn box_filter_matches_brute_force() {
        // An isolated bright pixel next to a corner, smoothed with a radius larger than
        // the image in one direction: every output is the mean over the clipped window.
        let (w, h) = (9u32, 3u32);
        let plate_px = vec![128u8; (w * h * 3) as usize];
        let mut img = plate_px.clone();
        img[3..6].copy_from_slice(&[0, 0, 0]); // pixel (1, 0)
        let plate = CleanPlate::new("c", RgbImage::packed(&plate_px, w, h)).unwrap();
        let d = 0.5 * 128.0 / 255.0; // value term of the dark pixel
        for r in [1u32, 2, 4] {
            let o = BackgroundOptions {
                smoothing_radius: r,
                exposure_compensation: false,
                lo: 0.0,
                hi: 1.0,
                ..Default::default()
            };
            let mut sub = BackgroundSubtractor::new(o).unwrap();
            let (m, _) = sub
                .subtract_matte(&plate, RgbImage::packed(&img, w, h))
                .unwrap();
            for y in 0..h as i64 {
                for x in 0..w as i64 {
                    let r = r as i64;
                    let nx = (x + r).min(w as i64 - 1) - (x - r).max(0) + 1;
                    let ny = (y + r).min(h as i64 - 1) - (y - r).max(0) + 1;
                    let inside = (x - 1).abs() <= r && y <= r;
                    let mean = if inside { d / (nx * ny) as f32 } else { 0.0 };
                    let want = smoothstep(mean);
                    let got = m.data()[(y * w as i64 + x) as usize];
                    assert!(
                        (got - want).abs() < 1e-6,
                        "r {r} ({x}, {y}): {got} vs {want}"
                    );
                }
            }
        }
    }

    #[test]
    fn tiny_images_and_large_radius() {
        for (w, h) in [(1u32, 1u32), (1, 5), (5, 1), (2, 2)] {
            let px = vec![77u8; (w * h * 3) as usize];
            let plate = CleanPlate::new("c", RgbImage::packed(&px, w, h)).unwrap();
            let o = BackgroundOptions {
                smoothing_radius: MAX_SMOOTHING_RADIUS,
                ..Default::default()
            };
            let mut sub = BackgroundSubtractor::new(o).unwrap();
            let (m, stats) = sub
                .subtract_matte(&plate, RgbImage::packed(&px, w, h))
                .unwrap();
            assert!(
                m.data().iter().all(|&v| v == 0.0),
                "{w}x{h}: {:?}",
                m.data()
            );
            assert_eq!(stats.foreground_fraction, 0.0);
        }
    }

    #[test]
    fn stand_in_plate_floods_without_panicking() {
        // A uniform green "no signal" frame as the plate (Panoptic 00_08 / 00_29).
        let plate_px: Vec<u8> = [0u8, 135, 0].repeat((W * H) as usize);
        let plate = CleanPlate::new("00_08", RgbImage::packed(&plate_px, W, H)).unwrap();
        let img = image_pixels([200, 40, 40], 1.0);
        let mut sub = BackgroundSubtractor::new(BackgroundOptions::default()).unwrap();
        let (m, stats) = sub
            .subtract_matte(&plate, RgbImage::packed(&img, W, H))
            .unwrap();
        assert!(stats.foreground_fraction > 0.9, "{stats:?}");
        assert!(m.data().iter().all(|v| (0.0..=1.0).contains(v)));
    }

    #[test]
    fn no_allocation_once_warm() {
        let plate_px = plate_pixels();
        let img = image_pixels([200, 40, 40], 1.0);
        let plate = CleanPlate::new("cam0", RgbImage::packed(&plate_px, W, H)).unwrap();
        let mut sub = BackgroundSubtractor::new(BackgroundOptions::default()).unwrap();
        let mut out = vec![0.0; (W * H) as usize];
        sub.subtract(&plate, RgbImage::packed(&img, W, H), &mut out)
            .unwrap();
        let ptrs = |s: &BackgroundSubtractor| {
            [
                s.scratch.ring.as_ptr() as usize,
                s.scratch.rgb.as_ptr() as usize,
                s.scratch.colsum.as_ptr() as usize,
                s.scratch.acc.as_ptr() as usize,
                s.scratch.inv_nx.as_ptr() as usize,
                s.samples.as_ptr() as usize,
            ]
        };
        let before = ptrs(&sub);
        for _ in 0..3 {
            sub.subtract(&plate, RgbImage::packed(&img, W, H), &mut out)
                .unwrap();
        }
        assert_eq!(before, ptrs(&sub));
    }

    #[test]
    fn bad_buffers() {
        let px = plate_pixels();
        let msg = |e: Error| e.to_string();
        // Stride shorter than a row.
        let e = CleanPlate::new("cam7", RgbImage::new(&px, W, H, 3 * W as usize - 1)).unwrap_err();
        assert!(matches!(e, Error::InvalidImage { ref camera, .. } if camera == "cam7"));
        let m = msg(e);
        assert!(m.contains("clean plate"), "{m}");
        assert!(m.contains("row stride of 191 bytes"), "{m}");
        assert!(m.contains("expected stride >= 192"), "{m}");
        // Buffer too small.
        let e = CleanPlate::new("cam7", RgbImage::packed(&px[..px.len() - 1], W, H)).unwrap_err();
        let m = msg(e);
        assert!(m.contains("buffer of 9215 bytes is too small"), "{m}");
        assert!(m.contains("expected at least 9216 bytes"), "{m}");
        // Empty.
        let e = CleanPlate::new("cam7", RgbImage::packed(&px, 0, H)).unwrap_err();
        assert!(msg(e).contains("expected a non-empty image"));
        // Stride overflow.
        let e = CleanPlate::new("cam7", RgbImage::new(&px, W, H, usize::MAX / 2)).unwrap_err();
        assert!(msg(e).contains("overflows"));

        let plate = CleanPlate::new("cam7", RgbImage::packed(&px, W, H)).unwrap();
        assert_eq!(plate.camera(), "cam7");
        assert_eq!((plate.width(), plate.height()), (W, H));
        let mut sub = BackgroundSubtractor::new(BackgroundOptions::default()).unwrap();
        let mut out = vec![0.0; (W * H) as usize];
        // Image buffer too small: named as the image.
        let e = sub
            .subtract(&plate, RgbImage::packed(&px[..100], W, H), &mut out)
            .unwrap_err();
        let m = msg(e);
        assert!(
            m.starts_with("image for camera `cam7`: image: buffer of 100 bytes"),
            "{m}"
        );
        // Size mismatch.
        let e = sub
            .subtract(&plate, RgbImage::packed(&px, W / 2, H), &mut out)
            .unwrap_err();
        let m = msg(e);
        assert!(
            m.contains("image is 32x48 pixels; expected the clean plate's 64x48"),
            "{m}"
        );
        // Wrong output length.
        let e = sub
            .subtract(&plate, RgbImage::packed(&px, W, H), &mut out[1..])
            .unwrap_err();
        assert!(matches!(e, Error::InvalidMatte { .. }));
        let m = msg(e);
        assert!(
            m.contains("output buffer holds 3071 values; expected width x height = 64 x 48 = 3072"),
            "{m}"
        );
        let e = sub
            .subtract_matte(&plate, RgbImage::new(&px, W, H, 5))
            .unwrap_err();
        assert!(msg(e).contains("expected stride >= 192"));
    }

    #[test]
    fn bad_options() {
        let check = |o: BackgroundOptions, name: &str, text: &str| {
            let e = BackgroundSubtractor::new(o).unwrap_err();
            assert!(
                matches!(e, Error::InvalidArgument { name: n, .. } if n == name),
                "{e}"
            );
            assert!(e.to_string().contains(text), "{e}");
        };
        let d = BackgroundOptions::default;
        check(
            BackgroundOptions {
                hue_weight: -1.0,
                ..d()
            },
            "BackgroundOptions::hue_weight",
            "expected a finite weight >= 0",
        );
        check(
            BackgroundOptions {
                value_weight: f32::NAN,
                ..d()
            },
            "BackgroundOptions::value_weight",
            "expected a finite weight >= 0",
        );
        check(
            BackgroundOptions {
                lo: 0.3,
                hi: 0.3,
                ..d()
            },
            "BackgroundOptions::hi",
            "expected a finite distance > lo",
        );
        check(
            BackgroundOptions { lo: -0.1, ..d() },
            "BackgroundOptions::lo",
            "expected a finite distance >= 0",
        );
        check(
            BackgroundOptions {
                exposure_step: 0,
                ..d()
            },
            "BackgroundOptions::exposure_step",
            "at least 1",
        );
        check(
            BackgroundOptions {
                smoothing_radius: 33,
                ..d()
            },
            "BackgroundOptions::smoothing_radius",
            "expected at most 32",
        );
        assert!(BackgroundOptions::default().validate().is_ok());
    }
}
