//! A fixed team of threads for the per-frame work (a native network here; the SDK's PVH
//! and subject search use it too): `run(n, f)` calls `f(0)..f(n-1)` spread over the team
//! and the calling thread, and returns when all have returned.
//!
//! Made at load, so that a run allocates nothing: one mutex, two condition variables and
//! an atomic task counter (futexes on Linux). Spawning per run, or handing work to rayon
//! from outside its pool (its injector queue allocates a block every 63 jobs), would not
//! be. Idle workers sleep on the condition variable: they take no CPU from the rest of
//! the pipeline between layers.

use std::panic::{catch_unwind, AssertUnwindSafe};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Arc, Condvar, Mutex, MutexGuard};
use std::thread::JoinHandle;

/// The job being run: a borrowed closure whose lifetime `run` guarantees by not returning
/// before every worker is done with it.
#[derive(Clone, Copy)]
struct Job {
    f: *const (dyn Fn(usize) + Sync + 'static),
    tasks: usize,
}

// SAFETY: the closure is `Sync` and outlives every use (see `Workers::run`).
unsafe impl Send for Job {}

struct State {
    generation: u64,
    job: Option<Job>,
    busy: usize,
    panicked: bool,
    stop: bool,
}

struct Shared {
    state: Mutex<State>,
    wake: Condvar,
    done: Condvar,
    next: AtomicUsize,
}

impl Shared {
    fn lock(&self) -> MutexGuard<'_, State> {
        // Nothing panics while holding the lock; a poisoned one still holds valid state.
        self.state.lock().unwrap_or_else(|e| e.into_inner())
    }

    /// Takes tasks until none are left.
    fn drain(&self, job: Job) {
        loop {
            let i = self.next.fetch_add(1, Ordering::Relaxed);
            if i >= job.tasks {
                break;
            }
            // SAFETY: `run` keeps the closure alive until every worker has left `drain`.
            unsafe { (*job.f)(i) };
        }
    }
}

/// A team of `threads - 1` workers plus the caller.
pub struct Workers {
    shared: Arc<Shared>,
    threads: Vec<JoinHandle<()>>,
}

impl std::fmt::Debug for Workers {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "Workers({} threads)", self.threads.len() + 1)
    }
}

impl Workers {
    /// `threads` in all, the caller included (1: no thread is started).
    pub fn new(threads: usize) -> std::io::Result<Workers> {
        let shared = Arc::new(Shared {
            state: Mutex::new(State {
                generation: 0,
                job: None,
                busy: 0,
                panicked: false,
                stop: false,
            }),
            wake: Condvar::new(),
            done: Condvar::new(),
            next: AtomicUsize::new(0),
        });
        let mut team = Workers {
            shared,
            threads: Vec::new(),
        };
        for k in 1..threads.max(1) {
            let shared = Arc::clone(&team.shared);
            let t = std::thread::Builder::new()
                .name(format!("pvhpose-team-{k}"))
                .spawn(move || worker(&shared))?;
            team.threads.push(t);
        }
        Ok(team)
    }

    /// Threads in the team, the caller included.
    pub fn threads(&self) -> usize {
        self.threads.len() + 1
    }

    /// Runs `f(i)` for every `i < tasks` on the team; panics if any call panicked (after
    /// all have finished), which the backend's guard turns into an error.
    pub fn run(&self, tasks: usize, f: &(dyn Fn(usize) + Sync)) {
        if self.threads.is_empty() || tasks <= 1 {
            (0..tasks).for_each(f);
            return;
        }
        // SAFETY: only the lifetime is erased; this function does not return before
        // `busy` is back to 0, i.e. before every worker has stopped calling `f`.
        let f: *const (dyn Fn(usize) + Sync + 'static) =
            unsafe { std::mem::transmute::<*const (dyn Fn(usize) + Sync + '_), _>(f as *const _) };
        let job = Job { f, tasks };
        {
            let mut st = self.shared.lock();
            self.shared.next.store(0, Ordering::Relaxed);
            st.job = Some(job);
            st.busy = self.threads.len();
            st.panicked = false;
            st.generation = st.generation.wrapping_add(1);
        }
        self.shared.wake.notify_all();
        let mine = catch_unwind(AssertUnwindSafe(|| self.shared.drain(job)));
        let theirs = {
            let mut st = self.shared.lock();
            while st.busy > 0 {
                st = self.shared.done.wait(st).unwrap_or_else(|e| e.into_inner());
            }
            st.job = None;
            st.panicked
        };
        if let Err(p) = mine {
            std::panic::resume_unwind(p);
        }
        if theirs {
            panic!("a pvhpose worker thread panicked");
        }
    }
}

impl Workers {
    /// Calls `f(i, chunk)` for every `chunk`-long piece of `data` (the last may be
    /// shorter), spread over the team: a safe split of one buffer among tasks.
    pub fn for_each_chunk(
        &self,
        data: &mut [f32],
        chunk: usize,
        f: &(dyn Fn(usize, &mut [f32]) + Sync),
    ) {
        let chunk = chunk.max(1);
        let (len, base) = (data.len(), SharedPtr(data.as_mut_ptr()));
        self.run(len.div_ceil(chunk), &|i| {
            let start = i * chunk;
            let n = chunk.min(len - start);
            // SAFETY: task i alone touches data[start..start + n], within `data`, which
            // is borrowed mutably until `run` returns, i.e. until every task has.
            let piece = unsafe { std::slice::from_raw_parts_mut(base.at(start), n) };
            f(i, piece);
        });
    }
}

/// A buffer's start, shared by tasks that each write their own part of it.
struct SharedPtr(*mut f32);

// SAFETY: see `for_each_chunk`: the tasks' parts are disjoint.
unsafe impl Sync for SharedPtr {}

impl SharedPtr {
    /// A method, so that closures capture the whole (Sync) wrapper, not its pointer.
    fn at(&self, offset: usize) -> *mut f32 {
        self.0.wrapping_add(offset)
    }
}

fn worker(shared: &Shared) {
    let mut seen = 0u64;
    loop {
        let job = {
            let mut st = shared.lock();
            while st.generation == seen && !st.stop {
                st = shared.wake.wait(st).unwrap_or_else(|e| e.into_inner());
            }
            if st.stop {
                return;
            }
            seen = st.generation;
            st.job
        };
        let ok = match job {
            Some(job) => catch_unwind(AssertUnwindSafe(|| shared.drain(job))).is_ok(),
            None => true,
        };
        let mut st = shared.lock();
        st.panicked |= !ok;
        st.busy = st.busy.saturating_sub(1);
        if st.busy == 0 {
            shared.done.notify_all();
        }
    }
}

impl Drop for Workers {
    fn drop(&mut self) {
        self.shared.lock().stop = true;
        self.shared.wake.notify_all();
        for t in self.threads.drain(..) {
            let _ = t.join();
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_task_runs_once_on_any_team() {
        for threads in [1, 2, 3] {
            let w = Workers::new(threads).unwrap();
            assert_eq!(w.threads(), threads);
            for tasks in [0, 1, 2, 7, 100] {
                let hits: Vec<AtomicUsize> = (0..tasks).map(|_| AtomicUsize::new(0)).collect();
                for _ in 0..3 {
                    w.run(tasks, &|i| {
                        hits[i].fetch_add(1, Ordering::Relaxed);
                    });
                }
                assert!(hits.iter().all(|h| h.load(Ordering::Relaxed) == 3));
            }
        }
    }

    #[test]
    fn chunks_cover_the_buffer_once() {
        let w = Workers::new(2).unwrap();
        for (len, chunk) in [(0, 3), (10, 3), (12, 4), (5, 100), (7, 0)] {
            let mut v = vec![0.0f32; len];
            w.for_each_chunk(&mut v, chunk, &|i, c| {
                for x in c.iter_mut() {
                    *x += 1.0 + i as f32;
                }
            });
            let chunk = chunk.max(1);
            for (k, x) in v.iter().enumerate() {
                assert_eq!(*x, 1.0 + (k / chunk) as f32, "len {len} chunk {chunk}");
            }
        }
    }

    #[test]
    fn a_panicking_task_is_reported_and_the_team_goes_on() {
        let w = Workers::new(2).unwrap();
        let r = catch_unwind(AssertUnwindSafe(|| {
            w.run(8, &|i| {
                if i == 5 {
                    panic!("task 5");
                }
            })
        }));
        assert!(r.is_err());
        let n = AtomicUsize::new(0);
        w.run(8, &|_| {
            n.fetch_add(1, Ordering::Relaxed);
        });
        assert_eq!(n.load(Ordering::Relaxed), 8);
    }
}
