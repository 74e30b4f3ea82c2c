//! Pictures of volumes for people: a shaded surface seen from a chosen viewpoint and
//! maximum-intensity projections along the grid axes. Volumes are `[z][y][x]` with z up.

use image::{Rgb, RgbImage};
use ndarray::ArrayView3;

/// Where the renderer looks from: azimuth about the vertical axis and elevation above
/// the horizontal, degrees.
#[derive(Clone, Copy, Debug)]
pub struct View {
    pub azimuth: f64,
    pub elevation: f64,
}

impl Default for View {
    fn default() -> Self {
        View {
            azimuth: 35.0,
            elevation: 20.0,
        }
    }
}

fn trilinear(v: &ArrayView3<f32>, x: f64, y: f64, z: f64) -> f32 {
    let (d, h, w) = v.dim();
    let cx = x.clamp(0.0, (w - 1) as f64);
    let cy = y.clamp(0.0, (h - 1) as f64);
    let cz = z.clamp(0.0, (d - 1) as f64);
    let (x0, y0, z0) = (cx as usize, cy as usize, cz as usize);
    let (x1, y1, z1) = (
        (x0 + 1).min(w - 1),
        (y0 + 1).min(h - 1),
        (z0 + 1).min(d - 1),
    );
    let (fx, fy, fz) = (
        (cx - x0 as f64) as f32,
        (cy - y0 as f64) as f32,
        (cz - z0 as f64) as f32,
    );
    let l = |a: f32, b: f32, t: f32| a + (b - a) * t;
    let c00 = l(v[[z0, y0, x0]], v[[z0, y0, x1]], fx);
    let c01 = l(v[[z0, y1, x0]], v[[z0, y1, x1]], fx);
    let c10 = l(v[[z1, y0, x0]], v[[z1, y0, x1]], fx);
    let c11 = l(v[[z1, y1, x0]], v[[z1, y1, x1]], fx);
    l(l(c00, c01, fy), l(c10, c11, fy), fz)
}

/// A shaded iso-surface (occupancy `threshold`) seen orthographically from `view`,
/// `size` pixels square, with a light grey floor grid feel left out for clarity.
pub fn surface(
    v: &ArrayView3<f32>,
    threshold: f32,
    view: View,
    size: u32,
    tint: [f32; 3],
) -> RgbImage {
    let (d, h, w) = v.dim();
    let n = d.max(h).max(w) as f64;
    let (az, el) = (view.azimuth.to_radians(), view.elevation.to_radians());
    // Viewing direction (towards the scene), right and up vectors in voxel space.
    let dir = [-(el.cos() * az.cos()), -(el.cos() * az.sin()), -el.sin()];
    let right = [-az.sin(), az.cos(), 0.0];
    let up = [
        dir[1] * right[2] - dir[2] * right[1],
        dir[2] * right[0] - dir[0] * right[2],
        dir[0] * right[1] - dir[1] * right[0],
    ];
    let up = if up[2] < 0.0 {
        [-up[0], -up[1], -up[2]]
    } else {
        up
    };
    let centre = [
        w as f64 / 2.0 - 0.5,
        h as f64 / 2.0 - 0.5,
        d as f64 / 2.0 - 0.5,
    ];
    let half = n * 0.6;
    let light = {
        let l = [0.4 - dir[0], -0.3 - dir[1], 0.8 - dir[2]];
        let m = (l[0] * l[0] + l[1] * l[1] + l[2] * l[2]).sqrt();
        [l[0] / m, l[1] / m, l[2] / m]
    };
    let steps = (2.0 * half / 0.5) as usize;
    let mut img = RgbImage::from_pixel(size, size, Rgb([24, 26, 32]));
    for py in 0..size {
        for px in 0..size {
            let sx = (px as f64 + 0.5) / size as f64 * 2.0 - 1.0;
            let sy = 1.0 - (py as f64 + 0.5) / size as f64 * 2.0;
            let mut p = [0.0; 3];
            for a in 0..3 {
                p[a] = centre[a] + (sx * right[a] + sy * up[a]) * half - dir[a] * half;
            }
            let mut hit = None;
            let mut prev = 0.0f32;
            for s in 0..steps {
                let t = s as f64 * 0.5;
                let q = [p[0] + dir[0] * t, p[1] + dir[1] * t, p[2] + dir[2] * t];
                if q[0] < -0.5
                    || q[1] < -0.5
                    || q[2] < -0.5
                    || q[0] > w as f64 - 0.5
                    || q[1] > h as f64 - 0.5
                    || q[2] > d as f64 - 0.5
                {
                    prev = 0.0;
                    continue;
                }
                let val = trilinear(v, q[0], q[1], q[2]);
                if val >= threshold {
                    // Refine between the previous and this sample.
                    let f = if val > prev {
                        ((threshold - prev) / (val - prev)).clamp(0.0, 1.0) as f64
                    } else {
                        0.0
                    };
                    let tt = t - 0.5 * (1.0 - f);
                    hit = Some([p[0] + dir[0] * tt, p[1] + dir[1] * tt, p[2] + dir[2] * tt]);
                    break;
                }
                prev = val;
            }
            if let Some(q) = hit {
                let g = [
                    trilinear(v, q[0] + 1.0, q[1], q[2]) - trilinear(v, q[0] - 1.0, q[1], q[2]),
                    trilinear(v, q[0], q[1] + 1.0, q[2]) - trilinear(v, q[0], q[1] - 1.0, q[2]),
                    trilinear(v, q[0], q[1], q[2] + 1.0) - trilinear(v, q[0], q[1], q[2] - 1.0),
                ];
                let m = (g[0] * g[0] + g[1] * g[1] + g[2] * g[2]).sqrt().max(1e-6);
                let nrm = [-g[0] / m, -g[1] / m, -g[2] / m];
                let lam = (nrm[0] as f64 * light[0]
                    + nrm[1] as f64 * light[1]
                    + nrm[2] as f64 * light[2])
                    .max(0.0);
                let shade = (0.25 + 0.75 * lam) as f32;
                img.put_pixel(
                    px,
                    py,
                    Rgb(tint.map(|c| (c * shade * 255.0).clamp(0.0, 255.0) as u8)),
                );
            }
        }
    }
    img
}

/// Maximum-intensity projection along one axis (0 = x, 1 = y, 2 = z), scaled to
/// `size` pixels square (nearest neighbour), z up in the picture for x and y.
pub fn mip(v: &ArrayView3<f32>, axis: usize, size: u32) -> RgbImage {
    let (d, h, w) = v.dim();
    // Picture axes (columns, rows) in voxel index space.
    let (cols, rows) = match axis {
        0 => (h, d),
        1 => (w, d),
        _ => (w, h),
    };
    let mut img = RgbImage::new(size, size);
    let n = cols.max(rows);
    for py in 0..size {
        for px in 0..size {
            let c = (px as usize * n) / size as usize;
            let r = (py as usize * n) / size as usize;
            let mut m = 0.0f32;
            if c < cols && r < rows {
                let r = rows - 1 - r; // up is up
                match axis {
                    0 => (0..w).for_each(|x| m = m.max(v[[r, c, x]])),
                    1 => (0..h).for_each(|y| m = m.max(v[[r, y, c]])),
                    _ => (0..d).for_each(|z| m = m.max(v[[z, r, c]])),
                }
            }
            let g = (m.clamp(0.0, 1.0) * 255.0) as u8;
            img.put_pixel(px, py, Rgb([g, g, g]));
        }
    }
    img
}

/// Paste pictures side by side with a small gap.
pub fn row(images: &[RgbImage]) -> RgbImage {
    let gap = 4;
    let w: u32 =
        images.iter().map(|i| i.width()).sum::<u32>() + gap * images.len().saturating_sub(1) as u32;
    let h = images.iter().map(|i| i.height()).max().unwrap_or(1);
    let mut out = RgbImage::from_pixel(w.max(1), h, Rgb([255, 255, 255]));
    let mut x0 = 0;
    for im in images {
        image::imageops::replace(&mut out, im, x0 as i64, 0);
        x0 += im.width() + gap;
    }
    out
}

/// The standard picture of a volume: shaded surface, then projections along x, y, z.
pub fn overview(v: &ArrayView3<f32>, size: u32) -> RgbImage {
    row(&[
        surface(v, 0.5, View::default(), size, [0.85, 0.75, 0.6]),
        mip(v, 0, size),
        mip(v, 1, size),
        mip(v, 2, size),
    ])
}

/// Draw a line (Bresenham), clipped to the image.
pub fn line(img: &mut RgbImage, a: [f32; 2], b: [f32; 2], color: [u8; 3]) {
    if !(a.iter().chain(b.iter()).all(|v| v.is_finite())) {
        return;
    }
    let (w, h) = (img.width() as i64, img.height() as i64);
    let (mut x0, mut y0) = (a[0].round() as i64, a[1].round() as i64);
    let (x1, y1) = (b[0].round() as i64, b[1].round() as i64);
    if (x0 - x1).abs() > 4 * w || (y0 - y1).abs() > 4 * h {
        return;
    }
    let dx = (x1 - x0).abs();
    let dy = -(y1 - y0).abs();
    let sx = if x0 < x1 { 1 } else { -1 };
    let sy = if y0 < y1 { 1 } else { -1 };
    let mut err = dx + dy;
    loop {
        if x0 >= 0 && y0 >= 0 && x0 < w && y0 < h {
            img.put_pixel(x0 as u32, y0 as u32, Rgb(color));
        }
        if x0 == x1 && y0 == y1 {
            break;
        }
        let e2 = 2 * err;
        if e2 >= dy {
            err += dy;
            x0 += sx;
        }
        if e2 <= dx {
            err += dx;
            y0 += sy;
        }
    }
}

/// A grey image from a matte (values in [0, 1]).
pub fn matte_image(data: &[f32], width: u32, height: u32) -> RgbImage {
    RgbImage::from_fn(width, height, |x, y| {
        let v = (data[(y * width + x) as usize].clamp(0.0, 1.0) * 255.0) as u8;
        Rgb([v, v, v])
    })
}

/// Stack pictures vertically with a small gap.
pub fn column(images: &[RgbImage]) -> RgbImage {
    let gap = 4;
    let h: u32 = images.iter().map(|i| i.height()).sum::<u32>()
        + gap * images.len().saturating_sub(1) as u32;
    let w = images.iter().map(|i| i.width()).max().unwrap_or(1);
    let mut out = RgbImage::from_pixel(w, h.max(1), Rgb([255, 255, 255]));
    let mut y0 = 0;
    for im in images {
        image::imageops::replace(&mut out, im, 0, y0 as i64);
        y0 += im.height() + gap;
    }
    out
}

/// Draw a skeleton (joints projected to pixels, NaN where not visible) with its bones:
/// left limbs red, right limbs blue, the spine green; `brightness` in (0, 1] dims it
/// (e.g. for the truth under an estimate).
pub fn skeleton(img: &mut RgbImage, px: &[[f32; 2]], brightness: f32) {
    for &(p, c) in pvhpose::skeleton::BONES.iter() {
        let (Some(&a), Some(&b)) = (px.get(p), px.get(c)) else {
            continue;
        };
        let name = pvhpose::skeleton::JOINTS[c];
        let colour: [f32; 3] = if name.starts_with("l_") {
            [255.0, 80.0, 60.0]
        } else if name.starts_with("r_") {
            [60.0, 140.0, 255.0]
        } else {
            [60.0, 220.0, 90.0]
        };
        let colour = colour.map(|v| (v * brightness.clamp(0.0, 1.0)) as u8);
        // Three pixels wide, so it survives down-scaling of HD frames.
        for d in [-1.0f32, 0.0, 1.0] {
            line(img, [a[0] + d, a[1]], [b[0] + d, b[1]], colour);
            line(img, [a[0], a[1] + d], [b[0], b[1] + d], colour);
        }
    }
}

/// A square crop of `img` around the projected joints (with a margin), scaled to
/// `size` pixels: people are small in a full frame.
pub fn crop_around(img: &RgbImage, px: &[[f32; 2]], size: u32) -> RgbImage {
    let pts: Vec<&[f32; 2]> = px
        .iter()
        .filter(|p| p[0].is_finite() && p[1].is_finite())
        .collect();
    let (w, h) = (img.width() as f32, img.height() as f32);
    let (mut x0, mut y0, mut x1, mut y1) = (w, h, 0.0f32, 0.0f32);
    for p in &pts {
        x0 = x0.min(p[0]);
        y0 = y0.min(p[1]);
        x1 = x1.max(p[0]);
        y1 = y1.max(p[1]);
    }
    if pts.is_empty() || x1 <= x0 {
        return image::imageops::resize(img, size, size, image::imageops::FilterType::Triangle);
    }
    let side = ((x1 - x0).max(y1 - y0) * 1.3 + 8.0).min(w.min(h));
    let cx = ((x0 + x1) / 2.0 - side / 2.0).clamp(0.0, w - side);
    let cy = ((y0 + y1) / 2.0 - side / 2.0).clamp(0.0, h - side);
    let sub =
        image::imageops::crop_imm(img, cx as u32, cy as u32, side as u32, side as u32).to_image();
    image::imageops::resize(&sub, size, size, image::imageops::FilterType::Triangle)
}

/// Zoom a rendering onto what differs from its corner colour (the background), keeping
/// it square and `size` pixels a side: a body fills only the middle of its 2.2 m box.
pub fn zoom_to_content(img: &RgbImage, size: u32) -> RgbImage {
    let bg = *img.get_pixel(0, 0);
    let (mut x0, mut y0, mut x1, mut y1) = (img.width(), img.height(), 0u32, 0u32);
    for (x, y, p) in img.enumerate_pixels() {
        if *p != bg {
            x0 = x0.min(x);
            y0 = y0.min(y);
            x1 = x1.max(x);
            y1 = y1.max(y);
        }
    }
    if x1 <= x0 || y1 <= y0 {
        return image::imageops::resize(img, size, size, image::imageops::FilterType::Triangle);
    }
    let side = ((x1 - x0).max(y1 - y0) as f32 * 1.15) as u32 + 4;
    let side = side.min(img.width()).min(img.height());
    let cx = ((x0 + x1) / 2)
        .saturating_sub(side / 2)
        .min(img.width() - side);
    let cy = ((y0 + y1) / 2)
        .saturating_sub(side / 2)
        .min(img.height() - side);
    let sub = image::imageops::crop_imm(img, cx, cy, side, side).to_image();
    image::imageops::resize(&sub, size, size, image::imageops::FilterType::Triangle)
}
