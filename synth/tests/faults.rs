//! Segmentation faults on a synthetic silhouette: each fault alone does what its
//! documentation says, presets and seeds behave, degenerate inputs do not panic.

use pvhpose_synth::faults::{
    apply, apply_logged, AppliedFaults, FaultContext, FaultLog, FaultProfile,
};
use pvhpose_synth::rng::rng_for;

const W: u32 = 160;
const H: u32 = 120;
/// The "body": a filled rectangle, columns X0..X1, rows Y0..Y1 (exclusive ends).
const X0: usize = 60;
const X1: usize = 100;
const Y0: usize = 20;
const Y1: usize = 100;
const BODY_H: f32 = (Y1 - Y0) as f32;

const EXTREMITIES: [[f32; 2]; 4] = [
    [X0 as f32, Y0 as f32],
    [(X1 - 1) as f32, Y0 as f32],
    [X0 as f32, (Y1 - 1) as f32],
    [(X1 - 1) as f32, (Y1 - 1) as f32],
];
const FEET: [[f32; 2]; 2] = [[65.0, (Y1 - 1) as f32], [94.0, (Y1 - 1) as f32]];

fn body() -> Vec<f32> {
    let mut m = vec![0.0f32; (W * H) as usize];
    for y in Y0..Y1 {
        for x in X0..X1 {
            m[y * W as usize + x] = 1.0;
        }
    }
    m
}

fn in_body(i: usize) -> bool {
    let (x, y) = (i % W as usize, i / W as usize);
    (X0..X1).contains(&x) && (Y0..Y1).contains(&y)
}

fn ctx() -> FaultContext<'static> {
    FaultContext {
        width: W,
        height: H,
        extremities: &EXTREMITIES,
        feet: &FEET,
        body_height_px: BODY_H,
    }
}

fn run(profile: &FaultProfile, seed: u64) -> (Vec<f32>, AppliedFaults) {
    let mut m = body();
    let mut scratch = Vec::new();
    let mut rng = rng_for(seed, &[3]);
    let applied = apply(profile, &mut rng, &ctx(), &mut m, &mut scratch);
    (m, applied)
}

fn only(f: impl FnOnce(&mut FaultProfile)) -> FaultProfile {
    let mut p = FaultProfile::none();
    f(&mut p);
    p
}

fn sum(m: &[f32]) -> f64 {
    m.iter().map(|&v| v as f64).sum()
}

fn assert_valid(m: &[f32]) {
    assert!(
        m.iter().all(|v| (0.0..=1.0).contains(v)),
        "value outside [0, 1]"
    );
}

#[test]
fn none_leaves_the_matte_bit_for_bit() {
    // A matte with fractional values, so that any clamp or blur would show.
    let mut base = body();
    for (i, v) in base.iter_mut().enumerate() {
        *v = (*v * 0.7 + (i % 13) as f32 * 0.01).min(1.0);
    }
    for seed in 0..20 {
        let mut m = base.clone();
        let mut rng = rng_for(seed, &[]);
        let applied = apply(
            &FaultProfile::none(),
            &mut rng,
            &ctx(),
            &mut m,
            &mut Vec::new(),
        );
        assert!(applied.is_empty());
        assert!(m.iter().zip(&base).all(|(a, b)| a.to_bits() == b.to_bits()));
    }
    assert_eq!(FaultProfile::default(), FaultProfile::none());
}

#[test]
fn same_seed_same_output_different_seed_differs() {
    for profile in [FaultProfile::realistic(), FaultProfile::harsh()] {
        for seed in 0..10 {
            let (a, fa) = run(&profile, seed);
            let (b, fb) = run(&profile, seed);
            assert_eq!(fa, fb);
            assert!(a.iter().zip(&b).all(|(x, y)| x.to_bits() == y.to_bits()));
            let (c, _) = run(&profile, seed + 1000);
            assert_ne!(a, c, "seeds {seed} and {} gave the same matte", seed + 1000);
            assert_valid(&a);
        }
    }
}

#[test]
fn missing_extremity_erases_a_disc_at_each_extremity_and_nothing_far() {
    let p = only(|p| p.missing_extremity = 1.0);
    // The largest disc: 7 % of the body height, plus a pixel of anti-aliasing.
    let reach = 0.07 * BODY_H + 1.5;
    for seed in 0..10 {
        let (m, applied) = run(&p, seed);
        assert_eq!(applied.bits, AppliedFaults::MISSING_EXTREMITY);
        let base = body();
        for e in EXTREMITIES {
            // The extremity's own pixel and its inward neighbour are gone.
            let (x, y) = (e[0] as usize, e[1] as usize);
            assert_eq!(
                m[y * W as usize + x],
                0.0,
                "seed {seed}: extremity {e:?} kept"
            );
            let (xi, yi) = (
                if x == X0 { x + 1 } else { x - 1 },
                if y == Y0 { y + 1 } else { y - 1 },
            );
            assert_eq!(m[yi * W as usize + xi], 0.0);
        }
        for (i, (&v, &b)) in m.iter().zip(&base).enumerate() {
            let (x, y) = ((i % W as usize) as f32, (i / W as usize) as f32);
            let near = EXTREMITIES
                .iter()
                .any(|e| (e[0] - x).hypot(e[1] - y) <= reach);
            if near {
                assert!(v <= b);
            } else {
                assert_eq!(
                    v, b,
                    "seed {seed}: pixel ({x}, {y}) far from every extremity changed"
                );
            }
        }
    }
    // One extremity only: the other corners stay whole.
    let one = [[X0 as f32, Y0 as f32]];
    let c = FaultContext {
        extremities: &one,
        ..ctx()
    };
    let mut m = body();
    apply(&p, &mut rng_for(1, &[]), &c, &mut m, &mut Vec::new());
    assert_eq!(m[Y0 * W as usize + X0], 0.0);
    assert_eq!(m[(Y1 - 1) * W as usize + X1 - 1], 1.0);
}

#[test]
fn holes_darken_the_inside_and_leave_the_outside() {
    let p = only(|p| p.holes = (1.0, 3));
    let inside = (X1 - X0) * (Y1 - Y0);
    for seed in 0..10 {
        let (m, applied) = run(&p, seed);
        assert_eq!(applied.bits, AppliedFaults::HOLES);
        let mut inside_sum = 0.0;
        for (i, &v) in m.iter().enumerate() {
            if in_body(i) {
                inside_sum += v as f64;
            } else {
                assert_eq!(v, 0.0, "seed {seed}: a hole changed the background");
            }
        }
        let mean = inside_sum / inside as f64;
        assert!(mean < 0.995, "seed {seed}: inside mean {mean}");
        assert!(mean > 0.5, "seed {seed}: holes ate the body ({mean})");
    }
}

#[test]
fn shadow_adds_mass_at_the_feet_only() {
    let p = only(|p| p.shadow = 1.0);
    let feet_x = (FEET[0][0] + FEET[1][0]) / 2.0;
    let feet_y = FEET[0][1];
    for seed in 0..20 {
        let (m, applied) = run(&p, seed);
        assert_eq!(applied.bits, AppliedFaults::SHADOW);
        let base = body();
        let (mut below, mut above) = (0.0, 0.0);
        for (i, (&v, &b)) in m.iter().zip(&base).enumerate() {
            assert!(v >= b);
            if v == b {
                continue;
            }
            let (x, y) = ((i % W as usize) as f32, (i / W as usize) as f32);
            assert!(
                (x - feet_x).abs() <= 0.45 * BODY_H && (y - feet_y).abs() <= 0.15 * BODY_H,
                "seed {seed}: shadow at ({x}, {y}), far from the feet"
            );
            if y > feet_y {
                below += (v - b) as f64;
            } else {
                above += (v - b) as f64;
            }
        }
        assert!(
            below > 1.0,
            "seed {seed}: shadow mass below the feet {below}"
        );
        assert!(below > above);
        let peak = m
            .iter()
            .enumerate()
            .filter(|(i, _)| !in_body(*i))
            .fold(0.0f32, |s, (_, &v)| s.max(v));
        assert!(peak <= 0.7 + 1e-6, "seed {seed}: shadow peak {peak}");
    }
    // No feet, no shadow.
    let c = FaultContext { feet: &[], ..ctx() };
    let mut m = body();
    let applied = apply(&p, &mut rng_for(0, &[]), &c, &mut m, &mut Vec::new());
    assert!(applied.is_empty());
    assert_eq!(m, body());
}

#[test]
fn false_positives_add_mass_outside_the_body() {
    let p = only(|p| p.false_positives = (1.0, 3));
    for seed in 0..10 {
        let (m, applied) = run(&p, seed);
        assert_eq!(applied.bits, AppliedFaults::FALSE_POSITIVES);
        let outside: f64 = m
            .iter()
            .enumerate()
            .filter(|(i, _)| !in_body(*i))
            .map(|(_, &v)| v as f64)
            .sum();
        assert!(outside > 2.0, "seed {seed}: outside mass {outside}");
        assert!(m
            .iter()
            .enumerate()
            .filter(|(i, _)| in_body(*i))
            .all(|(_, &v)| v == 1.0));
        assert_valid(&m);
    }
}

/// Brute-force box blur with replicated edges.
fn reference_blur(m: &[f32], w: usize, h: usize, r: usize) -> Vec<f32> {
    let r = r as isize;
    let mut out = vec![0.0; w * h];
    for y in 0..h as isize {
        for x in 0..w as isize {
            let mut s = 0.0f64;
            for dy in -r..=r {
                for dx in -r..=r {
                    let xx = (x + dx).clamp(0, w as isize - 1) as usize;
                    let yy = (y + dy).clamp(0, h as isize - 1) as usize;
                    s += m[yy * w + xx] as f64;
                }
            }
            out[y as usize * w + x as usize] = (s / ((2 * r + 1) * (2 * r + 1)) as f64) as f32;
        }
    }
    out
}

#[test]
fn blur_preserves_mass_and_softens_the_edge() {
    for r in [1, 2, 5, 12] {
        let p = only(|p| p.blur_radius = r);
        let (m, applied) = run(&p, 0);
        assert_eq!(applied.bits, AppliedFaults::BLUR);
        let (before, after) = (sum(&body()), sum(&m));
        assert!(
            ((after - before) / before).abs() < 0.02,
            "radius {r}: mass {before} -> {after}"
        );
        let row = 60 * W as usize;
        assert!(
            m[row + X0] < 0.99 && m[row + X0] > 0.3,
            "radius {r}: inner edge {}",
            m[row + X0]
        );
        assert!(
            m[row + X0 - 1] > 0.01,
            "radius {r}: outer edge {}",
            m[row + X0 - 1]
        );
        assert_valid(&m);
    }
}

#[test]
fn blur_matches_a_brute_force_box_filter() {
    // Random content, odd sizes, radii on both code paths (taps and running sums),
    // and images narrower than the window.
    let mut rng_state = 12345u64;
    let mut next = || {
        rng_state = rng_state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (rng_state >> 40) as f32 / (1u64 << 24) as f32
    };
    for (w, h) in [(17usize, 11usize), (3, 5), (1, 1), (40, 2)] {
        let base: Vec<f32> = (0..w * h).map(|_| next()).collect();
        for r in [1u32, 3, 8, 9, 20] {
            let p = only(|p| p.blur_radius = r);
            let c = FaultContext {
                width: w as u32,
                height: h as u32,
                extremities: &[],
                feet: &[],
                body_height_px: 10.0,
            };
            let mut m = base.clone();
            apply(&p, &mut rng_for(0, &[]), &c, &mut m, &mut Vec::new());
            let r_eff = (r as usize).min(w.max(h));
            let want = reference_blur(&base, w, h, r_eff);
            for (i, (a, b)) in m.iter().zip(&want).enumerate() {
                assert!((a - b).abs() < 1e-4, "{w}x{h} r {r}: pixel {i}: {a} vs {b}");
            }
        }
    }
}

#[test]
fn noise_stays_in_range_with_the_right_spread() {
    let sigma = 0.05;
    let p = only(|p| p.noise_sigma = sigma);
    let (m, applied) = run(&p, 4);
    assert_eq!(applied.bits, AppliedFaults::NOISE);
    assert_valid(&m);
    let mean_change = (sum(&m) - sum(&body())) / m.len() as f64;
    assert!(mean_change.abs() < 0.03, "mean change {mean_change}");

    // On a mid-grey image nothing clamps: zero mean, standard deviation sigma.
    let mut grey = vec![0.5f32; (W * H) as usize];
    let mut rng = rng_for(4, &[]);
    apply(&p, &mut rng, &ctx(), &mut grey, &mut Vec::new());
    let n = grey.len() as f64;
    let mean = grey.iter().map(|&v| v as f64 - 0.5).sum::<f64>() / n;
    let var = grey
        .iter()
        .map(|&v| (v as f64 - 0.5 - mean).powi(2))
        .sum::<f64>()
        / n;
    assert!(mean.abs() < 0.002, "noise mean {mean}");
    let sd = var.sqrt();
    assert!(
        (sd - sigma as f64).abs() < 0.05 * sigma as f64,
        "noise sd {sd}"
    );
    // No visible structure: neighbours, generator lanes (8 apart) and rows uncorrelated.
    for lag in [1usize, 8, W as usize, 8 * W as usize] {
        let c = grey
            .iter()
            .zip(&grey[lag..])
            .map(|(&a, &b)| (a as f64 - 0.5 - mean) * (b as f64 - 0.5 - mean))
            .sum::<f64>()
            / ((n - lag as f64) * var);
        assert!(c.abs() < 0.03, "noise correlation at lag {lag}: {c}");
    }
}

#[test]
fn dropped_camera_is_all_foreground() {
    let mut p = FaultProfile::harsh();
    p.drop_camera = 1.0;
    let (m, applied) = run(&p, 9);
    assert_eq!(applied.bits, AppliedFaults::DROP_CAMERA);
    assert_eq!(applied.names(), vec!["drop_camera"]);
    assert!(m.iter().all(|&v| v == 1.0));
}

#[test]
fn misexposed_view_floods_most_of_the_image() {
    let p = only(|p| p.misexposed = 1.0);
    for seed in 0..20 {
        let (m, applied) = run(&p, seed);
        assert_eq!(applied.bits, AppliedFaults::MISEXPOSED);
        assert!(m.iter().zip(&body()).all(|(a, b)| a >= b));
        let high = m.iter().filter(|&&v| v > 0.5).count() as f64 / m.len() as f64;
        assert!(
            high > 0.6,
            "seed {seed}: only {high} of the image above 0.5"
        );
        assert_valid(&m);
    }
}

#[test]
fn applied_faults_report_exactly_what_was_applied() {
    let cases: [(FaultProfile, u16); 8] = [
        (
            only(|p| p.missing_extremity = 1.0),
            AppliedFaults::MISSING_EXTREMITY,
        ),
        (only(|p| p.holes = (1.0, 2)), AppliedFaults::HOLES),
        (only(|p| p.shadow = 1.0), AppliedFaults::SHADOW),
        (
            only(|p| p.false_positives = (1.0, 2)),
            AppliedFaults::FALSE_POSITIVES,
        ),
        (only(|p| p.blur_radius = 1), AppliedFaults::BLUR),
        (only(|p| p.noise_sigma = 0.02), AppliedFaults::NOISE),
        (only(|p| p.drop_camera = 1.0), AppliedFaults::DROP_CAMERA),
        (only(|p| p.misexposed = 1.0), AppliedFaults::MISEXPOSED),
    ];
    for (profile, bit) in cases {
        for seed in 0..5 {
            assert_eq!(run(&profile, seed).1.bits, bit);
        }
    }
    // Everything but the drop at probability 1: every other bit, in order.
    let all = FaultProfile {
        noise_sigma: 0.02,
        blur_radius: 1,
        holes: (1.0, 1),
        missing_extremity: 1.0,
        shadow: 1.0,
        false_positives: (1.0, 1),
        drop_camera: 0.0,
        misexposed: 1.0,
    };
    let applied = run(&all, 0).1;
    assert_eq!(
        applied.names(),
        vec![
            "missing_extremity",
            "holes",
            "shadow",
            "false_positives",
            "blur",
            "noise",
            "misexposed"
        ]
    );
    assert!(applied.contains(AppliedFaults::HOLES | AppliedFaults::NOISE));
    assert!(!applied.contains(AppliedFaults::DROP_CAMERA));
    // A probability-0 fault with a count, or a count of 0 with probability 1: nothing.
    let zero = only(|p| {
        p.holes = (0.0, 5);
        p.false_positives = (1.0, 0);
    });
    assert!(run(&zero, 0).1.is_empty());
    assert_eq!(run(&zero, 0).0, body());
    // Realistic over many images: the bits vary, and the drop is always alone.
    let mut seen = 0u16;
    for seed in 0..400 {
        let a = run(&FaultProfile::realistic(), seed).1;
        if a.contains(AppliedFaults::DROP_CAMERA) {
            assert_eq!(a.bits, AppliedFaults::DROP_CAMERA);
        } else {
            assert!(a.contains(AppliedFaults::BLUR | AppliedFaults::NOISE));
        }
        seen |= a.bits;
    }
    assert_eq!(seen, 0xff, "realistic never applied some fault: {seen:#x}");
}

#[test]
fn presets_by_name() {
    for name in FaultProfile::NAMES {
        assert!(FaultProfile::by_name(name).is_some(), "{name}");
    }
    assert_eq!(
        FaultProfile::by_name("Realistic"),
        Some(FaultProfile::realistic())
    );
    assert_eq!(FaultProfile::by_name("harsh"), Some(FaultProfile::harsh()));
    assert_eq!(FaultProfile::by_name("none"), Some(FaultProfile::none()));
    assert_eq!(FaultProfile::by_name("medium"), None);
    let r = FaultProfile::realistic();
    assert_eq!(r.noise_sigma, 0.03);
    assert_eq!(r.blur_radius, 1);
    assert_eq!(r.holes, (0.3, 2));
    assert_eq!(r.false_positives, (0.25, 2));
}

#[test]
fn degenerate_inputs_do_not_panic() {
    let harsh_all = FaultProfile {
        noise_sigma: 0.1,
        blur_radius: 1000,
        holes: (1.0, 10),
        missing_extremity: 1.0,
        shadow: 1.0,
        false_positives: (1.0, 10),
        drop_camera: 0.0,
        misexposed: 1.0,
    };
    let weird = [
        [f32::NAN, 3.0],
        [2.0, f32::INFINITY],
        [-1e30, 1e30],
        [-50.0, -50.0],
        [1e9, 5.0],
        [0.0, 0.0],
    ];
    let mut scratch = Vec::new();
    for (w, h) in [(0u32, 0u32), (0, 5), (5, 0), (1, 1), (1, 7), (9, 1), (3, 3)] {
        for body_h in [f32::NAN, -5.0, 0.0, 1e30, f32::INFINITY, 2.0] {
            for profile in [harsh_all, FaultProfile::harsh(), FaultProfile::realistic()] {
                let c = FaultContext {
                    width: w,
                    height: h,
                    extremities: &weird,
                    feet: &weird,
                    body_height_px: body_h,
                };
                let mut m = vec![1.0f32; (w * h) as usize];
                let mut rng = rng_for(w as u64 * 31 + h as u64, &[]);
                apply(&profile, &mut rng, &c, &mut m, &mut scratch);
                assert!(m.iter().all(|v| (0.0..=1.0).contains(v)));
            }
        }
    }
    // Wrong length: untouched, nothing reported.
    let mut m = vec![0.25f32; 10];
    let c = FaultContext {
        width: 4,
        height: 4,
        ..ctx()
    };
    let a = apply(&harsh_all, &mut rng_for(0, &[]), &c, &mut m, &mut scratch);
    assert!(a.is_empty());
    assert!(m.iter().all(|&v| v == 0.25));
    // Dimensions whose product overflows.
    let c = FaultContext {
        width: u32::MAX,
        height: u32::MAX,
        ..ctx()
    };
    assert!(apply(&harsh_all, &mut rng_for(0, &[]), &c, &mut [], &mut scratch).is_empty());
    // Nonsense probabilities: clamped (NaN = never).
    let nonsense = FaultProfile {
        noise_sigma: f32::NAN,
        blur_radius: 0,
        holes: (f32::NAN, 3),
        missing_extremity: -1.0,
        shadow: 7.0,
        false_positives: (f32::INFINITY, 1),
        drop_camera: f32::NAN,
        misexposed: f32::NEG_INFINITY,
    };
    let (m, a) = run(&nonsense, 0);
    assert_eq!(
        a.bits,
        AppliedFaults::SHADOW | AppliedFaults::FALSE_POSITIVES
    );
    assert_valid(&m);
    // Absurd counts are capped (this would never finish otherwise).
    let many = only(|p| {
        p.holes = (1.0, u32::MAX);
        p.false_positives = (1.0, u32::MAX);
    });
    let (m, a) = run(&many, 0);
    assert_eq!(
        a.bits,
        AppliedFaults::HOLES | AppliedFaults::FALSE_POSITIVES
    );
    assert_valid(&m);
}

#[test]
fn scratch_is_reused_once_warm() {
    let mut scratch = Vec::new();
    let mut m = body();
    let p = only(|p| p.blur_radius = 2);
    apply(&p, &mut rng_for(0, &[]), &ctx(), &mut m, &mut scratch);
    let (ptr, cap) = (scratch.as_ptr(), scratch.capacity());
    for seed in 0..5 {
        let mut m = body();
        apply(&p, &mut rng_for(seed, &[]), &ctx(), &mut m, &mut scratch);
    }
    assert_eq!((scratch.as_ptr(), scratch.capacity()), (ptr, cap));
}

#[test]
fn timing_realistic_480x270() {
    // A 480x270 view with a ~200 px tall body, as the engine makes them.
    let (w, h) = (480u32, 270u32);
    let mut base = vec![0.0f32; (w * h) as usize];
    for y in 35..235 {
        for x in 200..280 {
            base[y * w as usize + x] = 1.0;
        }
    }
    let ext = [[200.0, 35.0], [279.0, 35.0], [205.0, 234.0], [275.0, 234.0]];
    let feet = [[215.0, 234.0], [265.0, 234.0]];
    let c = FaultContext {
        width: w,
        height: h,
        extremities: &ext,
        feet: &feet,
        body_height_px: 200.0,
    };
    let mut scratch = Vec::new();
    let mut m = base.clone();
    let n = 400u64;
    let mut time = |profile: &FaultProfile| {
        let mut total = std::time::Duration::ZERO;
        for seed in 0..n {
            m.copy_from_slice(&base);
            let mut rng = rng_for(seed, &[]);
            let t = std::time::Instant::now();
            std::hint::black_box(apply(profile, &mut rng, &c, &mut m, &mut scratch));
            total += t.elapsed();
        }
        total.as_secs_f64() * 1e3 / n as f64
    };
    let build = if cfg!(debug_assertions) {
        "debug"
    } else {
        "release"
    };
    let per = time(&FaultProfile::realistic());
    println!(
        "faults::apply(realistic) on 480x270: {per:.3} ms per image (mean of {n}; {build} build)"
    );
    let parts = [
        ("blur 1 only", only(|p| p.blur_radius = 1)),
        ("noise only", only(|p| p.noise_sigma = 0.03)),
        ("harsh", FaultProfile::harsh()),
    ];
    for (name, profile) in parts {
        println!("  {name}: {:.3} ms", time(&profile));
    }
}

/// The body of [`body`] on the image `k` times larger (pixel `(x, y)` covers the small
/// image's `(x / k, y / k)`).
fn body_at(k: usize) -> Vec<f32> {
    let (w, h) = (W as usize * k, H as usize * k);
    let mut m = vec![0.0f32; w * h];
    for y in Y0 * k..Y1 * k {
        for x in X0 * k..X1 * k {
            m[y * w + x] = 1.0;
        }
    }
    m
}

/// The mean of each `k x k` block.
fn shrink(m: &[f32], k: usize) -> Vec<f32> {
    let (w, h) = (W as usize, H as usize);
    let mut out = vec![0.0f32; w * h];
    for (i, o) in out.iter_mut().enumerate() {
        let (x, y) = (i % w, i / w);
        let mut s = 0.0;
        for dy in 0..k {
            for dx in 0..k {
                s += m[(y * k + dy) * w * k + x * k + dx];
            }
        }
        *o = s / (k * k) as f32;
    }
    out
}

/// A logged draw is the plain draw, bit for bit, and leaves the generator where the
/// plain one does; replayed on the clean matte at its own size it remakes the faulty
/// matte exactly.
#[test]
fn logged_faults_are_the_plain_faults_and_replay_exactly() {
    for seed in 0..40 {
        let (plain, bits) = run(&FaultProfile::harsh(), seed);
        let mut m = body();
        let (mut scratch, mut log) = (Vec::new(), FaultLog::default());
        let mut rng = rng_for(seed, &[3]);
        let logged = apply_logged(
            &FaultProfile::harsh(),
            &mut rng,
            &ctx(),
            &mut m,
            &mut scratch,
            &mut log,
        );
        assert_eq!(logged, bits, "seed {seed}");
        assert!(m == plain, "seed {seed}: the logged draw differs");
        let mut after = rng_for(seed, &[3]);
        apply(
            &FaultProfile::harsh(),
            &mut after,
            &ctx(),
            &mut body(),
            &mut scratch,
        );
        assert_eq!(
            rand::RngExt::random::<u64>(&mut rng),
            rand::RngExt::random::<u64>(&mut after)
        );
        assert_eq!(log.size(), (W, H));
        let mut again = body();
        log.replay(W, H, &mut again, &mut scratch);
        assert!(again == plain, "seed {seed}: the replay differs");
    }
}

/// Replayed on the same view filmed at 4x the resolution, each fault lands where it was
/// drawn and as large: the 4x matte, averaged back to the small image, is the small
/// faulty matte up to the edges the finer image draws more sharply (within a quarter of
/// what the fault changed). Noise is left out
/// (it is per pixel, drawn afresh at each resolution; averaging 16 pixels shrinks it).
#[test]
fn replayed_faults_land_in_the_same_place_at_another_resolution() {
    let k = 4;
    let faults = [
        ("missing_extremity", only(|p| p.missing_extremity = 1.0)),
        ("holes", only(|p| p.holes = (1.0, 4))),
        ("shadow", only(|p| p.shadow = 1.0)),
        ("false_positives", only(|p| p.false_positives = (1.0, 4))),
        ("blur", only(|p| p.blur_radius = 2)),
        ("misexposed", only(|p| p.misexposed = 1.0)),
        ("drop_camera", only(|p| p.drop_camera = 1.0)),
        (
            "harsh less noise",
            FaultProfile {
                noise_sigma: 0.0,
                ..FaultProfile::harsh()
            },
        ),
    ];
    for (name, profile) in faults {
        let mut worst = 0.0f64;
        for seed in 0..10 {
            let mut small = body();
            let (mut scratch, mut log) = (Vec::new(), FaultLog::default());
            let mut rng = rng_for(seed, &[5]);
            apply_logged(
                &profile,
                &mut rng,
                &ctx(),
                &mut small,
                &mut scratch,
                &mut log,
            );
            let mut big = body_at(k);
            log.replay(W * k as u32, H * k as u32, &mut big, &mut scratch);
            assert_valid(&big);
            let back = shrink(&big, k);
            let n = small.len() as f64;
            let mean = small
                .iter()
                .zip(&back)
                .map(|(a, b)| (a - b).abs() as f64)
                .sum::<f64>()
                / n;
            let changed = small
                .iter()
                .zip(body())
                .map(|(a, b)| (a - b).abs() as f64)
                .sum::<f64>()
                / n;
            let mass = (sum(&back) - sum(&small)).abs() / sum(&small).max(1.0);
            worst = worst.max(mean / changed.max(1e-9));
            assert!(
                mean <= 0.25 * changed && mass < 0.03,
                "{name}, seed {seed}: mean |small - big averaged| {mean:.4} (the fault changed \
                 {changed:.4}), mass differs by {:.1} %",
                mass * 100.0
            );
        }
        println!(
            "{name}: the replay's error is at most {:.1} % of the fault",
            worst * 100.0
        );
    }
    // A replay onto a matte of the wrong size, or from an empty log, changes nothing.
    let mut m = body_at(2);
    let before = m.clone();
    FaultLog::default().replay(W * 2, H * 2, &mut m, &mut Vec::new());
    let (mut log, mut scratch) = (FaultLog::default(), Vec::new());
    apply_logged(
        &only(|p| p.drop_camera = 1.0),
        &mut rng_for(1, &[1]),
        &ctx(),
        &mut body(),
        &mut scratch,
        &mut log,
    );
    log.replay(W * 3, H * 2, &mut m, &mut scratch);
    assert!(m == before);
}
