//! The whole front end on real images: CMU Panoptic frame 285 (one dancer, lunging)
//! from 29 HD cameras, downscaled 4x, against the empty dome of frame 0:
//! background subtraction -> PVH -> subject finding. The real rig has bad views
//! (tests/data/panoptic/CREDITS.md): the robust PVH must survive them where the plain
//! product does not.

use std::sync::OnceLock;

use pvhpose::background::{BackgroundOptions, BackgroundSubtractor, CleanPlate, RgbImage};
use pvhpose::calib::{self, LoadOptions};
use pvhpose::locate::{LocateOptions, Locator, Subject};
use pvhpose::pvh::{Combine, PvhBuilder, PvhOptions};
use pvhpose::{Grid, Matte, MatteView, Rig, UpAxis, Volume};
use pvhpose_tests::data;

/// Views the dataset notes call bad: exposure changed (08, 29) or disagreeing (22, 27, 28).
const BAD: [&str; 5] = ["hd_00_08", "hd_00_29", "hd_00_22", "hd_00_27", "hd_00_28"];

struct Scene {
    rig: Rig,
    mattes: Vec<Matte>,
}

fn scene() -> &'static Scene {
    static S: OnceLock<Scene> = OnceLock::new();
    S.get_or_init(|| {
        let full = calib::load(
            data("panoptic/calibration_150821_dance1_hd.json"),
            &LoadOptions::default(),
        )
        .unwrap();
        let mut sub = BackgroundSubtractor::new(BackgroundOptions::default()).unwrap();
        let mut cams = Vec::new();
        let mut mattes = Vec::new();
        for cam in full.cameras() {
            let img = data(&format!("panoptic/{}_frame285.jpg", cam.name()));
            let bg = data(&format!("panoptic/{}_frame0.jpg", cam.name()));
            if !img.exists() {
                continue;
            }
            let img = image::open(img).unwrap().to_rgb8();
            let bg = image::open(bg).unwrap().to_rgb8();
            let plate = CleanPlate::new(
                cam.name(),
                RgbImage::packed(bg.as_raw(), bg.width(), bg.height()),
            )
            .unwrap();
            let (m, _) = sub
                .subtract_matte(
                    &plate,
                    RgbImage::packed(img.as_raw(), img.width(), img.height()),
                )
                .unwrap();
            cams.push(cam.resized_to(img.width(), img.height()).unwrap());
            mattes.push(m);
        }
        // PVHPOSE_DUMP=DIR writes the mattes as PNGs, to look at them.
        if let Some(dir) = std::env::var_os("PVHPOSE_DUMP") {
            for (c, m) in cams.iter().zip(&mattes) {
                let img = image::GrayImage::from_raw(m.width(), m.height(), m.to_u8()).unwrap();
                img.save(std::path::Path::new(&dir).join(format!("{}.png", c.name())))
                    .unwrap();
            }
        }
        Scene {
            rig: Rig::new(cams, UpAxis::Declared(full.up())).unwrap(),
            mattes,
        }
    })
}

fn views(s: &Scene) -> Vec<MatteView<'_>> {
    s.mattes.iter().map(|m| m.view()).collect()
}

fn builder(rig: &Rig, combine: Combine) -> PvhBuilder {
    PvhBuilder::new(
        rig,
        PvhOptions {
            combine,
            min_views: 2,
            threads: 2,
        },
    )
    .unwrap()
}

fn find(s: &Scene, combine: Combine) -> Vec<Subject> {
    let mut loc = Locator::new(&s.rig, builder(&s.rig, combine), LocateOptions::default()).unwrap();
    let mut out = Vec::new();
    loc.find(&views(s), &mut out).unwrap();
    out
}

/// Share of the occupied voxels (>= 0.5) of `v` that project inside camera `ci`'s
/// silhouette (matte >= 0.5), and share of that silhouette's pixels that the hull's
/// voxels cover when projected.
fn reprojection(s: &Scene, v: &Volume, ci: usize) -> (f64, f64) {
    let cam = &s.rig.cameras()[ci];
    let m = &s.mattes[ci];
    let g = v.grid;
    let n = g.res();
    let (w, h) = (m.width() as usize, m.height() as usize);
    let mut covered = vec![false; w * h];
    let (mut inside, mut total) = (0usize, 0usize);
    for k in 0..n {
        for j in 0..n {
            for i in 0..n {
                if v.data[[k, j, i]] < 0.5 {
                    continue;
                }
                let p = g.voxel_center(i, j, k);
                let Some(px) = cam.project(&p).filter(|px| cam.contains_pixel(*px)) else {
                    continue;
                };
                total += 1;
                // Half a voxel's footprint in pixels: a voxel counts as inside when the
                // silhouette reaches it, not only its centre.
                let r = (cam.intrinsics().fx * g.voxel_size() / (p - cam.center()).norm() * 0.5)
                    .ceil() as i64;
                let (cx, cy) = (px.x.round() as i64, px.y.round() as i64);
                let reach = ((cy - r).max(0)..=(cy + r).min(h as i64 - 1)).any(|y| {
                    ((cx - r).max(0)..=(cx + r).min(w as i64 - 1))
                        .any(|x| m.data()[y as usize * w + x as usize] >= 0.5)
                });
                if reach {
                    inside += 1;
                }
                for y in (cy - r).max(0)..=(cy + r).min(h as i64 - 1) {
                    for x in (cx - r).max(0)..=(cx + r).min(w as i64 - 1) {
                        covered[y as usize * w + x as usize] = true;
                    }
                }
            }
        }
    }
    let sil: Vec<usize> = (0..w * h).filter(|&p| m.data()[p] >= 0.5).collect();
    let cov = sil.iter().filter(|&&p| covered[p]).count();
    (
        inside as f64 / total.max(1) as f64,
        cov as f64 / sil.len().max(1) as f64,
    )
}

#[test]
fn robust_hull_finds_exactly_one_lunging_dancer() {
    let s = scene();
    assert_eq!(s.rig.len(), 29, "29 HD views have images");
    let found = find(s, Combine::Robust { tolerate: 3 });
    assert_eq!(found.len(), 1, "{found:#?}");
    let p = found[0];
    assert!(
        (1.2..=2.0).contains(&p.height),
        "hull is {} m tall",
        p.height
    );
    assert!(
        (0.04..0.4).contains(&p.volume),
        "hull volume {} m^3",
        p.volume
    );
}

#[test]
fn plain_product_is_carved_away_by_the_bad_views() {
    let s = scene();
    let found = find(s, Combine::Product);
    // The bad views cut the body into pieces too small to be a person, or away entirely.
    assert!(
        found.iter().all(|p| p.height < 1.2),
        "plain product unexpectedly kept a whole body: {found:#?}"
    );
}

#[test]
fn robust_hull_reprojects_inside_the_good_silhouettes() {
    let s = scene();
    let found = find(s, Combine::Robust { tolerate: 3 });
    let grid = Grid::for_rig(&s.rig, found[0].center, 2.2, 64).unwrap();
    let robust = builder(&s.rig, Combine::Robust { tolerate: 3 })
        .build(&grid, &views(s))
        .unwrap();
    let plain = builder(&s.rig, Combine::Product)
        .build(&grid, &views(s))
        .unwrap();
    let (mut worst_inside, mut mean_inside): (f64, f64) = (1.0, 0.0);
    let (mut cov_robust, mut cov_plain, mut good) = (0.0, 0.0, 0);
    for (ci, cam) in s.rig.cameras().iter().enumerate() {
        if BAD.contains(&cam.name()) {
            continue;
        }
        let (inside, cov) = reprojection(s, &robust, ci);
        let (_, cov_p) = reprojection(s, &plain, ci);
        eprintln!(
            "{}: {:.3} of hull voxels inside, robust covers {:.3} of the silhouette, plain {:.3}",
            cam.name(),
            inside,
            cov,
            cov_p
        );
        worst_inside = worst_inside.min(inside);
        mean_inside += inside;
        cov_robust += cov;
        cov_plain += cov_p;
        good += 1;
    }
    mean_inside /= good as f64;
    cov_robust /= good as f64;
    cov_plain /= good as f64;
    eprintln!(
        "hull inside good silhouettes: mean {mean_inside:.3}, worst {worst_inside:.3}; \
         silhouette coverage: robust {cov_robust:.3}, plain {cov_plain:.3}"
    );
    // Measured: mean 0.985; the worst are hd_00_14 and hd_00_26 (0.83-0.84), whose
    // images cut the dancer's legs off at the bottom edge.
    assert!(
        mean_inside > 0.97,
        "mean share of the hull inside the good silhouettes {mean_inside}"
    );
    assert!(
        worst_inside > 0.8,
        "worst good view has {worst_inside} of the hull inside"
    );
    // Measured: robust 0.85, plain 0.03 (the bad views carve the body away).
    assert!(
        cov_robust > 0.8,
        "robust hull covers {cov_robust} of the good silhouettes"
    );
    assert!(
        cov_plain < 0.1,
        "plain product covers {cov_plain} of the good silhouettes"
    );
}
