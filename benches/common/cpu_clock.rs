//! The benchmarks' clock and their batches: this thread's CPU time, since on a shared, loaded
//! machine wall time includes waiting for a core and CPU time does not; and a call (or a set
//! of calls in turn) repeated until it has used [`BATCH_MS`] of that clock, so a figure of
//! 0.1 ms is a mean over hundreds of calls, never one call against a clock's tick. One
//! definition for the native benches (`#[path]`-included) and the Polyanya peer
//! (benches/polyanya/, natively and as wasm32-wasip1); benches/cpu_clock.mjs is the same
//! clock in Node, and benches/wasm_big_maps.mjs takes [`BATCH_MS`] from the cases
//! benches/big_maps.rs writes.

// Each bench uses a part of this file (vs_polyanya.rs the clock alone).
#![allow(dead_code)]

use std::time::Instant;

/// The least CPU a batch runs for before its mean per call is taken. The clocks below are
/// exact to a microsecond, so this is not about their resolution: a cache's warm-up or one
/// slow call then moves the mean by a few per cent at most.
pub const BATCH_MS: f64 = 50.0;

/// This thread's CPU ms, exact (not at the scheduler's ticks: Linux's
/// /proc/thread-self/schedstat, read before, moves only at ticks, 4 ms here, so a batch
/// shorter than a tick read 0). Natively `clock_gettime(CLOCK_THREAD_CPUTIME_ID)`.
#[cfg(all(target_os = "linux", target_pointer_width = "64"))]
pub fn cpu_ms() -> Option<f64> {
    #[repr(C)]
    struct Timespec {
        sec: i64,
        nsec: i64,
    }
    extern "C" {
        fn clock_gettime(clock: i32, t: *mut Timespec) -> i32;
    }
    const CLOCK_THREAD_CPUTIME_ID: i32 = 3;
    let mut t = Timespec { sec: 0, nsec: 0 };
    // SAFETY: glibc's clock_gettime on 64-bit Linux (time_t and long are 64 bits) writes
    // one timespec through the pointer, which is valid for the call.
    let ok = unsafe { clock_gettime(CLOCK_THREAD_CPUTIME_ID, &mut t) } == 0;
    ok.then(|| t.sec as f64 * 1e3 + t.nsec as f64 / 1e6)
}

/// In wasm32-wasip1: WASI's `clock_time_get` of the thread's CPU clock (id 3), which Node's
/// `node:wasi` (uvwasi) answers with the host's `clock_gettime(CLOCK_THREAD_CPUTIME_ID)` of
/// the thread running the wasm: the clock the native build and benches/cpu_clock.mjs read.
#[cfg(all(target_arch = "wasm32", target_os = "wasi"))]
pub fn cpu_ms() -> Option<f64> {
    // The import as Rust's own std declares it (i32, i64, i32) -> i32, so the two agree.
    #[link(wasm_import_module = "wasi_snapshot_preview1")]
    extern "C" {
        fn clock_time_get(id: i32, precision: i64, time: i32) -> i32;
    }
    const THREAD_CPUTIME_ID: i32 = 3;
    let mut ns = 0u64;
    // SAFETY: the host writes one u64 (a timestamp in ns) at the address, which is this
    // live local's, in the wasm's linear memory.
    let errno = unsafe { clock_time_get(THREAD_CPUTIME_ID, 1, &mut ns as *mut u64 as i32) };
    (errno == 0).then(|| ns as f64 / 1e6)
}

/// Without a thread clock: none (the batches then run on wall time, and say so).
#[cfg(not(any(
    all(target_os = "linux", target_pointer_width = "64"),
    all(target_arch = "wasm32", target_os = "wasi")
)))]
pub fn cpu_ms() -> Option<f64> {
    None
}

/// What a [`batch`] measured.
pub struct Batch<T> {
    /// The first round's results, one a call.
    pub out: Vec<T>,
    /// Every call's wall ms.
    pub wall: Vec<f64>,
    /// Every call's CPU ms, where asked for (else empty).
    pub cpu: Vec<f64>,
    /// The batch's CPU ms per call (its wall ms per call without a thread clock).
    pub mean: f64,
    /// The batch's CPU ms in all (wall without the clock).
    pub spent: f64,
    /// Whether `mean` is CPU time.
    pub on_cpu: bool,
}

impl<T> Batch<T> {
    /// The calls the batch made.
    pub fn calls(&self) -> usize {
        self.wall.len()
    }
}

/// `f(i)` for i in 0..n is a round; rounds run until the batch has used [`BATCH_MS`] of this
/// thread's CPU and at least `min_rounds` of them ran. The clock is read once a round for
/// that, and each call's wall time with `Instant` (tens of ns); `each_cpu` reads the CPU
/// clock round every call too (two reads a call, under a µs natively: only where a figure
/// per call is wanted, the drag's p95).
pub fn batch<T>(
    n: usize,
    min_rounds: usize,
    each_cpu: bool,
    mut f: impl FnMut(usize) -> T,
) -> Batch<T> {
    let (t0, c0) = (Instant::now(), cpu_ms());
    let spent = || match (c0, cpu_ms()) {
        (Some(a), Some(b)) => b - a,
        _ => t0.elapsed().as_secs_f64() * 1e3,
    };
    let mut b = Batch {
        out: Vec::with_capacity(n),
        wall: Vec::new(),
        cpu: Vec::new(),
        mean: f64::NAN,
        spent: 0.0,
        on_cpu: c0.is_some(),
    };
    if n == 0 {
        return b;
    }
    for round in 0.. {
        for i in 0..n {
            let c = if each_cpu { cpu_ms() } else { None };
            let t = Instant::now();
            let x = f(i);
            b.wall.push(t.elapsed().as_secs_f64() * 1e3);
            if each_cpu {
                b.cpu.push(c.zip(cpu_ms()).map_or(f64::NAN, |(a, z)| z - a));
            }
            if round == 0 {
                b.out.push(x);
            }
        }
        if round + 1 >= min_rounds && spent() >= BATCH_MS {
            break;
        }
    }
    b.spent = spent();
    b.mean = b.spent / b.calls() as f64;
    b
}
