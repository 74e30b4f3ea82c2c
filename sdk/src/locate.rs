//! Finding the people: integrators often have no tracker, so pvhpose builds a coarse
//! PVH of the whole capture volume, labels its connected components (26-connected,
//! occupancy above a threshold), keeps those big enough to be a person and supported by
//! the views, and returns a subject-centred box for each. The demo, the evaluation and
//! the engine all centre their grids this way, and so does the data engine when it makes
//! training samples.
//!
//! **People of every size.** The volume floor ([`LocateOptions::min_volume`]) is set
//! below a crouching small child's hull (about 0.02 m^3), not an adult's (0.1-0.3 m^3).
//!
//! **Ghosts.** A robust hull keeps voxels that a few views contradict, so where views
//! disagree (the silhouette cones of a person continued below the floor, two people's
//! cones crossing) it leaves components that no person makes. Such a component projects
//! outside the silhouettes of the cameras that contradict it, and the same cameras
//! contradict most of it. So each camera that sees a component votes: it *supports* the
//! component when at least half of the component's voxels it sees project onto its
//! foreground (matte at least 0.5); a camera sees it when a tenth of its voxels project
//! into the image. A component supported by less than [`LocateOptions::min_support`] of
//! the cameras that see it is not a person, nor one supported by fewer cameras than the
//! hull needs plus those it may drop (`min_views + tolerate`, at most the cameras
//! present): were every dropped view right, enough would remain. At the edge of the
//! capture volume, where few cameras overlap, a robust hull otherwise keeps what only
//! `min_views` rays agree on. Measured on 500 held-out frames on `ring8` through a
//! `robust:2` hull (`tests/people.rs`): 105 frames had such a component without the
//! check, none with it; the person was supported by 8 of 8 cameras in every frame.

use nalgebra::{Point3, Vector3};

use crate::camera::Camera;
use crate::error::{Error, Result};
use crate::grid::{Grid, Volume};
use crate::matte::MatteView;
use crate::pvh::PvhBuilder;
use crate::rig::{Aabb, Rig};

/// Two subjects whose refined centres are closer than this, metres, are one person (two
/// coarse pieces of it). Far below the distance between two people side by side, or a
/// child crouching beside an adult (0.5 m and more).
pub const MERGE_RADIUS: f64 = 0.3;

/// How far a person may move between two frames, metres, for [`Locator::find_near`]
/// (3 m/s at 10 fps).
pub const TRACK_MARGIN: f64 = 0.3;

/// Settings for [`Locator`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LocateOptions {
    /// Coarse voxel edge, metres. Raised automatically so that the coarse grid has at
    /// most [`LocateOptions::max_res`] voxels a side.
    pub voxel: f64,
    /// Largest coarse grid side.
    pub max_res: usize,
    /// A voxel belongs to a person when its occupancy is at least this.
    pub threshold: f32,
    /// Components smaller than this (cubic metres) are noise, not people, in the coarse
    /// hull and (with refinement) in the refined one. A standing adult's visual hull is
    /// 0.1-0.3 m^3, a 0.9 m child crouching about 0.02 m^3; a hand-sized blob is under
    /// 0.005.
    pub min_volume: f64,
    /// Components larger than this (cubic metres, refined when refinement is on) are
    /// not a person: a standing adult's hull is at most about 0.3 m^3, and a few people
    /// touching stay under 1. What is larger is a hull that the views barely constrain:
    /// at the edge of the capture volume, where only a few cameras overlap, a robust hull
    /// keeps metres of what they agree on (1.1 to 2.6 m^3 in the frames of
    /// `tests/people.rs`), and one camera with an all-foreground matte supports it.
    pub max_volume: f64,
    /// Least share of the cameras that see a component that must support it (see the
    /// module docs) for it to count as a person; 0 turns the support check off. A
    /// person is backed by all or all but a few views (8 of 8 in every synthetic
    /// frame, 27 of 29 on the bundled Panoptic frame); what a robust hull leaves where
    /// views disagree, by half to three quarters of them.
    pub min_support: f64,
    /// Edge of the box returned for each person, metres (the network's box).
    pub box_edge: f64,
    /// Voxels a side of the per-person refinement hull (0: no refinement). The
    /// network's own resolution, so the box is centred on what the network will see.
    pub refine_res: usize,
    /// Most components refined per search, the largest first. Refining one costs a box
    /// hull (32^3 voxels by default); a speckled or patterned matte can break the coarse
    /// hull into dozens of pieces that pass the support check (54 in one fuzzed frame),
    /// which made such a frame tens of times slower than a normal one. A person is among
    /// the largest pieces; the engine raises this to twice its `max_people`.
    pub max_refined: usize,
}

impl Default for LocateOptions {
    fn default() -> Self {
        LocateOptions {
            voxel: 0.1,
            max_res: 128,
            threshold: 0.5,
            min_volume: 0.008,
            max_volume: 1.0,
            min_support: 0.75,
            box_edge: 2.2,
            refine_res: 32,
            max_refined: 8,
        }
    }
}

/// One person found in the capture volume.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Subject {
    /// The centre of the box to use, world metres: the occupancy-weighted centroid
    /// across the up axis, the middle of the hull's vertical extent along it.
    pub center: Point3<f64>,
    /// World axis-aligned bounds of the component's voxels (voxel extents included).
    pub bounds: Aabb,
    /// Extent along the rig's up axis, metres (how tall the hull is).
    pub height: f64,
    /// Volume of the component, cubic metres.
    pub volume: f64,
    /// Number of coarse voxels in the component.
    pub voxels: usize,
    /// Cameras that see the component (at least a tenth of its voxels project into
    /// their image) and, of those, how many support it (see the module docs).
    pub support: Support,
}

/// How the views back a component: of the `seeing` cameras, `supporting` see most of it
/// on their foreground.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Support {
    /// Cameras that see at least a tenth of the component's voxels.
    pub seeing: usize,
    /// Of those, the cameras on whose foreground at least half of what they see lies.
    pub supporting: usize,
}

impl Support {
    /// Seeing cameras that do not support the component.
    pub fn dissent(&self) -> usize {
        self.seeing - self.supporting
    }

    /// The share of the seeing cameras that support it (0 when none sees it).
    pub fn share(&self) -> f64 {
        if self.seeing == 0 {
            0.0
        } else {
            self.supporting as f64 / self.seeing as f64
        }
    }

    /// Whether a person: at least `min_share` of the seeing cameras and `min_count`
    /// cameras support it (`min_share` 0: always).
    pub fn backs_a_person(&self, min_share: f64, min_count: usize) -> bool {
        min_share == 0.0 || (self.share() >= min_share && self.supporting >= min_count)
    }
}

impl Subject {
    /// The subject-centred grid of `res` voxels a side with edge `edge`.
    pub fn grid(&self, rig: &Rig, edge: f64, res: usize) -> Result<Grid> {
        Grid::for_rig(rig, self.center, edge, res)
    }
}

/// Finds people; holds the coarse grid and scratch buffers so that repeated calls
/// reuse their memory.
#[derive(Clone, Debug)]
pub struct Locator {
    builder: PvhBuilder,
    grid: Grid,
    opts: LocateOptions,
    coarse: Vec<f32>,
    /// The z-slices of the cube that lie inside the capture volume.
    slab: std::ops::Range<usize>,
    labels: Vec<u32>,
    stack: Vec<u32>,
    fine: Vec<f32>,
    fine_labels: Vec<u32>,
    /// Whether each refinement voxel lies within the coarse component's bounds.
    fine_mark: Vec<bool>,
    /// Whether each coarse voxel's centre lies inside the capture volume.
    inside: Vec<bool>,
    /// Voxel indices of every component of the last labelling, a run each.
    members: Vec<u32>,
    /// The runs in `members` of the components big enough to be people, in order.
    kept: Vec<std::ops::Range<usize>>,
    up: Vector3<f64>,
}

/// One connected component, in voxel index space.
struct Component {
    /// Where its voxel indices lie in the `members` list of [`components`].
    members: std::ops::Range<usize>,
    count: usize,
    /// Voxels in the `mark`ed region passed to [`components`].
    marked: usize,
    weight: f64,
    sum: Vector3<f64>,
    lo: [usize; 3],
    hi: [usize; 3],
}

impl Component {
    /// The person it describes: centre horizontally at the occupancy centroid and
    /// vertically at the middle of the component's extent (the centroid sits high, as
    /// the trunk carries the volume, and a box around it would cut off tall people's
    /// feet), with world bounds, height and volume.
    fn subject(&self, grid: &Grid, up: &Vector3<f64>) -> Subject {
        let c = self.sum / self.weight;
        let mid_z = 0.5 * (self.lo[2] + self.hi[2]) as f64;
        let center = grid.grid_to_world(&grid.index_to_local(c.x, c.y, mid_z));
        let mut min = [f64::INFINITY; 3];
        let mut max = [f64::NEG_INFINITY; 3];
        for corner in 0..8 {
            let pick = |a: usize| {
                if corner >> a & 1 == 0 {
                    self.lo[a] as f64 - 0.5
                } else {
                    self.hi[a] as f64 + 0.5
                }
            };
            let p = grid.grid_to_world(&grid.index_to_local(pick(0), pick(1), pick(2)));
            for a in 0..3 {
                min[a] = min[a].min(p[a]);
                max[a] = max[a].max(p[a]);
            }
        }
        let bounds = Aabb { min, max };
        let v = grid.voxel_size();
        Subject {
            center,
            bounds,
            height: bounds.size().dot(&up.abs()),
            volume: self.count as f64 * v * v * v,
            voxels: self.count,
            support: Support::default(),
        }
    }
}

/// Label the 26-connected components of `values >= threshold` on an `n^3` grid and
/// hand each to `f`; `members` receives every component's voxel indices, one run each,
/// and each component counts its voxels that `mark` holds (empty: none).
#[allow(clippy::too_many_arguments)]
fn components(
    values: &[f32],
    n: usize,
    threshold: f32,
    labels: &mut [u32],
    stack: &mut Vec<u32>,
    members: &mut Vec<u32>,
    mark: &[bool],
    mut f: impl FnMut(Component),
) {
    labels.fill(0);
    members.clear();
    let mut next = 0u32;
    let idx = |i: usize, j: usize, k: usize| (k * n + j) * n + i;
    for start in 0..values.len() {
        if labels[start] != 0 || values[start] < threshold {
            continue;
        }
        next += 1;
        stack.clear();
        stack.push(start as u32);
        labels[start] = next;
        let mut c = Component {
            members: members.len()..members.len(),
            count: 0,
            marked: 0,
            weight: 0.0,
            sum: Vector3::zeros(),
            lo: [usize::MAX; 3],
            hi: [0; 3],
        };
        while let Some(q) = stack.pop() {
            members.push(q);
            let q = q as usize;
            if mark.get(q).copied().unwrap_or(false) {
                c.marked += 1;
            }
            let (i, j, k) = (q % n, (q / n) % n, q / (n * n));
            let w = values[q] as f64;
            c.count += 1;
            c.weight += w;
            c.sum += Vector3::new(i as f64, j as f64, k as f64) * w;
            for (a, x) in [i, j, k].into_iter().enumerate() {
                c.lo[a] = c.lo[a].min(x);
                c.hi[a] = c.hi[a].max(x);
            }
            for dk in -1i64..=1 {
                for dj in -1i64..=1 {
                    for di in -1i64..=1 {
                        let (ni, nj, nk) = (i as i64 + di, j as i64 + dj, k as i64 + dk);
                        if ni < 0
                            || nj < 0
                            || nk < 0
                            || ni >= n as i64
                            || nj >= n as i64
                            || nk >= n as i64
                        {
                            continue;
                        }
                        let r = idx(ni as usize, nj as usize, nk as usize);
                        if labels[r] == 0 && values[r] >= threshold {
                            labels[r] = next;
                            stack.push(r as u32);
                        }
                    }
                }
            }
        }
        c.members.end = members.len();
        f(c);
    }
}

/// How `cameras` back the component of voxels `members` (see [`Support`]). Absent
/// cameras see nothing.
fn support(grid: &Grid, members: &[u32], cameras: &[Camera], mattes: &[MatteView<'_>]) -> Support {
    let n = grid.res();
    let count = members.len();
    let mut out = Support::default();
    for (cam, matte) in cameras.iter().zip(mattes) {
        if matte.is_absent() {
            continue;
        }
        let (mut seen, mut fg) = (0usize, 0usize);
        for &q in members {
            let q = q as usize;
            let (i, j, k) = (q % n, (q / n) % n, q / (n * n));
            let Some(px) = cam.project(&grid.voxel_center(i, j, k)) else {
                continue;
            };
            if !cam.contains_pixel(px) {
                continue;
            }
            seen += 1;
            if matte.sample(px.x as f32, px.y as f32).unwrap_or(0.0) >= 0.5 {
                fg += 1;
            }
        }
        if 10 * seen >= count && seen > 0 {
            out.seeing += 1;
            if 2 * fg >= seen {
                out.supporting += 1;
            }
        }
    }
    out
}

impl Locator {
    /// Prepare to search `rig`'s capture volume ([`Rig::capture_volume`]) using
    /// `builder` (built for the same rig) for the coarse hull.
    pub fn new(rig: &Rig, builder: PvhBuilder, opts: LocateOptions) -> Result<Locator> {
        if !(opts.voxel.is_finite() && opts.voxel > 0.0) {
            return Err(Error::arg(
                "voxel",
                format!("{}; expected a size > 0 in metres", opts.voxel),
            ));
        }
        if !(opts.threshold > 0.0 && opts.threshold <= 1.0) {
            return Err(Error::arg(
                "threshold",
                format!("{}; expected an occupancy in (0, 1]", opts.threshold),
            ));
        }
        if !(opts.min_volume.is_finite() && opts.min_volume >= 0.0) {
            return Err(Error::arg(
                "min_volume",
                format!("{}; expected cubic metres >= 0", opts.min_volume),
            ));
        }
        if !(opts.box_edge.is_finite() && (0.1..=100.0).contains(&opts.box_edge)) {
            return Err(Error::arg(
                "box_edge",
                format!(
                    "{} m; expected a person's box, 0.1 to 100 metres (2.2 by default)",
                    opts.box_edge
                ),
            ));
        }
        if opts.refine_res > 256 {
            return Err(Error::arg(
                "refine_res",
                format!("{}; expected 0 (off) to 256", opts.refine_res),
            ));
        }
        if !(opts.max_volume.is_finite() && opts.max_volume > opts.min_volume) {
            return Err(Error::arg(
                "max_volume",
                format!(
                    "{}; expected cubic metres above min_volume ({})",
                    opts.max_volume, opts.min_volume
                ),
            ));
        }
        if !(0.0..=1.0).contains(&opts.min_support) {
            return Err(Error::arg(
                "min_support",
                format!(
                    "{}; expected a share of the cameras in [0, 1] (0: no support check)",
                    opts.min_support
                ),
            ));
        }
        if opts.max_refined == 0 {
            return Err(Error::arg(
                "max_refined",
                "0; expected at least one component refined per search (8 by default)",
            ));
        }
        if opts.max_res < 4 || opts.max_res > 512 {
            return Err(Error::arg(
                "max_res",
                format!("{}; expected 4..=512", opts.max_res),
            ));
        }
        let vol = rig.capture_volume();
        let size = vol.size();
        let edge = size.max();
        let res = ((edge / opts.voxel).ceil() as usize).clamp(4, opts.max_res);
        let grid = Grid::for_rig(rig, vol.center(), edge, res)?;
        // The cube is as wide as the volume's widest side; only the slices within the
        // volume's vertical extent are searched.
        let height = size.dot(&rig.up().vector().abs());
        let skip =
            (((edge - height) / 2.0 / grid.voxel_size()).floor().max(0.0) as usize).min(res / 2);
        let slab = skip..res - skip;
        let mut inside = Vec::with_capacity(grid.len());
        for k in 0..res {
            for j in 0..res {
                for i in 0..res {
                    inside.push(vol.contains(&grid.voxel_center(i, j, k)));
                }
            }
        }
        Ok(Locator {
            inside,
            builder,
            grid,
            opts,
            coarse: vec![0.0; grid.len()],
            slab,
            labels: vec![0; grid.len()],
            stack: Vec::with_capacity(1024),
            fine: vec![0.0; opts.refine_res.pow(3)],
            fine_labels: vec![0; opts.refine_res.pow(3)],
            fine_mark: vec![false; opts.refine_res.pow(3)],
            members: Vec::with_capacity(grid.len().max(opts.refine_res.pow(3))),
            kept: Vec::with_capacity(64),
            up: rig.up().vector(),
        })
    }

    /// The coarse grid searched.
    pub fn grid(&self) -> &Grid {
        &self.grid
    }

    /// The coarse occupancy from the last call to [`Locator::find`].
    pub fn coarse(&self) -> Result<Volume> {
        let n = self.grid.res();
        let data = ndarray::Array3::from_shape_vec((n, n, n), self.coarse.clone())
            .map_err(|e| Error::InvalidGrid(e.to_string()))?;
        Volume::from_data(self.grid, data)
    }

    /// Find the people seen by `mattes` (one per rig camera). Writes them into `out`,
    /// largest first, and returns how many there are.
    ///
    /// Each person is found in the coarse hull, then refined: the hull is rebuilt on
    /// the person's own box at [`LocateOptions::refine_res`] voxels a side and the box
    /// re-centred on the largest component there, so the centre does not depend on
    /// where the coarse voxels happen to fall.
    pub fn find(&mut self, mattes: &[MatteView<'_>], out: &mut Vec<Subject>) -> Result<usize> {
        out.clear();
        self.builder
            .build_slab_into(&self.grid, mattes, &mut self.coarse, self.slab.clone())?;
        // The search cube is as wide as the volume's widest side: nothing outside the
        // capture volume itself counts.
        for (c, inside) in self.coarse.iter_mut().zip(&self.inside) {
            if !inside {
                *c = 0.0;
            }
        }
        let v = self.grid.voxel_size();
        let min_voxels = (self.opts.min_volume / (v * v * v)).ceil().max(1.0) as usize;
        let grid = self.grid;
        let up = self.up;
        let kept = &mut self.kept;
        kept.clear();
        components(
            &self.coarse,
            grid.res(),
            self.opts.threshold,
            &mut self.labels,
            &mut self.stack,
            &mut self.members,
            &[],
            |c| {
                if c.count >= min_voxels {
                    kept.push(c.members.clone());
                    out.push(c.subject(&grid, &up));
                }
            },
        );
        for (s, run) in out.iter_mut().zip(&self.kept) {
            s.support = support(
                &grid,
                &self.members[run.clone()],
                self.builder.cameras(),
                mattes,
            );
        }
        let min_support = self.opts.min_support;
        let need = self.min_supporting(mattes);
        out.retain(|s| s.support.backs_a_person(min_support, need));
        if self.opts.refine_res > 0 {
            out.sort_by_key(|s| std::cmp::Reverse(s.voxels));
            out.truncate(self.opts.max_refined);
            for s in out.iter_mut() {
                self.refine(mattes, s)?;
            }
            // The coarse hull is blobby: a fragment of a broken hull can pass the floor
            // there and not at the refined resolution.
            let floor = self.opts.min_volume;
            out.retain(|s| s.volume >= floor);
            // Two coarse pieces of one person refine onto the same hull, centred within
            // a voxel or two: keep the larger of any pair closer than MERGE_RADIUS.
            out.sort_by_key(|s| std::cmp::Reverse(s.voxels));
            let mut kept = 0;
            for i in 0..out.len() {
                if out[..kept]
                    .iter()
                    .all(|k| (k.center - out[i].center).norm() >= MERGE_RADIUS)
                {
                    out.swap(kept, i);
                    kept += 1;
                }
            }
            out.truncate(kept);
        }
        let ceiling = self.opts.max_volume;
        out.retain(|s| s.volume <= ceiling);
        out.sort_by_key(|s| std::cmp::Reverse(s.voxels));
        Ok(out.len())
    }

    /// Fewest cameras that must support a person (see the module docs): the views the
    /// hull needs plus those it may drop, so that were every dropped view right, enough
    /// would remain; at most the cameras present.
    fn min_supporting(&self, mattes: &[MatteView<'_>]) -> usize {
        if self.opts.min_support == 0.0 {
            return 0;
        }
        let pvh = self.builder.options();
        let tolerate = match pvh.combine {
            crate::pvh::Combine::Product => 0,
            crate::pvh::Combine::Robust { tolerate } => tolerate,
        };
        let present = mattes.iter().filter(|m| !m.is_absent()).count();
        (pvh.min_views + tolerate).min(present)
    }

    /// Re-centre `s` on its hull at the refine resolution: on the component there that
    /// overlaps the coarse one most (a neighbour in the same box, a crouching child
    /// beside an adult say, is not taken for it), the larger of equal ones.
    fn refine(&mut self, mattes: &[MatteView<'_>], s: &mut Subject) -> Result<()> {
        let support = s.support;
        self.refine_at(mattes, s, s.bounds)?;
        s.support = support;
        Ok(())
    }

    /// Build the refinement hull on `s`'s box and replace `s` by the component there
    /// that overlaps `region` most (the larger of equal ones); its support, measured on
    /// the refined voxels. False, and `s` unchanged, when no component overlaps it.
    fn refine_at(
        &mut self,
        mattes: &[MatteView<'_>],
        s: &mut Subject,
        region: Aabb,
    ) -> Result<bool> {
        let n = self.opts.refine_res.max(1);
        let grid = Grid::new(s.center, self.opts.box_edge, n, *self.grid.rotation())?;
        self.fine.resize(grid.len(), 0.0);
        self.fine_labels.resize(grid.len(), 0);
        self.fine_mark.resize(grid.len(), false);
        self.builder.build_into(&grid, mattes, &mut self.fine)?;
        for k in 0..n {
            for j in 0..n {
                for i in 0..n {
                    self.fine_mark[(k * n + j) * n + i] =
                        region.contains(&grid.voxel_center(i, j, k));
                }
            }
        }
        let mut best: Option<Component> = None;
        components(
            &self.fine,
            n,
            self.opts.threshold,
            &mut self.fine_labels,
            &mut self.stack,
            &mut self.members,
            &self.fine_mark,
            |c| {
                if best
                    .as_ref()
                    .is_none_or(|b| (c.marked, c.count) > (b.marked, b.count))
                {
                    best = Some(c);
                }
            },
        );
        match best {
            Some(c) if c.marked > 0 => {
                *s = c.subject(&grid, &self.up);
                s.support = support(
                    &grid,
                    &self.members[c.members.clone()],
                    self.builder.cameras(),
                    mattes,
                );
                Ok(true)
            }
            _ => Ok(false),
        }
    }

    /// The people of the last frame (`previous`, as [`Locator::find`] or this call gave
    /// them), found again near where they were without searching the capture volume:
    /// each one's box hull is rebuilt where it stood and the box re-centred on the
    /// component overlapping its last bounds (grown by [`TRACK_MARGIN`]), which must pass
    /// the same volume and support checks as a search's. Writes them into `out` and
    /// returns whether every one was found again; a caller then searches the whole
    /// volume when one was lost, and now and then anyway, for people who came in.
    pub fn find_near(
        &mut self,
        mattes: &[MatteView<'_>],
        previous: &[Subject],
        out: &mut Vec<Subject>,
    ) -> Result<bool> {
        out.clear();
        let mut all = true;
        let need = self.min_supporting(mattes);
        for p in previous {
            let mut s = *p;
            let found = self.refine_at(mattes, &mut s, p.bounds.expanded(TRACK_MARGIN))?;
            let fits = found
                && s.volume >= self.opts.min_volume
                && s.volume <= self.opts.max_volume
                && s.support.backs_a_person(self.opts.min_support, need)
                && out
                    .iter()
                    .all(|k| (k.center - s.center).norm() >= MERGE_RADIUS);
            if fits {
                out.push(s);
            } else {
                all = false;
            }
        }
        out.sort_by_key(|s| std::cmp::Reverse(s.voxels));
        Ok(all)
    }

    /// The box edge configured for subjects.
    pub fn box_edge(&self) -> f64 {
        self.opts.box_edge
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn support_needs_the_share_and_the_count() {
        let s = |seeing, supporting| Support { seeing, supporting };
        // A person: every view, or all but a few of many.
        assert!(s(8, 8).backs_a_person(0.75, 3));
        assert!(s(29, 27).backs_a_person(0.75, 5));
        assert!(s(8, 6).backs_a_person(0.75, 3));
        // What robust:2 leaves where views disagree: half to three quarters of few.
        assert!(!s(4, 2).backs_a_person(0.75, 4));
        assert!(!s(5, 3).backs_a_person(0.75, 4));
        assert!(
            !s(4, 3).backs_a_person(0.75, 4),
            "the share holds, the count not"
        );
        assert!(!s(0, 0).backs_a_person(0.75, 0), "seen by nobody");
        // 0: no check at all.
        assert!(s(4, 0).backs_a_person(0.0, 4));
        assert_eq!(s(29, 27).dissent(), 2);
    }
}
