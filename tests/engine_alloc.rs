//! After warm-up, a frame allocates nothing on the heap: counted by a global allocator
//! that wraps the system's. Its own test binary, so no other test's allocations count.

use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};

use pvhpose::backend::{BackendKind, BackendOptions};
use pvhpose::engine::{Engine, EngineOptions, Frame};
use pvhpose::MatteView;
use pvhpose_synth::dataset;
use pvhpose_synth::library::Split;
use pvhpose_synth::rigs;
use pvhpose_synth::sample::{Generator, SampleConfig, SequenceConfig};
use pvhpose_tests::data;

struct Counting;

static COUNTING: AtomicBool = AtomicBool::new(false);
static ALLOCS: AtomicUsize = AtomicUsize::new(0);
static BYTES: AtomicUsize = AtomicUsize::new(0);

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        if COUNTING.load(Ordering::Relaxed) {
            ALLOCS.fetch_add(1, Ordering::Relaxed);
            BYTES.fetch_add(layout.size(), Ordering::Relaxed);
        }
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        if COUNTING.load(Ordering::Relaxed) {
            ALLOCS.fetch_add(1, Ordering::Relaxed);
            BYTES.fetch_add(new_size, Ordering::Relaxed);
        }
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

/// Steady frames counted per scale, after 3 of warm-up: the rayon pool that builds the
/// PVH, for one, could allocate once every few dozen frames.
const STEADY_FRAMES: usize = 130;

/// The default engine on the native backend (named: the default is tract on CPUs the
/// native executor has no vector kernels for), LSTM on, 2 threads, every thread of the
/// process counted (the allocator is global): not one heap allocation per frame once warm.
/// Run with `PVHPOSE_KERNEL=portable` (or `avx2`) to count another set of kernels.
#[test]
fn a_steady_state_frame_allocates_nothing() {
    let rig = rigs::preset("ring8").unwrap();
    let clips = dataset::load_clips(&data("mocap"), Split::TestUnseen).unwrap();
    let cfg = SampleConfig {
        truth_res: vec![32],
        sequence: Some(SequenceConfig { len: 8, fps: 30.0 }),
        ..Default::default()
    };
    let gen = Generator::new(&rig, clips, Split::TestUnseen, 2, cfg).unwrap();
    let samples = dataset::make_range(&gen, 0..8, true).unwrap();
    let frames: Vec<Vec<MatteView>> = samples
        .iter()
        .map(|s| {
            gen.rig()
                .cameras()
                .iter()
                .zip(s.mattes.as_ref().unwrap())
                .map(|(c, m)| MatteView::f32(m, c.width(), c.height(), c.width() as usize).unwrap())
                .collect()
        })
        .collect();
    // Forth and back over the clip (the motion reverses smoothly, so the track is kept):
    // enough frames to catch an allocation made once every few dozen frames.
    let n = frames.len();
    let order: Vec<usize> = (1..n).chain((0..n - 1).rev()).collect();
    for scale in [1, 2, 4] {
        let opts = EngineOptions {
            scale,
            backend: BackendOptions {
                kind: BackendKind::Native,
                ..BackendOptions::default()
            },
            ..Default::default()
        };
        let mut engine = Engine::new(gen.rig(), opts).unwrap();
        for v in &frames[..3] {
            assert_eq!(engine.process(&Frame::new(v)).unwrap().len(), 1);
        }
        ALLOCS.store(0, Ordering::SeqCst);
        BYTES.store(0, Ordering::SeqCst);
        COUNTING.store(true, Ordering::SeqCst);
        let mut people = 0;
        let steady = STEADY_FRAMES;
        for &i in order.iter().cycle().take(steady) {
            people += engine
                .process(&Frame::new(&frames[i]))
                .map(|p| p.len())
                .unwrap_or(0);
        }
        COUNTING.store(false, Ordering::SeqCst);
        let (n, bytes) = (ALLOCS.load(Ordering::SeqCst), BYTES.load(Ordering::SeqCst));
        println!("x{scale}: {n} allocations, {bytes} bytes over {steady} frames");
        assert_eq!(people, steady);
        assert_eq!(
            n, 0,
            "x{scale}: {n} heap allocations ({bytes} bytes) in the steady state"
        );
    }
}
