//! `pvh_engine`: the per-frame pipeline, made from a rig and settings.

use nalgebra::Point3;
use sdk::{Engine, EngineOptions, Frame, MatteView};

use crate::frame::{matte_view, pvh_matte};
use crate::options::pvh_engine_options;
use crate::rig::pvh_rig;
use crate::status::{
    free_handle, guard, handle, handle_mut, invalid, null, out_ptr, pvh_status, Fail,
};

/// An engine (opaque). May be used from any thread, by one thread at a time: calls on one
/// engine must not overlap. Different engines are independent.
pub struct pvh_engine {
    pub(crate) engine: Engine,
    /// The frame's views, kept to reuse their allocation; empty between calls (see
    /// `pvh_engine_process`).
    views: Vec<MatteView<'static>>,
    /// The caller's box centres, likewise reused.
    centres: Vec<Point3<f64>>,
}

/// Most matte entries `pvh_engine_process` reads (a bound on what its pointer must hold,
/// above any rig's camera count).
use sdk::rig::MAX_CAMERAS as MAX_MATTES;

/// Create an engine for `rig` (copied) with `options` (copied; NULL: the defaults of
/// `pvh_engine_options_new`). Loads and checks the models. Free with
/// `pvh_engine_free`.
///
/// # Safety
/// `rig` is NULL or a live rig; `options` is NULL or live settings; `out` is NULL or a
/// writable `pvh_engine *`.
#[no_mangle]
pub unsafe extern "C" fn pvh_engine_new(
    rig: *const pvh_rig,
    options: *const pvh_engine_options,
    out: *mut *mut pvh_engine,
) -> pvh_status {
    guard(|| {
        // SAFETY: the caller's contract above.
        let out = unsafe { out_ptr(out, "out") }?;
        // SAFETY: the caller's contract above.
        let rig = unsafe { handle(rig, "rig") }?;
        // SAFETY: the caller's contract above.
        let opts = match unsafe { options.as_ref() } {
            Some(o) => o.options.clone(),
            None => EngineOptions::default(),
        };
        let max_people = opts.max_people;
        let engine = Engine::new(&rig.rig, opts)?;
        *out = Box::into_raw(Box::new(pvh_engine {
            views: Vec::with_capacity(rig.rig.len()),
            centres: Vec::with_capacity(max_people),
            engine,
        }));
        Ok(())
    })
}

/// Release an engine (NULL: nothing).
///
/// # Safety
/// `engine` is NULL or an engine from this library not yet freed; not used afterwards.
#[no_mangle]
pub unsafe extern "C" fn pvh_engine_free(engine: *mut pvh_engine) {
    // SAFETY: the caller's contract above; engines are made by Box::into_raw in this module.
    unsafe { free_handle(engine) }
}

/// Process one frame: `count` mattes, one per rig camera in rig order; optionally
/// `box_count` box centres (`boxes`: x y z world metres each; at most the engine's
/// `max_people`, else `PVH_STATUS_INVALID_ARGUMENT`) from your own tracker (NULL and 0:
/// the engine finds the people).
/// `*people` receives the number of people; read each with
/// `pvh_engine_person`. On failure the previous results are cleared and
/// the engine stays usable.
///
/// # Safety
/// `engine` is NULL or a live engine used by no other thread now; `mattes` is NULL or
/// `count` mattes, each of whose `data` is NULL or as documented at `pvh_matte`; `boxes` is
/// NULL or `3 * box_count` doubles; `people` is NULL or a writable size_t.
#[no_mangle]
pub unsafe extern "C" fn pvh_engine_process(
    engine: *mut pvh_engine,
    mattes: *const pvh_matte,
    count: usize,
    boxes: *const f64,
    box_count: usize,
    people: *mut usize,
) -> pvh_status {
    guard(|| {
        // SAFETY: the caller's contract above.
        let e = unsafe { handle_mut(engine, "engine") }?;
        // SAFETY: the caller's contract above.
        let people = unsafe { out_ptr(people, "people") }?;
        if mattes.is_null() {
            return Err(null("mattes"));
        }
        if boxes.is_null() && box_count > 0 {
            return Err(null("boxes"));
        }
        if count > MAX_MATTES {
            return Err(invalid(format!(
                "`count` is {count}; expected one matte per camera ({})",
                e.engine.rig().len()
            )));
        }
        let max_people = e.engine.options().max_people;
        if box_count > max_people {
            return Err(invalid(format!(
                "`box_count` is {box_count}; expected at most max_people ({max_people}, \
                 pvh_engine_options_set_max_people), one box per person to process"
            )));
        }
        // SAFETY: not NULL; the caller gives `count` (bounded above) mattes at `mattes`.
        let ms = unsafe { std::slice::from_raw_parts(mattes, count) };
        e.centres.clear();
        if box_count > 0 {
            // SAFETY: not NULL; the caller gives 3 * box_count doubles (box_count is at most
            // max_people, 64, so the product cannot overflow).
            let b = unsafe { std::slice::from_raw_parts(boxes, 3 * box_count) };
            e.centres
                .extend(b.chunks_exact(3).map(|c| Point3::new(c[0], c[1], c[2])));
        }
        let mut views = std::mem::take(&mut e.views);
        let result = (|| {
            for (k, m) in ms.iter().enumerate() {
                // SAFETY: the caller's contract above; the 'static lifetime is never
                // observed past this call, because `views` is cleared below before the
                // caller's buffers may change.
                views.push(unsafe { matte_view(m, k) }?);
            }
            let frame = Frame {
                mattes: &views,
                subjects: (box_count > 0).then_some(&e.centres[..]),
            };
            // The engine checks the count against the rig (and clears its results on failure).
            e.engine
                .process(&frame)
                .map(|p| p.len())
                .map_err(Fail::from)
        })();
        views.clear();
        e.views = views;
        *people = result?;
        Ok(())
    })
}

/// End every track of `engine` (after a cut): the next frame starts new tracks.
///
/// # Safety
/// `engine` is NULL or a live engine used by no other thread now.
#[no_mangle]
pub unsafe extern "C" fn pvh_engine_reset(engine: *mut pvh_engine) -> pvh_status {
    guard(|| {
        // SAFETY: the caller's contract above.
        let e = unsafe { handle_mut(engine, "engine") }?;
        e.engine.reset();
        Ok(())
    })
}
