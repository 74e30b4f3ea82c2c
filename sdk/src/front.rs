//! The pipeline's front half, in one place: where the people are (found in the mattes, or
//! the caller's box centres, checked) and each person's input PVH on a subject-centred
//! box, with the settings the models were trained with. The engine, the data engine's
//! sample builder and the evaluation all use a [`FrontEnd`], so what the network reads at
//! inference is made exactly as its training inputs were.
//!
//! ```text
//! mattes ─> FrontEnd::find (coarse hull, components, 32^3 refinement) ─> box centres
//!        ─> FrontEnd::grid + FrontEnd::build_input ─> input PVH per person
//! ```

use std::borrow::Cow;
use std::sync::Arc;

use nalgebra::Point3;

use crate::error::{Error, Result};
use crate::grid::Grid;
use crate::locate::{LocateOptions, Locator, Subject};
use crate::matte::MatteView;
use crate::pvh::{Combine, PvhBuilder, PvhOptions};
use crate::rig::Rig;
use crate::workers::Workers;
use crate::zoom::{HullSize, ZoomOptions};

/// A person matches a point (a track's or a given box centre, a true pelvis) when the
/// box centre lies within this many box edges of it: far enough for any pose inside the
/// box, near enough that a neighbour's box is not taken for it.
pub const MATCH_RADIUS_EDGES: f64 = 0.6;

/// A view lit over this share of its pixels ([`MatteView::lit_share`]) has failed for
/// the frame (a lamp or the sun in view, an exposure swing, a matting fault): no person
/// fills 90 % of a wide-baseline camera's image, and a hull that tolerates one camera
/// cannot outvote one that sees foreground everywhere (it makes phantom people).
pub const FAILED_LIT_SHARE: f32 = 0.9;

/// Finds the views that failed this frame and drops them ([`ViewScreen::screen`]).
/// Holds its buffers, so a frame allocates nothing while every view is usable.
#[derive(Clone, Debug, Default)]
pub struct ViewScreen {
    share: Vec<f32>,
    failed: Vec<bool>,
}

impl ViewScreen {
    /// Buffers for a rig of `cameras`.
    pub fn with_capacity(cameras: usize) -> ViewScreen {
        ViewScreen {
            share: Vec::with_capacity(cameras),
            failed: Vec::with_capacity(cameras),
        }
    }

    /// `mattes` with each view that failed this frame made absent ([`MatteView::absent`]):
    /// one lit almost all over ([`FAILED_LIT_SHARE`]), and one with no foreground at all
    /// while at least half of the other views (and two or more) see someone. Borrows
    /// `mattes` unchanged when every view is usable. A matte holding NaN is not a failed
    /// view but the caller's error, which the hull reports ([`crate::Error::InvalidMatte`]).
    pub fn screen<'m>(&mut self, mattes: &'m [MatteView<'m>]) -> Cow<'m, [MatteView<'m>]> {
        self.share.clear();
        self.share.extend(mattes.iter().map(MatteView::lit_share));
        self.failed.clear();
        self.failed
            .extend(self.share.iter().map(|s| *s > FAILED_LIT_SHARE));
        let usable = || {
            mattes
                .iter()
                .zip(&self.failed)
                .zip(&self.share)
                .filter(|((m, f), _)| !m.is_absent() && !**f)
        };
        let present = usable().count();
        let seeing = usable().filter(|(_, s)| **s > 0.0).count();
        // A dark view is failed when the others (at least half, at least two) see
        // someone.
        let others = present.saturating_sub(1);
        if seeing >= 2 && 2 * seeing >= others {
            for ((m, f), s) in mattes.iter().zip(&mut self.failed).zip(&self.share) {
                if !m.is_absent() && *s == 0.0 {
                    *f = true;
                }
            }
        }
        if !self.failed.contains(&true) {
            return Cow::Borrowed(mattes);
        }
        Cow::Owned(
            mattes
                .iter()
                .zip(&self.failed)
                .map(|(m, &f)| if f { MatteView::absent() } else { *m })
                .collect(),
        )
    }

    /// Which views the last [`ViewScreen::screen`] dropped, in rig order.
    pub fn failed(&self) -> &[bool] {
        &self.failed
    }
}

/// Settings of the front half. `Default` is what the bundled models were trained with,
/// and what [`crate::EngineOptions`] uses.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FrontOptions {
    /// How views are combined in every hull (the search's and the input's). Robust with
    /// one tolerated view by default: one camera with a hole cannot cut a limb off.
    pub combine: Combine,
    /// The subject search; its box edge is the input box's edge.
    pub locate: LocateOptions,
    /// Voxels a side of the input PVH (the networks read 32).
    pub input_res: usize,
    /// Threads for the hulls (1: the caller's thread).
    pub threads: usize,
}

impl Default for FrontOptions {
    fn default() -> Self {
        FrontOptions {
            combine: Combine::Robust { tolerate: 1 },
            locate: LocateOptions::default(),
            input_res: 32,
            threads: 2,
        }
    }
}

impl FrontOptions {
    /// The PVH settings for `rig`: a voxel must be seen by two cameras (one, on a
    /// one-camera rig), which is also the fewest views robust dropping keeps.
    pub fn pvh_options(&self, rig: &Rig) -> PvhOptions {
        PvhOptions {
            combine: self.combine,
            min_views: 2.min(rig.len()),
            threads: self.threads,
        }
    }
}

/// Finds people and builds their input PVHs for one rig. Holds the search's buffers, so
/// a frame allocates nothing; clone it for another thread.
#[derive(Clone, Debug)]
pub struct FrontEnd {
    rig: Rig,
    opts: FrontOptions,
    pvh: PvhBuilder,
    locator: Locator,
    found: Vec<Subject>,
    screen: ViewScreen,
}

impl FrontEnd {
    /// Prepare for `rig` (checks every option).
    pub fn new(rig: &Rig, options: FrontOptions) -> Result<FrontEnd> {
        FrontEnd::build(rig, options, None)
    }

    /// As [`FrontEnd::new`], the hulls built on `team` (the engine's threads).
    pub(crate) fn on_team(
        rig: &Rig,
        options: FrontOptions,
        team: Arc<Workers>,
    ) -> Result<FrontEnd> {
        FrontEnd::build(rig, options, Some(team))
    }

    fn build(rig: &Rig, opts: FrontOptions, team: Option<Arc<Workers>>) -> Result<FrontEnd> {
        if !(1..=crate::grid::MAX_RES).contains(&opts.input_res) {
            return Err(Error::arg(
                "input_res",
                format!(
                    "{}; expected 1..={} voxels a side (the networks read 32)",
                    opts.input_res,
                    crate::grid::MAX_RES
                ),
            ));
        }
        let mut pvh = PvhBuilder::new(rig, opts.pvh_options(rig))?;
        if let Some(team) = team {
            pvh = pvh.with_team(team);
        }
        let locator = Locator::new(rig, pvh.clone(), opts.locate)?;
        Ok(FrontEnd {
            rig: rig.clone(),
            opts,
            pvh,
            locator,
            found: Vec::with_capacity(64),
            screen: ViewScreen::with_capacity(rig.len()),
        })
    }

    /// The options in use.
    pub fn options(&self) -> &FrontOptions {
        &self.opts
    }

    /// The rig.
    pub fn rig(&self) -> &Rig {
        &self.rig
    }

    /// Edge of every person's box, metres ([`LocateOptions::box_edge`]).
    pub fn box_edge(&self) -> f64 {
        self.opts.locate.box_edge
    }

    /// The PVH builder of the input hulls (and of the search).
    pub fn pvh(&self) -> &PvhBuilder {
        &self.pvh
    }

    /// `mattes` without the views that failed this frame ([`ViewScreen::screen`]): what
    /// the engine and the data engine search and build inputs from, so that the network
    /// reads at inference what it was trained on.
    pub fn screen<'m>(&mut self, mattes: &'m [MatteView<'m>]) -> Cow<'m, [MatteView<'m>]> {
        self.screen.screen(mattes)
    }

    /// Which views the last [`FrontEnd::screen`] dropped, in rig order.
    pub fn failed_views(&self) -> &[bool] {
        self.screen.failed()
    }

    /// Check mattes against the rig: one per camera, each of its camera's size.
    pub fn check_mattes(&self, mattes: &[MatteView<'_>]) -> Result<()> {
        self.pvh.check_mattes(mattes)
    }

    /// The people seen by `mattes` (one per rig camera), largest first (see
    /// [`Locator::find`]). Valid until the next call.
    pub fn find(&mut self, mattes: &[MatteView<'_>]) -> Result<&[Subject]> {
        self.locator.find(mattes, &mut self.found)?;
        Ok(&self.found)
    }

    /// The people of `previous` (the last frame's, from [`FrontEnd::find`] or this
    /// call) found again near where they were ([`Locator::find_near`]): much cheaper
    /// than a search of the capture volume. The flag says whether every one was found;
    /// the people are valid until the next call.
    pub fn find_near(
        &mut self,
        mattes: &[MatteView<'_>],
        previous: &[Subject],
    ) -> Result<(bool, &[Subject])> {
        let all = self.locator.find_near(mattes, previous, &mut self.found)?;
        Ok((all, &self.found))
    }

    /// The people of the last [`FrontEnd::find`].
    pub fn found(&self) -> &[Subject] {
        &self.found
    }

    /// Check box centres given by the caller (their own tracker's, say): finite, and
    /// each within half a box of the rig's capture volume. `name` is the argument's name
    /// in the message.
    pub fn check_centers(&self, name: &'static str, centers: &[Point3<f64>]) -> Result<()> {
        let vol = self.rig.capture_volume();
        let near = vol.expanded(self.box_edge() * 0.5);
        for (i, c) in centers.iter().enumerate() {
            if !c.coords.iter().all(|v| v.is_finite()) {
                return Err(Error::arg(
                    name,
                    format!("box centre {i} is not finite; expected world metres"),
                ));
            }
            if !near.contains(c) {
                return Err(Error::arg(
                    name,
                    format!(
                        "box centre {i} at ({:.2}, {:.2}, {:.2}) m is outside the capture \
                         volume {vol}; expected a point within half a box of it",
                        c.x, c.y, c.z
                    ),
                ));
            }
        }
        Ok(())
    }

    /// The input box centred at `center`: [`FrontOptions::input_res`] voxels a side over
    /// the box edge, z along the rig's up.
    pub fn grid(&self, center: Point3<f64>) -> Result<Grid> {
        Grid::for_rig(&self.rig, center, self.box_edge(), self.opts.input_res)
    }

    /// A person's input box and PVH (into `out`): the box centred at `center`, or for a
    /// small person a smaller one around the same centre ([`crate::zoom`]), sized by
    /// `size` when the search measured them, else by the hull in the model's box (built
    /// first, then again on the smaller box). The box's edge over [`FrontEnd::box_edge`]
    /// is its factor (1 but for a small person). Allocates nothing.
    pub fn person_input(
        &self,
        center: Point3<f64>,
        size: Option<HullSize>,
        mattes: &[MatteView<'_>],
        zoom: &ZoomOptions,
        out: &mut [f32],
    ) -> Result<Grid> {
        let grid = self.grid(center)?;
        let built = size.is_none();
        if built {
            self.build_input(&grid, mattes, out)?;
        }
        let size = size.or_else(|| HullSize::of_input(out, grid.res(), grid.voxel_size()));
        let factor = size.map_or(1.0, |s| zoom.factor(&s, grid.edge()));
        if factor >= 1.0 {
            if !built {
                self.build_input(&grid, mattes, out)?;
            }
            return Ok(grid);
        }
        let small = grid.with_edge(grid.edge() * factor)?;
        self.build_input(&small, mattes, out)?;
        Ok(small)
    }

    /// Build the input PVH on `grid` (from [`FrontEnd::grid`]) into `out` (`res^3`
    /// values, `[k][j][i]`). Allocates nothing.
    pub fn build_input(
        &self,
        grid: &Grid,
        mattes: &[MatteView<'_>],
        out: &mut [f32],
    ) -> Result<()> {
        self.pvh.build_into(grid, mattes, out)
    }

    /// Which of `centers` (box centres) is the person at `point`: the nearest, if it lies
    /// within [`MATCH_RADIUS_EDGES`] box edges; the first of equally near ones.
    pub fn matching(
        &self,
        centers: impl IntoIterator<Item = Point3<f64>>,
        point: &Point3<f64>,
    ) -> Option<usize> {
        let radius = MATCH_RADIUS_EDGES * self.box_edge();
        centers
            .into_iter()
            .map(|c| (c - *point).norm())
            .enumerate()
            .min_by(|a, b| a.1.total_cmp(&b.1))
            .filter(|(_, d)| *d < radius)
            .map(|(i, _)| i)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::camera::{Camera, Distortion, Intrinsics};
    use crate::rig::UpAxis;
    use nalgebra::Vector3;

    /// Six cameras on a 4 m ring, 2 m up, looking at (0, 0, 1).
    fn ring() -> Rig {
        let cams = (0..6)
            .map(|i| {
                let a = i as f64 / 6.0 * std::f64::consts::TAU;
                Camera::look_at(
                    format!("c{i}"),
                    160,
                    120,
                    Intrinsics::new(125.0, 125.0, 79.5, 59.5),
                    Distortion::default(),
                    Point3::new(4.0 * a.cos(), 4.0 * a.sin(), 2.0),
                    Point3::new(0.0, 0.0, 1.0),
                    Vector3::z(),
                )
                .unwrap()
            })
            .collect();
        Rig::new(cams, UpAxis::Infer).unwrap()
    }

    /// A matte per camera of a 0.3 m sphere at `c`: foreground where the pixel's ray
    /// passes within the radius (the analytic silhouette, not the PVH's own sampling).
    fn sphere_mattes(rig: &Rig, c: Point3<f64>) -> Vec<Vec<f32>> {
        rig.cameras()
            .iter()
            .map(|cam| {
                let (w, h) = (cam.width(), cam.height());
                let mut m = vec![0.0; (w * h) as usize];
                for v in 0..h {
                    for u in 0..w {
                        let ray = cam
                            .pixel_to_ray(nalgebra::Point2::new(u as f64, v as f64))
                            .unwrap();
                        let d = ray.direction.into_inner();
                        let oc = c - ray.origin;
                        let dist = (oc - d * oc.dot(&d)).norm();
                        m[(v * w + u) as usize] = if dist < 0.3 { 1.0 } else { 0.0 };
                    }
                }
                m
            })
            .collect()
    }

    #[test]
    fn matching_takes_the_nearest_within_the_radius() {
        let f = FrontEnd::new(&ring(), FrontOptions::default()).unwrap();
        let edge = f.box_edge();
        let p = Point3::new(0.0, 0.0, 1.0);
        let at = |x: f64| Point3::new(x, 0.0, 1.0);
        assert_eq!(f.matching([at(1.0), at(0.2), at(-0.3)], &p), Some(1));
        // Just inside and just outside 0.6 box edges.
        assert_eq!(f.matching([at(0.6 * edge - 1e-9)], &p), Some(0));
        assert_eq!(f.matching([at(0.6 * edge + 1e-9)], &p), None);
        assert_eq!(f.matching([at(0.6 * edge)], &p), None);
        // The nearest is out of reach: nobody matches, even if others exist.
        assert_eq!(f.matching([at(2.0), at(-2.5)], &p), None);
        assert_eq!(f.matching(std::iter::empty(), &p), None);
        // Equally near: the first (the larger person, as the finder sorts).
        assert_eq!(f.matching([at(3.0), at(0.5), at(-0.5)], &p), Some(1));
    }

    #[test]
    fn given_centres_are_checked_against_the_capture_volume() {
        let f = FrontEnd::new(&ring(), FrontOptions::default()).unwrap();
        let vol = f.rig().capture_volume();
        let inside = vol.center();
        assert!(f.check_centers("subjects", &[inside]).is_ok());
        // Half a box beyond the volume is still accepted; a little further is not.
        let edge_x = vol.max[0] + 0.5 * f.box_edge();
        let ok = Point3::new(edge_x - 1e-6, inside.y, inside.z);
        assert!(f.check_centers("subjects", &[ok]).is_ok());
        let far = Point3::new(edge_x + 0.01, inside.y, inside.z);
        let e = f.check_centers("subjects", &[inside, far]).unwrap_err();
        let msg = e.to_string();
        assert!(
            msg.contains("`subjects`") && msg.contains("box centre 1"),
            "{msg}"
        );
        assert!(msg.contains("outside the capture volume"), "{msg}");
        let e = f
            .check_centers("subjects", &[Point3::new(f64::NAN, 0.0, 1.0)])
            .unwrap_err();
        assert!(e.to_string().contains("box centre 0 is not finite"), "{e}");
    }

    #[test]
    fn finds_a_sphere_and_builds_the_trained_input() {
        let rig = ring();
        let c = Point3::new(0.3, -0.2, 1.0);
        let mattes = sphere_mattes(&rig, c);
        let views: Vec<MatteView> = rig
            .cameras()
            .iter()
            .zip(&mattes)
            .map(|(cam, m)| MatteView::f32(m, cam.width(), cam.height(), cam.width() as usize))
            .collect::<Result<_>>()
            .unwrap();
        let opts = FrontOptions {
            locate: LocateOptions {
                min_volume: 0.01,
                ..Default::default()
            },
            threads: 1,
            ..Default::default()
        };
        let mut f = FrontEnd::new(&rig, opts).unwrap();
        let found = f.find(&views).unwrap();
        assert_eq!(found.len(), 1);
        assert!((found[0].center - c).norm() < 0.1, "{}", found[0].center);
        let centre = found[0].center;
        assert_eq!(f.matching(f.found().iter().map(|s| s.center), &c), Some(0));
        let grid = f.grid(centre).unwrap();
        assert_eq!((grid.res(), grid.edge()), (32, 2.2));
        assert_eq!(grid.center(), centre);
        let mut input = vec![0.0; grid.len()];
        f.build_input(&grid, &views, &mut input).unwrap();
        // The trained settings: robust with one view tolerated, two views needed.
        let reference = PvhBuilder::new(
            &rig,
            PvhOptions {
                combine: Combine::Robust { tolerate: 1 },
                min_views: 2,
                threads: 1,
            },
        )
        .unwrap()
        .build(&grid, &views)
        .unwrap();
        assert_eq!(input.as_slice(), reference.data.as_slice().unwrap());
        // The sphere's centre voxel is occupied, a corner is not.
        let v = grid.local_to_index(&grid.world_to_grid(&c));
        let [i, j, k] = [v.x, v.y, v.z].map(|x| x.round() as usize);
        assert!(input[(k * 32 + j) * 32 + i] > 0.5);
        assert_eq!(input[0], 0.0);
    }

    #[test]
    fn options_are_checked() {
        let rig = ring();
        let bad = FrontOptions {
            input_res: 0,
            ..Default::default()
        };
        let e = FrontEnd::new(&rig, bad).unwrap_err();
        assert!(e.to_string().contains("input_res"), "{e}");
        let bad = FrontOptions {
            threads: 0,
            ..Default::default()
        };
        assert!(FrontEnd::new(&rig, bad).is_err());
        // One camera: one view suffices (the only one there is).
        let one = rig.subset(&["c0"]).unwrap();
        assert_eq!(FrontOptions::default().pvh_options(&one).min_views, 1);
        assert_eq!(FrontOptions::default().pvh_options(&rig).min_views, 2);
    }
}
