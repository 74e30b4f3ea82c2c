//! Tricubic up-sampling of volumes: the paper's baseline for volume quality, against
//! which the network's x2 / x4 up-scaled volumes are compared.
//!
//! # Kernel
//!
//! Keys cubic convolution with `a = -1/2` (the Catmull-Rom spline), applied
//! separably along x, y and z (the tricubic weight of a tap is `W(dx) W(dy) W(dz)`):
//!
//! ```text
//!         ⎧ (a+2)|t|³ − (a+3)|t|² + 1            |t| ≤ 1      = 1.5|t|³ − 2.5|t|² + 1
//!  W(t) = ⎨ a|t|³ − 5a|t|² + 8a|t| − 4a          1 < |t| < 2  = −0.5|t|³ + 2.5|t|² − 4|t| + 2
//!         ⎩ 0                                    otherwise
//! ```
//!
//! For a sample at input coordinate `x` with `i = floor(x)` and `u = x − i`, the four
//! taps are the voxels `i−1, i, i+1, i+2` with weights
//! `W(u+1), W(u), W(1−u), W(2−u)`. The kernel interpolates (`W(0) = 1`,
//! `W(±1) = W(±2) = 0`), its weights sum to one, and it reproduces polynomials of
//! degree up to 2 exactly (it is third-order accurate, Keys 1981).
//!
//! # Sample positions
//!
//! Input and output cover the same box (as [`Grid::with_res`] does), with voxel
//! centres at integer coordinates (the "half-voxel" convention): output index `o`
//! along an axis samples the input at
//!
//! ```text
//!  x = (o + 0.5) / s − 0.5        s = factor
//! ```
//!
//! so output voxel centres coincide with the world positions of the finer grid's
//! voxel centres. The first output sample of an axis lies at `−0.5 + 0.5/s`, the last
//! at `n − 0.5 − 0.5/s`.
//!
//! # Boundary
//!
//! Clamp-to-edge: a tap that falls outside the input (index `< 0` or `≥ n`) reads the
//! nearest border voxel, i.e. the border is replicated. A constant field therefore
//! stays constant everywhere, borders included. Polynomial exactness only holds for
//! samples whose 4-voxel support lies inside the input.
//!
//! # Range
//!
//! Cubic convolution overshoots near sharp edges (a 1-D 0→1 step rings by about 7%
//! on either side), so up-sampled occupancy probabilities can leave `[0, 1]`. The
//! baseline is plain tricubic, [`OutputRange::Unclamped`] (the default).
//! [`OutputRange::Clamp01`] clamps the result to `[0, 1]`; against a ground truth in
//! `[0, 1]` that can only lower the per-voxel error. NaNs in the input propagate
//! (clamping leaves a NaN a NaN).
//!
//! # Speed
//!
//! The implementation is separable (an x pass, then y, then z) with the 4 weights and
//! 4 clamped source indices of every output coordinate computed once per axis length
//! (and shared between axes of equal length, as for a cubic grid). [`upsample_into`]
//! with a warm [`Scratch`] allocates nothing. Work runs on the caller's thread.

use ndarray::{s, Array3, ArrayView3, ArrayViewMut1, ArrayViewMut3, Axis};

use crate::error::{Error, Result};
use crate::grid::Volume;

#[cfg(doc)]
use crate::grid::Grid;

/// Largest up-sampling factor accepted.
pub const MAX_FACTOR: usize = 8;

/// What to do with values the cubic kernel pushes outside `[0, 1]`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum OutputRange {
    /// Plain tricubic: values are left as computed and may overshoot `[0, 1]`. The
    /// paper's baseline, and the default.
    #[default]
    Unclamped,
    /// Clamp every output value to `[0, 1]` (for occupancy probabilities).
    Clamp01,
}

/// Reusable working memory for [`upsample_into`]: the two intermediate volumes of the
/// separable passes (after x, and after x and y), a row buffer for non-contiguous
/// input, and the per-axis weight and index tables.
///
/// The first call with a given shape and factor allocates; later calls with the same
/// (or a smaller) input shape and the same factor reuse the buffers and tables and
/// allocate nothing. A `Scratch` may be reused across any shapes and factors; it only
/// grows.
#[derive(Clone, Debug, Default)]
pub struct Scratch {
    /// After the x pass: `(d, h, w*s)`.
    after_x: Vec<f32>,
    /// After the x and y passes: `(d, h*s, w*s)`.
    after_xy: Vec<f32>,
    /// One input row, copied when the input's rows are not contiguous.
    row: Vec<f32>,
    /// Tap tables; axes of equal length share one.
    tables: [Taps; 3],
}

impl Scratch {
    /// Empty scratch; the first [`upsample_into`] sizes it.
    pub fn new() -> Scratch {
        Scratch::default()
    }
}

/// The four clamped source indices and weights of every output coordinate of one axis.
#[derive(Clone, Debug, Default)]
struct Taps {
    n: usize,
    factor: usize,
    idx: Vec<[usize; 4]>,
    w: Vec<[f32; 4]>,
}

impl Taps {
    /// Fill the table for an axis of `n >= 1` input voxels (no-op when already so).
    fn prepare(&mut self, n: usize, factor: usize) {
        if self.n == n && self.factor == factor && self.idx.len() == n * factor {
            return;
        }
        self.n = n;
        self.factor = factor;
        self.idx.clear();
        self.w.clear();
        let last = n as isize - 1;
        let s = factor as isize;
        for o in 0..n * factor {
            // x = (o + 0.5)/s - 0.5 = (2o + 1 - s) / 2s, split exactly into floor and
            // fraction with integer arithmetic.
            let num = 2 * o as isize + 1 - s;
            let den = 2 * s;
            let i = num.div_euclid(den);
            let u = num.rem_euclid(den) as f64 / den as f64;
            self.idx
                .push([i - 1, i, i + 1, i + 2].map(|t| t.clamp(0, last) as usize));
            self.w.push(weights(u).map(|v| v as f32));
        }
    }
}

/// The Keys kernel with a = -1/2 (see the module documentation).
fn kernel(t: f64) -> f64 {
    let t = t.abs();
    if t <= 1.0 {
        (1.5 * t - 2.5) * t * t + 1.0
    } else if t < 2.0 {
        ((-0.5 * t + 2.5) * t - 4.0) * t + 2.0
    } else {
        0.0
    }
}

/// Weights of the taps `i-1, i, i+1, i+2` for a sample at `i + u`, `u` in `[0, 1)`.
fn weights(u: f64) -> [f64; 4] {
    [kernel(u + 1.0), kernel(u), kernel(1.0 - u), kernel(2.0 - u)]
}

fn check_factor(factor: usize) -> Result<()> {
    if factor == 0 || factor > MAX_FACTOR {
        return Err(Error::arg(
            "factor",
            format!("{factor}; expected an integer up-sampling factor in 1..={MAX_FACTOR}"),
        ));
    }
    Ok(())
}

/// Output shape for `dim` up-sampled by `factor`, after checking both.
fn output_dim(dim: (usize, usize, usize), factor: usize) -> Result<(usize, usize, usize)> {
    check_factor(factor)?;
    let (d, h, w) = dim;
    if d == 0 || h == 0 || w == 0 {
        return Err(Error::arg(
            "input",
            format!("shape {dim:?} has no voxels; expected at least one voxel along each axis"),
        ));
    }
    let too_large = || {
        Error::arg(
            "input",
            format!("shape {dim:?} up-sampled by {factor} is too large to address"),
        )
    };
    let out = (
        d.checked_mul(factor).ok_or_else(too_large)?,
        h.checked_mul(factor).ok_or_else(too_large)?,
        w.checked_mul(factor).ok_or_else(too_large)?,
    );
    let len = out
        .0
        .checked_mul(out.1)
        .and_then(|v| v.checked_mul(out.2))
        .ok_or_else(too_large)?;
    if len > isize::MAX as usize / std::mem::size_of::<f32>() {
        return Err(too_large());
    }
    Ok(out)
}

/// Tricubic up-sampling of `input` (shape `(d, h, w)`, z slowest) by `factor` along
/// every axis: the result has shape `(d*factor, h*factor, w*factor)`. Factor 1 returns
/// a copy (clamped when `range` asks for it).
///
/// Errors ([`Error::InvalidArgument`]): `factor` outside `1..=`[`MAX_FACTOR`], an
/// input with no voxels along some axis, or an output too large to address.
pub fn upsample(input: &ArrayView3<f32>, factor: usize, range: OutputRange) -> Result<Array3<f32>> {
    let dim = output_dim(input.dim(), factor)?;
    let mut out = Array3::zeros(dim);
    upsample_into(
        input,
        factor,
        range,
        &mut out.view_mut(),
        &mut Scratch::new(),
    )?;
    Ok(out)
}

/// [`upsample`] into a caller-provided `out` of shape `(d*factor, h*factor, w*factor)`,
/// using `scratch` for the intermediate volumes. With a warm `scratch` (one already
/// used for this input shape and factor) this allocates nothing. `input` and `out` may
/// have any memory layout; standard (C-order) layout is fastest.
///
/// Errors ([`Error::InvalidArgument`]): as [`upsample`], and `out` of the wrong shape.
/// On error `out` is left untouched.
pub fn upsample_into(
    input: &ArrayView3<f32>,
    factor: usize,
    range: OutputRange,
    out: &mut ArrayViewMut3<f32>,
    scratch: &mut Scratch,
) -> Result<()> {
    let out_dim = output_dim(input.dim(), factor)?;
    if out.dim() != out_dim {
        return Err(Error::arg(
            "out",
            format!(
                "shape {:?}; expected {out_dim:?} (input shape {:?} times factor {factor})",
                out.dim(),
                input.dim()
            ),
        ));
    }
    let clamp = range == OutputRange::Clamp01;
    if factor == 1 {
        out.assign(input);
        if clamp {
            out.mapv_inplace(|v| v.clamp(0.0, 1.0));
        }
        return Ok(());
    }

    let (d, h, w) = input.dim();
    let (dd, hh, ww) = out_dim;
    let Scratch {
        after_x,
        after_xy,
        row,
        tables,
    } = scratch;

    // Tap tables, shared between axes of equal length.
    tables[0].prepare(w, factor);
    let iy = if h == w {
        0
    } else {
        tables[1].prepare(h, factor);
        1
    };
    let iz = if d == w {
        0
    } else if d == h {
        iy
    } else {
        tables[2].prepare(d, factor);
        2
    };
    let (tx, ty, tz) = (&tables[0], &tables[iy], &tables[iz]);

    // x pass: (d, h, w) -> (d, h, ww).
    after_x.resize(d * h * ww, 0.0);
    for (r, dst) in after_x.chunks_exact_mut(ww).enumerate() {
        let lane = input.slice(s![r / h, r % h, ..]);
        let src: &[f32] = match lane.as_slice() {
            Some(src) => src,
            None => {
                row.clear();
                row.extend(lane.iter().copied());
                &row[..]
            }
        };
        for ((o, idx), wt) in dst.iter_mut().zip(&tx.idx).zip(&tx.w) {
            *o = wt[0] * src[idx[0]]
                + wt[1] * src[idx[1]]
                + wt[2] * src[idx[2]]
                + wt[3] * src[idx[3]];
        }
    }

    // y pass: (d, h, ww) -> (d, hh, ww), whole rows at a time.
    after_xy.resize(d * hh * ww, 0.0);
    for (k, dst_plane) in after_xy.chunks_exact_mut(hh * ww).enumerate() {
        let plane = &after_x[k * h * ww..][..h * ww];
        for ((dst, idx), wt) in dst_plane.chunks_exact_mut(ww).zip(&ty.idx).zip(&ty.w) {
            combine(dst, idx.map(|j| &plane[j * ww..][..ww]), *wt, false);
        }
    }

    // z pass: (d, hh, ww) -> (dd, hh, ww), whole planes at a time.
    let planes_len = hh * ww;
    let after_xy = &after_xy[..];
    for ((ko, idx), wt) in (0..dd).zip(&tz.idx).zip(&tz.w) {
        let planes = idx.map(|k| &after_xy[k * planes_len..][..planes_len]);
        let mut dst_plane = out.index_axis_mut(Axis(0), ko);
        if let Some(dst) = dst_plane.as_slice_mut() {
            combine(dst, planes, *wt, clamp);
            continue;
        }
        for jo in 0..hh {
            let rows = planes.map(|p| &p[jo * ww..][..ww]);
            let dst_row = dst_plane.index_axis_mut(Axis(0), jo);
            combine_strided(dst_row, rows, *wt, clamp);
        }
    }
    Ok(())
}

/// `dst = Σ w[t] * rows[t]`, element-wise, optionally clamped to [0, 1].
#[inline]
fn combine(dst: &mut [f32], rows: [&[f32]; 4], w: [f32; 4], clamp: bool) {
    let [r0, r1, r2, r3] = rows;
    for ((((o, &a), &b), &c), &e) in dst.iter_mut().zip(r0).zip(r1).zip(r2).zip(r3) {
        *o = w[0] * a + w[1] * b + w[2] * c + w[3] * e;
    }
    if clamp {
        for o in dst.iter_mut() {
            *o = o.clamp(0.0, 1.0);
        }
    }
}

/// [`combine`] into a row that may not be contiguous.
fn combine_strided(mut dst: ArrayViewMut1<f32>, rows: [&[f32]; 4], w: [f32; 4], clamp: bool) {
    if let Some(dst) = dst.as_slice_mut() {
        combine(dst, rows, w, clamp);
        return;
    }
    let [r0, r1, r2, r3] = rows;
    for ((((o, &a), &b), &c), &e) in dst.iter_mut().zip(r0).zip(r1).zip(r2).zip(r3) {
        let v = w[0] * a + w[1] * b + w[2] * c + w[3] * e;
        *o = if clamp { v.clamp(0.0, 1.0) } else { v };
    }
}

/// Up-sample a volume by `factor`: the result lies on `v.grid.with_res(res * factor)`
/// (the same box, finer voxels) and holds [`upsample`] of `v.data`.
///
/// Errors: [`Error::InvalidArgument`] for a bad `factor`; [`Error::InvalidGrid`] when
/// `v.data` does not have the grid's shape or `res * factor` exceeds
/// [`MAX_RES`](crate::grid::MAX_RES).
pub fn upsample_volume(v: &Volume, factor: usize, range: OutputRange) -> Result<Volume> {
    check_factor(factor)?;
    let n = v.grid.res();
    if v.data.dim() != (n, n, n) {
        return Err(Error::InvalidGrid(format!(
            "volume data of shape {:?}; expected ({n}, {n}, {n}) for its grid",
            v.data.dim()
        )));
    }
    let grid = v.grid.with_res(n * factor)?;
    let data = upsample(&v.data.view(), factor, range)?;
    Volume::from_data(grid, data)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::grid::Grid;
    use nalgebra::{Point3, Rotation3};
    use ndarray::Array3;

    /// Tiny deterministic generator (Knuth's MMIX LCG), values in [0, 1).
    struct Lcg(u64);
    impl Lcg {
        fn next(&mut self) -> f32 {
            self.0 = self
                .0
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((self.0 >> 40) as f32) / (1u64 << 24) as f32
        }
    }

    fn random(dim: (usize, usize, usize), seed: u64) -> Array3<f32> {
        let mut g = Lcg(seed);
        Array3::from_shape_simple_fn(dim, || g.next())
    }

    /// Keys' kernel straight from its piecewise definition, for general `a`.
    fn keys_reference(t: f64, a: f64) -> f64 {
        let t = t.abs();
        if t <= 1.0 {
            (a + 2.0) * t.powi(3) - (a + 3.0) * t.powi(2) + 1.0
        } else if t < 2.0 {
            a * t.powi(3) - 5.0 * a * t.powi(2) + 8.0 * a * t - 4.0 * a
        } else {
            0.0
        }
    }

    /// Input coordinate sampled by output index `o`.
    fn pos(o: usize, s: usize) -> f64 {
        (o as f64 + 0.5) / s as f64 - 0.5
    }

    /// Direct tricubic: for each output voxel, a triple loop over the 4x4x4
    /// neighbourhood, kernel from its formula, clamp-to-edge. f64 throughout.
    fn reference(input: &ArrayView3<f32>, s: usize) -> Array3<f64> {
        let (d, h, w) = input.dim();
        let clampi = |i: i64, n: usize| i.clamp(0, n as i64 - 1) as usize;
        Array3::from_shape_fn((d * s, h * s, w * s), |(ko, jo, io)| {
            let (z, y, x) = (pos(ko, s), pos(jo, s), pos(io, s));
            let (z0, y0, x0) = (z.floor() as i64, y.floor() as i64, x.floor() as i64);
            let mut acc = 0.0;
            for kz in z0 - 1..=z0 + 2 {
                for jy in y0 - 1..=y0 + 2 {
                    for ix in x0 - 1..=x0 + 2 {
                        let wgt = keys_reference(z - kz as f64, -0.5)
                            * keys_reference(y - jy as f64, -0.5)
                            * keys_reference(x - ix as f64, -0.5);
                        let v = input[[clampi(kz, d), clampi(jy, h), clampi(ix, w)]];
                        acc += wgt * v as f64;
                    }
                }
            }
            acc
        })
    }

    fn max_abs_diff(a: &ArrayView3<f32>, b: &Array3<f64>) -> f64 {
        assert_eq!(a.dim(), b.dim());
        a.iter()
            .zip(b.iter())
            .map(|(&x, &y)| (x as f64 - y).abs())
            .fold(0.0, f64::max)
    }

    fn quadratic(x: f64, y: f64, z: f64) -> f64 {
        0.3 + 0.1 * x - 0.05 * y + 0.02 * z + 0.01 * x * x - 0.003 * x * y
            + 0.004 * z * z
            + 0.002 * y * z
    }

    #[test]
    fn reproduces_quadratics_inside() {
        let n = 16;
        let input = Array3::from_shape_fn((n, n, n), |(k, j, i)| {
            quadratic(i as f64, j as f64, k as f64) as f32
        });
        for s in [2, 4] {
            let out = upsample(&input.view(), s, OutputRange::Unclamped).unwrap();
            let inside = |o: usize| {
                // Taps f-1 ..= f+2 all within 0 ..= n-1.
                let f = pos(o, s).floor() as i64;
                f >= 1 && f + 2 < n as i64
            };
            let mut checked = 0;
            for ((ko, jo, io), &v) in out.indexed_iter() {
                if !(inside(ko) && inside(jo) && inside(io)) {
                    continue;
                }
                let want = quadratic(pos(io, s), pos(jo, s), pos(ko, s));
                let err = (v as f64 - want).abs();
                assert!(
                    err <= 1e-4 * want.abs().max(1.0),
                    "x{s} at {:?}: {v} vs {want}",
                    (ko, jo, io)
                );
                checked += 1;
            }
            // (n - 3) input cells' worth of samples per axis are fully inside.
            assert!(checked >= ((n - 4) * s).pow(3), "only {checked} checked");
        }
    }

    #[test]
    fn matches_direct_reference() {
        for (dim, seed) in [((8, 8, 8), 1), ((3, 5, 7), 2), ((1, 2, 6), 3)] {
            let input = random(dim, seed);
            for s in [2, 3, 4] {
                let fast = upsample(&input.view(), s, OutputRange::Unclamped).unwrap();
                let slow = reference(&input.view(), s);
                let e = max_abs_diff(&fast.view(), &slow);
                assert!(e < 1e-5, "{dim:?} x{s}: max |fast - reference| = {e}");
            }
        }
    }

    #[test]
    fn non_contiguous_views_and_warm_scratch() {
        let base = random((6, 5, 4), 7);
        // A permuted (Fortran-like) input view and a strided output view.
        let input = base.view().permuted_axes([2, 1, 0]); // (4, 5, 6)
        let s = 2;
        let slow = reference(&input, s);
        let mut big = Array3::<f32>::from_elem((8, 10, 24), f32::NAN);
        let mut scratch = Scratch::new();
        for range in [OutputRange::Unclamped, OutputRange::Clamp01] {
            let mut out = big.slice_mut(s![.., .., ..;2]);
            upsample_into(&input, s, range, &mut out, &mut scratch).unwrap();
            let want = match range {
                OutputRange::Unclamped => slow.clone(),
                OutputRange::Clamp01 => slow.mapv(|v| v.clamp(0.0, 1.0)),
            };
            assert!(max_abs_diff(&out.view(), &want) < 1e-5);
        }
        // The other columns were not written.
        assert!(big.slice(s![.., .., 1..;2]).iter().all(|v| v.is_nan()));

        // Warm scratch: the buffers are not reallocated by a second call.
        let input = random((8, 8, 8), 9);
        let mut out = Array3::zeros((32, 32, 32));
        let mut scratch = Scratch::new();
        upsample_into(
            &input.view(),
            4,
            OutputRange::Unclamped,
            &mut out.view_mut(),
            &mut scratch,
        )
        .unwrap();
        let ptrs = (
            scratch.after_x.as_ptr(),
            scratch.after_xy.as_ptr(),
            scratch.tables[0].idx.as_ptr(),
        );
        let first = out.clone();
        upsample_into(
            &input.view(),
            4,
            OutputRange::Unclamped,
            &mut out.view_mut(),
            &mut scratch,
        )
        .unwrap();
        assert_eq!(
            ptrs,
            (
                scratch.after_x.as_ptr(),
                scratch.after_xy.as_ptr(),
                scratch.tables[0].idx.as_ptr()
            )
        );
        assert_eq!(first, out);
        // A cubic input uses a single tap table for all three axes.
        assert!(scratch.tables[1].idx.is_empty() && scratch.tables[2].idx.is_empty());
    }

    #[test]
    fn constant_stays_constant() {
        for dim in [(1, 1, 1), (3, 5, 4), (2, 1, 7)] {
            let input = Array3::from_elem(dim, 0.7f32);
            for s in 1..=MAX_FACTOR {
                let out = upsample(&input.view(), s, OutputRange::Unclamped).unwrap();
                assert_eq!(out.dim(), (dim.0 * s, dim.1 * s, dim.2 * s));
                let e = out.iter().map(|v| (v - 0.7).abs()).fold(0.0, f32::max);
                assert!(e < 1e-6, "{dim:?} x{s}: off by {e}");
            }
        }
    }

    #[test]
    fn factor_one_is_identity() {
        let input = random((4, 6, 5), 11);
        let out = upsample(&input.view(), 1, OutputRange::Unclamped).unwrap();
        assert_eq!(out, input);
        let mut scaled = input.mapv(|v| 3.0 * v - 1.0);
        let out = upsample(&scaled.view(), 1, OutputRange::Clamp01).unwrap();
        scaled.mapv_inplace(|v| v.clamp(0.0, 1.0));
        assert_eq!(out, scaled);
    }

    #[test]
    fn clamp01_removes_overshoot() {
        // A sharp cube of ones in zeros rings under cubic interpolation.
        let input = Array3::from_shape_fn((8, 8, 8), |(k, j, i)| {
            if (2..6).contains(&i) && (2..6).contains(&j) && (2..6).contains(&k) {
                1.0f32
            } else {
                0.0
            }
        });
        let plain = upsample(&input.view(), 4, OutputRange::Unclamped).unwrap();
        let (lo, hi) = plain
            .iter()
            .fold((f32::MAX, f32::MIN), |(lo, hi), &v| (lo.min(v), hi.max(v)));
        assert!(
            lo < -0.01 && hi > 1.01,
            "expected overshoot, got [{lo}, {hi}]"
        );
        let clamped = upsample(&input.view(), 4, OutputRange::Clamp01).unwrap();
        assert_eq!(clamped, plain.mapv(|v| v.clamp(0.0, 1.0)));
        assert_eq!(OutputRange::default(), OutputRange::Unclamped);
    }

    #[test]
    fn weights_partition_unity() {
        for i in 0..=1000 {
            let u = i as f64 / 1000.0;
            let w = weights(u);
            assert!(
                (w.iter().sum::<f64>() - 1.0).abs() < 1e-12,
                "u = {u}: {w:?}"
            );
            for (t, wt) in [u + 1.0, u, 1.0 - u, 2.0 - u].iter().zip(w) {
                assert!((wt - keys_reference(*t, -0.5)).abs() < 1e-12);
            }
        }
        assert_eq!(kernel(0.0), 1.0);
        for t in [-2.0, -1.0, 1.0, 2.0, 2.5, -3.0] {
            assert_eq!(kernel(t), 0.0, "W({t})");
        }
        // The tables the fast path uses, for every factor.
        for s in 1..=MAX_FACTOR {
            let mut t = Taps::default();
            t.prepare(5, s);
            assert_eq!(t.idx.len(), 5 * s);
            for (w, idx) in t.w.iter().zip(&t.idx) {
                assert!((w.iter().sum::<f32>() - 1.0).abs() < 1e-6, "x{s}: {w:?}");
                assert!(idx.iter().all(|&i| i < 5));
            }
        }
    }

    #[test]
    fn volume_keeps_the_box() {
        let g = Grid::new(Point3::new(0.5, -1.0, 0.9), 2.0, 8, Rotation3::identity()).unwrap();
        let v = Volume::from_data(g, random((8, 8, 8), 5)).unwrap();
        let up = upsample_volume(&v, 2, OutputRange::Unclamped).unwrap();
        assert_eq!(up.grid.res(), 16);
        assert_eq!(up.grid.edge(), g.edge());
        assert_eq!(up.grid.center(), g.center());
        assert_eq!(
            up.data,
            upsample(&v.data.view(), 2, OutputRange::Unclamped).unwrap()
        );
        // Output voxel centres sit where the half-voxel convention samples the input.
        for o in [0usize, 5, 15] {
            let fine = up.grid.voxel_center(o, 3, 15 - o);
            let p = g.grid_to_world(&g.index_to_local(pos(o, 2), pos(3, 2), pos(15 - o, 2)));
            assert!((fine - p).norm() < 1e-12);
        }
        let e = upsample_volume(&v, 0, OutputRange::Unclamped).unwrap_err();
        assert!(e.to_string().contains("invalid `factor`: 0"), "{e}");
        let bad = Volume {
            grid: g,
            data: Array3::zeros((8, 8, 4)),
        };
        let e = upsample_volume(&bad, 2, OutputRange::Unclamped).unwrap_err();
        assert!(matches!(e, Error::InvalidGrid(_)));
        assert!(e.to_string().contains("expected (8, 8, 8)"), "{e}");
    }

    #[test]
    fn bad_inputs_are_errors() {
        let input = random((4, 4, 4), 3);
        for f in [0, 9, 100] {
            let e = upsample(&input.view(), f, OutputRange::Unclamped).unwrap_err();
            assert!(matches!(e, Error::InvalidArgument { name: "factor", .. }));
            let msg = e.to_string();
            assert!(
                msg.contains(&format!("invalid `factor`: {f};")) && msg.contains("1..=8"),
                "{msg}"
            );
        }
        let empty = Array3::<f32>::zeros((0, 4, 4));
        let e = upsample(&empty.view(), 2, OutputRange::Unclamped).unwrap_err();
        let msg = e.to_string();
        assert!(
            msg.contains("invalid `input`: shape (0, 4, 4) has no voxels"),
            "{msg}"
        );

        let mut out = Array3::<f32>::from_elem((8, 8, 7), -1.0);
        let e = upsample_into(
            &input.view(),
            2,
            OutputRange::Unclamped,
            &mut out.view_mut(),
            &mut Scratch::new(),
        )
        .unwrap_err();
        let msg = e.to_string();
        assert!(
            msg.contains("invalid `out`: shape (8, 8, 7); expected (8, 8, 8)"),
            "{msg}"
        );
        assert!(out.iter().all(|&v| v == -1.0), "out was written on error");

        let huge = ArrayView3::from_shape((1, 1, 1), &[0.0f32]).unwrap();
        assert!(output_dim((usize::MAX / 2, 1, 1), 8).is_err());
        assert!(output_dim((1 << 20, 1 << 20, 1 << 20), 8)
            .unwrap_err()
            .to_string()
            .contains("too large"));
        assert!(upsample(&huge, 8, OutputRange::Unclamped).is_ok());
    }
}
