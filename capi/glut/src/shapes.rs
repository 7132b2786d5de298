//! The GLUT shapes, tessellated and drawn as freeglut 3.4 does, vertex for vertex, so a
//! program looks the same under either GLUT:
//!
//! - every shape goes through client vertex arrays (GL_VERTEX_ARRAY + GL_NORMAL_ARRAY, the
//!   solid teapot also a 2-float GL_TEXTURE_COORD_ARRAY), enabled for the draw and disabled
//!   after it, with GL_UNSIGNED_SHORT indices;
//! - polyhedra: one vertex per face corner carrying the face normal; triangle-faced solids
//!   are one glDrawArrays(GL_TRIANGLES), square- and pentagon-faced ones are fanned into
//!   triangles ({0,1,2, 0,2,3} and {0,1,2, 0,2,4, 4,2,3}) and drawn with one
//!   glDrawElements(GL_TRIANGLES); wire polyhedra are one GL_LINE_LOOP glDrawArrays per face;
//! - sphere, cone, torus: a circle table per direction (sin/cos of `angle*i` computed in
//!   double from a float angle; the sign of the count sets the direction), solids as one
//!   GL_TRIANGLE_STRIP glDrawElements per stack (sphere, cone) or side (torus), wires as
//!   line strips/loops along both directions.
//!
//! Float arithmetic follows the same order of operations so the vertices are bit-equal.

// Polyhedron data keeps freeglut's tabulated digits: rounded to f32 the same way, the
// vertices and normals come out bit-equal to freeglut's.
#![allow(clippy::excessive_precision, clippy::approx_constant)]

use crate::gl::{self, *};
use std::ffi::c_void;

/// Draws filled geometry: `idx` None → glDrawArrays(GL_TRIANGLES, 0, n); one part →
/// glDrawElements(GL_TRIANGLES); several → one GL_TRIANGLE_STRIP per part.
pub fn draw_solid(
    verts: &[f32],
    norms: &[f32],
    texcs: Option<&[f32]>,
    idx: Option<&[u16]>,
    parts: usize,
    per_part: usize,
) {
    let g = gl::gl();
    // SAFETY: GL and OSMesa calls of the loaded libOSMesa on the current window's context; the
    // pointers passed are to live data of the sizes the calls read.
    unsafe {
        (g.enable_client_state)(GL_VERTEX_ARRAY);
        (g.enable_client_state)(GL_NORMAL_ARRAY);
        (g.vertex_pointer)(3, GL_FLOAT, 0, verts.as_ptr() as *const c_void);
        (g.normal_pointer)(GL_FLOAT, 0, norms.as_ptr() as *const c_void);
        if let Some(t) = texcs {
            (g.enable_client_state)(GL_TEXTURE_COORD_ARRAY);
            (g.tex_coord_pointer)(2, GL_FLOAT, 0, t.as_ptr() as *const c_void);
        }
        match idx {
            None => (g.draw_arrays)(GL_TRIANGLES, 0, (verts.len() / 3) as GLsizei),
            Some(i) if parts > 1 => {
                for p in 0..parts {
                    let part = &i[p * per_part..(p + 1) * per_part];
                    (g.draw_elements)(
                        GL_TRIANGLE_STRIP,
                        per_part as GLsizei,
                        GL_UNSIGNED_SHORT,
                        part.as_ptr() as *const c_void,
                    );
                }
            }
            Some(i) => (g.draw_elements)(
                GL_TRIANGLES,
                per_part as GLsizei,
                GL_UNSIGNED_SHORT,
                i.as_ptr() as *const c_void,
            ),
        }
        (g.disable_client_state)(GL_VERTEX_ARRAY);
        (g.disable_client_state)(GL_NORMAL_ARRAY);
        if texcs.is_some() {
            (g.disable_client_state)(GL_TEXTURE_COORD_ARRAY);
        }
    }
}

/// Draws lines: `parts` primitives of `per_part` vertices in `mode` (from `idx`, or
/// consecutive vertices without it), then `parts2` GL_LINE_LOOPs of `per_part2` from `idx2`.
#[allow(clippy::too_many_arguments)]
pub fn draw_wire(
    verts: &[f32],
    norms: &[f32],
    idx: Option<&[u16]>,
    parts: usize,
    per_part: usize,
    mode: GLenum,
    idx2: Option<&[u16]>,
    parts2: usize,
    per_part2: usize,
) {
    let g = gl::gl();
    // SAFETY: GL and OSMesa calls of the loaded libOSMesa on the current window's context; the
    // pointers passed are to live data of the sizes the calls read.
    unsafe {
        (g.enable_client_state)(GL_VERTEX_ARRAY);
        (g.enable_client_state)(GL_NORMAL_ARRAY);
        (g.vertex_pointer)(3, GL_FLOAT, 0, verts.as_ptr() as *const c_void);
        (g.normal_pointer)(GL_FLOAT, 0, norms.as_ptr() as *const c_void);
        for p in 0..parts {
            match idx {
                None => (g.draw_arrays)(mode, (p * per_part) as GLint, per_part as GLsizei),
                Some(i) => (g.draw_elements)(
                    mode,
                    per_part as GLsizei,
                    GL_UNSIGNED_SHORT,
                    i[p * per_part..].as_ptr() as *const c_void,
                ),
            }
        }
        if let Some(i2) = idx2 {
            for p in 0..parts2 {
                (g.draw_elements)(
                    GL_LINE_LOOP,
                    per_part2 as GLsizei,
                    GL_UNSIGNED_SHORT,
                    i2[p * per_part2..].as_ptr() as *const c_void,
                );
            }
        }
        (g.disable_client_state)(GL_VERTEX_ARRAY);
        (g.disable_client_state)(GL_NORMAL_ARRAY);
    }
}

// Polyhedra ----------------------------------------------------------------------------------

/// A polyhedron: corner positions, one normal per face, faces as corner indices.
pub struct Polyhedron {
    pub v: &'static [[f32; 3]],
    pub n: &'static [[f32; 3]],
    pub faces: &'static [&'static [u8]],
}

/// Per-corner vertices/normals (face normal repeated) and, for faces of 4 or 5 corners, the
/// triangle indices.
pub struct Unrolled {
    pub verts: Vec<f32>,
    pub norms: Vec<f32>,
    pub tris: Option<Vec<u16>>,
    pub corners: usize,
}

const QUAD_FAN: [u16; 6] = [0, 1, 2, 0, 2, 3];
const PENTAGON_FAN: [u16; 9] = [0, 1, 2, 0, 2, 4, 4, 2, 3];

pub fn unroll(p: &Polyhedron) -> Unrolled {
    let corners = p.faces[0].len();
    let fan: &[u16] = match corners {
        4 => &QUAD_FAN,
        5 => &PENTAGON_FAN,
        _ => &[],
    };
    let mut verts = Vec::new();
    let mut norms = Vec::new();
    let mut tris = Vec::new();
    for (f, face) in p.faces.iter().enumerate() {
        for &c in face.iter() {
            verts.extend_from_slice(&p.v[c as usize]);
            norms.extend_from_slice(&p.n[f]);
        }
        let first = (f * corners) as u16;
        tris.extend(fan.iter().map(|&k| first + k));
    }
    Unrolled {
        verts,
        norms,
        tris: (!fan.is_empty()).then_some(tris),
        corners,
    }
}

pub fn draw_polyhedron(u: &Unrolled, verts: &[f32], wire: bool) {
    let faces = u.verts.len() / 3 / u.corners;
    if wire {
        draw_wire(
            verts,
            &u.norms,
            None,
            faces,
            u.corners,
            GL_LINE_LOOP,
            None,
            0,
            0,
        );
    } else {
        let n = u.tris.as_ref().map_or(0, |t| t.len());
        draw_solid(verts, &u.norms, None, u.tris.as_deref(), 1, n);
    }
}

const PHI: f32 = 1.618_033_988_75;
const IPHI: f32 = 0.618_033_988_75;

pub static CUBE: Polyhedron = Polyhedron {
    v: &[
        [0.5, 0.5, 0.5],
        [-0.5, 0.5, 0.5],
        [-0.5, -0.5, 0.5],
        [0.5, -0.5, 0.5],
        [0.5, -0.5, -0.5],
        [0.5, 0.5, -0.5],
        [-0.5, 0.5, -0.5],
        [-0.5, -0.5, -0.5],
    ],
    n: &[
        [0.0, 0.0, 1.0],
        [1.0, 0.0, 0.0],
        [0.0, 1.0, 0.0],
        [-1.0, 0.0, 0.0],
        [0.0, -1.0, 0.0],
        [0.0, 0.0, -1.0],
    ],
    faces: &[
        &[0, 1, 2, 3],
        &[0, 3, 4, 5],
        &[0, 5, 6, 1],
        &[1, 6, 7, 2],
        &[7, 4, 3, 2],
        &[4, 7, 6, 5],
    ],
};

pub static DODECAHEDRON: Polyhedron = Polyhedron {
    v: &[
        [0.0, PHI, IPHI],
        [-1.0, 1.0, 1.0],
        [-IPHI, 0.0, PHI],
        [IPHI, 0.0, PHI],
        [1.0, 1.0, 1.0],
        [0.0, PHI, -IPHI],
        [1.0, 1.0, -1.0],
        [IPHI, 0.0, -PHI],
        [-IPHI, 0.0, -PHI],
        [-1.0, 1.0, -1.0],
        [0.0, -PHI, IPHI],
        [1.0, -1.0, 1.0],
        [-1.0, -1.0, 1.0],
        [0.0, -PHI, -IPHI],
        [-1.0, -1.0, -1.0],
        [1.0, -1.0, -1.0],
        [PHI, -IPHI, 0.0],
        [PHI, IPHI, 0.0],
        [-PHI, IPHI, 0.0],
        [-PHI, -IPHI, 0.0],
    ],
    n: &[
        [0.0, DA, DB],
        [0.0, DA, -DB],
        [0.0, -DA, DB],
        [0.0, -DA, -DB],
        [DB, 0.0, DA],
        [-DB, 0.0, DA],
        [DB, 0.0, -DA],
        [-DB, 0.0, -DA],
        [DA, DB, 0.0],
        [DA, -DB, 0.0],
        [-DA, DB, 0.0],
        [-DA, -DB, 0.0],
    ],
    faces: &[
        &[0, 1, 2, 3, 4],
        &[5, 6, 7, 8, 9],
        &[10, 11, 3, 2, 12],
        &[13, 14, 8, 7, 15],
        &[3, 11, 16, 17, 4],
        &[2, 1, 18, 19, 12],
        &[7, 6, 17, 16, 15],
        &[8, 14, 19, 18, 9],
        &[17, 6, 5, 0, 4],
        &[16, 11, 10, 13, 15],
        &[18, 1, 0, 5, 9],
        &[19, 14, 13, 10, 12],
    ],
};
const DA: f32 = 0.525_731_112_119;
const DB: f32 = 0.850_650_808_354;

const IA: f32 = 0.447_213_595_500;
const IB: f32 = 0.894_427_191_000;
const IC: f32 = 0.276_393_202_252;
const ID: f32 = 0.723_606_797_748;

pub static ICOSAHEDRON: Polyhedron = Polyhedron {
    v: &[
        [1.0, 0.0, 0.0],
        [IA, IB, 0.0],
        [IA, IC, DB],
        [IA, -ID, DA],
        [IA, -ID, -DA],
        [IA, IC, -DB],
        [-IA, -IB, 0.0],
        [-IA, -IC, DB],
        [-IA, ID, DA],
        [-IA, ID, -DA],
        [-IA, -IC, -DB],
        [-1.0, 0.0, 0.0],
    ],
    // Face normals as freeglut tabulates them (unit cross products, to 15 digits).
    n: &[
        [0.760845213037948, 0.470228201835026, 0.341640786498800],
        [0.760845213036861, -0.179611190632978, 0.552786404500000],
        [0.760845213033849, -0.581234022404097, 0.0],
        [0.760845213036861, -0.179611190632978, -0.552786404500000],
        [0.760845213037948, 0.470228201835026, -0.341640786498800],
        [0.179611190628666, 0.760845213037948, 0.552786404498399],
        [0.179611190634277, -0.290617011204044, 0.894427191000000],
        [0.179611190633958, -0.940456403667806, 0.0],
        [0.179611190634278, -0.290617011204044, -0.894427191000000],
        [0.179611190628666, 0.760845213037948, -0.552786404498399],
        [-0.179611190633958, 0.940456403667806, 0.0],
        [-0.179611190634277, 0.290617011204044, 0.894427191000000],
        [-0.179611190628666, -0.760845213037948, 0.552786404498399],
        [-0.179611190628666, -0.760845213037948, -0.552786404498399],
        [-0.179611190634277, 0.290617011204044, -0.894427191000000],
        [-0.760845213036861, 0.179611190632978, -0.552786404500000],
        [-0.760845213033849, 0.581234022404097, 0.0],
        [-0.760845213036861, 0.179611190632978, 0.552786404500000],
        [-0.760845213037948, -0.470228201835026, 0.341640786498800],
        [-0.760845213037948, -0.470228201835026, -0.341640786498800],
    ],
    faces: &[
        &[0, 1, 2],
        &[0, 2, 3],
        &[0, 3, 4],
        &[0, 4, 5],
        &[0, 5, 1],
        &[1, 8, 2],
        &[2, 7, 3],
        &[3, 6, 4],
        &[4, 10, 5],
        &[5, 9, 1],
        &[1, 9, 8],
        &[2, 8, 7],
        &[3, 7, 6],
        &[4, 6, 10],
        &[5, 10, 9],
        &[11, 9, 10],
        &[11, 8, 9],
        &[11, 7, 8],
        &[11, 6, 7],
        &[11, 10, 6],
    ],
};

const S3: f32 = 0.577_350_269_189;

pub static OCTAHEDRON: Polyhedron = Polyhedron {
    v: &[
        [1.0, 0.0, 0.0],
        [0.0, 1.0, 0.0],
        [0.0, 0.0, 1.0],
        [-1.0, 0.0, 0.0],
        [0.0, -1.0, 0.0],
        [0.0, 0.0, -1.0],
    ],
    n: &[
        [S3, S3, S3],
        [S3, S3, -S3],
        [S3, -S3, S3],
        [S3, -S3, -S3],
        [-S3, S3, S3],
        [-S3, S3, -S3],
        [-S3, -S3, S3],
        [-S3, -S3, -S3],
    ],
    faces: &[
        &[0, 1, 2],
        &[0, 5, 1],
        &[0, 2, 4],
        &[0, 4, 5],
        &[3, 2, 1],
        &[3, 1, 5],
        &[3, 4, 2],
        &[3, 5, 4],
    ],
};

const T1: f32 = 0.333_333_333_333;
const T2: f32 = 0.942_809_041_582;
const T3: f32 = 0.471_404_520_791;
const T4: f32 = 0.816_496_580_928;

pub static TETRAHEDRON: Polyhedron = Polyhedron {
    v: &[
        [1.0, 0.0, 0.0],
        [-T1, T2, 0.0],
        [-T1, -T3, T4],
        [-T1, -T3, -T4],
    ],
    n: &[
        [-1.0, 0.0, 0.0],
        [T1, -T2, 0.0],
        [T1, T3, -T4],
        [T1, T3, T4],
    ],
    faces: &[&[1, 3, 2], &[0, 2, 3], &[0, 3, 1], &[0, 1, 2]],
};

const R1: f32 = 0.707_106_781_187;
const R2: f32 = 0.353_553_390_594;

pub static RHOMBIC_DODECAHEDRON: Polyhedron = Polyhedron {
    v: &[
        [0.0, 0.0, 1.0],
        [R1, 0.0, 0.5],
        [0.0, R1, 0.5],
        [-R1, 0.0, 0.5],
        [0.0, -R1, 0.5],
        [R1, R1, 0.0],
        [-R1, R1, 0.0],
        [-R1, -R1, 0.0],
        [R1, -R1, 0.0],
        [R1, 0.0, -0.5],
        [0.0, R1, -0.5],
        [-R1, 0.0, -0.5],
        [0.0, -R1, -0.5],
        [0.0, 0.0, -1.0],
    ],
    n: &[
        [R2, R2, 0.5],
        [-R2, R2, 0.5],
        [-R2, -R2, 0.5],
        [R2, -R2, 0.5],
        [0.0, 1.0, 0.0],
        [-1.0, 0.0, 0.0],
        [0.0, -1.0, 0.0],
        [1.0, 0.0, 0.0],
        [R2, R2, -0.5],
        [-R2, R2, -0.5],
        [-R2, -R2, -0.5],
        [R2, -R2, -0.5],
    ],
    faces: &[
        &[0, 1, 5, 2],
        &[0, 2, 6, 3],
        &[0, 3, 7, 4],
        &[0, 4, 8, 1],
        &[5, 10, 6, 2],
        &[6, 11, 7, 3],
        &[7, 12, 8, 4],
        &[8, 9, 5, 1],
        &[5, 9, 13, 10],
        &[6, 10, 13, 11],
        &[7, 11, 13, 12],
        &[8, 12, 13, 9],
    ],
};

// Round shapes ------------------------------------------------------------------------------

/// sin/cos at `n` steps around a full circle (or a half circle), plus the closing sample;
/// a negative `n` runs the other way.
pub fn circle_table(n: i32, half: bool) -> (Vec<f32>, Vec<f32>) {
    let size = n.unsigned_abs() as usize;
    let turns: f32 = if half { 1.0 } else { 2.0 };
    let angle: f32 = turns * std::f32::consts::PI / (if n == 0 { 1 } else { n }) as f32;
    let mut sin = vec![0.0f32; size + 1];
    let mut cos = vec![0.0f32; size + 1];
    cos[0] = 1.0;
    for i in 1..size {
        let a = angle * i as f32;
        sin[i] = (a as f64).sin() as f32;
        cos[i] = (a as f64).cos() as f32;
    }
    if half {
        sin[size] = 0.0;
        cos[size] = -1.0;
    } else {
        sin[size] = sin[0];
        cos[size] = cos[0];
    }
    (sin, cos)
}

pub struct Mesh {
    pub verts: Vec<f32>,
    pub norms: Vec<f32>,
}

impl Mesh {
    fn with_capacity(n: usize) -> Mesh {
        Mesh {
            verts: Vec::with_capacity(3 * n),
            norms: Vec::with_capacity(3 * n),
        }
    }
    fn push(&mut self, v: [f32; 3], n: [f32; 3]) {
        self.verts.extend_from_slice(&v);
        self.norms.extend_from_slice(&n);
    }
    pub fn count(&self) -> usize {
        self.verts.len() / 3
    }
}

/// Sphere: top pole, (stacks-1) rings of `slices`, bottom pole.
pub fn sphere_mesh(radius: f32, slices: i32, stacks: i32) -> Option<Mesh> {
    if slices <= 0 || stacks < 2 || too_big(slices, stacks) {
        return None;
    }
    let (s1, c1) = circle_table(-slices, false);
    let (s2, c2) = circle_table(stacks, true);
    let mut m = Mesh::with_capacity((slices * (stacks - 1) + 2) as usize);
    m.push([0.0, 0.0, radius], [0.0, 0.0, 1.0]);
    for i in 1..stacks as usize {
        for j in 0..slices as usize {
            let (x, y, z) = (c1[j] * s2[i], s1[j] * s2[i], c2[i]);
            m.push([x * radius, y * radius, z * radius], [x, y, z]);
        }
    }
    m.push([0.0, 0.0, -radius], [0.0, 0.0, -1.0]);
    Some(m)
}

pub fn sphere(radius: f32, slices: i32, stacks: i32, wire: bool) {
    let Some(m) = sphere_mesh(radius, slices, stacks) else {
        return;
    };
    let (sl, st) = (slices as usize, stacks as usize);
    let last = (m.count() - 1) as u16;
    if wire {
        let stack_idx: Vec<u16> = (0..st - 1)
            .flat_map(|i| (0..sl).map(move |j| (1 + i * sl + j) as u16))
            .collect();
        let mut slice_idx = Vec::with_capacity(sl * (st + 1));
        for i in 0..sl {
            slice_idx.push(0);
            slice_idx.extend((0..st - 1).map(|j| (1 + i + j * sl) as u16));
            slice_idx.push(last);
        }
        draw_wire(
            &m.verts,
            &m.norms,
            Some(&slice_idx),
            sl,
            st + 1,
            GL_LINE_STRIP,
            Some(&stack_idx),
            st - 1,
            sl,
        );
    } else {
        let mut idx: Vec<u16> = Vec::with_capacity((sl + 1) * 2 * st);
        for j in 0..sl {
            idx.extend([(j + 1) as u16, 0]);
        }
        idx.extend([1, 0]);
        for i in 0..st - 2 {
            let off = 1 + i * sl;
            for j in 0..sl {
                idx.extend([(off + j + sl) as u16, (off + j) as u16]);
            }
            idx.extend([(off + sl) as u16, off as u16]);
        }
        let off = 1 + (st - 2) * sl;
        for j in 0..sl {
            idx.extend([last, (off + j) as u16]);
        }
        idx.extend([last, off as u16]);
        draw_solid(&m.verts, &m.norms, None, Some(&idx), st, (sl + 1) * 2);
    }
}

/// Cone: base centre, a base ring with downward normals, then stacks+1 side rings.
pub fn cone_mesh(base: f32, height: f32, slices: i32, stacks: i32) -> Option<Mesh> {
    if slices <= 0 || stacks < 1 || too_big(slices, stacks) {
        return None;
    }
    let div = stacks.max(1) as f32;
    let z_step = height / div;
    let r_step = base / div;
    let hyp = ((height * height + base * base) as f64).sqrt();
    let cosn = (height as f64 / hyp) as f32;
    let sinn = (base as f64 / hyp) as f32;
    let (sin, cos) = circle_table(-slices, false);
    let sl = slices as usize;
    let mut m = Mesh::with_capacity(sl * (stacks as usize + 2) + 1);
    let (mut z, mut r) = (0.0f32, base);
    m.push([0.0, 0.0, z], [0.0, 0.0, -1.0]);
    for j in 0..sl {
        m.push([cos[j] * r, sin[j] * r, z], [0.0, 0.0, -1.0]);
    }
    for _ in 0..=stacks {
        for j in 0..sl {
            m.push(
                [cos[j] * r, sin[j] * r, z],
                [cos[j] * cosn, sin[j] * cosn, sinn],
            );
        }
        z += z_step;
        r -= r_step;
    }
    Some(m)
}

pub fn cone(base: f32, height: f32, slices: i32, stacks: i32, wire: bool) {
    let Some(m) = cone_mesh(base, height, slices, stacks) else {
        return;
    };
    let (sl, st) = (slices as usize, stacks as usize);
    if wire {
        let stack_idx: Vec<u16> = (0..st)
            .flat_map(|i| (0..sl).map(move |j| (1 + (i + 1) * sl + j) as u16))
            .collect();
        let slice_idx: Vec<u16> = (0..sl)
            .flat_map(|i| [(1 + i + sl) as u16, (1 + i + (st + 1) * sl) as u16])
            .collect();
        draw_wire(
            &m.verts,
            &m.norms,
            Some(&slice_idx),
            1,
            sl * 2,
            GL_LINES,
            Some(&stack_idx),
            st,
            sl,
        );
    } else {
        let mut idx: Vec<u16> = Vec::with_capacity((sl + 1) * 2 * (st + 1));
        bottom_and_side_strips(sl, st, &mut idx);
        draw_solid(&m.verts, &m.norms, None, Some(&idx), st + 1, (sl + 1) * 2);
    }
}

/// Strip indices shared by the solid cone and cylinder (freeglut's order): the bottom cap as a
/// strip around the centre vertex 0, then one strip per stack between consecutive side rings
/// (rings of `sl` vertices starting at 1 + sl).
fn bottom_and_side_strips(sl: usize, st: usize, idx: &mut Vec<u16>) {
    for j in 0..sl {
        idx.extend([0, (j + 1) as u16]);
    }
    idx.extend([0, 1]);
    for i in 0..st {
        let off = 1 + (i + 1) * sl;
        for j in 0..sl {
            idx.extend([(off + j) as u16, (off + j + sl) as u16]);
        }
        idx.extend([off as u16, (off + sl) as u16]);
    }
}

/// Cylinder (freeglut's extension): bottom centre, a bottom ring with downward normals,
/// stacks+1 side rings, a top ring with upward normals, top centre.
pub fn cylinder_mesh(radius: f32, height: f32, slices: i32, stacks: i32) -> Option<Mesh> {
    if slices <= 0 || stacks < 1 || too_big(slices, stacks) {
        return None;
    }
    let z_step = height / stacks.max(1) as f32;
    let (sin, cos) = circle_table(-slices, false);
    let sl = slices as usize;
    let mut m = Mesh::with_capacity(sl * (stacks as usize + 3) + 2);
    let mut z = 0.0f32;
    m.push([0.0, 0.0, 0.0], [0.0, 0.0, -1.0]);
    for j in 0..sl {
        m.push([cos[j] * radius, sin[j] * radius, z], [0.0, 0.0, -1.0]);
    }
    for _ in 0..=stacks {
        for j in 0..sl {
            m.push([cos[j] * radius, sin[j] * radius, z], [cos[j], sin[j], 0.0]);
        }
        z += z_step;
    }
    z -= z_step;
    for j in 0..sl {
        m.push([cos[j] * radius, sin[j] * radius, z], [0.0, 0.0, 1.0]);
    }
    m.push([0.0, 0.0, height], [0.0, 0.0, 1.0]);
    Some(m)
}

pub fn cylinder(radius: f32, height: f32, slices: i32, stacks: i32, wire: bool) {
    let Some(m) = cylinder_mesh(radius, height, slices, stacks) else {
        return;
    };
    let (sl, st) = (slices as usize, stacks as usize);
    let last = (m.count() - 1) as u16;
    if wire {
        let stack_idx: Vec<u16> = (0..=st)
            .flat_map(|i| (0..sl).map(move |j| (1 + (i + 1) * sl + j) as u16))
            .collect();
        let slice_idx: Vec<u16> = (0..sl)
            .flat_map(|i| [(1 + i + sl) as u16, (1 + i + (st + 1) * sl) as u16])
            .collect();
        draw_wire(
            &m.verts,
            &m.norms,
            Some(&slice_idx),
            1,
            sl * 2,
            GL_LINES,
            Some(&stack_idx),
            st + 1,
            sl,
        );
    } else {
        let mut idx: Vec<u16> = Vec::with_capacity((sl + 1) * 2 * (st + 2));
        bottom_and_side_strips(sl, st, &mut idx);
        let off = 1 + (st + 2) * sl;
        for j in 0..sl {
            idx.extend([(off + j) as u16, last]);
        }
        idx.extend([off as u16, last]);
        draw_solid(&m.verts, &m.norms, None, Some(&idx), st + 2, (sl + 1) * 2);
    }
}

/// Subdivisions beyond what 16-bit indices can address many times over draw nothing (freeglut
/// would wrap its indices; here an absurd count must not exhaust memory).
fn too_big(a: i32, b: i32) -> bool {
    (a as i64) * (b as i64 + 3) > 1 << 22
}

/// Torus: `rings` rings of `sides` vertices.
pub fn torus_mesh(inner: f32, outer: f32, sides: i32, rings: i32) -> Option<Mesh> {
    if sides < 2 || rings < 2 || too_big(sides, rings) {
        return None;
    }
    let (spsi, cpsi) = circle_table(rings, false);
    let (sphi, cphi) = circle_table(-sides, false);
    let mut m = Mesh::with_capacity((sides * rings) as usize);
    for j in 0..rings as usize {
        for i in 0..sides as usize {
            let r = outer + cphi[i] * inner;
            m.push(
                [cpsi[j] * r, spsi[j] * r, sphi[i] * inner],
                [cpsi[j] * cphi[i], spsi[j] * cphi[i], sphi[i]],
            );
        }
    }
    Some(m)
}

pub fn torus(inner: f32, outer: f32, sides: i32, rings: i32, wire: bool) {
    let Some(m) = torus_mesh(inner, outer, sides, rings) else {
        return;
    };
    let (ns, nr) = (sides as usize, rings as usize);
    if wire {
        let ring_idx: Vec<u16> = (0..nr)
            .flat_map(|j| (0..ns).map(move |i| (j * ns + i) as u16))
            .collect();
        let side_idx: Vec<u16> = (0..ns)
            .flat_map(|i| (0..nr).map(move |j| (j * ns + i) as u16))
            .collect();
        draw_wire(
            &m.verts,
            &m.norms,
            Some(&ring_idx),
            nr,
            ns,
            GL_LINE_LOOP,
            Some(&side_idx),
            ns,
            nr,
        );
    } else {
        let mut idx: Vec<u16> = Vec::with_capacity((nr + 1) * 2 * ns);
        for i in 0..ns {
            let ioff: isize = if i == ns - 1 { -(i as isize) } else { 1 };
            for j in 0..nr {
                let off = (j * ns + i) as isize;
                idx.extend([off as u16, (off + ioff) as u16]);
            }
            idx.extend([i as u16, (i as isize + ioff) as u16]);
        }
        draw_solid(&m.verts, &m.norms, None, Some(&idx), ns, (nr + 1) * 2);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn counts_match_freeglut() {
        let s = sphere_mesh(1.0, 16, 16).unwrap();
        assert_eq!(s.count(), 16 * 15 + 2);
        let c = cone_mesh(1.0, 2.0, 12, 4).unwrap();
        assert_eq!(c.count(), 12 * 6 + 1);
        let y = cylinder_mesh(1.0, 2.0, 12, 4).unwrap();
        assert_eq!(y.count(), 12 * 7 + 2);
        assert!(
            sphere_mesh(1.0, i32::MAX, 1 << 20).is_none(),
            "absurd counts draw nothing"
        );
        let t = torus_mesh(0.275, 0.85, 16, 16).unwrap();
        assert_eq!(t.count(), 256);
        let cube = unroll(&CUBE);
        assert_eq!(cube.tris.as_ref().unwrap().len(), 36);
        assert_eq!(unroll(&DODECAHEDRON).tris.as_ref().unwrap().len(), 108);
        assert!(unroll(&OCTAHEDRON).tris.is_none());
        assert_eq!(unroll(&OCTAHEDRON).verts.len(), 24 * 3);
        assert_eq!(unroll(&ICOSAHEDRON).verts.len(), 60 * 3);
    }

    #[test]
    fn circle_table_closes() {
        let (s, c) = circle_table(-8, false);
        assert_eq!((s[8], c[8]), (0.0, 1.0));
        assert!(s[2] < -0.99, "negative count runs clockwise");
        let (s, c) = circle_table(4, true);
        assert_eq!((s[4], c[4]), (0.0, -1.0));
        assert!((c[2]).abs() < 1e-6);
    }

    #[test]
    fn polyhedron_normals_face_outwards() {
        for p in [
            &CUBE,
            &DODECAHEDRON,
            &ICOSAHEDRON,
            &OCTAHEDRON,
            &TETRAHEDRON,
            &RHOMBIC_DODECAHEDRON,
        ] {
            for (f, face) in p.faces.iter().enumerate() {
                let a = p.v[face[0] as usize];
                let b = p.v[face[1] as usize];
                let c = p.v[face[2] as usize];
                let u = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
                let v = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
                let n = [
                    u[1] * v[2] - u[2] * v[1],
                    u[2] * v[0] - u[0] * v[2],
                    u[0] * v[1] - u[1] * v[0],
                ];
                let d: f32 = (0..3).map(|k| n[k] * p.n[f][k]).sum();
                assert!(d > 0.0, "face {f} winds against its normal");
            }
        }
    }
}
