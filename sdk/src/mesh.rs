//! A volume as a triangle mesh: marching cubes (the `mcubes` crate) at an occupancy level,
//! welded into an indexed, closed surface in world metres, written as binary PLY.
//!
//! The volume is padded with one empty voxel on every side before meshing, so a body that
//! touches the box still gives a closed (watertight) surface.

use std::collections::HashMap;
use std::io::Write;
use std::path::Path;

use nalgebra::{Matrix4, Point3, Vector3};

use crate::error::{Error, Result};

/// An indexed triangle mesh, world metres; triangles wind counter-clockwise seen from
/// outside (normals point out of the body).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Mesh {
    /// Vertex positions.
    pub vertices: Vec<[f32; 3]>,
    /// Unit outward normals, one per vertex (from the occupancy gradient).
    pub normals: Vec<[f32; 3]>,
    /// Vertex indices, three per triangle.
    pub triangles: Vec<[u32; 3]>,
}

/// Mesh the level `iso` of a cubic volume of `res`^3 values (x fastest, then y, then z,
/// as [`crate::Person::volume`]) placed in the world by `index_to_world` (homogeneous voxel
/// indices to metres, as [`crate::Grid::index_to_world_matrix`]).
pub fn marching_cubes(
    volume: &[f32],
    res: usize,
    index_to_world: &Matrix4<f64>,
    iso: f32,
) -> Result<Mesh> {
    if !(2..=1024).contains(&res) {
        return Err(Error::InvalidArgument {
            name: "res",
            problem: format!("{res}; expected 2 to 1024 voxels a side"),
        });
    }
    if volume.len() != res * res * res {
        return Err(Error::InvalidArgument {
            name: "volume",
            problem: format!(
                "{} values; expected {res}^3 = {}",
                volume.len(),
                res * res * res
            ),
        });
    }
    if !(iso.is_finite() && iso > 0.0 && iso < 1.0) {
        return Err(Error::InvalidArgument {
            name: "iso",
            problem: format!("{iso}; expected an occupancy level strictly between 0 and 1"),
        });
    }
    if let Some(i) = volume.iter().position(|v| !v.is_finite()) {
        return Err(Error::InvalidArgument {
            name: "volume",
            problem: format!("value {i} is {}; expected finite occupancies", volume[i]),
        });
    }
    if !index_to_world.iter().all(|v| v.is_finite()) {
        return Err(Error::InvalidArgument {
            name: "index_to_world",
            problem: "non-finite entries; expected an affine voxel-to-world map".into(),
        });
    }
    let lin = index_to_world.fixed_view::<3, 3>(0, 0).into_owned();
    let Some(normal_map) = lin.try_inverse().map(|m| m.transpose()) else {
        return Err(Error::InvalidArgument {
            name: "index_to_world",
            problem: "singular linear part; expected an invertible voxel-to-world map".into(),
        });
    };
    // mcubes wants the levels as "inside below iso": negate occupancy.
    let p = res + 2;
    let mut padded = vec![0.0f32; p * p * p];
    for k in 0..res {
        for j in 0..res {
            let src = &volume[(k * res + j) * res..(k * res + j + 1) * res];
            let dst = ((k + 1) * p + j + 1) * p + 1;
            padded[dst..dst + res].copy_from_slice(src);
        }
    }
    let mc = mcubes::MarchingCubes::new(
        (p, p, p),
        (1.0, 1.0, 1.0),
        (1.0, 1.0, 1.0),
        lin_alg::f32::Vec3::new(-1.0, -1.0, -1.0),
        padded,
        iso,
    )
    .map_err(|e| Error::InvalidArgument {
        name: "volume",
        problem: e.to_string(),
    })?;
    let soup = mc.generate(mcubes::MeshSide::OutsideOnly);

    // Weld: the same edge crossing is computed by up to four cubes; key it by position
    // quantised far below a voxel.
    let mut mesh = Mesh::default();
    let mut index: HashMap<[i64; 3], u32> = HashMap::new();
    let mut normal_sum: Vec<Vector3<f64>> = Vec::new();
    let q = |x: f32| (f64::from(x) * 1e5).round() as i64;
    for tri in soup.indices.chunks_exact(3) {
        let mut t = [0u32; 3];
        for (slot, &vi) in t.iter_mut().zip(tri) {
            let v = &soup.vertices[vi];
            let key = [q(v.posit.x), q(v.posit.y), q(v.posit.z)];
            let id = *index.entry(key).or_insert_with(|| {
                let w = index_to_world.transform_point(&Point3::new(
                    f64::from(v.posit.x),
                    f64::from(v.posit.y),
                    f64::from(v.posit.z),
                ));
                mesh.vertices.push([w.x as f32, w.y as f32, w.z as f32]);
                normal_sum.push(Vector3::zeros());
                (mesh.vertices.len() - 1) as u32
            });
            let n = Vector3::new(
                f64::from(v.normal.x),
                f64::from(v.normal.y),
                f64::from(v.normal.z),
            );
            if n.iter().all(|c| c.is_finite()) {
                normal_sum[id as usize] += normal_map * n;
            }
            *slot = id;
        }
        // Cells whose crossing collapses onto a corner give degenerate triangles.
        if t[0] != t[1] && t[1] != t[2] && t[0] != t[2] {
            mesh.triangles.push(t);
        }
    }
    // Orient outward whatever the crate's convention and the map's handedness.
    if mesh.signed_volume() < 0.0 {
        for t in &mut mesh.triangles {
            t.swap(0, 1);
        }
    }
    mesh.normals = normal_sum
        .iter()
        .map(|n| {
            let n = n.try_normalize(1e-12).unwrap_or_else(Vector3::z);
            [n.x as f32, n.y as f32, n.z as f32]
        })
        .collect();
    Ok(mesh)
}

impl Mesh {
    /// Enclosed volume in cubic metres, signed: positive when the triangles face outward.
    pub fn signed_volume(&self) -> f64 {
        let p = |i: u32| {
            let v = self.vertices[i as usize];
            Vector3::new(f64::from(v[0]), f64::from(v[1]), f64::from(v[2]))
        };
        self.triangles
            .iter()
            .map(|t| p(t[0]).dot(&p(t[1]).cross(&p(t[2]))) / 6.0)
            .sum()
    }

    /// Binary little-endian PLY: `x y z nx ny nz` floats per vertex, `vertex_indices` per
    /// face. Every mesh viewer (MeshLab, Blender, Open3D) reads it.
    pub fn write_ply<W: Write>(&self, mut w: W) -> std::io::Result<()> {
        write!(
            w,
            "ply\nformat binary_little_endian 1.0\ncomment pvhpose {} volume, metres\n\
             element vertex {}\nproperty float x\nproperty float y\nproperty float z\n\
             property float nx\nproperty float ny\nproperty float nz\n\
             element face {}\nproperty list uchar uint vertex_indices\nend_header\n",
            crate::VERSION,
            self.vertices.len(),
            self.triangles.len()
        )?;
        let mut buf = Vec::with_capacity(self.vertices.len() * 24 + self.triangles.len() * 13);
        for (v, n) in self.vertices.iter().zip(&self.normals) {
            for c in v.iter().chain(n) {
                buf.extend_from_slice(&c.to_le_bytes());
            }
        }
        for t in &self.triangles {
            buf.push(3);
            for i in t {
                buf.extend_from_slice(&i.to_le_bytes());
            }
        }
        w.write_all(&buf)?;
        w.flush()
    }

    /// A mesh from the binary PLY [`Mesh::write_ply`] writes (what `pvhpose run` and the C
    /// ABI save), for tools that read results back (`pvhpose view`). Other PLY layouts
    /// are refused with what was expected.
    pub fn read_ply(path: &Path) -> Result<Mesh> {
        let bytes = crate::files::read(path, crate::files::Limit::Results)?;
        Mesh::parse_ply(&bytes).map_err(|e| {
            Error::io(
                path,
                std::io::Error::new(std::io::ErrorKind::InvalidData, e),
            )
        })
    }

    /// [`Mesh::read_ply`] on bytes; the error says what was wrong.
    pub fn parse_ply(bytes: &[u8]) -> std::result::Result<Mesh, String> {
        const END: &[u8] = b"end_header\n";
        let end = bytes
            .windows(END.len())
            .take(4096)
            .position(|w| w == END)
            .ok_or("no `end_header` line in the first 4 KB; expected a PLY file")?;
        let header = std::str::from_utf8(&bytes[..end]).map_err(|_| "a header that is not text")?;
        let mut lines = header.lines().filter(|l| !l.starts_with("comment"));
        let want_line = |got: Option<&str>, want: &str| match got {
            Some(g) if g.trim() == want => Ok(()),
            g => Err(format!(
                "header line `{}`; expected `{want}` (pvhpose's binary PLY)",
                g.unwrap_or("")
            )),
        };
        want_line(lines.next(), "ply")?;
        want_line(lines.next(), "format binary_little_endian 1.0")?;
        let count = |got: Option<&str>, element: &str| -> std::result::Result<usize, String> {
            let g = got.unwrap_or("");
            g.strip_prefix(&format!("element {element} "))
                .and_then(|n| n.trim().parse().ok())
                .ok_or(format!("header line `{g}`; expected `element {element} N`"))
        };
        let nv = count(lines.next(), "vertex")?;
        for p in ["x", "y", "z", "nx", "ny", "nz"] {
            want_line(lines.next(), &format!("property float {p}"))?;
        }
        let nf = count(lines.next(), "face")?;
        want_line(lines.next(), "property list uchar uint vertex_indices")?;
        let body = &bytes[end + END.len()..];
        let need = nv
            .checked_mul(24)
            .and_then(|v| nf.checked_mul(13).and_then(|f| v.checked_add(f)))
            .ok_or("element counts that overflow")?;
        if body.len() != need {
            return Err(format!(
                "{} bytes of data; expected {need} for {nv} vertices and {nf} triangles",
                body.len()
            ));
        }
        let f32_at =
            |o: usize| f32::from_le_bytes([body[o], body[o + 1], body[o + 2], body[o + 3]]);
        let mut m = Mesh {
            vertices: Vec::with_capacity(nv),
            normals: Vec::with_capacity(nv),
            triangles: Vec::with_capacity(nf),
        };
        for v in 0..nv {
            let o = v * 24;
            m.vertices.push([f32_at(o), f32_at(o + 4), f32_at(o + 8)]);
            m.normals
                .push([f32_at(o + 12), f32_at(o + 16), f32_at(o + 20)]);
        }
        let base = nv * 24;
        for t in 0..nf {
            let o = base + t * 13;
            if body[o] != 3 {
                return Err(format!("face {t} has {} vertices; expected 3", body[o]));
            }
            let idx = |k: usize| {
                let i = o + 1 + 4 * k;
                u32::from_le_bytes([body[i], body[i + 1], body[i + 2], body[i + 3]])
            };
            let tri = [idx(0), idx(1), idx(2)];
            if tri.iter().any(|&i| i as usize >= nv) {
                return Err(format!("face {t} names a vertex past the {nv} there are"));
            }
            m.triangles.push(tri);
        }
        if m.vertices.iter().flatten().any(|c| !c.is_finite()) {
            return Err("a vertex that is not finite".into());
        }
        Ok(m)
    }

    /// [`Mesh::write_ply`] to a file, written whole or not at all ([`crate::files::write_with`]:
    /// never through a link, never over a device or a folder).
    pub fn save_ply(&self, path: &Path) -> Result<()> {
        crate::files::write_with(path, |w| self.write_ply(w))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::collections::HashMap;

    /// Occupancy of a ball of radius `r` voxels centred at `c`, soft over one voxel.
    fn ball(res: usize, c: [f64; 3], r: f64) -> Vec<f32> {
        let mut v = vec![0.0; res * res * res];
        for k in 0..res {
            for j in 0..res {
                for i in 0..res {
                    let d = ((i as f64 - c[0]).powi(2)
                        + (j as f64 - c[1]).powi(2)
                        + (k as f64 - c[2]).powi(2))
                    .sqrt();
                    v[(k * res + j) * res + i] = (0.5 - (d - r)).clamp(0.0, 1.0) as f32;
                }
            }
        }
        v
    }

    fn scaled(s: f64, t: [f64; 3]) -> Matrix4<f64> {
        let mut m = Matrix4::identity() * s;
        m[(3, 3)] = 1.0;
        m[(0, 3)] = t[0];
        m[(1, 3)] = t[1];
        m[(2, 3)] = t[2];
        m
    }

    #[test]
    fn a_ball_is_closed_outward_and_of_the_right_size() {
        let (res, r, s) = (32, 10.0, 0.02);
        let m = marching_cubes(
            &ball(res, [15.5, 15.5, 15.5], r),
            res,
            &scaled(s, [1.0, 2.0, 3.0]),
            0.5,
        )
        .unwrap();
        // Every edge shared by exactly two triangles, once in each direction: closed and
        // consistently oriented.
        let mut edges: HashMap<(u32, u32), i32> = HashMap::new();
        for t in &m.triangles {
            for e in 0..3 {
                *edges.entry((t[e], t[(e + 1) % 3])).or_default() += 1;
            }
        }
        for (&(a, b), &n) in &edges {
            assert_eq!(n, 1, "edge {a}-{b} used {n} times in one direction");
            assert_eq!(edges.get(&(b, a)), Some(&1), "edge {a}-{b} has no twin");
        }
        let rm = r * s;
        let want = 4.0 / 3.0 * std::f64::consts::PI * rm.powi(3);
        let got = m.signed_volume();
        assert!((got / want - 1.0).abs() < 0.03, "volume {got} vs {want}");
        // Vertices on the sphere, normals radial.
        let c = [1.0 + 15.5 * s, 2.0 + 15.5 * s, 3.0 + 15.5 * s];
        for (v, n) in m.vertices.iter().zip(&m.normals) {
            let d: Vec<f64> = (0..3).map(|a| f64::from(v[a]) - c[a]).collect();
            let len = d.iter().map(|x| x * x).sum::<f64>().sqrt();
            assert!(
                (len - rm).abs() < 0.3 * s,
                "vertex {v:?} at {len} m, want {rm}"
            );
            let dot: f64 = (0..3).map(|a| d[a] / len * f64::from(n[a])).sum();
            assert!(dot > 0.95, "normal {n:?} at {v:?} is not radial");
        }
    }

    #[test]
    fn a_body_touching_the_box_still_gives_a_closed_surface() {
        let res = 8;
        let full = vec![1.0f32; res * res * res];
        let m = marching_cubes(&full, res, &scaled(0.1, [0.0; 3]), 0.5).unwrap();
        // The padded cube's surface lies half a voxel outside the outer voxel centres.
        let want = (res as f64 * 0.1).powi(3);
        assert!(
            (m.signed_volume() / want - 1.0).abs() < 0.2,
            "{}",
            m.signed_volume()
        );
        assert!(m
            .vertices
            .iter()
            .flatten()
            .all(|&c| (-0.06..=0.76).contains(&c)));
    }

    #[test]
    fn ply_header_and_sizes() {
        let res = 16;
        let m = marching_cubes(
            &ball(res, [7.5, 7.5, 7.5], 5.0),
            res,
            &scaled(0.05, [0.0; 3]),
            0.5,
        )
        .unwrap();
        let mut bytes = Vec::new();
        m.write_ply(&mut bytes).unwrap();
        let end = b"end_header\n";
        let at = bytes.windows(end.len()).position(|w| w == end).unwrap() + end.len();
        let header = std::str::from_utf8(&bytes[..at]).unwrap();
        assert!(header.contains(&format!("element vertex {}\n", m.vertices.len())));
        assert!(header.contains(&format!("element face {}\n", m.triangles.len())));
        assert_eq!(
            bytes.len() - at,
            m.vertices.len() * 24 + m.triangles.len() * 13
        );
        // The first vertex reads back.
        let x = f32::from_le_bytes(bytes[at..at + 4].try_into().unwrap());
        assert_eq!(x, m.vertices[0][0]);
        // And the whole mesh reads back exactly.
        assert_eq!(Mesh::parse_ply(&bytes).unwrap(), m);
    }

    #[test]
    fn broken_ply_is_refused_with_what_was_expected() {
        let res = 8;
        let m =
            marching_cubes(&ball(res, [3.5; 3], 2.0), res, &scaled(0.1, [0.0; 3]), 0.5).unwrap();
        let mut good = Vec::new();
        m.write_ply(&mut good).unwrap();
        let e = Mesh::parse_ply(&good[..good.len() - 1]).unwrap_err();
        assert!(e.contains("bytes of data; expected"), "{e}");
        let ascii = String::from_utf8_lossy(&good).replace("binary_little_endian", "ascii");
        let e = Mesh::parse_ply(ascii.as_bytes()).unwrap_err();
        assert!(
            e.contains("expected `format binary_little_endian 1.0`"),
            "{e}"
        );
        assert!(Mesh::parse_ply(b"not a mesh")
            .unwrap_err()
            .contains("end_header"));
        // A face naming a vertex that is not there.
        let mut bad = good.clone();
        let at = bad.len() - 4;
        bad[at..].copy_from_slice(&u32::MAX.to_le_bytes());
        assert!(Mesh::parse_ply(&bad).unwrap_err().contains("past the"));
    }

    #[test]
    fn bad_arguments_are_refused() {
        let m = scaled(1.0, [0.0; 3]);
        assert!(marching_cubes(&[0.0; 7], 2, &m, 0.5).is_err());
        assert!(marching_cubes(&[0.0; 8], 1, &m, 0.5).is_err());
        assert!(marching_cubes(&[0.0; 8], 2, &m, 1.0).is_err());
        assert!(marching_cubes(&[0.0; 8], 2, &m, f32::NAN).is_err());
        assert!(marching_cubes(&[f32::NAN; 8], 2, &m, 0.5).is_err());
        assert!(marching_cubes(&[0.0; 8], 2, &Matrix4::zeros(), 0.5).is_err());
        // Empty volume: empty mesh, not an error.
        assert!(marching_cubes(&[0.0; 8], 2, &m, 0.5)
            .unwrap()
            .triangles
            .is_empty());
    }
}
