//! Shape generators (torus, sphere, cube, octahedron, tube, grid) with normals, and three ways to
//! draw a mesh: client vertex arrays + glDrawElements/glDrawArrays (the way freeglut 3.4 draws its
//! solids), glBegin/glEnd, and either of them compiled into a display list by the caller.
//!
//! The tessellations follow freeglut's draw-call structure (one GL_TRIANGLE_STRIP of 2·(n+1)
//! indices per ring/stack, 36 indices for the cube, 24 vertices for the octahedron) but are written
//! here from the geometry alone.

use crate::gl::{self, types::GLenum, Gl};
use std::f32::consts::PI;

/// Swaps each pair of strip indices, which reverses the winding of every triangle of the strip.
fn flip_strips(batches: &mut [Batch]) {
    for idx in batches.iter_mut().filter_map(|b| b.indices.as_mut()) {
        for pair in idx.chunks_mut(2) {
            pair.swap(0, 1);
        }
    }
}

/// One draw call over the mesh's vertices: `indices: None` means glDrawArrays over `0..count`.
pub struct Batch {
    pub mode: GLenum,
    pub indices: Option<Vec<u16>>,
    pub count: usize,
}

/// Interleaving-free vertex data (xyz positions, xyz normals, optional rgba colours).
pub struct Mesh {
    pub positions: Vec<[f32; 3]>,
    pub normals: Vec<[f32; 3]>,
    pub colors: Option<Vec<[f32; 4]>>,
    pub batches: Vec<Batch>,
}

impl Mesh {
    fn strip_batches(rows: usize, row_len: usize) -> Vec<Batch> {
        // Row r uses vertices of ring r and ring r+1, alternating, each ring `row_len` long.
        (0..rows)
            .map(|r| {
                let mut idx = Vec::with_capacity(2 * row_len);
                for j in 0..row_len {
                    idx.push((r * row_len + j) as u16);
                    idx.push(((r + 1) * row_len + j) as u16);
                }
                Batch {
                    mode: gl::TRIANGLE_STRIP,
                    count: idx.len(),
                    indices: Some(idx),
                }
            })
            .collect()
    }

    /// Torus around the z axis: tube radius `inner`, centre-line radius `outer`.
    pub fn torus(inner: f32, outer: f32, sides: usize, rings: usize) -> Mesh {
        let (mut positions, mut normals) = (Vec::new(), Vec::new());
        // Ring i goes around the z axis (angle theta); side j goes around the tube (angle phi).
        for i in 0..=rings {
            let theta = 2.0 * PI * i as f32 / rings as f32;
            let (st, ct) = theta.sin_cos();
            for j in 0..=sides {
                let phi = 2.0 * PI * j as f32 / sides as f32;
                let (sp, cp) = phi.sin_cos();
                let dist = outer + inner * cp;
                positions.push([ct * dist, st * dist, inner * sp]);
                normals.push([ct * cp, st * cp, sp]);
            }
        }
        let batches = Self::strip_batches(rings, sides + 1);
        Mesh {
            positions,
            normals,
            colors: None,
            batches,
        }
    }

    /// Sphere around the origin, poles on ±z.
    pub fn sphere(radius: f32, slices: usize, stacks: usize) -> Mesh {
        let (mut positions, mut normals) = (Vec::new(), Vec::new());
        for i in 0..=stacks {
            let polar = PI * i as f32 / stacks as f32;
            let (sp, cp) = polar.sin_cos();
            for j in 0..=slices {
                let az = 2.0 * PI * j as f32 / slices as f32;
                let (sa, ca) = az.sin_cos();
                let n = [ca * sp, sa * sp, cp];
                positions.push([n[0] * radius, n[1] * radius, n[2] * radius]);
                normals.push(n);
            }
        }
        // Polar angle grows towards -z and azimuth towards +y: strips are counter-clockwise outside.
        let batches = Self::strip_batches(stacks, slices + 1);
        Mesh {
            positions,
            normals,
            colors: None,
            batches,
        }
    }

    /// Open cylinder (no caps) along z from -len/2 to len/2: its inside shows back faces.
    pub fn tube(radius: f32, len: f32, slices: usize, stacks: usize) -> Mesh {
        let (mut positions, mut normals) = (Vec::new(), Vec::new());
        for i in 0..=stacks {
            let z = -len / 2.0 + len * i as f32 / stacks as f32;
            for j in 0..=slices {
                let az = 2.0 * PI * j as f32 / slices as f32;
                let (sa, ca) = az.sin_cos();
                positions.push([ca * radius, sa * radius, z]);
                normals.push([ca, sa, 0.0]);
            }
        }
        let mut batches = Self::strip_batches(stacks, slices + 1);
        flip_strips(&mut batches); // ring order reversed: counter-clockwise seen from outside
        Mesh {
            positions,
            normals,
            colors: None,
            batches,
        }
    }

    /// Axis-aligned cube of edge `size`, 24 vertices, one GL_TRIANGLES batch of 36 indices.
    pub fn cube(size: f32) -> Mesh {
        let h = size / 2.0;
        // (normal, two in-face axes u, v with u × v = normal)
        let faces: [([f32; 3], [f32; 3], [f32; 3]); 6] = [
            ([1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]),
            ([-1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, 1.0, 0.0]),
            ([0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [1.0, 0.0, 0.0]),
            ([0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]),
            ([0.0, 0.0, 1.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]),
            ([0.0, 0.0, -1.0], [0.0, 1.0, 0.0], [1.0, 0.0, 0.0]),
        ];
        let (mut positions, mut normals, mut idx) = (Vec::new(), Vec::new(), Vec::new());
        for (n, u, v) in faces {
            let base = positions.len() as u16;
            for (su, sv) in [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)] {
                let p: [f32; 3] = std::array::from_fn(|k| h * (n[k] + su * u[k] + sv * v[k]));
                positions.push(p);
                normals.push(n);
            }
            idx.extend_from_slice(&[base, base + 1, base + 2, base, base + 2, base + 3]);
        }
        let batches = vec![Batch {
            mode: gl::TRIANGLES,
            count: idx.len(),
            indices: Some(idx),
        }];
        Mesh {
            positions,
            normals,
            colors: None,
            batches,
        }
    }

    /// Regular octahedron of circumradius 1: 8 faces × 3 vertices, drawn with glDrawArrays.
    pub fn octahedron() -> Mesh {
        let (mut positions, mut normals) = (Vec::new(), Vec::new());
        for sx in [1.0f32, -1.0] {
            for sy in [1.0f32, -1.0] {
                for sz in [1.0f32, -1.0] {
                    let mut tri = [[sx, 0.0, 0.0], [0.0, sy, 0.0], [0.0, 0.0, sz]];
                    // Counter-clockwise seen from outside iff the octant has an even sign count.
                    if sx * sy * sz < 0.0 {
                        tri.swap(1, 2);
                    }
                    let k = 1.0 / 3.0f32.sqrt();
                    for p in tri {
                        positions.push(p);
                        normals.push([sx * k, sy * k, sz * k]);
                    }
                }
            }
        }
        let count = positions.len();
        Mesh {
            positions,
            normals,
            colors: None,
            batches: vec![Batch {
                mode: gl::TRIANGLES,
                indices: None,
                count,
            }],
        }
    }

    /// Flat grid in the xy plane, normal +z, `n`×`n` cells over [-half, half]², strips per row.
    pub fn grid(half: f32, n: usize) -> Mesh {
        let (mut positions, mut normals) = (Vec::new(), Vec::new());
        for i in 0..=n {
            let y = -half + 2.0 * half * i as f32 / n as f32;
            for j in 0..=n {
                let x = -half + 2.0 * half * j as f32 / n as f32;
                positions.push([x, y, 0.0]);
                normals.push([0.0, 0.0, 1.0]);
            }
        }
        // Ring r+1 first so each strip's first triangle is counter-clockwise seen from +z.
        let mut batches = Self::strip_batches(n, n + 1);
        flip_strips(&mut batches);
        Mesh {
            positions,
            normals,
            colors: None,
            batches,
        }
    }

    /// Gives every vertex a colour computed from its position (smooth rainbow, alpha 1).
    pub fn with_position_colors(mut self) -> Mesh {
        let colors = self
            .positions
            .iter()
            .map(|p| {
                let f = |x: f32| 0.5 + 0.45 * x.sin();
                [
                    f(2.1 * p[0] + 0.3),
                    f(1.7 * p[1] + 1.9),
                    f(1.3 * p[2] + 3.7),
                    1.0,
                ]
            })
            .collect();
        self.colors = Some(colors);
        self
    }

    /// Draws with client vertex arrays: glVertexPointer/glNormalPointer (+glColorPointer), then
    /// one glDrawElements (GL_UNSIGNED_SHORT) or glDrawArrays per batch.
    pub fn draw_arrays(&self, gl: &Gl) {
        // SAFETY: GL calls on the context the harness made current; every pointer passed points to
        // live local data of the length the call reads.
        unsafe {
            gl.EnableClientState(gl::VERTEX_ARRAY);
            gl.EnableClientState(gl::NORMAL_ARRAY);
            gl.VertexPointer(3, gl::FLOAT, 0, self.positions.as_ptr().cast());
            gl.NormalPointer(gl::FLOAT, 0, self.normals.as_ptr().cast());
            if let Some(c) = &self.colors {
                gl.EnableClientState(gl::COLOR_ARRAY);
                gl.ColorPointer(4, gl::FLOAT, 0, c.as_ptr().cast());
            }
            for b in &self.batches {
                match &b.indices {
                    Some(idx) => gl.DrawElements(
                        b.mode,
                        idx.len() as i32,
                        gl::UNSIGNED_SHORT,
                        idx.as_ptr().cast(),
                    ),
                    None => gl.DrawArrays(b.mode, 0, b.count as i32),
                }
            }
            gl.DisableClientState(gl::VERTEX_ARRAY);
            gl.DisableClientState(gl::NORMAL_ARRAY);
            if self.colors.is_some() {
                gl.DisableClientState(gl::COLOR_ARRAY);
            }
        }
    }

    /// Draws the same batches with glBegin/glNormal3fv/(glColor4fv)/glVertex3fv/glEnd.
    pub fn draw_immediate(&self, gl: &Gl) {
        // SAFETY: GL calls on the context the harness made current; every pointer passed points to
        // live local data of the length the call reads.
        unsafe {
            for b in &self.batches {
                gl.Begin(b.mode);
                let mut emit = |i: usize| {
                    if let Some(c) = &self.colors {
                        gl.Color4fv(c[i].as_ptr());
                    }
                    gl.Normal3fv(self.normals[i].as_ptr());
                    gl.Vertex3fv(self.positions[i].as_ptr());
                };
                match &b.indices {
                    Some(idx) => idx.iter().for_each(|&i| emit(i as usize)),
                    None => (0..b.count).for_each(&mut emit),
                }
                gl.End();
            }
        }
    }
}
