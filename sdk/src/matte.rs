//! Borrowed, zero-copy views of per-camera soft mattes: foreground probability per
//! pixel, as 8-bit (0..=255 read as 0..=1) or f32 (0..=1), with any row stride; or no
//! matte at all for a camera that is absent this frame ([`MatteView::absent`]).

use crate::camera::Camera;
use crate::error::{Error, Result};

/// Pixel storage of a matte.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PixelFormat {
    /// One byte per pixel, 255 = certainly foreground.
    U8,
    /// One f32 per pixel, in [0, 1].
    F32,
}

/// A matte's pixel buffer, for loops that specialise on the storage type.
#[derive(Clone, Copy, Debug)]
pub(crate) enum Data<'a> {
    U8(&'a [u8]),
    F32(&'a [f32]),
    /// The camera delivered nothing usable this frame: it abstains.
    Absent,
}

/// A stored pixel type.
pub(crate) trait Pixel: Copy {
    /// The stored value as f32 (not yet scaled to [0, 1]).
    fn value(self) -> f32;
}

impl Pixel for u8 {
    #[inline(always)]
    fn value(self) -> f32 {
        self as f32
    }
}

impl Pixel for f32 {
    #[inline(always)]
    fn value(self) -> f32 {
        self
    }
}

/// Bilinear interpolation of stored values at (x, y), clamped to the image. The caller
/// scales the result (1/255 for u8).
#[inline(always)]
pub(crate) fn bilinear<T: Pixel>(
    p: &[T],
    stride: usize,
    width: u32,
    height: u32,
    x: f32,
    y: f32,
) -> f32 {
    let max_x = (width - 1) as f32;
    let max_y = (height - 1) as f32;
    let x = x.clamp(0.0, max_x);
    let y = y.clamp(0.0, max_y);
    let x0 = x as usize; // floor, x >= 0
    let y0 = y as usize;
    let fx = x - x0 as f32;
    let fy = y - y0 as f32;
    let x1 = (x0 + 1).min(width as usize - 1);
    let y1 = (y0 + 1).min(height as usize - 1);
    let r0 = y0 * stride;
    let r1 = y1 * stride;
    let (a, b, c, d) = (
        p[r0 + x0].value(),
        p[r0 + x1].value(),
        p[r1 + x0].value(),
        p[r1 + x1].value(),
    );
    let top = a + (b - a) * fx;
    let bot = c + (d - c) * fx;
    top + (bot - top) * fy
}

/// A borrowed matte. `stride` is the distance between rows in pixels (elements), at
/// least `width`. Construction checks that the buffer holds every row.
///
/// Every view of a frame is optional: [`MatteView::absent`] stands for a camera that
/// delivered nothing this frame (a dropped stream, an unusable image). An absent camera
/// abstains everywhere, in the PVH and in the subject search, exactly as a camera that
/// does not see a voxel: the result is that of the rig without it.
#[derive(Clone, Copy, Debug)]
pub struct MatteView<'a> {
    data: Data<'a>,
    width: u32,
    height: u32,
    stride: usize,
}

fn check_dims(len: usize, width: u32, height: u32, stride: usize) -> Result<()> {
    if width == 0 || height == 0 {
        return Err(Error::arg(
            "matte",
            format!("{width}x{height} pixels; expected a non-empty image"),
        ));
    }
    if stride < width as usize {
        return Err(Error::arg(
            "stride",
            format!("{stride} pixels is less than the width {width}; expected stride >= width"),
        ));
    }
    let need = (height as usize - 1)
        .checked_mul(stride)
        .and_then(|v| v.checked_add(width as usize))
        .ok_or_else(|| Error::arg("stride", format!("{stride} x {height} rows overflows")))?;
    if len < need {
        return Err(Error::arg(
            "matte",
            format!(
                "buffer of {len} pixels is too small for {width}x{height} with stride {stride}; \
                 expected at least {need}"
            ),
        ));
    }
    Ok(())
}

impl<'a> MatteView<'a> {
    /// An 8-bit matte.
    pub fn u8(data: &'a [u8], width: u32, height: u32, stride: usize) -> Result<Self> {
        check_dims(data.len(), width, height, stride)?;
        Ok(MatteView {
            data: Data::U8(data),
            width,
            height,
            stride,
        })
    }

    /// An f32 matte. Values must lie in [0, 1]; the PVH reports any sampled value that
    /// does not (NaN included) as an error rather than checking every pixel up front.
    pub fn f32(data: &'a [f32], width: u32, height: u32, stride: usize) -> Result<Self> {
        check_dims(data.len(), width, height, stride)?;
        Ok(MatteView {
            data: Data::F32(data),
            width,
            height,
            stride,
        })
    }

    /// No matte: the camera is absent this frame and abstains (0x0 pixels).
    pub const fn absent() -> MatteView<'static> {
        MatteView {
            data: Data::Absent,
            width: 0,
            height: 0,
            stride: 0,
        }
    }

    /// The share of foreground (> 0.5) among about 256 x 256 pixels spread evenly over
    /// the image: cheap enough for every frame, fine enough to see a child far off in an
    /// HD view (one sample every 8 pixels). NaN when a sampled value is not a number, 0
    /// when absent.
    pub fn lit_share(&self) -> f32 {
        if self.is_absent() {
            return 0.0;
        }
        let step_x = (self.width / 256).max(1);
        let step_y = (self.height / 256).max(1);
        let (mut lit, mut all) = (0u32, 0u32);
        for y in (step_y / 2..self.height).step_by(step_y as usize) {
            for x in (step_x / 2..self.width).step_by(step_x as usize) {
                match self.get(x, y) {
                    Some(v) if v.is_nan() => return f32::NAN,
                    Some(v) => lit += u32::from(v > 0.5),
                    None => {}
                }
                all += 1;
            }
        }
        lit as f32 / all.max(1) as f32
    }

    /// Whether the camera is absent this frame ([`MatteView::absent`]).
    pub fn is_absent(&self) -> bool {
        matches!(self.data, Data::Absent)
    }

    /// Width in pixels (0 when absent).
    pub fn width(&self) -> u32 {
        self.width
    }
    /// Height in pixels (0 when absent).
    pub fn height(&self) -> u32 {
        self.height
    }
    /// Row stride in pixels.
    pub fn stride(&self) -> usize {
        self.stride
    }
    /// Storage format (None when absent).
    pub fn format(&self) -> Option<PixelFormat> {
        match self.data {
            Data::U8(_) => Some(PixelFormat::U8),
            Data::F32(_) => Some(PixelFormat::F32),
            Data::Absent => None,
        }
    }

    /// Check that this matte fits `camera`'s image size (an absent camera always does).
    pub fn check_fits(&self, camera: &Camera) -> Result<()> {
        if self.is_absent() {
            return Ok(());
        }
        if self.width != camera.width() || self.height != camera.height() {
            return Err(Error::InvalidMatte {
                camera: camera.name().to_owned(),
                problem: format!(
                    "{}x{} pixels; expected the camera's {}x{} (if the mattes are scaled \
                     copies of the images, resize the rig by the same factor)",
                    self.width,
                    self.height,
                    camera.width(),
                    camera.height()
                ),
            });
        }
        Ok(())
    }

    /// The probability at pixel (x, y), `None` outside the image or when absent.
    #[inline]
    pub fn get(&self, x: u32, y: u32) -> Option<f32> {
        if x >= self.width || y >= self.height {
            return None;
        }
        let i = y as usize * self.stride + x as usize;
        match self.data {
            Data::U8(d) => Some(d[i] as f32 * (1.0 / 255.0)),
            Data::F32(d) => Some(d[i]),
            Data::Absent => None,
        }
    }

    /// Bilinear sample at a sub-pixel position (pixel centres at integers). Positions
    /// are clamped to the image, so the caller decides what "outside" means. `None`
    /// when absent.
    #[inline]
    pub fn sample(&self, x: f32, y: f32) -> Option<f32> {
        match self.data {
            Data::U8(p) => {
                Some(bilinear(p, self.stride, self.width, self.height, x, y) * (1.0 / 255.0))
            }
            Data::F32(p) => Some(bilinear(p, self.stride, self.width, self.height, x, y)),
            Data::Absent => None,
        }
    }

    /// The pixel buffer.
    pub(crate) fn data(&self) -> Data<'a> {
        self.data
    }
}

/// An owned matte (f32, tightly packed), e.g. the output of background subtraction.
/// Its buffer always holds exactly `width * height` values.
#[derive(Clone, Debug, PartialEq)]
pub struct Matte {
    width: u32,
    height: u32,
    data: Vec<f32>,
}

impl Matte {
    /// Wrap row-major probabilities; `data` must hold exactly `width * height` values.
    pub fn new(width: u32, height: u32, data: Vec<f32>) -> Result<Matte> {
        check_dims(data.len(), width, height, width as usize)?;
        if data.len() != width as usize * height as usize {
            return Err(Error::arg(
                "matte",
                format!(
                    "{} values for {width}x{height} pixels; expected exactly {}",
                    data.len(),
                    width as usize * height as usize
                ),
            ));
        }
        Ok(Matte {
            width,
            height,
            data,
        })
    }

    /// Width in pixels.
    pub fn width(&self) -> u32 {
        self.width
    }

    /// Height in pixels.
    pub fn height(&self) -> u32 {
        self.height
    }

    /// Row-major probabilities.
    pub fn data(&self) -> &[f32] {
        &self.data
    }

    /// Row-major probabilities, writable (the length is fixed).
    pub fn data_mut(&mut self) -> &mut [f32] {
        &mut self.data
    }

    /// An all-background matte.
    pub fn zeros(width: u32, height: u32) -> Matte {
        Matte {
            width,
            height,
            data: vec![0.0; width as usize * height as usize],
        }
    }

    /// Borrow as a view.
    pub fn view(&self) -> MatteView<'_> {
        MatteView {
            data: Data::F32(&self.data),
            width: self.width,
            height: self.height,
            stride: self.width as usize,
        }
    }

    /// Quantise to 8 bits (for writing as an image).
    pub fn to_u8(&self) -> Vec<u8> {
        self.data
            .iter()
            .map(|v| (v.clamp(0.0, 1.0) * 255.0).round() as u8)
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn strided_u8_sampling() {
        // 3x2 image in a stride-4 buffer; the padding byte must never be read.
        let buf = [0u8, 255, 0, 77, 255, 255, 255, 77];
        let m = MatteView::u8(&buf, 3, 2, 4).unwrap();
        assert_eq!(m.get(1, 0), Some(1.0));
        assert_eq!(m.get(3, 0), None, "the padding is not part of the image");
        assert!((m.sample(0.5, 0.0).unwrap() - 0.5).abs() < 1e-6);
        assert!((m.sample(0.0, 0.5).unwrap() - 0.5).abs() < 1e-6);
        assert!((m.sample(2.0, 0.0).unwrap()).abs() < 1e-6);
        assert!(
            (m.sample(9.0, 9.0).unwrap() - 1.0).abs() < 1e-6,
            "clamped to the corner"
        );
    }

    #[test]
    fn owned_mattes_hold_exactly_their_pixels() {
        let e = Matte::new(4, 3, vec![0.0; 11]).unwrap_err();
        assert_eq!(
            e.to_string(),
            "invalid `matte`: buffer of 11 pixels is too small for 4x3 with stride 4; expected at least 12"
        );
        let e = Matte::new(4, 3, vec![0.0; 13]).unwrap_err();
        assert!(
            e.to_string()
                .contains("13 values for 4x3 pixels; expected exactly 12"),
            "{e}"
        );
        let m = Matte::new(4, 3, vec![0.5; 12]).unwrap();
        assert_eq!(m.view().sample(1.5, 1.5), Some(0.5));
    }

    #[test]
    fn bad_dimensions() {
        let buf = [0u8; 10];
        let e = MatteView::u8(&buf, 4, 3, 4).unwrap_err();
        assert!(matches!(e, Error::InvalidArgument { name: "matte", .. }));
        assert!(e.to_string().contains("expected at least 12"), "{e}");
        let e = MatteView::u8(&buf, 4, 2, 3).unwrap_err();
        assert!(matches!(e, Error::InvalidArgument { name: "stride", .. }));
        let e = MatteView::f32(&[], 0, 2, 3).unwrap_err();
        assert!(e.to_string().contains("non-empty"), "{e}");
    }
}
