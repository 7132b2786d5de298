//! Buffer objects (GL 2.1 §2.9) and pixel buffer objects (§4.3.5) through the safe API:
//! every error the spec gives, the state queries, bindings under glDeleteBuffers and
//! glPushClientAttrib, drawing from buffers (identical bytes to client arrays), and pixel
//! transfers through pack / unpack buffers.

use crate::{ctx, run};
use glemu::internals::api::arrays::Indices;
use glemu::gl_enums as gl;
use glemu::internals::vertex::arrays::{ArrayKind, ArraySlices};
use glemu::{Cmd, Context, P4};

fn geti(c: &mut Context, pname: u32) -> i32 {
    c.get(pname).expect("valid pname").to_ints().next().unwrap()
}

fn param(c: &mut Context, target: u32, pname: u32) -> i32 {
    c.get_buffer_parameter(target, pname).expect("valid query").to_ints().next().unwrap()
}

fn err(c: &mut Context) -> u32 {
    c.get_error()
}

/// A new buffer bound to `target` holding `data`.
fn buffer(c: &mut Context, target: u32, data: &[u8]) -> u32 {
    let mut n = [0];
    c.gen_buffers(1, &mut n);
    c.bind_buffer(target, n[0]);
    c.buffer_data(target, data.len() as isize, Some(data), gl::STATIC_DRAW);
    assert_eq!(err(c), gl::NO_ERROR);
    n[0]
}

fn floats(v: &[f32]) -> Vec<u8> {
    v.iter().flat_map(|f| f.to_ne_bytes()).collect()
}

#[test]
fn names_and_is_buffer() {
    let mut c = ctx(4, 4);
    let mut n = [0u32; 3];
    c.gen_buffers(3, &mut n);
    assert_eq!(n, [1, 2, 3]);
    assert!(!c.is_buffer(1), "a generated name is not a buffer until bound (§2.9)");
    assert!(!c.is_buffer(0));
    c.bind_buffer(gl::ARRAY_BUFFER, 2);
    assert!(c.is_buffer(2));
    c.bind_buffer(gl::ARRAY_BUFFER, 7);
    assert!(c.is_buffer(7), "binding an unused name creates the object");
    let mut m = [0u32; 2];
    c.gen_buffers(2, &mut m);
    assert_eq!(m, [8, 9], "names after the highest in use (reserved or bound), as Mesa gives them");
    c.delete_buffers(3, &[2, 0, 99]);
    assert_eq!(err(&mut c), gl::NO_ERROR, "0 and unknown names are ignored");
    assert!(!c.is_buffer(2));
    c.gen_buffers(-1, &mut []);
    assert_eq!(err(&mut c), gl::INVALID_VALUE);
    c.delete_buffers(-1, &[]);
    assert_eq!(err(&mut c), gl::INVALID_VALUE);
}

#[test]
fn initial_state_and_parameters() {
    let mut c = ctx(4, 4);
    for p in [
        gl::ARRAY_BUFFER_BINDING,
        gl::ELEMENT_ARRAY_BUFFER_BINDING,
        gl::PIXEL_PACK_BUFFER_BINDING,
        gl::PIXEL_UNPACK_BUFFER_BINDING,
        gl::VERTEX_ARRAY_BUFFER_BINDING,
        gl::NORMAL_ARRAY_BUFFER_BINDING,
        gl::COLOR_ARRAY_BUFFER_BINDING,
        gl::TEXTURE_COORD_ARRAY_BUFFER_BINDING,
        gl::EDGE_FLAG_ARRAY_BUFFER_BINDING,
    ] {
        assert_eq!(geti(&mut c, p), 0, "{p:#x}");
    }
    c.bind_buffer(gl::PIXEL_UNPACK_BUFFER, 3);
    // Table 2.7's initial values.
    assert_eq!(param(&mut c, gl::PIXEL_UNPACK_BUFFER, gl::BUFFER_SIZE), 0);
    assert_eq!(param(&mut c, gl::PIXEL_UNPACK_BUFFER, gl::BUFFER_USAGE), gl::STATIC_DRAW as i32);
    assert_eq!(param(&mut c, gl::PIXEL_UNPACK_BUFFER, gl::BUFFER_ACCESS), gl::READ_WRITE as i32);
    assert_eq!(param(&mut c, gl::PIXEL_UNPACK_BUFFER, gl::BUFFER_MAPPED), 0);
    assert_eq!(c.get_buffer_pointer(gl::PIXEL_UNPACK_BUFFER, gl::BUFFER_MAP_POINTER), Some(std::ptr::null_mut()));
    assert_eq!(geti(&mut c, gl::PIXEL_UNPACK_BUFFER_BINDING), 3);
    for usage in [
        gl::STREAM_DRAW,
        gl::STREAM_READ,
        gl::STREAM_COPY,
        gl::STATIC_DRAW,
        gl::STATIC_READ,
        gl::STATIC_COPY,
        gl::DYNAMIC_DRAW,
        gl::DYNAMIC_READ,
        gl::DYNAMIC_COPY,
    ] {
        c.buffer_data(gl::PIXEL_UNPACK_BUFFER, 10, None, usage);
        assert_eq!(err(&mut c), gl::NO_ERROR);
        assert_eq!(param(&mut c, gl::PIXEL_UNPACK_BUFFER, gl::BUFFER_USAGE), usage as i32);
    }
    assert_eq!(param(&mut c, gl::PIXEL_UNPACK_BUFFER, gl::BUFFER_SIZE), 10);
    let mut out = [0xFFu8; 10];
    c.get_buffer_sub_data(gl::PIXEL_UNPACK_BUFFER, 0, 10, &mut out);
    assert_eq!(out, [0; 10], "NULL data: glemu zero-fills (the contents are undefined)");
}

#[test]
fn errors_of_every_command() {
    let mut c = ctx(4, 4);
    c.bind_buffer(gl::TEXTURE_2D, 1);
    assert_eq!(err(&mut c), gl::INVALID_ENUM);
    // Nothing bound: INVALID_OPERATION.
    c.buffer_data(gl::ARRAY_BUFFER, 4, None, gl::STATIC_DRAW);
    assert_eq!(err(&mut c), gl::INVALID_OPERATION);
    c.buffer_sub_data(gl::ARRAY_BUFFER, 0, 0, None);
    assert_eq!(err(&mut c), gl::INVALID_OPERATION);
    c.get_buffer_sub_data(gl::ARRAY_BUFFER, 0, 0, &mut []);
    assert_eq!(err(&mut c), gl::INVALID_OPERATION);
    assert!(c.map_buffer(gl::ARRAY_BUFFER, gl::READ_ONLY).is_none());
    assert_eq!(err(&mut c), gl::INVALID_OPERATION);
    assert!(!c.unmap_buffer(gl::ARRAY_BUFFER));
    assert_eq!(err(&mut c), gl::INVALID_OPERATION);
    assert!(c.get_buffer_parameter(gl::ARRAY_BUFFER, gl::BUFFER_SIZE).is_none());
    assert_eq!(err(&mut c), gl::INVALID_OPERATION);
    assert!(c.get_buffer_pointer(gl::ARRAY_BUFFER, gl::BUFFER_MAP_POINTER).is_none());
    assert_eq!(err(&mut c), gl::INVALID_OPERATION);

    buffer(&mut c, gl::ARRAY_BUFFER, &[1, 2, 3, 4, 5, 6, 7, 8]);
    // Bad enums.
    c.buffer_data(gl::TEXTURE_2D, 4, None, gl::STATIC_DRAW);
    assert_eq!(err(&mut c), gl::INVALID_ENUM);
    c.buffer_data(gl::ARRAY_BUFFER, 4, None, gl::READ_ONLY);
    assert_eq!(err(&mut c), gl::INVALID_ENUM, "not a usage");
    c.buffer_sub_data(gl::TEXTURE_2D, 0, 1, Some(&[0]));
    assert_eq!(err(&mut c), gl::INVALID_ENUM);
    assert!(c.map_buffer(gl::ARRAY_BUFFER, gl::STATIC_DRAW).is_none());
    assert_eq!(err(&mut c), gl::INVALID_ENUM, "not an access");
    assert!(c.map_buffer(gl::TEXTURE_2D, gl::READ_ONLY).is_none());
    assert_eq!(err(&mut c), gl::INVALID_ENUM);
    assert!(!c.unmap_buffer(gl::TEXTURE_2D));
    assert_eq!(err(&mut c), gl::INVALID_ENUM);
    assert!(c.get_buffer_parameter(gl::ARRAY_BUFFER, gl::BUFFER_MAP_POINTER).is_none());
    assert_eq!(err(&mut c), gl::INVALID_ENUM, "a pointer is no parameter");
    assert!(c.get_buffer_parameter(gl::TEXTURE_2D, gl::BUFFER_SIZE).is_none());
    assert_eq!(err(&mut c), gl::INVALID_ENUM);
    assert!(c.get_buffer_pointer(gl::ARRAY_BUFFER, gl::BUFFER_SIZE).is_none());
    assert_eq!(err(&mut c), gl::INVALID_ENUM);
    // Bad sizes and ranges (§2.9.2): INVALID_VALUE, nothing changes.
    c.buffer_data(gl::ARRAY_BUFFER, -1, None, gl::STATIC_DRAW);
    assert_eq!(err(&mut c), gl::INVALID_VALUE);
    assert_eq!(param(&mut c, gl::ARRAY_BUFFER, gl::BUFFER_SIZE), 8);
    for (off, size) in [(-1, 1), (0, -1), (7, 2), (9, 0), (isize::MAX, isize::MAX)] {
        c.buffer_sub_data(gl::ARRAY_BUFFER, off, size, Some(&[9, 9]));
        assert_eq!(err(&mut c), gl::INVALID_VALUE, "sub data {off} {size}");
        c.get_buffer_sub_data(gl::ARRAY_BUFFER, off, size, &mut [0, 0]);
        assert_eq!(err(&mut c), gl::INVALID_VALUE, "get sub data {off} {size}");
    }
    c.buffer_sub_data(gl::ARRAY_BUFFER, 8, 0, Some(&[]));
    assert_eq!(err(&mut c), gl::NO_ERROR, "an empty range at the end is in range");
    let mut out = [0u8; 8];
    c.get_buffer_sub_data(gl::ARRAY_BUFFER, 0, 8, &mut out);
    assert_eq!(out, [1, 2, 3, 4, 5, 6, 7, 8]);
    c.buffer_sub_data(gl::ARRAY_BUFFER, 6, 2, Some(&[70, 80]));
    let mut two = [0u8; 2];
    c.get_buffer_sub_data(gl::ARRAY_BUFFER, 6, 2, &mut two);
    assert_eq!(two, [70, 80]);
    // Mapped: mapping again, Sub-data either way are INVALID_OPERATION; unmapping twice too.
    assert!(c.map_buffer(gl::ARRAY_BUFFER, gl::WRITE_ONLY).is_some());
    assert!(c.map_buffer(gl::ARRAY_BUFFER, gl::WRITE_ONLY).is_none());
    assert_eq!(err(&mut c), gl::INVALID_OPERATION);
    c.buffer_sub_data(gl::ARRAY_BUFFER, 0, 1, Some(&[0]));
    assert_eq!(err(&mut c), gl::INVALID_OPERATION);
    c.get_buffer_sub_data(gl::ARRAY_BUFFER, 0, 1, &mut [0]);
    assert_eq!(err(&mut c), gl::INVALID_OPERATION);
    assert!(c.unmap_buffer(gl::ARRAY_BUFFER));
    assert!(!c.unmap_buffer(gl::ARRAY_BUFFER));
    assert_eq!(err(&mut c), gl::INVALID_OPERATION);
    // Between glBegin and glEnd every buffer command is INVALID_OPERATION.
    c.submit(Cmd::Begin(gl::POINTS));
    c.bind_buffer(gl::ARRAY_BUFFER, 0);
    assert_eq!(err(&mut c), gl::INVALID_OPERATION);
    c.gen_buffers(1, &mut [0]);
    assert_eq!(err(&mut c), gl::INVALID_OPERATION);
    c.delete_buffers(1, &[1]);
    assert_eq!(err(&mut c), gl::INVALID_OPERATION);
    assert!(!c.is_buffer(1));
    assert_eq!(err(&mut c), gl::INVALID_OPERATION);
    c.buffer_data(gl::ARRAY_BUFFER, 1, None, gl::STATIC_DRAW);
    assert_eq!(err(&mut c), gl::INVALID_OPERATION);
    c.buffer_sub_data(gl::ARRAY_BUFFER, 0, 1, Some(&[0]));
    assert_eq!(err(&mut c), gl::INVALID_OPERATION);
    assert!(c.map_buffer(gl::ARRAY_BUFFER, gl::READ_ONLY).is_none());
    assert_eq!(err(&mut c), gl::INVALID_OPERATION);
    assert!(c.get_buffer_parameter(gl::ARRAY_BUFFER, gl::BUFFER_SIZE).is_none());
    assert_eq!(err(&mut c), gl::INVALID_OPERATION);
    c.submit(Cmd::End);
    assert_eq!(err(&mut c), gl::NO_ERROR);
    assert!(c.is_buffer(1), "the refused glDeleteBuffers deleted nothing");
    assert_eq!(param(&mut c, gl::ARRAY_BUFFER, gl::BUFFER_SIZE), 8);
}

#[test]
fn map_write_unmap_and_buffer_data_on_a_mapped_buffer() {
    let mut c = ctx(4, 4);
    buffer(&mut c, gl::ELEMENT_ARRAY_BUFFER, &[0; 4]);
    let p = c.map_buffer(gl::ELEMENT_ARRAY_BUFFER, gl::READ_WRITE).unwrap();
    assert_eq!(param(&mut c, gl::ELEMENT_ARRAY_BUFFER, gl::BUFFER_MAPPED), 1);
    assert_eq!(param(&mut c, gl::ELEMENT_ARRAY_BUFFER, gl::BUFFER_ACCESS), gl::READ_WRITE as i32);
    assert_eq!(c.get_buffer_pointer(gl::ELEMENT_ARRAY_BUFFER, gl::BUFFER_MAP_POINTER), Some(p));
    // SAFETY: the mapped store is 4 bytes and stays put until glUnmapBuffer.
    unsafe { std::ptr::copy_nonoverlapping([5u8, 6, 7, 8].as_ptr(), p, 4) };
    assert!(c.unmap_buffer(gl::ELEMENT_ARRAY_BUFFER));
    assert_eq!(c.get_buffer_pointer(gl::ELEMENT_ARRAY_BUFFER, gl::BUFFER_MAP_POINTER), Some(std::ptr::null_mut()));
    let mut out = [0u8; 4];
    c.get_buffer_sub_data(gl::ELEMENT_ARRAY_BUFFER, 0, 4, &mut out);
    assert_eq!(out, [5, 6, 7, 8], "writes through the mapped pointer are in the store");
    assert!(c.map_buffer(gl::ELEMENT_ARRAY_BUFFER, gl::READ_ONLY).is_some());
    assert_eq!(param(&mut c, gl::ELEMENT_ARRAY_BUFFER, gl::BUFFER_ACCESS), gl::READ_ONLY as i32);
    // glBufferData on a mapped buffer unmaps it and replaces the store (GL 3.0 §2.9.2, Mesa).
    c.buffer_data(gl::ELEMENT_ARRAY_BUFFER, 2, Some(&[1, 2]), gl::DYNAMIC_DRAW);
    assert_eq!(err(&mut c), gl::NO_ERROR);
    assert_eq!(param(&mut c, gl::ELEMENT_ARRAY_BUFFER, gl::BUFFER_MAPPED), 0);
    assert_eq!(param(&mut c, gl::ELEMENT_ARRAY_BUFFER, gl::BUFFER_SIZE), 2);
    // Deleting a mapped buffer is allowed (it is unmapped first).
    c.map_buffer(gl::ELEMENT_ARRAY_BUFFER, gl::READ_ONLY).unwrap();
    c.delete_buffers(1, &[1]);
    assert_eq!(err(&mut c), gl::NO_ERROR);
    assert_eq!(geti(&mut c, gl::ELEMENT_ARRAY_BUFFER_BINDING), 0);
}

#[test]
fn arrays_record_the_binding_and_delete_unbinds_everywhere() {
    let mut c = ctx(4, 4);
    let a = buffer(&mut c, gl::ARRAY_BUFFER, &[0; 64]);
    c.array_pointer(ArrayKind::Vertex, 3, gl::FLOAT, 0, 16);
    c.array_pointer(ArrayKind::Color, 4, gl::FLOAT, 0, 0);
    c.bind_buffer(gl::ARRAY_BUFFER, 0);
    c.array_pointer(ArrayKind::Normal, 3, gl::FLOAT, 0, 0x1000);
    c.client_active_texture(gl::TEXTURE1);
    c.bind_buffer(gl::ARRAY_BUFFER, a);
    c.array_pointer(ArrayKind::Tex(usize::MAX), 2, gl::FLOAT, 0, 8);
    c.array_pointer(ArrayKind::Edge, 1, gl::UNSIGNED_BYTE, 0, 4);
    assert_eq!(geti(&mut c, gl::VERTEX_ARRAY_BUFFER_BINDING), a as i32);
    assert_eq!(geti(&mut c, gl::COLOR_ARRAY_BUFFER_BINDING), a as i32);
    assert_eq!(geti(&mut c, gl::NORMAL_ARRAY_BUFFER_BINDING), 0);
    assert_eq!(geti(&mut c, gl::TEXTURE_COORD_ARRAY_BUFFER_BINDING), a as i32, "the client-active unit's");
    assert_eq!(geti(&mut c, gl::EDGE_FLAG_ARRAY_BUFFER_BINDING), a as i32);
    c.client_active_texture(gl::TEXTURE0);
    assert_eq!(geti(&mut c, gl::TEXTURE_COORD_ARRAY_BUFFER_BINDING), 0);
    assert_eq!(c.get_pointer(gl::VERTEX_ARRAY_POINTER), Some(16), "the pointer is the offset");
    // Interleaved arrays take the binding too.
    c.interleaved_arrays(gl::C4F_N3F_V3F, 0, 0);
    assert_eq!(geti(&mut c, gl::NORMAL_ARRAY_BUFFER_BINDING), a as i32);
    assert_eq!(c.get_pointer(gl::VERTEX_ARRAY_POINTER), Some(28));
    c.bind_buffer(gl::ELEMENT_ARRAY_BUFFER, a);
    c.bind_buffer(gl::PIXEL_PACK_BUFFER, a);
    c.bind_buffer(gl::PIXEL_UNPACK_BUFFER, a);
    c.delete_buffers(1, &[a]);
    for p in [
        gl::ARRAY_BUFFER_BINDING,
        gl::ELEMENT_ARRAY_BUFFER_BINDING,
        gl::PIXEL_PACK_BUFFER_BINDING,
        gl::PIXEL_UNPACK_BUFFER_BINDING,
        gl::VERTEX_ARRAY_BUFFER_BINDING,
        gl::NORMAL_ARRAY_BUFFER_BINDING,
        gl::COLOR_ARRAY_BUFFER_BINDING,
        gl::EDGE_FLAG_ARRAY_BUFFER_BINDING,
    ] {
        assert_eq!(geti(&mut c, p), 0, "{p:#x} reverts to 0");
    }
    c.client_active_texture(gl::TEXTURE1);
    assert_eq!(geti(&mut c, gl::TEXTURE_COORD_ARRAY_BUFFER_BINDING), 0);
    assert_eq!(c.get_pointer(gl::VERTEX_ARRAY_POINTER), Some(0), "an orphaned offset is no client address");
    assert!(c.arrays().extents(4).iter().all(|&(_, addr, _)| addr != 28));
}

#[test]
fn client_attrib_saves_the_bindings_of_its_groups() {
    let mut c = ctx(4, 4);
    let a = buffer(&mut c, gl::ARRAY_BUFFER, &[0; 16]);
    let e = buffer(&mut c, gl::ELEMENT_ARRAY_BUFFER, &[0; 16]);
    let p = buffer(&mut c, gl::PIXEL_PACK_BUFFER, &[0; 16]);
    c.array_pointer(ArrayKind::Vertex, 2, gl::FLOAT, 0, 0);
    c.push_client_attrib(gl::CLIENT_VERTEX_ARRAY_BIT);
    c.bind_buffer(gl::ARRAY_BUFFER, 0);
    c.bind_buffer(gl::ELEMENT_ARRAY_BUFFER, 0);
    c.bind_buffer(gl::PIXEL_PACK_BUFFER, 0);
    c.array_pointer(ArrayKind::Vertex, 2, gl::FLOAT, 0, 0);
    c.pop_client_attrib();
    // Table 6.8: the array bindings are vertex-array state; Table 6.17: pack/unpack are pixel-store.
    assert_eq!(geti(&mut c, gl::ARRAY_BUFFER_BINDING), a as i32);
    assert_eq!(geti(&mut c, gl::ELEMENT_ARRAY_BUFFER_BINDING), e as i32);
    assert_eq!(geti(&mut c, gl::VERTEX_ARRAY_BUFFER_BINDING), a as i32);
    assert_eq!(geti(&mut c, gl::PIXEL_PACK_BUFFER_BINDING), 0, "not in CLIENT_VERTEX_ARRAY_BIT");
    c.bind_buffer(gl::PIXEL_PACK_BUFFER, p);
    c.bind_buffer(gl::PIXEL_UNPACK_BUFFER, p);
    c.push_client_attrib(gl::CLIENT_PIXEL_STORE_BIT);
    c.bind_buffer(gl::PIXEL_PACK_BUFFER, 0);
    c.bind_buffer(gl::PIXEL_UNPACK_BUFFER, a);
    c.bind_buffer(gl::ARRAY_BUFFER, e);
    c.pop_client_attrib();
    assert_eq!(geti(&mut c, gl::PIXEL_PACK_BUFFER_BINDING), p as i32);
    assert_eq!(geti(&mut c, gl::PIXEL_UNPACK_BUFFER_BINDING), p as i32);
    assert_eq!(geti(&mut c, gl::ARRAY_BUFFER_BINDING), e as i32, "not in CLIENT_PIXEL_STORE_BIT");
    // A binding saved, then its buffer deleted: the pop restores 0, not a dead name.
    c.push_client_attrib(gl::CLIENT_ALL_ATTRIB_BITS);
    c.delete_buffers(2, &[e, p]);
    c.pop_client_attrib();
    assert_eq!(err(&mut c), gl::NO_ERROR);
    assert_eq!(geti(&mut c, gl::ARRAY_BUFFER_BINDING), 0);
    assert_eq!(geti(&mut c, gl::PIXEL_PACK_BUFFER_BINDING), 0);
    assert_eq!(geti(&mut c, gl::ELEMENT_ARRAY_BUFFER_BINDING), 0);
    assert_eq!(geti(&mut c, gl::VERTEX_ARRAY_BUFFER_BINDING), a as i32);
}

// ----- drawing from buffers

/// Interleaved C4F_N3F_V3F vertices of a lit, coloured fan (4 vertices).
fn fan() -> Vec<f32> {
    let mut v = Vec::new();
    let pts = [[-0.9f32, -0.9], [0.9, -0.7], [0.8, 0.9], [-0.7, 0.6]];
    for (i, p) in pts.iter().enumerate() {
        let t = i as f32 / 3.0;
        v.extend_from_slice(&[1.0 - t, t, 0.5, 1.0, 0.0, t * 0.5, 1.0, p[0], p[1], 0.0]);
    }
    v
}

fn scene(c: &mut Context) {
    run(
        c,
        &[
            Cmd::ClearColor([0.1, 0.1, 0.1, 1.0]),
            Cmd::Clear(gl::COLOR_BUFFER_BIT),
            Cmd::Enable(gl::LIGHTING),
            Cmd::Enable(gl::LIGHT0),
            Cmd::Enable(gl::COLOR_MATERIAL),
            Cmd::Light(gl::LIGHT0, gl::POSITION, P4::F([0.3, 0.5, 1.0, 0.0])),
        ],
    );
    c.set_client_state(gl::VERTEX_ARRAY, true);
    c.set_client_state(gl::NORMAL_ARRAY, true);
    c.set_client_state(gl::COLOR_ARRAY, true);
}

fn pixels(c: &mut Context) -> Vec<u8> {
    let mut out = vec![0u8; 16 * 16 * 4];
    c.read_pixels(0, 0, 16, 16, gl::RGBA, gl::UNSIGNED_BYTE, &mut out);
    assert_eq!(err(c), gl::NO_ERROR);
    out
}

/// The fan drawn three ways from client memory: glDrawArrays, glDrawElements, glArrayElement.
fn client_picture(v: &[u8], idx: &[u8]) -> Vec<u8> {
    let mut c = ctx(16, 16);
    scene(&mut c);
    let addr = v.as_ptr() as usize;
    c.interleaved_arrays(gl::C4F_N3F_V3F, 0, addr);
    let s = ArraySlices::default().set(ArrayKind::Vertex, &v[28..]).set(ArrayKind::Normal, &v[16..]).set(ArrayKind::Color, v);
    c.draw_arrays(gl::TRIANGLE_FAN, 0, 4, &s);
    c.draw_elements(gl::LINE_LOOP, 4, gl::UNSIGNED_BYTE, Indices::Client(idx), &s);
    c.submit(Cmd::Begin(gl::POINTS));
    c.array_element(2, &s);
    c.submit(Cmd::End);
    pixels(&mut c)
}

#[test]
fn buffer_draws_equal_client_draws() {
    let v = floats(&fan());
    let idx = [3u8, 2, 1, 0];
    let want = client_picture(&v, &idx);
    let mut c = ctx(16, 16);
    scene(&mut c);
    // The vertices at an offset in the buffer, the indices at an offset in another.
    let mut store = vec![0xAAu8; 40];
    store.extend_from_slice(&v);
    buffer(&mut c, gl::ARRAY_BUFFER, &store);
    let mut istore = vec![0u8; 3];
    istore.extend_from_slice(&idx);
    buffer(&mut c, gl::ELEMENT_ARRAY_BUFFER, &istore);
    c.interleaved_arrays(gl::C4F_N3F_V3F, 0, 40);
    c.bind_buffer(gl::ARRAY_BUFFER, 0);
    assert!(c.arrays().extents(3).is_empty(), "nothing for the C layer to read");
    let none = ArraySlices::default();
    c.draw_arrays(gl::TRIANGLE_FAN, 0, 4, &none);
    c.draw_elements(gl::LINE_LOOP, 4, gl::UNSIGNED_BYTE, Indices::Buffer(3), &none);
    assert_eq!(c.max_index(gl::UNSIGNED_BYTE, Indices::Buffer(3), 4), Some(3));
    c.submit(Cmd::Begin(gl::POINTS));
    c.array_element(2, &none);
    c.submit(Cmd::End);
    assert_eq!(pixels(&mut c), want, "identical bytes from buffers and from client memory");
    assert_ne!(want, client_picture(&v, &[3, 2, 1, 1]), "the comparison can tell a difference");
}

#[test]
fn separate_buffers_per_array_and_mixed_client_memory() {
    let v = floats(&fan());
    let want = client_picture(&v, &[3, 2, 1, 0]);
    let mut c = ctx(16, 16);
    scene(&mut c);
    // Positions from one buffer, normals from another, colours from client memory.
    let (mut pos, mut nrm) = (Vec::new(), Vec::new());
    for vert in v.chunks(40) {
        pos.extend_from_slice(&vert[28..40]);
        nrm.extend_from_slice(&vert[16..28]);
    }
    buffer(&mut c, gl::ARRAY_BUFFER, &pos);
    c.array_pointer(ArrayKind::Vertex, 3, gl::FLOAT, 0, 0);
    buffer(&mut c, gl::ARRAY_BUFFER, &nrm);
    c.array_pointer(ArrayKind::Normal, 3, gl::FLOAT, 12, 0);
    c.bind_buffer(gl::ARRAY_BUFFER, 0);
    c.array_pointer(ArrayKind::Color, 4, gl::FLOAT, 40, v.as_ptr() as usize);
    let ext = c.arrays().extents(3);
    assert_eq!(ext.len(), 1, "only the colour array is in client memory");
    let s = ArraySlices::default().set(ArrayKind::Color, &v);
    c.draw_arrays(gl::TRIANGLE_FAN, 0, 4, &s);
    c.draw_elements(gl::LINE_LOOP, 4, gl::UNSIGNED_BYTE, Indices::Client(&[3, 2, 1, 0]), &s);
    c.submit(Cmd::Begin(gl::POINTS));
    c.array_element(2, &s);
    c.submit(Cmd::End);
    assert_eq!(pixels(&mut c), want);
}

#[test]
fn mapped_sources_and_out_of_range_reads() {
    let v = floats(&fan());
    let mut c = ctx(16, 16);
    scene(&mut c);
    let before = pixels(&mut c);
    let a = buffer(&mut c, gl::ARRAY_BUFFER, &v);
    c.interleaved_arrays(gl::C4F_N3F_V3F, 0, 0);
    let none = ArraySlices::default();
    c.map_buffer(gl::ARRAY_BUFFER, gl::READ_ONLY).unwrap();
    c.draw_arrays(gl::TRIANGLE_FAN, 0, 4, &none);
    assert_eq!(err(&mut c), gl::INVALID_OPERATION, "drawing from a mapped buffer");
    c.submit(Cmd::Begin(gl::POINTS));
    c.array_element(0, &none);
    assert_eq!(err(&mut c), gl::INVALID_OPERATION);
    c.submit(Cmd::End);
    c.unmap_buffer(gl::ARRAY_BUFFER);
    let e = buffer(&mut c, gl::ELEMENT_ARRAY_BUFFER, &[0, 1, 2]);
    c.map_buffer(gl::ELEMENT_ARRAY_BUFFER, gl::READ_ONLY).unwrap();
    c.draw_elements(gl::TRIANGLES, 3, gl::UNSIGNED_BYTE, Indices::Buffer(0), &none);
    assert_eq!(err(&mut c), gl::INVALID_OPERATION, "indices from a mapped buffer");
    assert_eq!(c.max_index(gl::UNSIGNED_BYTE, Indices::Buffer(0), 3), None, "a mapped store is not read");
    c.unmap_buffer(gl::ELEMENT_ARRAY_BUFFER);
    assert_eq!(pixels(&mut c), before, "the refused draws drew nothing");
    // Past the end: vertices beyond the store are skipped, never read (no crash).
    c.draw_arrays(gl::TRIANGLE_FAN, 3, 1000, &none);
    c.draw_elements(gl::TRIANGLES, 3, gl::UNSIGNED_INT, Indices::Buffer(usize::MAX), &none);
    c.draw_elements(gl::TRIANGLES, 3, gl::UNSIGNED_BYTE, Indices::Buffer(2), &none);
    c.bind_buffer(gl::ARRAY_BUFFER, a);
    c.array_pointer(ArrayKind::Vertex, 3, gl::FLOAT, 0, usize::MAX - 3);
    c.draw_arrays(gl::TRIANGLES, 0, 3, &none);
    assert_eq!(err(&mut c), gl::NO_ERROR);
    assert_eq!(pixels(&mut c), before, "no complete primitive had all its vertices");
    let _ = e;
}

#[test]
fn lists_compile_buffer_draws_as_their_vertices() {
    let v = floats(&fan());
    let want = client_picture(&v, &[3, 2, 1, 0]);
    let mut c = ctx(16, 16);
    scene(&mut c);
    buffer(&mut c, gl::ARRAY_BUFFER, &v);
    c.interleaved_arrays(gl::C4F_N3F_V3F, 0, 0);
    buffer(&mut c, gl::ELEMENT_ARRAY_BUFFER, &[3, 2, 1, 0]);
    let none = ArraySlices::default();
    c.new_list(1, gl::COMPILE);
    c.draw_arrays(gl::TRIANGLE_FAN, 0, 4, &none);
    c.draw_elements(gl::LINE_LOOP, 4, gl::UNSIGNED_BYTE, Indices::Buffer(0), &none);
    c.submit(Cmd::Begin(gl::POINTS));
    c.array_element(2, &none);
    c.submit(Cmd::End);
    c.end_list();
    assert_eq!(err(&mut c), gl::NO_ERROR);
    // The buffers change after compilation; the list keeps what they held (§5.4).
    c.buffer_data(gl::ARRAY_BUFFER, 8, None, gl::STATIC_DRAW);
    c.buffer_data(gl::ELEMENT_ARRAY_BUFFER, 4, Some(&[0, 0, 0, 0]), gl::STATIC_DRAW);
    c.submit(Cmd::CallList(1));
    assert_eq!(pixels(&mut c), want);
}

// ----- pixel buffer objects

#[test]
fn read_pixels_into_a_pack_buffer() {
    let mut c = ctx(4, 4);
    run(&mut c, &[Cmd::ClearColor([0.2, 0.4, 0.6, 1.0]), Cmd::Clear(gl::COLOR_BUFFER_BIT)]);
    let mut want = vec![0u8; 64];
    c.read_pixels(0, 0, 4, 4, gl::RGBA, gl::UNSIGNED_BYTE, &mut want);
    buffer(&mut c, gl::PIXEL_PACK_BUFFER, &[0xEE; 72]);
    let len = c.pixel_pack_size(4, 4, gl::RGBA, gl::UNSIGNED_BYTE);
    assert!(c.with_pack_buffer(8, len, gl::UNSIGNED_BYTE, |c, out| c.read_pixels(0, 0, 4, 4, gl::RGBA, gl::UNSIGNED_BYTE, out)));
    assert_eq!(err(&mut c), gl::NO_ERROR);
    let mut got = vec![0u8; 72];
    c.get_buffer_sub_data(gl::PIXEL_PACK_BUFFER, 0, 72, &mut got);
    assert_eq!(&got[..8], &[0xEE; 8], "bytes before the offset are untouched");
    assert_eq!(&got[8..], &want[..]);
    // Past the end, or mapped: INVALID_OPERATION, nothing written (§4.3.5).
    assert!(c.with_pack_buffer(9, len, gl::UNSIGNED_BYTE, |c, out| c.read_pixels(0, 0, 4, 4, gl::RGBA, gl::UNSIGNED_BYTE, out)));
    assert_eq!(err(&mut c), gl::INVALID_OPERATION);
    assert!(c.with_pack_buffer(usize::MAX, len, gl::UNSIGNED_BYTE, |_, _| panic!("not called")));
    assert_eq!(err(&mut c), gl::INVALID_OPERATION);
    c.map_buffer(gl::PIXEL_PACK_BUFFER, gl::READ_ONLY).unwrap();
    assert!(c.with_pack_buffer(0, len, gl::UNSIGNED_BYTE, |_, _| panic!("not called")));
    assert_eq!(err(&mut c), gl::INVALID_OPERATION);
    c.unmap_buffer(gl::PIXEL_PACK_BUFFER);
    // An offset that is not a multiple of the datum size (ARB_pixel_buffer_object §4.3.2).
    let flen = c.pixel_pack_size(1, 1, gl::RED, gl::FLOAT);
    assert!(c.with_pack_buffer(2, flen, gl::FLOAT, |_, _| panic!("misaligned")));
    assert_eq!(err(&mut c), gl::INVALID_OPERATION);
    assert!(c.with_pack_buffer(4, flen, gl::FLOAT, |c, out| c.read_pixels(0, 0, 1, 1, gl::RED, gl::FLOAT, out)));
    assert_eq!(err(&mut c), gl::NO_ERROR);
    // An empty rectangle accesses nothing: no range error wherever it points.
    let zero = c.pixel_pack_size(0, 0, gl::RGBA, gl::UNSIGNED_BYTE);
    assert!(c.with_pack_buffer(1000, zero, gl::UNSIGNED_BYTE, |c, out| c.read_pixels(0, 0, 0, 0, gl::RGBA, gl::UNSIGNED_BYTE, out)));
    assert_eq!(err(&mut c), gl::NO_ERROR);
    // Bad arguments are the command's own errors.
    assert!(c.with_pack_buffer(0, None, gl::BITMAP + 7, |c, out| c.read_pixels(0, 0, 4, 4, gl::RGBA, gl::BITMAP + 7, out)));
    assert_eq!(err(&mut c), gl::INVALID_ENUM);
    c.bind_buffer(gl::PIXEL_PACK_BUFFER, 0);
    assert!(!c.with_pack_buffer(0, len, gl::UNSIGNED_BYTE, |_, _| panic!("no pack buffer: client memory")));
}

fn texels() -> Vec<u8> {
    (0..4 * 4 * 4).map(|i| (i * 13 % 251) as u8).collect()
}

#[test]
fn textures_from_an_unpack_buffer() {
    let mut c = ctx(4, 4);
    let t = texels();
    let mut store = vec![0u8; 4];
    store.extend_from_slice(&t);
    buffer(&mut c, gl::PIXEL_UNPACK_BUFFER, &store);
    let len = c.tex_image_unpack_size(4, 4, gl::RGBA, gl::UNSIGNED_BYTE);
    let up = c.with_unpack_buffer(4, len, gl::UNSIGNED_BYTE, |c, d| c.tex_image(2, gl::TEXTURE_2D, 0, gl::RGBA as i32, 4, 4, 0, gl::RGBA, gl::UNSIGNED_BYTE, Some(d)));
    assert_eq!(up, Some(()));
    assert_eq!(err(&mut c), gl::NO_ERROR);
    let mut out = vec![0u8; 64];
    c.get_tex_image(gl::TEXTURE_2D, 0, gl::RGBA, gl::UNSIGNED_BYTE, &mut out);
    assert_eq!(out, t);
    // A sub-image from offset 0 of a 2×1 block.
    let len = c.tex_image_unpack_size(2, 1, gl::RGBA, gl::UNSIGNED_BYTE);
    c.with_unpack_buffer(0, len, gl::UNSIGNED_BYTE, |c, d| c.tex_sub_image(2, gl::TEXTURE_2D, 0, 1, 1, 2, 1, gl::RGBA, gl::UNSIGNED_BYTE, Some(d)));
    c.get_tex_image(gl::TEXTURE_2D, 0, gl::RGBA, gl::UNSIGNED_BYTE, &mut out);
    assert_eq!(&out[20..28], &store[..8]);
    // Out of range and mapped: INVALID_OPERATION, the image unchanged.
    let len = c.tex_image_unpack_size(4, 4, gl::RGBA, gl::UNSIGNED_BYTE);
    assert_eq!(c.with_unpack_buffer(5, len, gl::UNSIGNED_BYTE, |_, _| panic!("not called")), Some(()));
    assert_eq!(err(&mut c), gl::INVALID_OPERATION);
    c.map_buffer(gl::PIXEL_UNPACK_BUFFER, gl::WRITE_ONLY).unwrap();
    assert_eq!(c.with_unpack_buffer(0, len, gl::UNSIGNED_BYTE, |_, _| panic!("not called")), Some(()));
    assert_eq!(err(&mut c), gl::INVALID_OPERATION);
    c.unmap_buffer(gl::PIXEL_UNPACK_BUFFER);
    let slen = c.tex_image_unpack_size(1, 1, gl::RGB, gl::UNSIGNED_SHORT_5_6_5);
    assert_eq!(c.with_unpack_buffer(1, slen, gl::UNSIGNED_SHORT_5_6_5, |_, _| panic!("misaligned")), Some(()));
    assert_eq!(err(&mut c), gl::INVALID_OPERATION);
    // glGetTexImage into a pack buffer.
    buffer(&mut c, gl::PIXEL_PACK_BUFFER, &[0; 64]);
    let n = c.tex_image_pack_size(gl::TEXTURE_2D, 0, gl::RGBA, gl::UNSIGNED_BYTE);
    assert!(c.with_pack_buffer(0, Some(n), gl::UNSIGNED_BYTE, |c, o| c.get_tex_image(gl::TEXTURE_2D, 0, gl::RGBA, gl::UNSIGNED_BYTE, o)));
    let mut packed = vec![0u8; 64];
    c.get_buffer_sub_data(gl::PIXEL_PACK_BUFFER, 0, 64, &mut packed);
    assert_eq!(packed, out);
}

#[test]
fn a_list_reads_the_unpack_buffer_when_compiled() {
    let mut c = ctx(4, 4);
    let t = texels();
    buffer(&mut c, gl::PIXEL_UNPACK_BUFFER, &t);
    let len = c.tex_image_unpack_size(4, 4, gl::RGBA, gl::UNSIGNED_BYTE);
    c.new_list(1, gl::COMPILE);
    c.with_unpack_buffer(0, len, gl::UNSIGNED_BYTE, |c, d| c.tex_image(2, gl::TEXTURE_2D, 0, gl::RGBA as i32, 4, 4, 0, gl::RGBA, gl::UNSIGNED_BYTE, Some(d)));
    c.end_list();
    c.buffer_sub_data(gl::PIXEL_UNPACK_BUFFER, 0, 64, Some(&[0; 64]));
    assert_eq!(err(&mut c), gl::NO_ERROR);
    c.submit(Cmd::CallList(1));
    let mut out = vec![0u8; 64];
    c.get_tex_image(gl::TEXTURE_2D, 0, gl::RGBA, gl::UNSIGNED_BYTE, &mut out);
    assert_eq!(out, t, "the texels the buffer held at glNewList time");
}

#[test]
fn bitmaps_from_an_unpack_buffer() {
    let draw = |pbo: bool| {
        let mut c = ctx(8, 8);
        run(&mut c, &[Cmd::Ortho([0.0, 8.0, 0.0, 8.0, -1.0, 1.0]), Cmd::RasterPos([1.0, 1.0, 0.0, 1.0])]);
        c.pixel_store(gl::UNPACK_ALIGNMENT, 1.0);
        let bits = [0b1010_0000u8, 0b0101_0000, 0b1111_0000, 0b1001_0000];
        if pbo {
            let mut store = vec![0u8; 2];
            store.extend_from_slice(&bits);
            buffer(&mut c, gl::PIXEL_UNPACK_BUFFER, &store);
            let len = c.bitmap_size(4, 4);
            c.with_unpack_buffer(2, Some(len), gl::BITMAP, |c, d| c.bitmap(4, 4, 0.0, 0.0, 0.0, 0.0, Some(d)));
        } else {
            c.bitmap(4, 4, 0.0, 0.0, 0.0, 0.0, Some(&bits));
        }
        assert_eq!(err(&mut c), gl::NO_ERROR);
        let mut out = vec![0u8; 256];
        c.read_pixels(0, 0, 8, 8, gl::RGBA, gl::UNSIGNED_BYTE, &mut out);
        out
    };
    let want = draw(false);
    assert!(want.iter().any(|&b| b == 255));
    assert_eq!(draw(true), want);
}
