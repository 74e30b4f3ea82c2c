//! Anti-aliased coverage of closed triangle meshes: silhouettes in an image and the
//! occupied fraction of each voxel of a grid.
//!
//! Both work on a closed, consistently oriented triangle mesh (every edge shared by two
//! triangles, counter-clockwise seen from outside); self-intersections, as linear blend
//! skinning makes at bent joints, are fine (the union is taken).
//!
//! - [`coverage`]: the silhouette. Only the triangles facing the camera are drawn (a
//!   closed surface is covered by them alone), each into a 4x4 grid of samples per
//!   pixel restricted to its bounding box, one bit per sample; a pixel's value is the
//!   fraction of its 16 samples covered. Vertices snap to 1/64 pixel and edge
//!   functions are exact integers, inclusive, so neighbouring triangles leave no
//!   crack. Triangles are drawn straight in the image between their projected
//!   vertices (lens distortion is applied at the vertices only: the body's triangles
//!   span a few millimetres); a triangle with a vertex that does not project (behind
//!   the camera, or outside the lens model's valid radius) is skipped.
//! - [`occupancy`]: the volume. Per voxel column, rays along the grid's z at 2x2
//!   sub-positions cross the surface; the crossings, sorted along the ray, give the
//!   inside intervals by their winding number (a crossing of a triangle whose normal
//!   points down enters, up leaves; inside is winding > 0, so overlapping parts are a
//!   union; an exit with nothing to leave is ignored, and an entry never closed is
//!   dropped, so a hole in a mesh that is not watertight cannot flood a column). Each
//!   interval adds its exact length within each voxel along z; the 4 sub-rays are
//!   averaged. A ray through an edge or a vertex counts it once (top-left rule on
//!   exactly antisymmetric edge functions).

/// Samples per pixel side in [`coverage`] (4x4 = 16 levels of coverage, one bit each in
/// a 16-bit mask per pixel).
pub const SILHOUETTE_SAMPLES: usize = 4;

/// Sub-rays per voxel side in [`occupancy`] (2x2 per column).
pub const OCCUPANCY_RAYS: usize = 2;

/// Fixed-point steps per sample in [`coverage`]: vertices snap to 1/64 pixel.
const SUBSTEPS: i64 = 16;

/// Largest |pixel coordinate| a vertex may have in [`coverage`] (the triangles using
/// one farther out, only possible within centimetres of the camera, are skipped).
const MAX_PIXEL: f64 = 1.0e6;

/// Silhouette coverage of a mesh whose vertices are already projected to pixels.
///
/// `pixels[v]` is vertex `v`'s image position (pixel centres at integer coordinates,
/// x right, y down), or `None` where it does not project (behind the camera): the
/// triangles using it are skipped. `triangles` index `pixels` (an index out of range
/// skips the triangle). `out` (`width * height`, row-major) receives coverages in
/// [0, 1]; nothing is written when its length is wrong.
///
/// Vertices snap to 1/64 pixel and the edge functions are exact integers, stepped
/// across each triangle's bounding box of samples: shared edges leave no crack.
pub fn coverage(
    width: usize,
    height: usize,
    pixels: &[Option<[f64; 2]>],
    triangles: &[[u32; 3]],
    out: &mut [f32],
) {
    const S: usize = SILHOUETTE_SAMPLES;
    if out.len() != width * height || width == 0 || height == 0 {
        return;
    }
    let mut mask = vec![0u16; width * height];
    let (sw, sh) = ((width * S) as i64, (height * S) as i64);
    let scale = (S as i64 * SUBSTEPS) as f64;
    let half = SUBSTEPS / 2;
    // Fixed point: X = (x + 0.5) * 64, so sample `i` sits at X = 16 i + 8.
    let fixed: Vec<Option<[i64; 2]>> = pixels
        .iter()
        .map(|p| {
            p.filter(|q| q[0].abs() < MAX_PIXEL && q[1].abs() < MAX_PIXEL)
                .map(|q| {
                    [
                        ((q[0] + 0.5) * scale).round() as i64,
                        ((q[1] + 0.5) * scale).round() as i64,
                    ]
                })
        })
        .collect();
    // First sample at or after X, last sample at or before X.
    let first = |x: i64| -((half - x).div_euclid(SUBSTEPS));
    let last = |x: i64| (x - half).div_euclid(SUBSTEPS);
    for t in triangles {
        let get = |i: u32| fixed.get(i as usize).copied().flatten();
        let (Some(a), Some(b), Some(c)) = (get(t[0]), get(t[1]), get(t[2])) else {
            continue;
        };
        // Facing the camera: clockwise in the y-down image (negative signed area).
        let area = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
        if area >= 0 {
            continue;
        }
        // Counter-clockwise order (a, c, b): inside is E >= 0 for all three edges.
        let v = [a, c, b];
        let sx0 = first(a[0].min(b[0]).min(c[0])).max(0);
        let sx1 = last(a[0].max(b[0]).max(c[0])).min(sw - 1);
        let sy0 = first(a[1].min(b[1]).min(c[1])).max(0);
        let sy1 = last(a[1].max(b[1]).max(c[1])).min(sh - 1);
        if sx0 > sx1 || sy0 > sy1 {
            continue;
        }
        // E(X, Y) = (x1 - x0) (Y - y0) - (y1 - y0) (X - x0) at the first sample of the
        // first pixel column, and its steps along x and y. Whole pixel rows of 4 samples
        // are tested at once (samples of the bounding pixels outside the bounding box
        // are outside the triangle anyway).
        let (px0, px1) = (sx0 as usize / S, sx1 as usize / S);
        let (x, y) = ((px0 * S) as i64 * SUBSTEPS + half, sy0 * SUBSTEPS + half);
        let mut row = [0i64; 3];
        let mut dx = [0i64; 3];
        let mut dy = [0i64; 3];
        for e in 0..3 {
            let (p0, p1) = (v[e], v[(e + 1) % 3]);
            row[e] = (p1[0] - p0[0]) * (y - p0[1]) - (p1[1] - p0[1]) * (x - p0[0]);
            dx[e] = -(p1[1] - p0[1]) * SUBSTEPS;
            dy[e] = (p1[0] - p0[0]) * SUBSTEPS;
        }
        let step = [dx[0] * S as i64, dx[1] * S as i64, dx[2] * S as i64];
        for sy in sy0 as usize..sy1 as usize + 1 {
            let mut e = row;
            let line = &mut mask[(sy / S) * width..(sy / S + 1) * width];
            let bit_row = (sy % S) * S;
            for cell in &mut line[px0..px1 + 1] {
                let mut nibble = 0u16;
                for k in 0..S as i64 {
                    let ok = ((e[0] + k * dx[0]) | (e[1] + k * dx[1]) | (e[2] + k * dx[2])) >= 0;
                    nibble |= (ok as u16) << k;
                }
                *cell |= nibble << bit_row;
                e[0] += step[0];
                e[1] += step[1];
                e[2] += step[2];
            }
            row[0] += dy[0];
            row[1] += dy[1];
            row[2] += dy[2];
        }
    }
    let norm = 1.0 / (S * S) as f32;
    for (o, &m) in out.iter_mut().zip(&mask) {
        *o = if m == 0 {
            0.0
        } else {
            m.count_ones() as f32 * norm
        };
    }
}

/// One surface crossing of a sub-ray.
#[derive(Clone, Copy)]
struct Crossing {
    ray: u32,
    z: f64,
    /// +1 entering (normal down), -1 leaving (normal up).
    dir: i32,
}

/// Exactly antisymmetric edge function: `cross(a - p, b - p)`, positive when `p` lies to
/// the left of `a -> b`; swapping `a` and `b` negates it bit for bit.
#[inline]
fn edge(a: [f64; 3], b: [f64; 3], p: [f64; 2]) -> f64 {
    (a[0] - p[0]) * (b[1] - p[1]) - (a[1] - p[1]) * (b[0] - p[0])
}

/// The tie-break for a point exactly on edge `a -> b`: exactly one of the two
/// directions of an edge owns it.
#[inline]
fn owns(a: [f64; 3], b: [f64; 3]) -> bool {
    let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
    dy > 0.0 || (dy == 0.0 && dx < 0.0)
}

/// Occupied fraction of each voxel of a `res`^3 grid.
///
/// `points` are the mesh vertices in continuous voxel coordinates of the grid (voxel
/// `(i, j, k)` spans `[i - 0.5, i + 0.5] x ...`, as `pvhpose::Grid::local_to_index`
/// gives); `triangles` index them (an index out of range skips the triangle). `out`
/// (`res^3`, `[k][j][i]`) receives the fractions in [0, 1]; nothing is written when its
/// length is wrong.
pub fn occupancy(res: usize, points: &[[f64; 3]], triangles: &[[u32; 3]], out: &mut [f32]) {
    const R: usize = OCCUPANCY_RAYS;
    if out.len() != res * res * res || res == 0 {
        return;
    }
    out.fill(0.0);
    let nr = res * R;
    let r = R as f64;
    let to_ray = |x: f64| r * (x + 0.5) - 0.5;
    let from_ray = |i: usize| (i as f64 + 0.5) / r - 0.5;
    let mut crossings: Vec<Crossing> = Vec::new();
    for t in triangles {
        let get = |i: u32| points.get(i as usize).copied();
        let (Some(a), Some(mut b), Some(mut c)) = (get(t[0]), get(t[1]), get(t[2])) else {
            continue;
        };
        let area = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
        if area == 0.0 || !area.is_finite() {
            continue;
        }
        // Normal up (counter-clockwise seen from +z) leaves the body going up.
        let dir = if area > 0.0 { -1 } else { 1 };
        if area < 0.0 {
            std::mem::swap(&mut b, &mut c);
        }
        let xmin = a[0].min(b[0]).min(c[0]);
        let xmax = a[0].max(b[0]).max(c[0]);
        let ymin = a[1].min(b[1]).min(c[1]);
        let ymax = a[1].max(b[1]).max(c[1]);
        let x0 = to_ray(xmin).ceil().max(0.0);
        let x1 = to_ray(xmax).floor().min(nr as f64 - 1.0);
        let y0 = to_ray(ymin).ceil().max(0.0);
        let y1 = to_ray(ymax).floor().min(nr as f64 - 1.0);
        if x0 > x1 || y0 > y1 {
            continue;
        }
        let (oa, ob, oc) = (owns(b, c), owns(c, a), owns(a, b));
        for sy in y0 as usize..=y1 as usize {
            let py = from_ray(sy);
            for sx in x0 as usize..=x1 as usize {
                let p = [from_ray(sx), py];
                let wa = edge(b, c, p);
                let wb = edge(c, a, p);
                let wc = edge(a, b, p);
                let inside = (wa > 0.0 || (wa == 0.0 && oa))
                    && (wb > 0.0 || (wb == 0.0 && ob))
                    && (wc > 0.0 || (wc == 0.0 && oc));
                if !inside {
                    continue;
                }
                let sum = wa + wb + wc;
                if sum <= 0.0 {
                    continue;
                }
                let z = (wa * a[2] + wb * b[2] + wc * c[2]) / sum;
                crossings.push(Crossing {
                    ray: (sy * nr + sx) as u32,
                    z,
                    dir,
                });
            }
        }
    }
    if crossings.is_empty() {
        return;
    }
    // Counting sort by ray, then sort each ray's crossings along z.
    let mut start = vec![0u32; nr * nr + 1];
    for c in &crossings {
        start[c.ray as usize + 1] += 1;
    }
    for i in 0..nr * nr {
        start[i + 1] += start[i];
    }
    let mut fill = start.clone();
    let mut sorted = vec![
        Crossing {
            ray: 0,
            z: 0.0,
            dir: 0
        };
        crossings.len()
    ];
    for c in &crossings {
        let f = &mut fill[c.ray as usize];
        sorted[*f as usize] = *c;
        *f += 1;
    }
    let weight = 1.0 / (R * R) as f64;
    let top = res as f64 - 0.5;
    let mut column = vec![0.0f64; res];
    for ray in 0..nr * nr {
        let (s, e) = (start[ray] as usize, start[ray + 1] as usize);
        if s == e {
            continue;
        }
        let list = &mut sorted[s..e];
        list.sort_unstable_by(|p, q| p.z.total_cmp(&q.z).then(q.dir.cmp(&p.dir)));
        let (sx, sy) = (ray % nr, ray / nr);
        let (i, j) = (sx / R, sy / R);
        let mut winding = 0i32;
        let mut enter = 0.0;
        let mut touched = false;
        for c in list.iter() {
            let next = (winding + c.dir).max(0);
            if winding == 0 && next > 0 {
                enter = c.z;
            } else if winding > 0 && next == 0 {
                // Inside from `enter` to `c.z`: add the overlap with each voxel.
                let (z0, z1) = (enter.max(-0.5), c.z.min(top));
                if z1 > z0 {
                    let k0 = (z0 + 0.5).floor() as usize;
                    let k1 = ((z1 + 0.5).floor() as usize).min(res - 1);
                    for (k, cell) in column.iter_mut().enumerate().take(k1 + 1).skip(k0) {
                        let lo = z0.max(k as f64 - 0.5);
                        let hi = z1.min(k as f64 + 0.5);
                        if hi > lo {
                            *cell += hi - lo;
                        }
                    }
                    touched = true;
                }
            }
            winding = next;
        }
        if touched {
            for (k, cell) in column.iter_mut().enumerate() {
                if *cell > 0.0 {
                    let o = &mut out[(k * res + j) * res + i];
                    *o = (*o as f64 + *cell * weight).min(1.0) as f32;
                    *cell = 0.0;
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A closed axis-aligned box as 12 outward triangles.
    fn cube(lo: [f64; 3], hi: [f64; 3]) -> (Vec<[f64; 3]>, Vec<[u32; 3]>) {
        let mut v = Vec::new();
        for k in 0..8 {
            v.push([
                if k & 1 == 0 { lo[0] } else { hi[0] },
                if k & 2 == 0 { lo[1] } else { hi[1] },
                if k & 4 == 0 { lo[2] } else { hi[2] },
            ]);
        }
        // Faces as quads, counter-clockwise seen from outside.
        let quads = [
            [0, 2, 3, 1], // z = lo
            [4, 5, 7, 6], // z = hi
            [0, 1, 5, 4], // y = lo
            [2, 6, 7, 3], // y = hi
            [0, 4, 6, 2], // x = lo
            [1, 3, 7, 5], // x = hi
        ];
        let mut t = Vec::new();
        for q in quads {
            t.push([q[0], q[1], q[2]]);
            t.push([q[0], q[2], q[3]]);
        }
        (v, t)
    }

    #[test]
    fn box_occupancy_is_exact_along_z() {
        // x, y on sub-ray boundaries' safe side, z fractional.
        let (v, t) = cube([1.6, 2.6, 3.2], [5.4, 4.4, 6.9]);
        let n = 8;
        let mut out = vec![0.0; n * n * n];
        occupancy(n, &v, &t, &mut out);
        let total: f32 = out.iter().sum();
        // Sub-rays at i +- 0.25: x in [1.6, 5.4] holds 1.75..5.25 (8 sub-rays), y in
        // [2.6, 4.4] holds 2.75..4.25 (4 sub-rays): 8 * 4 / 4 = 8 column units, times
        // the z length 3.7.
        assert!((total - 8.0 * 3.7).abs() < 1e-4, "{total}");
        // Voxel (3, 3, 3) is fully in z (2.5..3.5 inside 3.2..6.9 partly: 0.3).
        let at = |i: usize, j: usize, k: usize| out[(k * n + j) * n + i];
        assert!((at(3, 3, 3) - 0.3).abs() < 1e-6, "{}", at(3, 3, 3));
        assert!((at(3, 3, 5) - 1.0).abs() < 1e-6);
        assert_eq!(at(0, 0, 0), 0.0);
    }

    #[test]
    fn box_coverage_counts_samples() {
        // Project the box orthographically (drop z), image y down: flip y so that the
        // triangles facing -z in the world face the "camera".
        let (v, t) = cube([1.0, 1.0, 0.0], [3.0, 2.0, 1.0]);
        let px: Vec<Option<[f64; 2]>> = v.iter().map(|p| Some([p[0], p[1]])).collect();
        let (w, h) = (5, 4);
        let mut out = vec![0.0; w * h];
        coverage(w, h, &px, &t, &mut out);
        let total: f32 = out.iter().sum();
        assert!((total - 2.0).abs() < 1e-6, "{total}");
        // Pixel (2, 1) spans [1.5, 2.5] x [0.5, 1.5]: half covered in y.
        assert!((out[w + 2] - 0.5).abs() < 1e-6, "{}", out[w + 2]);
    }
}
