//! Background subtraction on real frames: CMU Panoptic Studio 150821_dance1, frame 0
//! (empty dome) as the clean plate and frame 285 (one dancer), downscaled fixtures in
//! tests/data/panoptic (see CREDITS.md there).

use std::path::PathBuf;

use pvhpose::background::{BackgroundOptions, BackgroundSubtractor, CleanPlate, RgbImage};

fn fixture(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("data/panoptic")
        .join(name)
}

fn load(path: &std::path::Path) -> image::RgbImage {
    image::open(path)
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()))
        .to_rgb8()
}

#[test]
#[ignore]
fn dump() {
    let dir = std::env::var("DUMP_SRC").ok();
    let views: Vec<String> = std::env::var("DUMP_VIEWS")
        .unwrap_or_else(|_| "00_00,00_03,00_12,00_08".into())
        .split(',')
        .map(str::to_owned)
        .collect();
    let env = |k: &str, d: f32| std::env::var(k).ok().map(|v| v.parse().unwrap()).unwrap_or(d);
    let def = BackgroundOptions::default();
    let o = BackgroundOptions {
        lo: env("LO", def.lo),
        hi: env("HI", def.hi),
        value_weight: env("WV", def.value_weight),
        hue_weight: env("WH", def.hue_weight),
        saturation_weight: env("WS", def.saturation_weight),
        smoothing_radius: env("R", def.smoothing_radius as f32) as u32,
        exposure_compensation: env("EXP", 1.0) > 0.5,
        ..def
    };
    let mut sub = BackgroundSubtractor::new(o).unwrap();
    let mut tiles = Vec::new();
    for v in &views {
        let (p0, p1) = match &dir {
            Some(d) => (
                PathBuf::from(d).join(format!("hd_{v}_frame0.jpg")),
                PathBuf::from(d).join(format!("hd_{v}_frame285.jpg")),
            ),
            None => (
                fixture(&format!("hd_{v}_frame0.jpg")),
                fixture(&format!("hd_{v}_frame285.jpg")),
            ),
        };
        let plate = load(&p0);
        let img = load(&p1);
        let (w, h) = plate.dimensions();
        let plate = CleanPlate::new(v.as_str(), RgbImage::packed(plate.as_raw(), w, h)).unwrap();
        let t = std::time::Instant::now();
        let (m, st) = sub
            .subtract_matte(&plate, RgbImage::packed(img.as_raw(), w, h))
            .unwrap();
        println!("{v}: {:?} {:.2} ms", st, t.elapsed().as_secs_f64() * 1e3);
        let gray = image::GrayImage::from_raw(w, h, m.to_u8()).unwrap();
        tiles.push((img, gray));
    }
    let (w, h) = tiles[0].1.dimensions();
    let mut out = image::RgbImage::new(2 * w, h * tiles.len() as u32);
    for (i, (img, g)) in tiles.iter().enumerate() {
        for y in 0..h {
            for x in 0..w {
                out.put_pixel(x, y + i as u32 * h, *img.get_pixel(x, y));
                let v = g.get_pixel(x, y)[0];
                out.put_pixel(w + x, y + i as u32 * h, image::Rgb([v, v, v]));
            }
        }
    }
    out.save(std::env::var("DUMP_OUT").unwrap_or("/tmp/mattes.png".into()))
        .unwrap();
}

#[test]
#[ignore]
fn timing() {
    let d = "/work/shared/data/multiview/panoptic_dance1";
    let plate = load(&PathBuf::from(d).join("hd_00_00_frame0.jpg"));
    let img = load(&PathBuf::from(d).join("hd_00_00_frame285.jpg"));
    let (w, h) = plate.dimensions();
    let plate = CleanPlate::new("00_00", RgbImage::packed(plate.as_raw(), w, h)).unwrap();
    let mut out = vec![0.0f32; (w * h) as usize];
    for (r, e) in [(2, true), (0, true), (2, false), (0, false)] {
        let o = BackgroundOptions { smoothing_radius: r, exposure_compensation: e, ..Default::default() };
        let mut sub = BackgroundSubtractor::new(o).unwrap();
        sub.subtract(&plate, RgbImage::packed(img.as_raw(), w, h), &mut out).unwrap();
        let mut ts: Vec<f64> = (0..40).map(|_| {
            let t = std::time::Instant::now();
            sub.subtract(&plate, RgbImage::packed(img.as_raw(), w, h), &mut out).unwrap();
            t.elapsed().as_secs_f64() * 1e3
        }).collect();
        ts.sort_by(f64::total_cmp);
        println!("r={r} exposure={e}: min {:.2} ms median {:.2} ms", ts[0], ts[20]);
    }
}
#[test]
#[ignore]
fn probe() {
    let mut sub = BackgroundSubtractor::new(BackgroundOptions::default()).unwrap();
    for (v, pts) in [("00_00", [(190u32, 175u32), (185, 200), (200, 150)]), ("00_03", [(290, 170), (285, 200), (275, 140)]), ("00_12", [(280, 160), (275, 200), (285, 120)])] {
        let plate = load(&fixture(&format!("hd_{v}_frame0.jpg")));
        let img = load(&fixture(&format!("hd_{v}_frame285.jpg")));
        let (w, h) = plate.dimensions();
        let plate = CleanPlate::new(v, RgbImage::packed(plate.as_raw(), w, h)).unwrap();
        let (m, _) = sub.subtract_matte(&plate, RgbImage::packed(img.as_raw(), w, h)).unwrap();
        let (mut x0, mut x1, mut y0, mut y1) = (w, 0, h, 0);
        for y in 0..h { for x in 0..w { if m.data[(y*w+x) as usize] > 0.5 && x > 150 { x0=x0.min(x); x1=x1.max(x); y0=y0.min(y); y1=y1.max(y);} } }
        let top: f32 = m.data[..(w*30) as usize].iter().sum::<f32>() / (w*30) as f32;
        println!("{v}: bbox x {x0}..{x1} y {y0}..{y1}, top30 mean {top}, pts {:?}", pts.map(|(x,y)| m.data[(y*w+x) as usize]));
    }
}
