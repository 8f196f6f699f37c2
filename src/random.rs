//! A tiny linear congruential generator (Knuth's MMIX constants) for reproducible jitter in
//! tests and set-ups: the same numbers on every machine and thread count.

/// Uniform numbers in [0, 1) from a 64-bit state.
#[derive(Clone, Copy, Debug)]
pub struct Lcg(pub u64);

impl Lcg {
    #[allow(clippy::should_implement_trait)]
    pub fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
}
