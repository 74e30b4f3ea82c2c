//! Every motion-capture family maps onto the 26 canonical joints with human bone lengths,
//! a plausible standing height, feet on the floor and left on the left: always on the
//! repository's trimmed copies (`tests/data/mocap`), and on every file of the shared data
//! set when it is present.

mod common;

use std::path::{Path, PathBuf};
use std::time::Instant;

use common::{check_motion, repo_mocap, shared_mocap};
use pvhpose::skeleton::Joint;
use pvhpose_synth::bvh::{Bvh, Units};
use pvhpose_synth::retarget::{
    guess_units, retarget_bvh, retarget_deepmimic, BvhRetarget, DeepMimicCharacter,
    DeepMimicMotion, Family, Motion26,
};

/// The units of each source, by file name (see tests/data/mocap/CREDITS.md).
fn units_for(path: &Path) -> Units {
    let s = path.to_string_lossy();
    if s.contains("bandai") || s.contains("iclone") || s.contains("martial") {
        Units::Centimetres
    } else if s.contains("salsa") {
        // The salsa_beemsoft files hold the Daz skeleton in centimetres divided by 128.
        Units::Scale(1.28)
    } else if s.contains("pirouette") {
        Units::Centimetres
    } else {
        Units::Cmu
    }
}

fn expected_family(path: &Path) -> Family {
    let s = path.to_string_lossy();
    if s.contains("bandai") {
        Family::Bandai
    } else if s.contains("iclone") {
        Family::CcBase
    } else if s.contains("pirouette") || s.contains("salsa") || s.contains("martial") {
        Family::Daz
    } else if s.contains("131_0") || s.contains("94_01") {
        Family::Cmu3dsMax
    } else {
        Family::CmuMotionBuilder
    }
}

/// Range for the standing height measured on a frame (the max over frames of crown z
/// minus the lowest foot point): 1.3-2.1 m, except for clips in which the subject is never
/// upright: the DeepMimic crawl (on all fours throughout) and Bandai's sad walk-left
/// (stooped, head hanging, throughout: 1.28 m at most). For those the posture-free chain
/// height, checked for every clip, carries the scale check.
fn stand_range(path: &Path) -> (f64, f64) {
    let s = path.to_string_lossy();
    if s.contains("humanoid3d_crawl") || s.contains("walk-left_sad") {
        (0.3, 2.1)
    } else {
        (1.3, 2.1)
    }
}

fn check_bvh(path: &Path) -> Result<(Motion26, String), String> {
    let bvh = Bvh::from_path(path).map_err(|e| e.to_string())?;
    let units = units_for(path);
    let fam = BvhRetarget::new(&bvh).map_err(|e| e.to_string())?.family();
    if fam != expected_family(path) {
        return Err(format!(
            "detected {fam:?}, expected {:?}",
            expected_family(path)
        ));
    }
    let guessed = guess_units(&bvh).map_err(|e| e.to_string())?;
    if guessed != units {
        return Err(format!("guess_units says {guessed:?}, expected {units:?}"));
    }
    let mut m = retarget_bvh(&bvh, units).map_err(|e| e.to_string())?;
    if m.len() != bvh.num_frames() {
        return Err(format!("{} poses for {} frames", m.len(), bvh.num_frames()));
    }
    if !m.warnings.is_empty() {
        return Err(format!("unexpected warnings: {:?}", m.warnings));
    }
    let s = path.to_string_lossy();
    if s.contains("iclone") || s.contains("martial") {
        floor(&mut m);
    }
    let st = check_motion(&m, stand_range(path))?;
    Ok((m, format!("{st:.3?}")))
}

/// These files put the floor where their export did (the iClone root at the hip, the
/// karate figure's feet at -0.2 m); the data engine floors every clip itself
/// (`PreparedClip`), so the floor check is made on the floored clip.
fn floor(m: &mut Motion26) {
    let floor = m
        .frames
        .iter()
        .flat_map(|p| {
            [Joint::LToe, Joint::RToe, Joint::LAnkle, Joint::RAnkle].map(|j| p[j as usize][2])
        })
        .fold(f32::INFINITY, f32::min);
    for j in m.frames.iter_mut().flatten() {
        j[2] -= floor;
    }
}

fn check_deepmimic(ch: &DeepMimicCharacter, path: &Path) -> Result<String, String> {
    let mo = DeepMimicMotion::from_path(path).map_err(|e| e.to_string())?;
    let m = retarget_deepmimic(ch, &mo).map_err(|e| e.to_string())?;
    let st = check_motion(&m, stand_range(path))?;
    Ok(format!("{st:.3?}"))
}

fn files_with_ext(dir: &Path, ext: &str, out: &mut Vec<PathBuf>) {
    let Ok(rd) = std::fs::read_dir(dir) else {
        return;
    };
    let mut entries: Vec<_> = rd.filter_map(|e| e.ok()).map(|e| e.path()).collect();
    entries.sort();
    for p in entries {
        if p.is_dir() {
            files_with_ext(&p, ext, out);
        } else if p.extension().is_some_and(|e| e == ext) {
            out.push(p);
        }
    }
}

#[test]
fn repo_copies_every_family() {
    let dir = repo_mocap();
    let mut bvhs = Vec::new();
    files_with_ext(&dir, "bvh", &mut bvhs);
    files_with_ext(&dir.join("../mocap-extra"), "bvh", &mut bvhs);
    bvhs.retain(|p| !p.ends_with("handcheck.bvh"));
    assert!(bvhs.len() >= 9, "fixtures missing in {}", dir.display());
    let mut families = std::collections::HashSet::new();
    for p in &bvhs {
        match check_bvh(p) {
            Ok((m, s)) => {
                println!("{}: {:?} {} frames: {s}", p.display(), m.family, m.len());
                families.insert(m.family);
            }
            Err(e) => panic!("{}: {e}", p.display()),
        }
    }
    let ch = DeepMimicCharacter::from_path(dir.join("deepmimic_humanoid3d_character.txt"))
        .expect("character");
    let walk = dir.join("deepmimic_humanoid3d_walk.txt");
    match check_deepmimic(&ch, &walk) {
        Ok(s) => println!("{}: {s}", walk.display()),
        Err(e) => panic!("{}: {e}", walk.display()),
    }
    families.insert(Family::DeepMimic);
    assert_eq!(families.len(), Family::ALL.len(), "{families:?}");
}

#[test]
fn shared_every_file() {
    let dir = shared_mocap();
    if !dir.is_dir() {
        println!(
            "note: {} is absent; the every-file test of the shared mocap set is skipped \
             (the repository copies are tested by repo_copies_every_family)",
            dir.display()
        );
        return;
    }
    let t0 = Instant::now();
    let mut bvhs = Vec::new();
    files_with_ext(&dir, "bvh", &mut bvhs);
    let mut failures = Vec::new();
    let mut frames = 0usize;
    for p in &bvhs {
        match check_bvh(p) {
            Ok((m, _)) => frames += m.len(),
            Err(e) => failures.push(format!("{}: {e}", p.display())),
        }
    }
    let ch = DeepMimicCharacter::from_path(dir.join("deepmimic/humanoid3d_character.txt"))
        .expect("character");
    let mut jsons = Vec::new();
    files_with_ext(&dir.join("deepmimic/motions"), "txt", &mut jsons);
    for p in &jsons {
        if let Err(e) = check_deepmimic(&ch, p) {
            failures.push(format!("{}: {e}", p.display()));
        }
    }
    println!(
        "shared mocap: {} BVH files ({frames} frames) and {} DeepMimic clips parsed, retargeted and checked in {:.2?} ({} build)",
        bvhs.len(),
        jsons.len(),
        t0.elapsed(),
        if cfg!(debug_assertions) { "debug" } else { "release" }
    );
    assert!(bvhs.len() > 300, "only {} BVH files found", bvhs.len());
    assert!(
        jsons.len() >= 20,
        "only {} DeepMimic clips found",
        jsons.len()
    );
    assert!(
        failures.is_empty(),
        "{} failures:\n{}",
        failures.len(),
        failures.join("\n")
    );
}

/// The karate clips (Daz naming, 120 fps) and the iClone re-export of CMU subjects 1-7
/// (`CC_Base_*`, frame 0 an added T-pose): every file read, its family detected from the
/// skeleton, its units guessed, and the motion checked like every other family's.
#[test]
fn shared_extra_every_file() {
    let dir = common::shared_mocap_extra();
    if !dir.is_dir() {
        println!("note: {} is absent; skipped", dir.display());
        return;
    }
    let mut bvhs = Vec::new();
    files_with_ext(&dir, "bvh", &mut bvhs);
    bvhs.retain(|p| !p.ends_with("standard.bvh"));
    let mut failures = Vec::new();
    let mut frames = 0usize;
    for p in &bvhs {
        let s = p.to_string_lossy();
        let want = if s.contains("martial") {
            Family::Daz
        } else {
            Family::CcBase
        };
        let run = || -> Result<usize, String> {
            let bvh = Bvh::from_path(p).map_err(|e| e.to_string())?;
            let rt = BvhRetarget::new(&bvh).map_err(|e| e.to_string())?;
            if rt.family() != want {
                return Err(format!("detected {:?}, expected {want:?}", rt.family()));
            }
            let units = guess_units(&bvh).map_err(|e| e.to_string())?;
            if units != Units::Centimetres {
                return Err(format!("guess_units says {units:?}, expected centimetres"));
            }
            let mut m = retarget_bvh(&bvh, units).map_err(|e| e.to_string())?;
            // These files put the floor where their export did (the iClone root at the
            // hip, the karate figure's feet at -0.2 m); the data engine floors every
            // clip itself (PreparedClip), so the floor check is made on the floored clip.
            let floor = m
                .frames
                .iter()
                .flat_map(|p| {
                    [Joint::LToe, Joint::RToe, Joint::LAnkle, Joint::RAnkle]
                        .map(|j| p[j as usize][2])
                })
                .fold(f32::INFINITY, f32::min);
            for j in m.frames.iter_mut().flatten() {
                j[2] -= floor;
            }
            let st = check_motion(&m, (1.3, 2.1))?;
            println!("{}: {st:.3?}", p.display());
            Ok(m.len())
        };
        match run() {
            Ok(n) => frames += n,
            Err(e) => failures.push(format!("{}: {e}", p.display())),
        }
    }
    println!("mocap-extra: {} files, {frames} frames", bvhs.len());
    assert!(bvhs.len() >= 60, "only {} BVH files", bvhs.len());
    assert!(
        failures.is_empty(),
        "{} failures:\n{}",
        failures.len(),
        failures.join("\n")
    );
}
