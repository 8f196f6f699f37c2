//! Neighbour search and one full evaluation of the scheme (ghosts, pass 1, free surface,
//! pass 2) at ~10k and ~100k fluid particles, reported as pair interactions per second.

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion, Throughput};
use rayon::prelude::*;
use thermosph::case::Case;
use thermosph::scene::Scene;
use thermosph::scheme::Scheme;

/// The hydrostatic tank at a spacing giving about `n` fluid particles.
fn scene(n: usize) -> Scene {
    let mut c = Case::parse(include_str!("../cases/hydrostatic.toml")).unwrap();
    c.numerics.dx = (2.0 / n as f64).sqrt();
    Scene::new(&c).unwrap()
}

/// Fluid–fluid plus fluid–wall pairs within the support.
fn pairs(s: &Scene) -> u64 {
    let k = s.kernel.support2();
    let (f, w) = (&s.fluid, &s.walls.set);
    (0..f.len())
        .into_par_iter()
        .map(|i| {
            let mut c = 0u64;
            s.fluid_grid.for_each_near(&f.x, &f.y, f.x[i], f.y[i], k, |_, _, _, _| c += 1);
            s.wall_grid.for_each_near(&w.x, &w.y, f.x[i], f.y[i], k, |_, _, _, _| c += 1);
            c
        })
        .sum()
}

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("neighbours");
    g.sample_size(10);
    for n in [10_000usize, 100_000] {
        let mut s = scene(n);
        let np = pairs(&s);
        g.throughput(Throughput::Elements(np));
        g.bench_with_input(BenchmarkId::new("build_and_sweep", n), &n, |b, _| {
            b.iter(|| {
                s.rebuild_fluid_grid().unwrap();
                pairs(&s)
            })
        });
        let mut sc = Scheme::new(&s);
        g.bench_with_input(BenchmarkId::new("full_evaluation", n), &n, |b, _| b.iter(|| sc.evaluate(&mut s, thermosph::scheme::Stage::Start).unwrap()));
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
