//! A lying or bent-over person, read a second time turned upright.
//!
//! The networks learnt mostly from people standing up. On the validation split's augmented
//! poses (bodies pitched or rolled by up to 90 degrees), x1 errs by 58 mm where the trunk is
//! within 15 degrees of upright, and by 204-293 mm where it tilts 60 degrees or more. Yet the
//! network still reads the trunk's direction to within 13 degrees there. So when the first
//! reading's trunk (pelvis to neck) tilts from the box's z by more than
//! [`UprightOptions::min_tilt_deg`], the engine builds the PVH again on the same box turned
//! so that its z lies along that trunk. It then runs the network once more and keeps that
//! pose. The PVH is made from the views on any grid, so the turned box is exact: nothing is
//! resampled.
//!
//! The first reading's trunk is off by 13-19 degrees on lying people, so the turned box is
//! off by as much. The pose read on it is nearer the truth, and so is its trunk: the engine
//! turns the box again along that one ([`UprightOptions::turns`]), from the rig-aligned box
//! each time.
//!
//! Only the pose is read again. The volume stays the first reading's, on the box aligned
//! with the rig's up axis, which is where every volume consumer expects it. People who stand
//! cost nothing extra: there is no second pass for them.
//!
//! The LSTM learnt from people standing too. On the box's own axes it made tilted frames
//! worse (validation's augmented poses at x1: 91.4 mm raw, 106.6 smoothed). So the engine
//! feeds it a track whose newest pose tilts past the same threshold on the box turned
//! upright along that pose's trunk: 89.1 mm smoothed there (a threshold of 35 degrees, one
//! turn), and the plain adults' 46.8 mm is unchanged.

use nalgebra::{Rotation3, Unit, Vector3};

use crate::error::{Error, Result};
use crate::grid::Grid;
use crate::skeleton::{Joint, Pose};

/// When a person is read again turned upright.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct UprightOptions {
    /// Read a tilted person again upright, and smooth their track upright (on by default).
    pub enabled: bool,
    /// A trunk tilted by more than this from the box's z (degrees) triggers the second
    /// reading, and the LSTM's turned box. Chosen on the validation split's children and
    /// large adults with augmented poses (600 frames, x1, raw): 127.5 mm with no second
    /// reading; with one turn 97.9 at 45, 91.4 at 35 and 91.3 at 25; with two turns 85.4 /
    /// 82.5 mm (raw / + LSTM) at 35 and 84.9 / 80.9 at 25. The plain adults' frames stayed
    /// at 51.2 / 46.8 mm throughout.
    pub min_tilt_deg: f64,
    /// How many times a tilted person's box is turned, each time along the trunk of the
    /// reading before (1 to [`MAX_TURNS`]); each turn is one more PVH and network pass, for
    /// tilted people only. 2 was chosen on the same validation frames (raw / + LSTM): 91.4 /
    /// 89.1 mm with one turn, 85.4 / 82.5 with two, 85.2 / 82.3 with three; the plain
    /// adults' 51.2 / 46.8 mm was the same with one or two.
    pub turns: usize,
}

/// The most turns [`UprightOptions::turns`] takes: a third turn gained 0.2 mm over a second.
pub const MAX_TURNS: usize = 4;

impl Default for UprightOptions {
    fn default() -> Self {
        UprightOptions {
            enabled: true,
            min_tilt_deg: 25.0,
            turns: 2,
        }
    }
}

impl UprightOptions {
    /// Refuses a threshold that is not an angle in [0, 180), and a number of turns outside
    /// 1 to [`MAX_TURNS`].
    pub fn check(&self) -> Result<()> {
        let t = self.min_tilt_deg;
        if !(t.is_finite() && (0.0..180.0).contains(&t)) {
            return Err(Error::arg(
                "upright.min_tilt_deg",
                format!("{t}; expected degrees in [0, 180)"),
            ));
        }
        if !(1..=MAX_TURNS).contains(&self.turns) {
            return Err(Error::arg(
                "upright.turns",
                format!("{}; expected 1 to {MAX_TURNS}", self.turns),
            ));
        }
        Ok(())
    }

    /// `grid` turned about its centre so that its z lies along the trunk of `pose`
    /// (world metres), when that trunk tilts from `grid`'s z by more than the threshold.
    /// None when off, when the trunk is within the threshold, or when the pose has no
    /// trunk to speak of (a zero-length or non-finite pelvis-to-neck vector).
    pub fn turned(&self, grid: &Grid, pose: &Pose) -> Option<Grid> {
        if !self.enabled {
            return None;
        }
        along_trunk(grid, pose, self.min_tilt_deg)
    }
}

/// `grid` turned about its centre so that its z lies along the trunk of `pose` (world
/// metres), when that trunk tilts from `grid`'s z by more than `min_tilt_deg` (0: whenever
/// it tilts at all). None for a pose with no trunk to speak of (a zero-length or
/// non-finite pelvis-to-neck vector).
pub fn along_trunk(grid: &Grid, pose: &Pose, min_tilt_deg: f64) -> Option<Grid> {
    let (p, n) = (pose[Joint::Pelvis as usize], pose[Joint::Neck as usize]);
    let world = Vector3::new(
        (n[0] - p[0]) as f64,
        (n[1] - p[1]) as f64,
        (n[2] - p[2]) as f64,
    );
    let local = grid.rotation().inverse_transform_vector(&world);
    let len = local.norm();
    if !(len.is_finite() && len > 1e-6) {
        return None;
    }
    let tilt = (local.z / len).clamp(-1.0, 1.0).acos().to_degrees();
    if tilt <= min_tilt_deg {
        return None;
    }
    // The shortest turn taking z onto the trunk; a trunk pointing straight down
    // (no unique shortest turn) turns half a revolution about x.
    let turn = Rotation3::rotation_between(&Vector3::z(), &local).unwrap_or_else(|| {
        Rotation3::from_axis_angle(&Unit::new_unchecked(Vector3::x()), std::f64::consts::PI)
    });
    Grid::new(
        grid.center(),
        grid.edge(),
        grid.res(),
        grid.rotation() * turn,
    )
    .ok()
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Point3;

    fn grid() -> Grid {
        Grid::new(
            Point3::new(0.5, -1.0, 0.9),
            2.2,
            32,
            Rotation3::from_euler_angles(0.0, 0.0, 0.3),
        )
        .unwrap()
    }

    /// A pose whose pelvis is at the origin and whose neck is at `neck`.
    fn trunk(neck: [f32; 3]) -> Pose {
        let mut p = [[0.0; 3]; crate::skeleton::NUM_JOINTS];
        p[Joint::Neck as usize] = neck;
        p
    }

    #[test]
    fn a_standing_person_is_read_once() {
        let o = UprightOptions::default();
        assert_eq!(o.turned(&grid(), &trunk([0.0, 0.0, 0.5])), None);
        // 20 degrees of lean is within the default 25.
        let lean = 20f32.to_radians();
        assert_eq!(
            o.turned(&grid(), &trunk([0.5 * lean.sin(), 0.0, 0.5 * lean.cos()])),
            None
        );
    }

    #[test]
    fn a_lying_persons_box_turns_its_z_onto_the_trunk() {
        let g = grid();
        for neck in [
            [0.6, 0.0, 0.0],
            [0.0, -0.4, 0.1],
            [0.3, 0.3, -0.2],
            [0.0, 0.0, -0.5],
        ] {
            let t = UprightOptions::default()
                .turned(&g, &trunk(neck))
                .expect("tilted beyond 25 degrees");
            let axis = t.rotation() * Vector3::z();
            let want = Vector3::new(neck[0] as f64, neck[1] as f64, neck[2] as f64).normalize();
            assert!((axis - want).norm() < 1e-9, "{neck:?}: z goes to {axis:?}");
            assert_eq!(
                (t.center(), t.edge(), t.res()),
                (g.center(), g.edge(), g.res())
            );
            assert!((t.rotation().matrix().determinant() - 1.0).abs() < 1e-12);
        }
    }

    #[test]
    fn the_threshold_is_measured_from_the_boxs_own_z() {
        // Tilted by 40 degrees from world z, but the box's z is tilted the same way.
        let a = 40f64.to_radians();
        let g = Grid::new(
            Point3::origin(),
            2.2,
            32,
            Rotation3::from_axis_angle(&Vector3::y_axis(), a),
        )
        .unwrap();
        let neck = [(0.5 * a.sin()) as f32, 0.0, (0.5 * a.cos()) as f32];
        assert_eq!(UprightOptions::default().turned(&g, &trunk(neck)), None);
        let flat = grid();
        assert!(UprightOptions::default()
            .turned(&flat, &trunk(neck))
            .is_some());
    }

    #[test]
    fn off_or_no_trunk_reads_once() {
        let off = UprightOptions {
            enabled: false,
            ..UprightOptions::default()
        };
        assert_eq!(off.turned(&grid(), &trunk([0.5, 0.0, 0.0])), None);
        let o = UprightOptions::default();
        assert_eq!(o.turned(&grid(), &trunk([0.0, 0.0, 0.0])), None);
        assert_eq!(o.turned(&grid(), &trunk([f32::NAN, 0.0, 0.0])), None);
        assert_eq!(o.turned(&grid(), &trunk([f32::INFINITY, 0.0, 1.0])), None);
    }

    #[test]
    fn bad_thresholds_and_turns_are_refused() {
        for t in [-1.0, 180.0, f64::NAN, f64::INFINITY] {
            let o = UprightOptions {
                min_tilt_deg: t,
                ..UprightOptions::default()
            };
            assert!(o.check().is_err(), "{t}");
        }
        for turns in [0, MAX_TURNS + 1] {
            let o = UprightOptions {
                turns,
                ..UprightOptions::default()
            };
            assert!(o.check().is_err(), "{turns} turns");
        }
        assert!(UprightOptions::default().check().is_ok());
    }

    #[test]
    fn a_later_turn_follows_any_tilt_from_the_rig_aligned_box() {
        // 10 degrees: no first turn at the default threshold, but a later turn (threshold
        // 0) lays z along it, measured from the box it is given.
        let g = grid();
        let a = 10f32.to_radians();
        let neck = [0.0, 0.5 * a.sin(), 0.5 * a.cos()];
        assert_eq!(UprightOptions::default().turned(&g, &trunk(neck)), None);
        let t = along_trunk(&g, &trunk(neck), 0.0).expect("any tilt turns");
        let axis = t.rotation() * Vector3::z();
        let want = Vector3::new(neck[0] as f64, neck[1] as f64, neck[2] as f64).normalize();
        assert!((axis - want).norm() < 1e-9);
        // Already along the trunk: nothing to turn.
        assert_eq!(along_trunk(&g, &trunk([0.0, 0.0, 0.5]), 0.0), None);
    }
}
