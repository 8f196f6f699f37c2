//! Whole time steps of the heated cylinder in a stream (`cylinder_re100`: open boundaries,
//! heat, body loads, shifting) at D/Δx = 10 and 20, reported as particle-steps per second (the
//! number each run's summary.json gives). The stream starts at rest, so the steps measured are
//! the start-up's; the neighbour counts and the work per particle are those of the developed flow.

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion, Throughput};
use thermosph::case::Case;
use thermosph::integrator::Integrator;
use thermosph::scene::Scene;
use thermosph::scheme::Scheme;

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("cylinder_re100_step");
    g.sample_size(10);
    for dx in [0.1, 0.05] {
        let mut case = Case::parse(thermosph::cases::shipped("cylinder_re100").unwrap()).unwrap();
        case.numerics.dx = dx;
        let mut s = Scene::new(&case).unwrap();
        let mut sc = Scheme::new(&s);
        let mut it = Integrator::default();
        g.throughput(Throughput::Elements((s.fluid.len() + s.walls.len()) as u64));
        g.bench_with_input(BenchmarkId::from_parameter(format!("D/dx={:.0}", 1.0 / dx)), &dx, |b, _| {
            b.iter(|| {
                let dt = it.prepare(&mut s, &mut sc).unwrap();
                it.step(&mut s, &mut sc, dt).unwrap();
            })
        });
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
