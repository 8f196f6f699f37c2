//! FP64 peak of this machine: independent chains of fused multiply-adds, a[i] = a[i]·x + y, on
//! one thread and on N threads (rayon), in GFLOP/s (an FMA is 2 FLOPs).
//!
//! ```sh
//! RUSTFLAGS="-C target-cpu=native" CARGO_TARGET_DIR=target/native \
//!     cargo run --release --example fma_peak -- [ITERATIONS] [THREADS] [REPEATS]
//! ```
//!
//! Build it with `-C target-cpu=native` (or `-C target-feature=+avx,+fma`): without the FMA
//! target feature the chains are `f64::mul_add` on an f64 array, a call to libm's `fma` each,
//! and the result is not the peak (the program says so). `ITERATIONS` (default 500 000 000)
//! passes over the `CHAINS` accumulators per thread, `THREADS` (default: all cores), `REPEATS`
//! (default 3; the best is printed). With AVX and FMA the 48 f64 are 12 ymm accumulators of 4
//! lanes (`std::arch` intrinsics: LLVM keeps an f64 array of the same chains in scalar
//! registers, one `vfmadd...sd` per f64), enough independent chains to cover an FMA latency of
//! 4–5 cycles on 2 pipes; the hot loop is 12 `vfmadd213pd %ymm` (`objdump -d` of the example,
//! `fma_peak::chains_avx`). Machines with AVX-512 would need zmm chains for their peak.

use rayon::prelude::*;
use std::hint::black_box;
use std::time::Instant;

/// The number of f64 accumulators: independent dependency chains, 12 of 4 lanes with AVX2.
const CHAINS: usize = 48;

/// `iters` passes of a[i] = a[i]·x + y over the accumulators; their sum (so that nothing is
/// optimised away). FLOPs: 2 · CHAINS · iters.
#[cfg(all(target_arch = "x86_64", target_feature = "avx", target_feature = "fma"))]
fn chains(iters: u64, x: f64, y: f64) -> f64 {
    // SAFETY: the build enables avx and fma (the cfg above), which is all chains_avx needs.
    unsafe { chains_avx(iters, x, y) }
}

/// 12 ymm accumulators, one `vfmadd` on each per pass: LLVM keeps an f64 array of the same
/// chains in scalar registers and spills (one `vfmadd...sd` per f64).
#[cfg(all(target_arch = "x86_64", target_feature = "avx", target_feature = "fma"))]
#[target_feature(enable = "sse2,avx,fma")]
#[inline(never)]
fn chains_avx(iters: u64, x: f64, y: f64) -> f64 {
    use std::arch::x86_64::{__m256d, _mm256_add_pd, _mm256_castpd256_pd128, _mm256_extractf128_pd, _mm256_fmadd_pd, _mm256_set1_pd, _mm256_set_pd, _mm_add_pd, _mm_cvtsd_f64, _mm_unpackhi_pd};
    let mut acc: [__m256d; CHAINS / 4] = [_mm256_set1_pd(0.0); CHAINS / 4];
    for (i, a) in acc.iter_mut().enumerate() {
        let v = 4e-3 * i as f64;
        *a = _mm256_set_pd(v + 3e-3, v + 2e-3, v + 1e-3, v);
    }
    let (x, y) = (_mm256_set1_pd(black_box(x)), _mm256_set1_pd(black_box(y)));
    for _ in 0..iters {
        for a in acc.iter_mut() {
            *a = _mm256_fmadd_pd(*a, x, y);
        }
    }
    let sum = acc.iter().fold(_mm256_set1_pd(0.0), |s, &a| _mm256_add_pd(s, a));
    let half = _mm_add_pd(_mm256_castpd256_pd128(sum), _mm256_extractf128_pd::<1>(sum));
    _mm_cvtsd_f64(half) + _mm_cvtsd_f64(_mm_unpackhi_pd(half, half))
}

/// The same chains on an f64 array (`f64::mul_add`: a libm call without the FMA feature).
#[cfg(not(all(target_arch = "x86_64", target_feature = "avx", target_feature = "fma")))]
#[inline(never)]
fn chains(iters: u64, x: f64, y: f64) -> f64 {
    let mut acc = [0.0f64; CHAINS];
    for (i, a) in acc.iter_mut().enumerate() {
        *a = 1e-3 * i as f64;
    }
    let (x, y) = (black_box(x), black_box(y));
    for _ in 0..iters {
        for a in acc.iter_mut() {
            *a = a.mul_add(x, y);
        }
    }
    acc.iter().sum()
}

/// The best of `repeats` runs on `threads` threads: (GFLOP/s, seconds, checksum).
fn measure(pool: &rayon::ThreadPool, threads: usize, iters: u64, repeats: usize) -> (f64, f64, f64) {
    let mut best = (0.0, f64::INFINITY, 0.0);
    for _ in 0..repeats {
        let t0 = Instant::now();
        // x < 1: the accumulators converge to y / (1 − x), no overflow and no subnormals
        let sum: f64 = pool.install(|| (0..threads).into_par_iter().map(|t| chains(iters, 0.999_999, 1e-6 * (1 + t) as f64)).sum());
        let s = t0.elapsed().as_secs_f64();
        if s < best.1 {
            best = (2.0 * CHAINS as f64 * iters as f64 * threads as f64 / s / 1e9, s, sum);
        }
    }
    best
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let arg = |i: usize, default: u64| -> u64 { args.get(i).map(|s| s.replace('_', "").parse().expect("a non-negative integer")).unwrap_or(default) };
    let cores = std::thread::available_parallelism().map(|n| n.get()).unwrap_or(1);
    let (iters, threads, repeats) = (arg(0, 500_000_000), arg(1, cores as u64).max(1) as usize, arg(2, 3).max(1) as usize);
    if !cfg!(target_feature = "fma") {
        eprintln!("fma_peak: built without the fma target feature: mul_add is a libm call, this is not the peak (RUSTFLAGS=\"-C target-cpu=native\")");
    }
    println!("chains: {CHAINS} f64, iterations: {iters} per thread, best of {repeats}, fma target feature: {}", cfg!(target_feature = "fma"));
    for n in [1, threads] {
        let pool = rayon::ThreadPoolBuilder::new().num_threads(n).build().expect("a thread pool");
        let (gflops, s, sum) = measure(&pool, n, iters, repeats);
        println!("{n} thread(s): {gflops:.2} GFLOP/s ({:.3e} FLOP in {s:.4} s; checksum {sum:.6e})", 2.0 * CHAINS as f64 * iters as f64 * n as f64);
        if threads == 1 {
            break;
        }
    }
}
