//! Occlusion queries (GL 1.5 §4.1.7, §6.1.12): every error case, the query state, display
//! lists, and exact counts (the counts against Mesa: rig/tests/c_programs.rs, osm_occlusion).

use crate::{ctx, run};
use glemu::gl_enums as gl;
use glemu::Cmd;

fn gen(c: &mut glemu::Context, n: usize) -> Vec<u32> {
    let mut v = vec![0; n];
    c.gen_queries(n as i32, &mut v);
    v
}

fn quad(x0: f32, y0: f32, x1: f32, y1: f32, z: f32) -> Vec<Cmd> {
    vec![
        Cmd::Begin(gl::QUADS),
        Cmd::Vertex([x0, y0, z, 1.0]),
        Cmd::Vertex([x1, y0, z, 1.0]),
        Cmd::Vertex([x1, y1, z, 1.0]),
        Cmd::Vertex([x0, y1, z, 1.0]),
        Cmd::End,
    ]
}

fn result(c: &mut glemu::Context, id: u32) -> u64 {
    let r = c.get_query_object(id, gl::QUERY_RESULT);
    assert_eq!(c.get_error(), gl::NO_ERROR);
    r.unwrap()
}

#[test]
fn names_and_is_query() {
    let mut c = ctx(4, 4);
    let ids = gen(&mut c, 3);
    assert_eq!(ids, vec![1, 2, 3]);
    assert!(!c.is_query(ids[0]), "a generated name is no object until BeginQuery (§4.1.7)");
    assert!(!c.is_query(0));
    run(&mut c, &[Cmd::BeginQuery(gl::SAMPLES_PASSED, ids[0]), Cmd::EndQuery(gl::SAMPLES_PASSED)]);
    assert!(c.is_query(ids[0]));
    // A name never generated becomes a query object by BeginQuery (GL 2.1).
    assert_eq!(run(&mut c, &[Cmd::BeginQuery(gl::SAMPLES_PASSED, 77), Cmd::EndQuery(gl::SAMPLES_PASSED)]), gl::NO_ERROR);
    assert!(c.is_query(77));
    assert_eq!(gen(&mut c, 2), vec![4, 5], "names in use are not given again");
    c.delete_queries(2, &[ids[0], 1234]);
    assert_eq!(c.get_error(), gl::NO_ERROR, "unused names are ignored");
    assert!(!c.is_query(ids[0]));
    c.gen_queries(-1, &mut []);
    assert_eq!(c.get_error(), gl::INVALID_VALUE);
    c.delete_queries(-1, &[]);
    assert_eq!(c.get_error(), gl::INVALID_VALUE);
}

#[test]
fn begin_end_errors() {
    let mut c = ctx(4, 4);
    assert_eq!(run(&mut c, &[Cmd::BeginQuery(gl::TEXTURE_2D, 1)]), gl::INVALID_ENUM);
    assert_eq!(run(&mut c, &[Cmd::BeginQuery(gl::SAMPLES_PASSED, 0)]), gl::INVALID_OPERATION, "name 0");
    assert_eq!(run(&mut c, &[Cmd::EndQuery(gl::SAMPLES_PASSED)]), gl::INVALID_OPERATION, "none active");
    assert_eq!(run(&mut c, &[Cmd::BeginQuery(gl::SAMPLES_PASSED, 1)]), gl::NO_ERROR);
    assert_eq!(run(&mut c, &[Cmd::BeginQuery(gl::SAMPLES_PASSED, 2)]), gl::INVALID_OPERATION, "one active already");
    assert_eq!(run(&mut c, &[Cmd::BeginQuery(gl::SAMPLES_PASSED, 1)]), gl::INVALID_OPERATION, "itself active");
    assert_eq!(c.get_query(gl::SAMPLES_PASSED, gl::CURRENT_QUERY), Some(1), "failed calls change nothing");
    assert_eq!(run(&mut c, &[Cmd::EndQuery(gl::TEXTURE_2D)]), gl::INVALID_ENUM);
    assert_eq!(run(&mut c, &[Cmd::EndQuery(gl::SAMPLES_PASSED)]), gl::NO_ERROR);
    assert_eq!(c.get_query(gl::SAMPLES_PASSED, gl::CURRENT_QUERY), Some(0));
}

#[test]
fn query_state_errors() {
    let mut c = ctx(4, 4);
    assert_eq!(c.get_query(gl::SAMPLES_PASSED, gl::QUERY_COUNTER_BITS), Some(64));
    assert_eq!(c.get_query(gl::SAMPLES_PASSED, gl::CURRENT_QUERY), Some(0));
    assert_eq!(c.get_error(), gl::NO_ERROR);
    assert_eq!(c.get_query(gl::TEXTURE_2D, gl::CURRENT_QUERY), None);
    assert_eq!(c.get_error(), gl::INVALID_ENUM);
    assert_eq!(c.get_query(gl::SAMPLES_PASSED, gl::QUERY_RESULT), None);
    assert_eq!(c.get_error(), gl::INVALID_ENUM);
    // GetQueryObject: not a query object, the active one, a bad pname.
    let ids = gen(&mut c, 1);
    assert_eq!(c.get_query_object(ids[0], gl::QUERY_RESULT), None);
    assert_eq!(c.get_error(), gl::INVALID_OPERATION, "generated but never begun");
    assert_eq!(c.get_query_object(99, gl::QUERY_RESULT_AVAILABLE), None);
    assert_eq!(c.get_error(), gl::INVALID_OPERATION, "unused name");
    run(&mut c, &[Cmd::BeginQuery(gl::SAMPLES_PASSED, ids[0])]);
    assert_eq!(c.get_query_object(ids[0], gl::QUERY_RESULT), None);
    assert_eq!(c.get_error(), gl::INVALID_OPERATION, "active");
    run(&mut c, &[Cmd::EndQuery(gl::SAMPLES_PASSED)]);
    assert_eq!(c.get_query_object(ids[0], gl::CURRENT_QUERY), None);
    assert_eq!(c.get_error(), gl::INVALID_ENUM);
    assert_eq!(c.get_query_object(ids[0], gl::QUERY_RESULT_AVAILABLE), Some(1));
    assert_eq!(c.get_query_object(ids[0], gl::QUERY_RESULT), Some(0));
    assert_eq!(c.get_error(), gl::NO_ERROR);
}

#[test]
fn inside_begin_end_every_query_call_is_invalid_operation() {
    let mut c = ctx(4, 4);
    run(&mut c, &[Cmd::BeginQuery(gl::SAMPLES_PASSED, 1), Cmd::EndQuery(gl::SAMPLES_PASSED)]);
    c.submit(Cmd::Begin(gl::TRIANGLES));
    assert_eq!(run(&mut c, &[Cmd::BeginQuery(gl::SAMPLES_PASSED, 2)]), gl::INVALID_OPERATION);
    assert_eq!(run(&mut c, &[Cmd::EndQuery(gl::SAMPLES_PASSED)]), gl::INVALID_OPERATION);
    c.gen_queries(1, &mut [0]);
    assert_eq!(c.get_error(), gl::INVALID_OPERATION);
    c.delete_queries(1, &[1]);
    assert_eq!(c.get_error(), gl::INVALID_OPERATION);
    assert!(!c.is_query(1));
    assert_eq!(c.get_error(), gl::INVALID_OPERATION);
    assert_eq!(c.get_query(gl::SAMPLES_PASSED, gl::CURRENT_QUERY), None);
    assert_eq!(c.get_error(), gl::INVALID_OPERATION);
    assert_eq!(c.get_query_object(1, gl::QUERY_RESULT), None);
    assert_eq!(c.get_error(), gl::INVALID_OPERATION);
    c.submit(Cmd::End);
    assert!(c.is_query(1), "the failed delete did nothing");
}

#[test]
fn counts_are_exact_and_restart() {
    // 16 × 16 buffer, identity matrices: a quad over x, y ∈ [−0.5, 0.5] covers 8 × 8 pixels.
    let mut c = ctx(16, 16);
    run(&mut c, &[Cmd::Enable(gl::DEPTH_TEST), Cmd::Clear(gl::DEPTH_BUFFER_BIT)]);
    run(&mut c, &[Cmd::BeginQuery(gl::SAMPLES_PASSED, 1)]);
    run(&mut c, &quad(-0.5, -0.5, 0.5, 0.5, 0.0));
    run(&mut c, &[Cmd::EndQuery(gl::SAMPLES_PASSED)]);
    assert_eq!(result(&mut c, 1), 64);
    // Behind it (LESS fails), then the left half in front: 32.
    run(&mut c, &[Cmd::BeginQuery(gl::SAMPLES_PASSED, 2)]);
    run(&mut c, &quad(-0.5, -0.5, 0.5, 0.5, 0.5));
    run(&mut c, &quad(-0.5, -0.5, 0.0, 0.5, -0.5));
    run(&mut c, &[Cmd::EndQuery(gl::SAMPLES_PASSED)]);
    assert_eq!(result(&mut c, 2), 32);
    assert_eq!(result(&mut c, 1), 64, "a result stays until the name is begun again");
    // Depth test off: every fragment, overlaps counted twice; the name restarts at 0.
    run(&mut c, &[Cmd::Disable(gl::DEPTH_TEST), Cmd::BeginQuery(gl::SAMPLES_PASSED, 1)]);
    run(&mut c, &quad(-0.5, -0.5, 0.5, 0.5, 0.5));
    run(&mut c, &quad(-1.0, -1.0, 1.0, 1.0, 0.5));
    run(&mut c, &[Cmd::EndQuery(gl::SAMPLES_PASSED)]);
    assert_eq!(result(&mut c, 1), 64 + 256);
    // Nothing drawn between Begin and End: 0. Drawing after End is not counted.
    run(&mut c, &[Cmd::BeginQuery(gl::SAMPLES_PASSED, 3), Cmd::EndQuery(gl::SAMPLES_PASSED)]);
    run(&mut c, &quad(-1.0, -1.0, 1.0, 1.0, 0.5));
    assert_eq!(result(&mut c, 3), 0);
}

#[test]
fn deleting_the_active_query_ends_it() {
    let mut c = ctx(8, 8);
    run(&mut c, &[Cmd::BeginQuery(gl::SAMPLES_PASSED, 5)]);
    c.delete_queries(1, &[5]);
    assert_eq!(c.get_error(), gl::NO_ERROR);
    assert_eq!(c.get_query(gl::SAMPLES_PASSED, gl::CURRENT_QUERY), Some(0));
    assert!(!c.is_query(5));
    assert_eq!(run(&mut c, &[Cmd::EndQuery(gl::SAMPLES_PASSED)]), gl::INVALID_OPERATION);
    assert_eq!(run(&mut c, &[Cmd::BeginQuery(gl::SAMPLES_PASSED, 6)]), gl::NO_ERROR);
}

#[test]
fn begin_and_end_are_compiled_into_lists() {
    let mut c = ctx(16, 16);
    c.new_list(1, gl::COMPILE);
    run(&mut c, &[Cmd::BeginQuery(gl::SAMPLES_PASSED, 9)]);
    run(&mut c, &quad(-0.5, -0.5, 0.5, 0.5, 0.0));
    run(&mut c, &[Cmd::EndQuery(gl::SAMPLES_PASSED)]);
    c.end_list();
    assert_eq!(c.get_error(), gl::NO_ERROR);
    assert!(!c.is_query(9), "COMPILE does not execute");
    run(&mut c, &[Cmd::CallList(1)]);
    assert_eq!(result(&mut c, 9), 64);
}

/// An active query changes which fragment path runs, never the pixels.
#[test]
fn counting_leaves_the_pixels_unchanged() {
    let draw = |count: bool| {
        let mut c = ctx(32, 32);
        run(&mut c, &[
            Cmd::Enable(gl::DEPTH_TEST),
            Cmd::Enable(gl::BLEND),
            Cmd::BlendFuncSeparate(gl::SRC_ALPHA, gl::ONE_MINUS_SRC_ALPHA, gl::ONE, gl::ZERO),
            Cmd::Clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT),
        ]);
        if count {
            run(&mut c, &[Cmd::BeginQuery(gl::SAMPLES_PASSED, 1)]);
        }
        for (k, z) in [0.3f32, -0.2, 0.1].into_iter().enumerate() {
            let o = k as f32 * 0.2;
            run(&mut c, &[Cmd::Color([0.9 - o, 0.3 + o, 0.5, 0.6])]);
            run(&mut c, &[
                Cmd::Begin(gl::TRIANGLES),
                Cmd::Vertex([-0.9 + o, -0.8, z, 1.0]),
                Cmd::Color([0.1, 0.8, 0.3 + o, 0.7]),
                Cmd::Vertex([0.7 + o, -0.6 + o, -z, 1.0]),
                Cmd::Vertex([-0.2, 0.9 - o, z, 1.0]),
                Cmd::End,
            ]);
        }
        if count {
            run(&mut c, &[Cmd::EndQuery(gl::SAMPLES_PASSED)]);
            assert!(result(&mut c, 1) > 300);
        }
        let mut px = vec![0u8; 32 * 32 * 4];
        c.read_pixels(0, 0, 32, 32, gl::RGBA, gl::UNSIGNED_BYTE, &mut px);
        px
    };
    assert_eq!(draw(true), draw(false));
}
