//! The error measures of `pvhpose eval` (and of `onnx/train/evaluate.py`, which computes
//! the same ones in numpy): per-joint position error, its Procrustes-aligned form,
//! the share of joints within a distance, and volume MSE and IoU.
//!
//! Poses are lists of points in metres; errors are returned in metres. Functions over
//! two lists use the pairs the lists share (the shorter length) and return NaN where
//! there is no pair at all: nothing here panics on its input.

use nalgebra::{Matrix3, Vector3};

/// Distances of the PCK ("percentage of correct keypoints") shares, millimetres.
pub const PCK_THRESHOLDS_MM: [f64; 3] = [50.0, 100.0, 150.0];

/// Occupancy at or above this is inside, for [`iou`].
pub const IOU_THRESHOLD: f32 = 0.5;

fn v64(p: &[f32; 3]) -> Vector3<f64> {
    Vector3::new(p[0] as f64, p[1] as f64, p[2] as f64)
}

/// Euclidean distance of each joint of `pred` to its counterpart in `truth`, metres.
pub fn joint_errors(pred: &[[f32; 3]], truth: &[[f32; 3]]) -> Vec<f64> {
    pred.iter()
        .zip(truth)
        .map(|(p, q)| (v64(p) - v64(q)).norm())
        .collect()
}

fn mean(v: &[f64]) -> f64 {
    if v.is_empty() {
        f64::NAN
    } else {
        v.iter().sum::<f64>() / v.len() as f64
    }
}

/// Mean per-joint position error (MPJPE), metres.
pub fn mpjpe(pred: &[[f32; 3]], truth: &[[f32; 3]]) -> f64 {
    mean(&joint_errors(pred, truth))
}

/// `pred` moved onto `truth` by the similarity (rotation, uniform scale, translation)
/// that minimises the summed squared distances (Umeyama 1991): with centred point sets
/// `X` (pred) and `Y` (truth) and the SVD `U S V^T` of `Y^T X`, the rotation is
/// `U D V^T` with `D = diag(1, 1, sign det(U V^T))` (a proper rotation, never a
/// reflection), the scale `trace(S D) / |X|^2` and the translation the one that maps the
/// centroids onto each other. A degenerate `pred` (all points equal) is only translated.
pub fn similarity_align(pred: &[[f32; 3]], truth: &[[f32; 3]]) -> Vec<[f64; 3]> {
    let n = pred.len().min(truth.len());
    if n == 0 {
        return Vec::new();
    }
    let xs: Vec<Vector3<f64>> = pred[..n].iter().map(v64).collect();
    let ys: Vec<Vector3<f64>> = truth[..n].iter().map(v64).collect();
    let mx = xs.iter().sum::<Vector3<f64>>() / n as f64;
    let my = ys.iter().sum::<Vector3<f64>>() / n as f64;
    let mut cov = Matrix3::zeros();
    let mut var_x = 0.0;
    for (x, y) in xs.iter().zip(&ys) {
        let (xc, yc) = (x - mx, y - my);
        cov += yc * xc.transpose();
        var_x += xc.norm_squared();
    }
    let to_arr = |v: Vector3<f64>| [v.x, v.y, v.z];
    let svd = cov.svd(true, true);
    let (Some(u), Some(v_t)) = (svd.u, svd.v_t) else {
        return xs.iter().map(|x| to_arr(x - mx + my)).collect();
    };
    if var_x <= 0.0 || !var_x.is_finite() {
        return xs.iter().map(|x| to_arr(x - mx + my)).collect();
    }
    // The sign correction goes on the smallest singular value (nalgebra does not
    // promise an order).
    let s = svd.singular_values;
    let smallest = (0..3).min_by(|&a, &b| s[a].total_cmp(&s[b])).unwrap_or(2);
    let mut d = Vector3::new(1.0, 1.0, 1.0);
    if (u * v_t).determinant() < 0.0 {
        d[smallest] = -1.0;
    }
    let rot = u * Matrix3::from_diagonal(&d) * v_t;
    let scale = s.component_mul(&d).sum() / var_x;
    xs.iter()
        .map(|x| to_arr(rot * (x - mx) * scale + my))
        .collect()
}

/// Procrustes-aligned MPJPE (PA-MPJPE): [`mpjpe`] after [`similarity_align`], metres.
pub fn pa_mpjpe(pred: &[[f32; 3]], truth: &[[f32; 3]]) -> f64 {
    let aligned = similarity_align(pred, truth);
    mean(
        &aligned
            .iter()
            .zip(truth)
            .map(|(a, t)| (Vector3::new(a[0], a[1], a[2]) - v64(t)).norm())
            .collect::<Vec<_>>(),
    )
}

/// How many of `errors` (metres) are at most `threshold_mm` millimetres.
pub fn count_within(errors: &[f64], threshold_mm: f64) -> usize {
    errors
        .iter()
        .filter(|e| **e * 1000.0 <= threshold_mm)
        .count()
}

/// Mean squared difference of two volumes (NaN when empty).
pub fn mse(a: &[f32], b: &[f32]) -> f64 {
    let n = a.len().min(b.len());
    if n == 0 {
        return f64::NAN;
    }
    a.iter()
        .zip(b)
        .map(|(x, y)| (*x as f64 - *y as f64).powi(2))
        .sum::<f64>()
        / n as f64
}

/// Intersection over union of the voxels at or above `threshold` in `a` and in `b`;
/// 1 when both are empty (they agree), NaN when there are no voxels.
pub fn iou(a: &[f32], b: &[f32], threshold: f32) -> f64 {
    if a.is_empty() || b.is_empty() {
        return f64::NAN;
    }
    let (mut inter, mut union) = (0usize, 0usize);
    for (x, y) in a.iter().zip(b) {
        let (p, q) = (*x >= threshold, *y >= threshold);
        inter += (p && q) as usize;
        union += (p || q) as usize;
    }
    if union == 0 {
        1.0
    } else {
        inter as f64 / union as f64
    }
}

/// The Human3.6M 17-joint points of a pose (the SDK's definition,
/// [`pvhpose::skeleton::H36M17`]: the joints H36M-trained methods report on; three of
/// them, spine, neck/nose and head, are approximations from our 26 joints).
pub fn h36m17(pose: &pvhpose::skeleton::Pose) -> [[f32; 3]; 17] {
    pvhpose::skeleton::to_h36m17(pose)
}

/// Ranks of `v` from 1, ties sharing their mean rank.
fn ranks(v: &[f64]) -> Vec<f64> {
    let mut idx: Vec<usize> = (0..v.len()).collect();
    idx.sort_by(|&a, &b| v[a].total_cmp(&v[b]));
    let mut r = vec![0.0; v.len()];
    let mut i = 0;
    while i < idx.len() {
        let mut j = i;
        while j + 1 < idx.len() && v[idx[j + 1]] == v[idx[i]] {
            j += 1;
        }
        let mean = (i + j) as f64 / 2.0 + 1.0;
        for &k in &idx[i..=j] {
            r[k] = mean;
        }
        i = j + 1;
    }
    r
}

/// Spearman's rank correlation of `a` and `b` (the Pearson correlation of their ranks);
/// NaN for fewer than 3 pairs or a constant series.
pub fn spearman(a: &[f64], b: &[f64]) -> f64 {
    if a.len() != b.len() || a.len() < 3 {
        return f64::NAN;
    }
    let (ra, rb) = (ranks(a), ranks(b));
    let n = a.len() as f64;
    let (ma, mb) = (ra.iter().sum::<f64>() / n, rb.iter().sum::<f64>() / n);
    let (mut sab, mut saa, mut sbb) = (0.0, 0.0, 0.0);
    for (x, y) in ra.iter().zip(&rb) {
        sab += (x - ma) * (y - mb);
        saa += (x - ma) * (x - ma);
        sbb += (y - mb) * (y - mb);
    }
    sab / (saa * sbb).sqrt()
}

/// Of the frames whose `error` exceeds `over`, the share whose `score` is among the
/// lowest `fraction` of all frames' scores (None when no frame exceeds `over`). Ties
/// at the cut count as low.
pub fn share_flagged(score: &[f64], error: &[f64], over: f64, fraction: f64) -> Option<f64> {
    let bad: Vec<usize> = (0..error.len()).filter(|&i| error[i] > over).collect();
    if bad.is_empty() || score.is_empty() {
        return None;
    }
    let mut sorted = score.to_vec();
    sorted.sort_by(f64::total_cmp);
    let k = ((fraction * score.len() as f64).ceil() as usize).clamp(1, score.len());
    let cut = sorted[k - 1];
    let flagged = bad.iter().filter(|&&i| score[i] <= cut).count();
    Some(flagged as f64 / bad.len() as f64)
}

#[cfg(test)]
mod tests {

    #[test]
    fn rank_statistics() {
        // A monotone relation is +-1 whatever its shape; ties share ranks.
        let a = [1.0, 2.0, 3.0, 4.0, 5.0];
        assert!((spearman(&a, &[1.0, 4.0, 9.0, 16.0, 100.0]) - 1.0).abs() < 1e-12);
        assert!((spearman(&a, &[5.0, 4.0, 3.0, 2.0, 1.0]) + 1.0).abs() < 1e-12);
        assert_eq!(ranks(&[3.0, 1.0, 3.0]), vec![2.5, 1.0, 2.5]);
        // Numbers worked by hand: ranks (1,2,3,4) and (2,1,4,3) give 0.6.
        assert!((spearman(&[1.0, 2.0, 3.0, 4.0], &[2.0, 1.0, 4.0, 3.0]) - 0.6).abs() < 1e-12);
        assert!(spearman(&[1.0, 2.0], &[1.0, 2.0]).is_nan());
        // Ten frames; the two bad ones score lowest and second lowest: with the lowest
        // 10 % (one frame) flagged, one of the two is caught.
        let score = [0.9, 0.1, 0.8, 0.2, 0.7, 0.9, 0.8, 0.95, 0.85, 0.6];
        let error = [20.0, 150.0, 30.0, 120.0, 40.0, 20.0, 25.0, 10.0, 30.0, 60.0];
        assert_eq!(share_flagged(&score, &error, 100.0, 0.1), Some(0.5));
        assert_eq!(share_flagged(&score, &error, 100.0, 0.2), Some(1.0));
        assert_eq!(share_flagged(&score, &error, 500.0, 0.1), None);
    }

    use super::*;

    #[test]
    fn mpjpe_of_a_shifted_pose_is_the_shift() {
        let a = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0]];
        let b = [[0.0, 0.0, 0.1], [1.0, 0.0, 0.1]];
        assert!((mpjpe(&a, &b) - 0.1).abs() < 1e-7);
        assert!(mpjpe(&[], &[]).is_nan());
    }
}
