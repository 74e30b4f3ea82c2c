//! The probabilistic visual hull (PVH): for every voxel, project its centre into each
//! camera (with distortion), sample that camera's matte bilinearly, and combine the
//! views into an occupancy probability.
//!
//! **Why not the paper's eq. 4.** Trumble et al. print
//! `p(v) = prod_c 1 / (1 + exp(p(v|c)))`, which *decreases* as the mattes grow more
//! certain of foreground (and never exceeds 0.5^C): it cannot be what was meant. The
//! default here is the plain product of the per-view probabilities, `prod_c I_c(x_c)`,
//! the probabilistic form of silhouette carving (Grauman et al. 2003, with independent
//! views).
//!
//! **Abstention.** A camera whose image does not contain the voxel's projection (or that
//! the voxel is behind) gives no evidence: it abstains instead of carving. A voxel seen
//! by fewer than [`PvhOptions::min_views`] cameras is empty. A camera absent this frame
//! ([`MatteView::absent`]) abstains from every voxel, so a frame with cameras absent
//! gives the hull of the rig without them.
//!
//! **Empty voxels.** Occupancies below [`EMPTY_BELOW`] are set to 0 as they are
//! computed, which also stops further sampling of that voxel.
//!
//! **Robust combination.** Real rigs have bad views: a mis-calibrated camera, a matte
//! ruined by an exposure change. [`Combine::Robust`] drops, per voxel, the `tolerate`
//! lowest per-view probabilities before taking the product (keeping at least
//! [`PvhOptions::min_views`] views), so up to `tolerate` cameras
//! that disagree with the rest cannot carve the body away (at the price of a hull that
//! is `tolerate` views looser).

use std::sync::atomic::{AtomicUsize, Ordering};

use rayon::prelude::*;

use crate::workers::Workers;

use crate::camera::Camera;
use crate::error::{Error, Result};
use crate::grid::{Grid, Volume, MAX_RES};
use crate::matte::{bilinear, Data, MatteView, Pixel};
use crate::rig::Rig;

/// Most disagreeing views [`Combine::Robust`] may tolerate.
pub const MAX_TOLERATE: usize = 8;

/// How per-view probabilities become one occupancy.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Combine {
    /// Product of every seeing view's probability.
    Product,
    /// Product after dropping the `tolerate` lowest views (at most [`MAX_TOLERATE`]).
    Robust {
        /// How many views may disagree.
        tolerate: usize,
    },
}

/// PVH settings.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct PvhOptions {
    /// How views are combined.
    pub combine: Combine,
    /// A voxel seen by fewer cameras than this is empty, and robust dropping never
    /// leaves fewer views than this in the product. One camera alone only says that a
    /// voxel lies on a foreground ray, so the default is 2.
    pub min_views: usize,
    /// Worker threads: 1 runs on the caller's thread; more run on rayon's current pool
    /// (install a pool with that many threads around the call to bound it).
    pub threads: usize,
}

impl Default for PvhOptions {
    fn default() -> Self {
        PvhOptions {
            combine: Combine::Product,
            min_views: 2,
            threads: 2,
        }
    }
}

/// A camera reduced to what the inner loop needs, in f32.
#[derive(Clone, Debug)]
struct Proj {
    fx: f32,
    fy: f32,
    cx: f32,
    cy: f32,
    skew: f32,
    k1: f32,
    k2: f32,
    k3: f32,
    p1: f32,
    p2: f32,
    valid_r2: f32,
    max_u: f32,
    max_v: f32,
}

impl Proj {
    fn new(c: &Camera) -> Proj {
        let k = c.intrinsics();
        let d = c.distortion();
        Proj {
            fx: k.fx as f32,
            fy: k.fy as f32,
            cx: k.cx as f32,
            cy: k.cy as f32,
            skew: k.skew as f32,
            k1: d.k1 as f32,
            k2: d.k2 as f32,
            k3: d.k3 as f32,
            p1: d.p1 as f32,
            p2: d.p2 as f32,
            valid_r2: c.valid_radius_squared().min(f32::MAX as f64) as f32,
            max_u: c.width() as f32 - 0.5,
            max_v: c.height() as f32 - 0.5,
        }
    }

    /// Camera-frame point to pixel, or None when it is not on the image.
    #[inline(always)]
    fn pixel(&self, p: [f32; 3]) -> Option<(f32, f32)> {
        if p[2] <= 1e-6 {
            return None;
        }
        let iz = 1.0 / p[2];
        let x = p[0] * iz;
        let y = p[1] * iz;
        let r2 = x * x + y * y;
        if r2 >= self.valid_r2 {
            return None;
        }
        let radial = 1.0 + r2 * (self.k1 + r2 * (self.k2 + r2 * self.k3));
        let xy2 = 2.0 * x * y;
        let xd = x * radial + self.p1 * xy2 + self.p2 * (r2 + 2.0 * x * x);
        let yd = y * radial + self.p1 * (r2 + 2.0 * y * y) + self.p2 * xy2;
        let u = self.fx * xd + self.skew * yd + self.cx;
        let v = self.fy * yd + self.cy;
        if u >= -0.5 && v >= -0.5 && u <= self.max_u && v <= self.max_v {
            Some((u, v))
        } else {
            None
        }
    }
}

impl Proj {
    /// Sample `matte` at every still-occupied voxel of a row that this camera sees, and
    /// hand `(index, &mut occupancy, value)` to `f`. Returns true when an f32 matte gave
    /// a value outside [0, 1] (those samples are skipped). The storage type is matched
    /// once per row, not per sample.
    #[inline(always)]
    fn pass(
        &self,
        rc: &RowCam,
        matte: &MatteView<'_>,
        out: &mut [f32],
        f: &mut impl FnMut(usize, &mut f32, f32),
    ) -> bool {
        match matte.data() {
            Data::U8(p) => self.pass_typed(rc, p, matte, 1.0 / 255.0, false, out, f),
            Data::F32(p) => self.pass_typed(rc, p, matte, 1.0, true, out, f),
            // Absent this frame: no evidence, as for a voxel the camera does not see.
            Data::Absent => false,
        }
    }

    #[allow(clippy::too_many_arguments)]
    #[inline(always)]
    fn pass_typed<T: Pixel>(
        &self,
        rc: &RowCam,
        p: &[T],
        matte: &MatteView<'_>,
        scale: f32,
        check: bool,
        out: &mut [f32],
        f: &mut impl FnMut(usize, &mut f32, f32),
    ) -> bool {
        let (w, h, stride) = (matte.width(), matte.height(), matte.stride());
        let mut bad = false;
        for (i, o) in out.iter_mut().enumerate() {
            if *o == 0.0 {
                continue;
            }
            let Some((u, v)) = self.pixel(rc.at(i)) else {
                continue;
            };
            let s = bilinear(p, stride, w, h, u, v) * scale;
            if check && !(0.0..=1.0).contains(&s) {
                bad = true;
                continue;
            }
            f(i, o, s);
        }
        bad
    }
}

/// Builds PVHs for one rig. Everything sized by the rig is prepared here, so a build
/// allocates nothing but its output (and nothing at all with [`PvhBuilder::build_into`]).
#[derive(Clone, Debug)]
pub struct PvhBuilder {
    cameras: Vec<Camera>,
    proj: Vec<Proj>,
    opts: PvhOptions,
    /// The engine's thread team, which (unlike a call into rayon from outside its pool)
    /// allocates nothing per build; None: rayon's current pool.
    team: Option<std::sync::Arc<Workers>>,
}

/// `out`'s start, shared by the team's tasks, each of which writes its own rows.
struct SharedOut(*mut f32);

// SAFETY: see the use in `build_slab_into`: tasks write disjoint rows.
unsafe impl Sync for SharedOut {}

impl SharedOut {
    /// A method, so that closures capture the whole (Sync) wrapper, not its pointer.
    fn at(&self, offset: usize) -> *mut f32 {
        self.0.wrapping_add(offset)
    }
}

/// Row geometry in one camera: camera-frame position of the row's first voxel and the
/// step per voxel along x.
#[derive(Clone, Copy)]
struct RowCam {
    p0: [f32; 3],
    step: [f32; 3],
}

impl RowCam {
    /// Camera-frame position of voxel `i` of the row (multiplied, not accumulated, so
    /// that rounding does not drift along the row).
    #[inline(always)]
    fn at(&self, i: usize) -> [f32; 3] {
        let fi = i as f32;
        [
            self.p0[0] + fi * self.step[0],
            self.p0[1] + fi * self.step[1],
            self.p0[2] + fi * self.step[2],
        ]
    }
}

impl PvhBuilder {
    /// Prepare for `rig` with `opts`.
    pub fn new(rig: &Rig, opts: PvhOptions) -> Result<PvhBuilder> {
        if let Combine::Robust { tolerate } = opts.combine {
            if tolerate > MAX_TOLERATE {
                return Err(Error::arg(
                    "tolerate",
                    format!("{tolerate}; expected at most {MAX_TOLERATE} disagreeing views"),
                ));
            }
        }
        if opts.min_views == 0 || opts.min_views > rig.len() {
            return Err(Error::arg(
                "min_views",
                format!(
                    "{}; expected 1..={} (the rig's camera count)",
                    opts.min_views,
                    rig.len()
                ),
            ));
        }
        if opts.threads == 0 {
            return Err(Error::arg("threads", "0; expected at least 1"));
        }
        Ok(PvhBuilder {
            cameras: rig.cameras().to_vec(),
            proj: rig.cameras().iter().map(Proj::new).collect(),
            opts,
            team: None,
        })
    }

    /// Builds on `team` (the engine's) instead of rayon's current pool.
    pub(crate) fn with_team(mut self, team: std::sync::Arc<Workers>) -> PvhBuilder {
        self.team = Some(team);
        self
    }

    /// The options in use.
    pub fn options(&self) -> &PvhOptions {
        &self.opts
    }

    /// The rig's cameras, in rig order.
    pub fn cameras(&self) -> &[Camera] {
        &self.cameras
    }

    /// Check mattes against the rig: one per camera, each of its camera's size.
    pub fn check_mattes(&self, mattes: &[MatteView<'_>]) -> Result<()> {
        if mattes.len() != self.cameras.len() {
            return Err(Error::MatteCount {
                expected: self.cameras.len(),
                got: mattes.len(),
            });
        }
        for (m, c) in mattes.iter().zip(&self.cameras) {
            m.check_fits(c)?;
        }
        Ok(())
    }

    /// Build the PVH on `grid` into a new volume.
    pub fn build(&self, grid: &Grid, mattes: &[MatteView<'_>]) -> Result<Volume> {
        let mut v = Volume::zeros(*grid);
        // A freshly made standard-layout array always has a contiguous slice.
        let out = v
            .data
            .as_slice_mut()
            .ok_or_else(|| Error::InvalidGrid("volume is not contiguous".into()))?;
        self.build_into(grid, mattes, out)?;
        Ok(v)
    }

    /// Build the PVH on `grid` into `out` (`res^3` values, `[k][j][i]`). Allocates
    /// nothing. On error `out` holds partial results.
    pub fn build_into(&self, grid: &Grid, mattes: &[MatteView<'_>], out: &mut [f32]) -> Result<()> {
        self.build_slab_into(grid, mattes, out, 0..grid.res())
    }

    /// As [`PvhBuilder::build_into`], but only the z-slices `slab` are computed; the
    /// others are set to 0. Lets a search over a wide, low capture volume skip the air
    /// above it.
    pub fn build_slab_into(
        &self,
        grid: &Grid,
        mattes: &[MatteView<'_>],
        out: &mut [f32],
        slab: std::ops::Range<usize>,
    ) -> Result<()> {
        self.check_mattes(mattes)?;
        let n = grid.res();
        if out.len() != grid.len() {
            return Err(Error::arg(
                "out",
                format!(
                    "{} values; expected {} for a {n}^3 grid",
                    out.len(),
                    grid.len()
                ),
            ));
        }
        // Lowest camera index whose f32 matte gave a value outside [0, 1] (usize::MAX:
        // none), the same whatever the order rows finish in.
        let bad = AtomicUsize::new(usize::MAX);
        let row = |scratch: &mut RowScratch, (row_index, chunk): (usize, &mut [f32])| {
            let j = row_index % n;
            let k = row_index / n;
            if !slab.contains(&k) {
                chunk.fill(0.0);
                return;
            }
            if let Some(cam) = self.process_row(grid, mattes, j, k, chunk, scratch) {
                bad.fetch_min(cam, Ordering::Relaxed);
            }
        };
        if self.opts.threads <= 1 || n < 4 {
            let mut scratch = RowScratch::new();
            out.chunks_mut(n)
                .enumerate()
                .for_each(|item| row(&mut scratch, item));
        } else if let Some(team) = &self.team {
            // Tasks of whole z-slices (n rows each), a few per thread.
            let rows = out.len() / n;
            let per = n.max(rows.div_ceil(4 * team.threads()));
            let base = SharedOut(out.as_mut_ptr());
            team.run(rows.div_ceil(per), &|t| {
                let mut scratch = RowScratch::new();
                let (r0, r1) = (t * per, ((t + 1) * per).min(rows));
                for r in r0..r1 {
                    // SAFETY: task t alone writes rows r0..r1 of `out`, which outlives
                    // the run (Workers::run returns when every task has).
                    let chunk = unsafe { std::slice::from_raw_parts_mut(base.at(r * n), n) };
                    row(&mut scratch, (r, chunk));
                }
            });
        } else {
            // One scratch per rayon job (not per row): it lives on the worker's stack.
            out.par_chunks_mut(n)
                .enumerate()
                .with_min_len(n.max(8))
                .for_each_init(RowScratch::new, row);
        }
        match bad.load(Ordering::Relaxed) {
            usize::MAX => Ok(()),
            c => Err(Error::InvalidMatte {
                camera: self.cameras[c].name().to_owned(),
                problem: "holds values outside [0, 1] (NaN or out of range); expected \
                          foreground probabilities"
                    .into(),
            }),
        }
    }

    /// Fill one x-row. Returns the index of a camera whose matte gave an invalid value.
    fn process_row(
        &self,
        grid: &Grid,
        mattes: &[MatteView<'_>],
        j: usize,
        k: usize,
        out: &mut [f32],
        scratch: &mut RowScratch,
    ) -> Option<usize> {
        let n = out.len();
        debug_assert!(n <= MAX_RES);
        let start = grid.voxel_center(0, j, k);
        let ax = grid.rotation() * nalgebra::Vector3::x() * grid.voxel_size();
        let mut bad = None;
        let views = &mut scratch.views[..n];
        views.fill(0);
        out.fill(1.0);
        match self.opts.combine {
            Combine::Product => {
                for (ci, (cam, matte)) in self.cameras.iter().zip(mattes).enumerate() {
                    let rc = row_cam(cam, &start, &ax);
                    let mut f = |i: usize, o: &mut f32, s: f32| {
                        *o = flush(*o * s);
                        views[i] += 1;
                    };
                    if self.proj[ci].pass(&rc, matte, out, &mut f) {
                        bad.get_or_insert(ci);
                    }
                }
                let min = self.opts.min_views as u32;
                for (o, v) in out.iter_mut().zip(views.iter()) {
                    if *v < min {
                        *o = 0.0;
                    }
                }
            }
            Combine::Robust { tolerate } => {
                // Per voxel: the `tolerate` lowest values, ascending, kept out of the product.
                // Only the first nlow[i] entries of lows[i] are ever read.
                let lows = &mut scratch.lows[..n];
                let nlow = &mut scratch.nlow[..n];
                nlow.fill(0);
                for (ci, (cam, matte)) in self.cameras.iter().zip(mattes).enumerate() {
                    let rc = row_cam(cam, &start, &ax);
                    let mut f = |i: usize, o: &mut f32, s: f32| {
                        views[i] += 1;
                        let l = &mut lows[i];
                        let m = nlow[i] as usize;
                        if m < tolerate {
                            insert_sorted(&mut l[..m + 1], s);
                            nlow[i] += 1;
                        } else if tolerate > 0 && s < l[tolerate - 1] {
                            *o = flush(*o * l[tolerate - 1]);
                            insert_sorted(&mut l[..tolerate], s);
                        } else {
                            *o = flush(*o * s);
                        }
                    };
                    if self.proj[ci].pass(&rc, matte, out, &mut f) {
                        bad.get_or_insert(ci);
                    }
                }
                let min = self.opts.min_views;
                for i in 0..n {
                    let seen = views[i] as usize;
                    if seen < min {
                        out[i] = 0.0;
                        continue;
                    }
                    // Drop as many low views as allowed while keeping `min` views.
                    let drop = tolerate.min(seen - min);
                    let kept = nlow[i] as usize;
                    for &v in &lows[i][drop.min(kept)..kept] {
                        out[i] *= v;
                    }
                    out[i] = flush(out[i]);
                }
            }
        }
        bad
    }
}

/// Per-row working memory, reused across the rows one worker processes.
struct RowScratch {
    views: [u32; MAX_RES],
    lows: [[f32; MAX_TOLERATE]; MAX_RES],
    nlow: [u8; MAX_RES],
}

impl RowScratch {
    fn new() -> RowScratch {
        RowScratch {
            views: [0; MAX_RES],
            lows: [[0.0; MAX_TOLERATE]; MAX_RES],
            nlow: [0; MAX_RES],
        }
    }
}

/// Occupancies below this are empty. Real mattes are never exactly 0 off the body
/// (segmentation noise, compression), so without a floor every voxel would be sampled in
/// every view; with it, a voxel stops being sampled once two views make it negligible.
pub const EMPTY_BELOW: f32 = 1.0 / 1024.0;

#[inline(always)]
fn flush(v: f32) -> f32 {
    if v < EMPTY_BELOW {
        0.0
    } else {
        v
    }
}

/// Insert `v` into the ascending slice whose last slot is free.
#[inline]
fn insert_sorted(l: &mut [f32], v: f32) {
    let mut p = l.len() - 1;
    while p > 0 && l[p - 1] > v {
        l[p] = l[p - 1];
        p -= 1;
    }
    l[p] = v;
}

#[inline]
fn row_cam(cam: &Camera, start: &nalgebra::Point3<f64>, ax: &nalgebra::Vector3<f64>) -> RowCam {
    let p0 = cam.world_to_camera(start);
    let step = cam.rotation() * ax;
    RowCam {
        p0: [p0.x as f32, p0.y as f32, p0.z as f32],
        step: [step.x as f32, step.y as f32, step.z as f32],
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn insert_sorted_keeps_order() {
        let mut l = [0.5, 0.7, 0.0];
        insert_sorted(&mut l, 0.6);
        assert_eq!(l, [0.5, 0.6, 0.7]);
        let mut l = [0.5, 0.7, 0.0];
        insert_sorted(&mut l, 0.1);
        assert_eq!(l, [0.1, 0.5, 0.7]);
        let mut l = [0.0];
        insert_sorted(&mut l, 0.3);
        assert_eq!(l, [0.3]);
    }
}
