//! A small person's box: the network was trained on adults filling a box of
//! `pvhpose.edge_m`, and reads a child in that box badly (too few voxels a limb, a body
//! unlike any it saw). A person whose hull is well below an adult's is given a smaller box
//! around the same centre, so that the network sees them at an adult's size; their pose
//! is scaled back by the same factor ([`crate::Engine`] does both).
//!
//! The size cue is the hull's volume. The visual hull contains the body, so a small
//! hull means a small body, whatever the posture (a crouching adult keeps their volume);
//! a large hull need not mean a large body (phantom volume between views, props), so
//! boxes only shrink. The factor is the cube root of the volume against an adult's,
//! which for a child over-estimates their size (their hull is larger than their body):
//! the box errs on the large side. It never shrinks below the hull's own height around
//! the box centre either (the centre sits at the middle of the person's height), so an
//! upright limb seen clearly is not cut off; horizontally it is not bounded, as a prop
//! beside a child would then stop their zoom (measured: 2.6 mm on the validation split's
//! children).
//!
//! A person the engine found is sized by their own component of the hull
//! ([`HullSize::of_subject`]), so an adult beside a child leaves the child's box free to
//! shrink; a box the caller placed, by all the hull in it ([`HullSize::of_input`]).

use crate::error::{Error, Result};
use crate::locate::Subject;

/// How boxes follow a small person's size.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ZoomOptions {
    /// Shrink a small person's box (on by default).
    pub enabled: bool,
    /// The hull volume of an adult of the training bodies' median size, m^3 (voxels at
    /// occupancy 0.5 or more on the 32^3 box). 0.058: the median over the validation
    /// split's 300 frames (ring8, realistic faults).
    pub adult_volume: f64,
    /// Shrink only when the size factor is below this: an adult's hull varies by about
    /// a fifth in volume (a few percent in the factor), and they keep their box.
    pub below: f64,
    /// The smallest factor (a box of `min_scale` times the model's edge).
    pub min_scale: f64,
}

impl Default for ZoomOptions {
    fn default() -> Self {
        ZoomOptions {
            enabled: true,
            adult_volume: 0.058,
            below: 0.87,
            min_scale: 0.55,
        }
    }
}

/// Occupancy at or above this counts as hull (as the subject search counts it).
const OCCUPIED: f32 = 0.5;
/// Free space kept above and below the hull's vertical extent, metres (two voxels of
/// the 2.2 m box).
const EXTENT_MARGIN: f64 = 0.14;

/// What a person's size is judged by: their hull's volume, and how far it reaches above
/// or below the box centre along the up axis.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HullSize {
    /// Cubic metres.
    pub volume: f64,
    /// Metres from the box centre to the hull's farther end, up or down.
    pub reach: f64,
}

impl HullSize {
    /// A found person's: their own component of the hull, so a neighbour in the same box
    /// does not count (the box centre is the middle of the component's height).
    pub fn of_subject(s: &Subject) -> HullSize {
        HullSize {
            volume: s.volume,
            reach: 0.5 * s.height,
        }
    }

    /// Of a box's whole input (`res`^3 occupancy, `[k][j][i]`, voxel edge `voxel`
    /// metres), for a box the caller placed: whatever else is in the box counts too, which
    /// can only keep it larger. None when nothing in it is clearly occupied.
    pub fn of_input(input: &[f32], res: usize, voxel: f64) -> Option<HullSize> {
        if res == 0 || input.len() != res * res * res {
            return None;
        }
        let h = res as f64 * 0.5;
        let (mut count, mut reach) = (0usize, None::<f64>);
        for (n, _) in input.iter().enumerate().filter(|(_, &v)| v >= OCCUPIED) {
            count += 1;
            // Voxel k spans [k, k + 1] from the box's floor; the centre is at h.
            let k = (n / (res * res)) as f64;
            let far = (k - h).abs().max((k + 1.0 - h).abs());
            reach = Some(reach.map_or(far, |r| r.max(far)));
        }
        reach.map(|r| HullSize {
            volume: count as f64 * voxel.powi(3),
            reach: r * voxel,
        })
    }
}

impl ZoomOptions {
    /// Refuses settings that cannot describe a box.
    pub fn check(&self) -> Result<()> {
        let ok = |v: f64, lo: f64, hi: f64| v.is_finite() && v > lo && v <= hi;
        if !ok(self.adult_volume, 0.0, f64::MAX) {
            return Err(Error::arg(
                "zoom.adult_volume",
                format!("{}; expected m^3 > 0", self.adult_volume),
            ));
        }
        if !ok(self.min_scale, 0.0, 1.0) {
            return Err(Error::arg(
                "zoom.min_scale",
                format!("{}; expected a factor in (0, 1]", self.min_scale),
            ));
        }
        if !ok(self.below, 0.0, 1.0) {
            return Err(Error::arg(
                "zoom.below",
                format!("{}; expected a factor in (0, 1]", self.below),
            ));
        }
        Ok(())
    }

    /// The box factor for a person of `size` in a box of `edge` metres: 1 unless the
    /// hull is small, else the cube root of its volume against an adult's, at least
    /// `min_scale` and at least what the hull's height around the box centre needs.
    pub fn factor(&self, size: &HullSize, edge: f64) -> f64 {
        if !self.enabled || edge.is_nan() || edge <= 0.0 {
            return 1.0;
        }
        let by_volume = (size.volume / self.adult_volume).cbrt();
        // NaN (a NaN volume) keeps the box too.
        if by_volume.is_nan() || by_volume >= self.below {
            return 1.0;
        }
        let by_extent = (size.reach + EXTENT_MARGIN) / (0.5 * edge);
        by_volume.max(by_extent).max(self.min_scale).min(1.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const RES: usize = 32;
    const EDGE: f64 = 2.2;
    const VOXEL: f64 = EDGE / RES as f64;

    /// A solid box of voxels `lo..hi` on each axis, occupancy 1.
    fn cube(lo: usize, hi: usize) -> Vec<f32> {
        let mut v = vec![0.0f32; RES * RES * RES];
        for k in lo..hi {
            for j in lo..hi {
                for i in lo..hi {
                    v[(k * RES + j) * RES + i] = 1.0;
                }
            }
        }
        v
    }

    #[test]
    fn an_adults_hull_keeps_its_box() {
        let o = ZoomOptions::default();
        let adult = HullSize {
            volume: o.adult_volume,
            reach: 0.9,
        };
        assert_eq!(o.factor(&adult, EDGE), 1.0);
        // Crouching or lying changes the reach, not the volume: still the model's box.
        let lying = HullSize {
            reach: 0.2,
            ..adult
        };
        assert_eq!(o.factor(&lying, EDGE), 1.0);
        // An adult's hull 20 % smaller in volume (a few percent in size) keeps it too.
        let lean = HullSize {
            volume: 0.8 * o.adult_volume,
            ..adult
        };
        assert_eq!(o.factor(&lean, EDGE), 1.0);
    }

    #[test]
    fn a_small_hull_is_boxed_by_the_cube_root_of_its_volume() {
        let o = ZoomOptions::default();
        let child = HullSize {
            volume: 0.021,
            reach: 0.3,
        };
        let want = (0.021f64 / o.adult_volume).cbrt();
        assert!(want < o.below && want > o.min_scale, "{want}");
        assert!((o.factor(&child, EDGE) - want).abs() < 1e-12);
    }

    #[test]
    fn the_box_never_cuts_the_hulls_height() {
        let o = ZoomOptions::default();
        // Little volume, but reaching 0.8 m from the centre (a raised arm seen clearly).
        let tall = HullSize {
            volume: 0.01,
            reach: 0.8,
        };
        let got = o.factor(&tall, EDGE);
        assert!((got - (0.8 + EXTENT_MARGIN) / 1.1).abs() < 1e-12, "{got}");
        // Never below min_scale, never above 1, and 1 when off.
        let tiny = HullSize {
            volume: 1e-4,
            reach: 0.05,
        };
        assert_eq!(o.factor(&tiny, EDGE), o.min_scale);
        let reaching = HullSize {
            volume: 1e-4,
            reach: 1.5,
        };
        assert_eq!(o.factor(&reaching, EDGE), 1.0);
        let off = ZoomOptions {
            enabled: false,
            ..o
        };
        assert_eq!(off.factor(&tiny, EDGE), 1.0);
    }

    #[test]
    fn the_input_measures_its_clear_voxels_and_their_height() {
        // A 4-voxel cube at the centre (voxels 14..18): 64 voxels, reaching 2 voxels up
        // and down from the centre.
        let size = HullSize::of_input(&cube(14, 18), RES, VOXEL).unwrap();
        assert!((size.volume - 64.0 * VOXEL.powi(3)).abs() < 1e-12);
        assert!((size.reach - 2.0 * VOXEL).abs() < 1e-12);
        // An upright rod from voxel 3 to 28: its far end is 13 voxels from the centre.
        let mut rod = vec![0.0f32; RES * RES * RES];
        for k in 3..29 {
            rod[(k * RES + 16) * RES + 16] = 1.0;
        }
        let size = HullSize::of_input(&rod, RES, VOXEL).unwrap();
        assert!((size.reach - 13.0 * VOXEL).abs() < 1e-12);
        // Lying along x it reaches one voxel: height is what a box could cut.
        let mut lying = vec![0.0f32; RES * RES * RES];
        for i in 3..29 {
            lying[(16 * RES + 16) * RES + i] = 1.0;
        }
        let size = HullSize::of_input(&lying, RES, VOXEL).unwrap();
        assert!((size.reach - VOXEL).abs() < 1e-12);
        // Nothing clearly occupied, or no input of this grid: nothing to measure.
        let mut faint = vec![0.0f32; RES * RES * RES];
        faint[..10].iter_mut().for_each(|x| *x = 0.4);
        assert_eq!(HullSize::of_input(&faint, RES, VOXEL), None);
        assert_eq!(HullSize::of_input(&[1.0; 7], RES, VOXEL), None);
    }

    #[test]
    fn bad_settings_are_refused() {
        for bad in [
            ZoomOptions {
                adult_volume: 0.0,
                ..Default::default()
            },
            ZoomOptions {
                min_scale: 1.5,
                ..Default::default()
            },
            ZoomOptions {
                below: f64::NAN,
                ..Default::default()
            },
        ] {
            assert!(bad.check().is_err(), "{bad:?}");
        }
        assert!(ZoomOptions::default().check().is_ok());
    }
}
