//! `point_sprites` (GL 2.0 §3.4.1): textured point sprites with COORD_REPLACE against
//! llvmpipe — a texture whose quadrants differ (so s, t and the coordinate origin show),
//! NEAREST and LINEAR, sizes and positions off the rasterization ties, both
//! POINT_SPRITE_COORD_ORIGIN values, a unit without COORD_REPLACE (its coordinate stays the
//! vertex's), attenuated sprites, a mipmapped texture (λ from the sprite's size), and the
//! vertices of a triangle drawn in glPolygonMode POINT (sprites too, §3.5.4).

use super::begin_frame;
use super::textures::{filters, image_2d, pixels};
use crate::gl::{self, Gl};

fn quadrants(n: usize, shade: u8) -> Vec<u8> {
    pixels(n, n, |i, j| {
        let (r, t) = (i >= n / 2, j >= n / 2);
        let c = (i * 7 + j * 13) as u8 % 40;
        match (r, t) {
            (false, false) => [220, 40 + c, 40, 255],
            (true, false) => [40, 200 + c / 2, 60, 255],
            (false, true) => [50, 60 + c, 230, 255],
            (true, true) => [shade, shade, 40 + c, 255],
        }
    })
}

pub fn point_sprites(g: &Gl, w: i32, h: i32) {
    begin_frame(g, w, h, [0.1, 0.1, 0.12, 1.0]);
    // SAFETY: GL calls on the context the harness made current; every pointer passed points to live
    // local data of the length the call reads.
    unsafe {
        g.MatrixMode(gl::PROJECTION);
        g.Ortho(0.0, w as f64, 0.0, h as f64, -10.0, 10.0);
        g.MatrixMode(gl::MODELVIEW);
        let mut tex = [0u32; 2];
        g.GenTextures(2, tex.as_mut_ptr());
        g.BindTexture(gl::TEXTURE_2D, tex[0]);
        image_2d(g, gl::TEXTURE_2D, 0, gl::RGBA, 8, 8, gl::RGBA, &quadrants(8, 240));
        g.BindTexture(gl::TEXTURE_2D, tex[1]);
        for (level, n) in [64usize, 32, 16, 8, 4, 2, 1].into_iter().enumerate() {
            image_2d(g, gl::TEXTURE_2D, level as i32, gl::RGBA, n, n, gl::RGBA, &quadrants(n, 250 - 30 * level as u8));
        }
        filters(g, gl::TEXTURE_2D, gl::LINEAR_MIPMAP_LINEAR, gl::LINEAR);
        g.TexEnvi(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::MODULATE as i32);
        g.Enable(gl::TEXTURE_2D);
        g.Enable(gl::POINT_SPRITE);
        g.TexEnvi(gl::POINT_SPRITE, gl::COORD_REPLACE, gl::TRUE as i32);
        let sizes = [5.3f32, 9.7, 14.2, 19.6, 24.3, 30.7];
        // Rows: (texture, filter, origin, replace).
        let rows = [
            (0, gl::NEAREST, gl::UPPER_LEFT, true),
            (0, gl::NEAREST, gl::LOWER_LEFT, true),
            (0, gl::LINEAR, gl::UPPER_LEFT, true),
            (1, gl::LINEAR_MIPMAP_LINEAR, gl::UPPER_LEFT, true),
            (0, gl::NEAREST, gl::UPPER_LEFT, false),
        ];
        for (row, &(t, filter, origin, replace)) in rows.iter().enumerate() {
            g.BindTexture(gl::TEXTURE_2D, tex[t]);
            if t == 0 {
                filters(g, gl::TEXTURE_2D, filter, filter);
            }
            g.PointParameteri(gl::POINT_SPRITE_COORD_ORIGIN, origin as i32);
            g.TexEnvi(gl::POINT_SPRITE, gl::COORD_REPLACE, if replace { gl::TRUE } else { gl::FALSE } as i32);
            for (col, &s) in sizes.iter().enumerate() {
                g.PointSize(s);
                g.Color4f(1.0, 1.0 - 0.08 * col as f32, 0.9, 1.0);
                g.Begin(gl::POINTS);
                g.TexCoord2f(0.13 + 0.12 * col as f32, 0.71);
                g.Vertex2f(20.37 + 40.0 * col as f32, 20.61 + 40.0 * row as f32);
                g.End();
            }
        }
        // A triangle's vertices as sprites (polygon mode POINT), right of the columns.
        g.TexEnvi(gl::POINT_SPRITE, gl::COORD_REPLACE, gl::TRUE as i32);
        g.PolygonMode(gl::FRONT_AND_BACK, gl::POINT);
        g.PointSize(9.7);
        g.Begin(gl::TRIANGLES);
        g.Vertex2f(243.3, 35.7);
        g.Vertex2f(249.6, 95.2);
        g.Vertex2f(244.4, 160.9);
        g.End();
        g.PolygonMode(gl::FRONT_AND_BACK, gl::FILL);
        // Attenuated sprites (sizes from the distance, eye on the axis of each viewport).
        g.BindTexture(gl::TEXTURE_2D, tex[0]);
        filters(g, gl::TEXTURE_2D, gl::LINEAR, gl::LINEAR);
        g.TexEnvi(gl::POINT_SPRITE, gl::COORD_REPLACE, gl::TRUE as i32);
        g.PointParameterfv(gl::POINT_DISTANCE_ATTENUATION, [0.0f32, 0.0, 0.25].as_ptr());
        g.PointSize(20.0);
        g.MatrixMode(gl::PROJECTION);
        g.LoadIdentity();
        super::perspective(g, 90.0, 1.0, 0.5, 20.0);
        for col in 0..6 {
            g.Viewport(col * 40, 200, 40, 40);
            g.Begin(gl::POINTS);
            g.Vertex3f(0.0, 0.0, -1.13 - 0.41 * col as f32);
            g.End();
        }
        g.Viewport(0, 0, w, h);
        g.PointParameterfv(gl::POINT_DISTANCE_ATTENUATION, [1.0f32, 0.0, 0.0].as_ptr());
        g.PointParameteri(gl::POINT_SPRITE_COORD_ORIGIN, gl::UPPER_LEFT as i32);
        g.TexEnvi(gl::POINT_SPRITE, gl::COORD_REPLACE, gl::FALSE as i32);
        g.Disable(gl::POINT_SPRITE);
        g.Disable(gl::TEXTURE_2D);
        g.PointSize(1.0);
        g.DeleteTextures(2, tex.as_ptr());
    }
}
