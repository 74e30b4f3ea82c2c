//! Line plots drawn with the `image` crate alone (no plotting dependency): per-frame
//! error curves like the paper's Fig. 5, with a small built-in 5x7 pixel font for the
//! labels.

use image::{Rgb, RgbImage};

/// One panel: a title and lines over a shared x axis (frame index).
pub struct Panel {
    /// Drawn above the panel.
    pub title: String,
    /// (label, colour, y per frame; None = no value, a gap).
    pub lines: Vec<(String, [u8; 3], Vec<Option<f64>>)>,
    /// Faint vertical lines at these x (e.g. sequence starts), drawn when not too dense.
    pub marks: Vec<usize>,
}

const W: u32 = 1200;
const H: u32 = 300;
const LEFT: u32 = 70;
const RIGHT: u32 = 20;
const TOP: u32 = 34;
const BOTTOM: u32 = 40;
const BG: [u8; 3] = [255, 255, 255];
const AXIS: [u8; 3] = [40, 40, 40];
const GRIDC: [u8; 3] = [225, 225, 225];
const MARK: [u8; 3] = [240, 240, 240];

/// Panels stacked vertically, `y_label` on each y axis.
pub fn panels(panels: &[Panel], x_label: &str, y_label: &str) -> RgbImage {
    let mut img = RgbImage::from_pixel(W, H * panels.len().max(1) as u32, Rgb(BG));
    for (k, p) in panels.iter().enumerate() {
        draw_panel(&mut img, p, k as u32 * H, x_label, y_label);
    }
    img
}

/// A "nice" step (1, 2 or 5 times a power of ten) giving about `n` intervals over `span`.
fn nice_step(span: f64, n: f64) -> f64 {
    if !(span.is_finite() && span > 0.0) {
        return 1.0;
    }
    let raw = span / n;
    let p = 10f64.powf(raw.log10().floor());
    let m = raw / p;
    let f = if m <= 1.0 {
        1.0
    } else if m <= 2.0 {
        2.0
    } else if m <= 5.0 {
        5.0
    } else {
        10.0
    };
    f * p
}

fn draw_panel(img: &mut RgbImage, p: &Panel, y0: u32, x_label: &str, y_label: &str) {
    let n = p.lines.iter().map(|l| l.2.len()).max().unwrap_or(0).max(2);
    let ymax = p
        .lines
        .iter()
        .flat_map(|l| l.2.iter().flatten())
        .copied()
        .filter(|v| v.is_finite())
        .fold(0.0f64, f64::max);
    let ystep = nice_step(ymax.max(1.0), 5.0);
    let ytop = ((ymax / ystep).ceil() * ystep).max(ystep);
    let (px0, px1) = (LEFT as f64, (W - RIGHT) as f64);
    let (py0, py1) = ((y0 + H - BOTTOM) as f64, (y0 + TOP) as f64);
    let fx = |i: f64| px0 + (px1 - px0) * i / (n - 1) as f64;
    let fy = |v: f64| py0 + (py1 - py0) * (v / ytop).clamp(0.0, 1.05);

    // Sequence marks, only when they are at least 6 pixels apart.
    if p.marks.len() >= 2 && (px1 - px0) / p.marks.len() as f64 >= 6.0 {
        for &m in &p.marks {
            let x = fx(m as f64);
            line(img, (x, py0), (x, py1), MARK);
        }
    }
    // Grid and y ticks.
    let mut v = 0.0;
    while v <= ytop + 1e-9 {
        let y = fy(v);
        line(img, (px0, y), (px1, y), GRIDC);
        let t = format!("{v:.0}");
        text(
            img,
            &t,
            LEFT as i64 - 8 - text_width(&t) as i64,
            y as i64 - 7,
            AXIS,
        );
        v += ystep;
    }
    // x ticks.
    let xstep = nice_step((n - 1) as f64, 10.0).max(1.0);
    let mut i = 0.0;
    while i <= (n - 1) as f64 + 1e-9 {
        let x = fx(i);
        line(img, (x, py0), (x, py0 + 5.0), AXIS);
        let t = format!("{i:.0}");
        text(
            img,
            &t,
            x as i64 - text_width(&t) as i64 / 2,
            py0 as i64 + 8,
            AXIS,
        );
        i += xstep;
    }
    // Axes.
    line(img, (px0, py0), (px1, py0), AXIS);
    line(img, (px0, py0), (px0, py1), AXIS);
    // Lines.
    for (_, colour, ys) in &p.lines {
        let mut prev: Option<(f64, f64)> = None;
        for (i, v) in ys.iter().enumerate() {
            match v {
                Some(v) if v.is_finite() => {
                    let q = (fx(i as f64), fy(*v));
                    if let Some(a) = prev {
                        line(img, a, q, *colour);
                    } else {
                        line(img, q, q, *colour);
                    }
                    prev = Some(q);
                }
                _ => prev = None,
            }
        }
    }
    // Labels: title and legend on top, axis names.
    text(img, &p.title, LEFT as i64, y0 as i64 + 8, AXIS);
    let mut lx = W as i64 - RIGHT as i64;
    for (label, colour, _) in p.lines.iter().rev() {
        lx -= text_width(label) as i64 + 34;
        for dy in 0..3 {
            line(
                img,
                (lx as f64, (y0 + 14 + dy) as f64),
                ((lx + 22) as f64, (y0 + 14 + dy) as f64),
                *colour,
            );
        }
        text(img, label, lx + 28, y0 as i64 + 8, AXIS);
    }
    text(
        img,
        x_label,
        ((px0 + px1) / 2.0) as i64 - text_width(x_label) as i64 / 2,
        (y0 + H) as i64 - 16,
        AXIS,
    );
    text(img, y_label, 4, y0 as i64 + 8, AXIS);
}

fn put(img: &mut RgbImage, x: i64, y: i64, c: [u8; 3]) {
    if x >= 0 && y >= 0 && (x as u32) < img.width() && (y as u32) < img.height() {
        img.put_pixel(x as u32, y as u32, Rgb(c));
    }
}

/// A one-pixel line (DDA).
fn line(img: &mut RgbImage, a: (f64, f64), b: (f64, f64), c: [u8; 3]) {
    let steps = (b.0 - a.0).abs().max((b.1 - a.1).abs()).ceil().max(1.0) as usize;
    if steps > 100_000 {
        return;
    }
    for s in 0..=steps {
        let t = s as f64 / steps as f64;
        put(
            img,
            (a.0 + (b.0 - a.0) * t).round() as i64,
            (a.1 + (b.1 - a.1) * t).round() as i64,
            c,
        );
    }
}

/// Glyphs scale by this.
const SCALE: i64 = 2;

fn text_width(s: &str) -> u32 {
    s.chars().count() as u32 * 6 * SCALE as u32
}

/// Text, upper case, 5x7 glyphs scaled by [`SCALE`]; `(x, y)` is the top left.
fn text(img: &mut RgbImage, s: &str, x: i64, y: i64, c: [u8; 3]) {
    for (k, ch) in s.chars().enumerate() {
        let g = glyph(ch.to_ascii_uppercase());
        for (row, bits) in g.iter().enumerate() {
            for col in 0..5 {
                if bits & (0x10 >> col) != 0 {
                    for dy in 0..SCALE {
                        for dx in 0..SCALE {
                            put(
                                img,
                                x + (k as i64 * 6 + col) * SCALE + dx,
                                y + row as i64 * SCALE + dy,
                                c,
                            );
                        }
                    }
                }
            }
        }
    }
}

/// 5x7 glyphs, one byte per row, bit 4 leftmost.
fn glyph(c: char) -> [u8; 7] {
    match c {
        '0' => [0x0E, 0x11, 0x13, 0x15, 0x19, 0x11, 0x0E],
        '1' => [0x04, 0x0C, 0x04, 0x04, 0x04, 0x04, 0x0E],
        '2' => [0x0E, 0x11, 0x01, 0x02, 0x04, 0x08, 0x1F],
        '3' => [0x1F, 0x02, 0x04, 0x02, 0x01, 0x11, 0x0E],
        '4' => [0x02, 0x06, 0x0A, 0x12, 0x1F, 0x02, 0x02],
        '5' => [0x1F, 0x10, 0x1E, 0x01, 0x01, 0x11, 0x0E],
        '6' => [0x06, 0x08, 0x10, 0x1E, 0x11, 0x11, 0x0E],
        '7' => [0x1F, 0x01, 0x02, 0x04, 0x08, 0x08, 0x08],
        '8' => [0x0E, 0x11, 0x11, 0x0E, 0x11, 0x11, 0x0E],
        '9' => [0x0E, 0x11, 0x11, 0x0F, 0x01, 0x02, 0x0C],
        'A' => [0x0E, 0x11, 0x11, 0x1F, 0x11, 0x11, 0x11],
        'B' => [0x1E, 0x11, 0x11, 0x1E, 0x11, 0x11, 0x1E],
        'C' => [0x0E, 0x11, 0x10, 0x10, 0x10, 0x11, 0x0E],
        'D' => [0x1C, 0x12, 0x11, 0x11, 0x11, 0x12, 0x1C],
        'E' => [0x1F, 0x10, 0x10, 0x1E, 0x10, 0x10, 0x1F],
        'F' => [0x1F, 0x10, 0x10, 0x1E, 0x10, 0x10, 0x10],
        'G' => [0x0E, 0x11, 0x10, 0x17, 0x11, 0x11, 0x0F],
        'H' => [0x11, 0x11, 0x11, 0x1F, 0x11, 0x11, 0x11],
        'I' => [0x0E, 0x04, 0x04, 0x04, 0x04, 0x04, 0x0E],
        'J' => [0x07, 0x02, 0x02, 0x02, 0x02, 0x12, 0x0C],
        'K' => [0x11, 0x12, 0x14, 0x18, 0x14, 0x12, 0x11],
        'L' => [0x10, 0x10, 0x10, 0x10, 0x10, 0x10, 0x1F],
        'M' => [0x11, 0x1B, 0x15, 0x15, 0x11, 0x11, 0x11],
        'N' => [0x11, 0x11, 0x19, 0x15, 0x13, 0x11, 0x11],
        'O' => [0x0E, 0x11, 0x11, 0x11, 0x11, 0x11, 0x0E],
        'P' => [0x1E, 0x11, 0x11, 0x1E, 0x10, 0x10, 0x10],
        'Q' => [0x0E, 0x11, 0x11, 0x11, 0x15, 0x12, 0x0D],
        'R' => [0x1E, 0x11, 0x11, 0x1E, 0x14, 0x12, 0x11],
        'S' => [0x0F, 0x10, 0x10, 0x0E, 0x01, 0x01, 0x1E],
        'T' => [0x1F, 0x04, 0x04, 0x04, 0x04, 0x04, 0x04],
        'U' => [0x11, 0x11, 0x11, 0x11, 0x11, 0x11, 0x0E],
        'V' => [0x11, 0x11, 0x11, 0x11, 0x11, 0x0A, 0x04],
        'W' => [0x11, 0x11, 0x11, 0x15, 0x15, 0x15, 0x0A],
        'X' => [0x11, 0x11, 0x0A, 0x04, 0x0A, 0x11, 0x11],
        'Y' => [0x11, 0x11, 0x11, 0x0A, 0x04, 0x04, 0x04],
        'Z' => [0x1F, 0x01, 0x02, 0x04, 0x08, 0x10, 0x1F],
        ' ' => [0; 7],
        '.' => [0, 0, 0, 0, 0, 0x0C, 0x0C],
        ',' => [0, 0, 0, 0, 0x0C, 0x04, 0x08],
        '-' => [0, 0, 0, 0x1F, 0, 0, 0],
        '+' => [0, 0x04, 0x04, 0x1F, 0x04, 0x04, 0],
        ':' => [0, 0x0C, 0x0C, 0, 0x0C, 0x0C, 0],
        '/' => [0, 0x01, 0x02, 0x04, 0x08, 0x10, 0],
        '(' => [0x02, 0x04, 0x08, 0x08, 0x08, 0x04, 0x02],
        ')' => [0x08, 0x04, 0x02, 0x02, 0x02, 0x04, 0x08],
        '=' => [0, 0, 0x1F, 0, 0x1F, 0, 0],
        '%' => [0x18, 0x19, 0x02, 0x04, 0x08, 0x13, 0x03],
        '_' => [0, 0, 0, 0, 0, 0, 0x1F],
        _ => [0x0E, 0x11, 0x01, 0x02, 0x04, 0, 0x04],
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lines_and_gaps_are_drawn_in_their_colours() {
        let p = Panel {
            title: "test 1".into(),
            lines: vec![
                (
                    "raw".into(),
                    [200, 0, 0],
                    vec![Some(10.0), Some(50.0), None, Some(20.0)],
                ),
                ("lstm".into(), [0, 0, 200], vec![Some(5.0); 4]),
            ],
            marks: vec![0, 2],
        };
        let img = panels(&[p], "frame", "mm");
        assert_eq!(img.dimensions(), (W, H));
        let count = |c: [u8; 3]| img.pixels().filter(|p| p.0 == c).count();
        assert!(count([200, 0, 0]) > 100, "the raw line and its legend");
        assert!(count([0, 0, 200]) > 100, "the LSTM line and its legend");
        assert_eq!(nice_step(97.0, 5.0), 20.0);
        assert_eq!(nice_step(1999.0, 10.0), 200.0);
    }
}
