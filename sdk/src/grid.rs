//! A subject-centred voxel grid: a cube of edge `edge` metres around `center`, `res`
//! voxels a side, in a frame whose z is the rig's up. Voxel `(i, j, k)` (x, y, z
//! indices) has its centre at `center + R * ((i, j, k) + 0.5 - res/2) * voxel`, where
//! `R` is the grid-to-world rotation. Volumes are stored `[k][j][i]` (z slowest, x
//! fastest), which is numpy's and ONNX's `(D, H, W)` order.

use nalgebra::{Matrix4, Point3, Rotation3, Vector3};
use ndarray::Array3;

use crate::error::{Error, Result};
use crate::rig::Rig;

/// Smallest grid edge accepted, metres (1 mm: no body part is smaller).
pub const MIN_EDGE_M: f64 = 1e-3;
/// Largest grid edge accepted, metres.
pub const MAX_EDGE_M: f64 = 1000.0;

/// Largest resolution accepted (1024^3 f32 is already 4 GiB).
pub const MAX_RES: usize = 1024;

/// Geometry of a cubic voxel grid in the world.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Grid {
    center: Point3<f64>,
    edge: f64,
    res: usize,
    rotation: Rotation3<f64>,
}

impl Grid {
    /// A grid of `res`^3 voxels over a cube of `edge` metres centred at `center`, with
    /// grid-to-world rotation `rotation`.
    pub fn new(
        center: Point3<f64>,
        edge: f64,
        res: usize,
        rotation: Rotation3<f64>,
    ) -> Result<Grid> {
        let far = crate::camera::MAX_COORDINATE_M;
        if !center
            .coords
            .iter()
            .all(|v| v.is_finite() && v.abs() <= far)
        {
            return Err(Error::InvalidGrid(format!(
                "centre {:?}; expected a finite point in metres within {far} m of the origin",
                center.coords.as_slice()
            )));
        }
        if !(edge.is_finite() && (MIN_EDGE_M..=MAX_EDGE_M).contains(&edge)) {
            return Err(Error::InvalidGrid(format!(
                "edge {edge} m; expected {MIN_EDGE_M} to {MAX_EDGE_M} metres"
            )));
        }
        if res == 0 || res > MAX_RES {
            return Err(Error::InvalidGrid(format!(
                "resolution {res}; expected 1..={MAX_RES} voxels a side"
            )));
        }
        Ok(Grid {
            center,
            edge,
            res,
            rotation,
        })
    }

    /// A grid aligned with `rig`'s up axis.
    pub fn for_rig(rig: &Rig, center: Point3<f64>, edge: f64, res: usize) -> Result<Grid> {
        Grid::new(center, edge, res, rig.grid_rotation())
    }

    /// Centre of the cube, world metres.
    pub fn center(&self) -> Point3<f64> {
        self.center
    }
    /// Edge length, metres.
    pub fn edge(&self) -> f64 {
        self.edge
    }
    /// Voxels a side.
    pub fn res(&self) -> usize {
        self.res
    }
    /// Grid-to-world rotation.
    pub fn rotation(&self) -> &Rotation3<f64> {
        &self.rotation
    }
    /// Voxel edge length, metres.
    pub fn voxel_size(&self) -> f64 {
        self.edge / self.res as f64
    }
    /// Number of voxels.
    pub fn len(&self) -> usize {
        self.res * self.res * self.res
    }
    /// Always false (res >= 1).
    pub fn is_empty(&self) -> bool {
        false
    }

    /// The same box at another resolution (the up-scaled output of a network).
    pub fn with_res(&self, res: usize) -> Result<Grid> {
        Grid::new(self.center, self.edge, res, self.rotation)
    }

    /// The same box, centre and resolution with another edge (metres).
    pub fn with_edge(&self, edge: f64) -> Result<Grid> {
        Grid::new(self.center, edge, self.res, self.rotation)
    }

    /// The same grid moved to another centre.
    pub fn with_center(&self, center: Point3<f64>) -> Result<Grid> {
        Grid::new(center, self.edge, self.res, self.rotation)
    }

    /// World position of voxel (i, j, k)'s centre.
    pub fn voxel_center(&self, i: usize, j: usize, k: usize) -> Point3<f64> {
        self.grid_to_world(&self.index_to_local(i as f64, j as f64, k as f64))
    }

    /// Metric position in the grid frame (origin at the centre, z up) of continuous
    /// voxel coordinates (voxel centres at integers).
    pub fn index_to_local(&self, i: f64, j: f64, k: f64) -> Point3<f64> {
        let v = self.voxel_size();
        let h = self.res as f64 * 0.5;
        Point3::new((i + 0.5 - h) * v, (j + 0.5 - h) * v, (k + 0.5 - h) * v)
    }

    /// Continuous voxel coordinates of a grid-frame position.
    pub fn local_to_index(&self, p: &Point3<f64>) -> Vector3<f64> {
        let v = self.voxel_size();
        let h = self.res as f64 * 0.5;
        p.coords.map(|c| c / v + h - 0.5)
    }

    /// Grid frame (metres, origin at the centre, z up) to world.
    pub fn grid_to_world(&self, p: &Point3<f64>) -> Point3<f64> {
        self.center + self.rotation * p.coords
    }

    /// World to grid frame.
    pub fn world_to_grid(&self, p: &Point3<f64>) -> Point3<f64> {
        Point3::from(self.rotation.inverse() * (p - self.center))
    }

    /// The 4x4 affine map from homogeneous voxel indices `(i, j, k, 1)` to world
    /// metres: what a renderer or mesher needs to place a volume.
    pub fn index_to_world_matrix(&self) -> Matrix4<f64> {
        let v = self.voxel_size();
        let h = self.res as f64 * 0.5;
        let r = self.rotation.matrix() * v;
        let origin = self.center + self.rotation * Vector3::repeat((0.5 - h) * v);
        let mut m = Matrix4::identity();
        m.fixed_view_mut::<3, 3>(0, 0).copy_from(&r);
        m.fixed_view_mut::<3, 1>(0, 3).copy_from(&origin.coords);
        m
    }

    /// True when the world point lies inside the cube.
    pub fn contains(&self, p: &Point3<f64>) -> bool {
        let l = self.world_to_grid(p);
        l.coords.iter().all(|c| c.abs() <= self.edge * 0.5)
    }
}

/// A grid with one f32 per voxel, `[k][j][i]`.
#[derive(Clone, Debug, PartialEq)]
pub struct Volume {
    /// Where the volume lies.
    pub grid: Grid,
    /// Values, shape `(res, res, res)`, z slowest.
    pub data: Array3<f32>,
}

impl Volume {
    /// An all-zero volume on `grid`.
    pub fn zeros(grid: Grid) -> Volume {
        let n = grid.res();
        Volume {
            grid,
            data: Array3::zeros((n, n, n)),
        }
    }

    /// Wrap existing data; its shape must be `(res, res, res)`.
    pub fn from_data(grid: Grid, data: Array3<f32>) -> Result<Volume> {
        let n = grid.res();
        if data.dim() != (n, n, n) {
            return Err(Error::InvalidGrid(format!(
                "data of shape {:?}; expected ({n}, {n}, {n}) for the grid",
                data.dim()
            )));
        }
        Ok(Volume { grid, data })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rig::{grid_rotation_for, Axis};

    #[test]
    fn voxel_centres_and_matrix_agree() {
        let g = Grid::new(
            Point3::new(1.0, 2.0, 3.0),
            2.0,
            32,
            grid_rotation_for(Axis::NegY),
        )
        .unwrap();
        let m = g.index_to_world_matrix();
        for (i, j, k) in [(0, 0, 0), (31, 0, 5), (7, 19, 31)] {
            let a = g.voxel_center(i, j, k);
            let b = m * nalgebra::Vector4::new(i as f64, j as f64, k as f64, 1.0);
            assert!((a.coords - b.xyz()).norm() < 1e-12);
            let back = g.local_to_index(&g.world_to_grid(&a));
            assert!((back - Vector3::new(i as f64, j as f64, k as f64)).norm() < 1e-9);
        }
        // First and last voxel centres sit half a voxel inside the cube.
        let first = g.world_to_grid(&g.voxel_center(0, 0, 0));
        assert!((first.x + 1.0 - 1.0 / 32.0).abs() < 1e-12);
        // Grid z is the world's up (-y here).
        let up = g.voxel_center(0, 0, 1) - g.voxel_center(0, 0, 0);
        assert!((up.normalize() - Vector3::new(0.0, -1.0, 0.0)).norm() < 1e-12);
    }

    #[test]
    fn bad_grids() {
        let r = Rotation3::identity();
        let e = Grid::new(Point3::origin(), 0.0, 32, r).unwrap_err();
        assert!(e.to_string().contains("edge 0 m"), "{e}");
        let e = Grid::new(Point3::origin(), 2.0, 0, r).unwrap_err();
        assert!(e.to_string().contains("resolution 0"), "{e}");
        let e = Grid::new(Point3::new(f64::NAN, 0.0, 0.0), 2.0, 8, r).unwrap_err();
        assert!(matches!(e, Error::InvalidGrid(_)));
        let g = Grid::new(Point3::origin(), 2.0, 4, r).unwrap();
        let e = Volume::from_data(g, Array3::zeros((4, 4, 3))).unwrap_err();
        assert!(e.to_string().contains("expected (4, 4, 4)"), "{e}");
    }
}
