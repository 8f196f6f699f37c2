//! The pair-term abstraction of pass 2. Each term of eqs. 5–12 is a type implementing
//! [`PairTerm`]: what it adds for a fluid–fluid pair, what it adds for a fluid–ghost pair
//! together with the reaction on the ghost (the body loads are summed from these, so the
//! fluid–ghost physics exists once), and what it adds once per particle after the sums. A scheme
//! is a tuple of terms chosen at start-up (`Scheme::pass_rates`); a term a case leaves off is
//! [`Off`], which the compiler removes, so the pair loop holds no branch for it.
//!
//! Terms are applied in the tuple's order, and each adds into its own fields of [`Sums`], so the
//! order of every floating-point sum is the order of the tuple.

use super::loads::Load;
use crate::kernel::Kernel;

/// One neighbour pair: `(dx, dy) = r_i − r_j`, `r2 = |r_ij|²`, `w = W_ij`, `gf` with
/// `∇_i W_ij = gf (dx, dy)`, and `fij = F_ij = gf r²/(r² + η²)` (eqs. 6–7).
#[derive(Clone, Copy, Debug)]
pub struct Pair {
    pub dx: f64,
    pub dy: f64,
    pub r2: f64,
    pub w: f64,
    pub gf: f64,
    pub fij: f64,
}

impl Pair {
    #[inline(always)]
    pub fn new(k: &Kernel, eta2: f64, dx: f64, dy: f64, r2: f64) -> Pair {
        let (w, gf) = k.pair(r2.sqrt());
        Pair { dx, dy, r2, w, gf, fij: gf * r2 / (r2 + eta2) }
    }
}

/// Fluid particle i as every term sees it.
#[derive(Clone, Copy, Debug)]
pub struct Particle {
    pub i: usize,
    pub rho: f64,
    pub inv_rho: f64,
    pub p: f64,
    pub u: [f64; 2],
    pub mass: f64,
    /// In the free-surface region F_s.
    pub fs: bool,
}

/// What pass 2 reads of a fluid neighbour j, gathered side by side once per evaluation: one
/// cache line per pair instead of a load from each array.
#[derive(Clone, Copy, Debug, Default)]
#[repr(C, align(64))]
pub struct FluidSide {
    pub u: [f64; 2],
    pub p: f64,
    pub vol: f64,
    pub rho: f64,
    /// ⟨∇ρ⟩ᴸ_j of pass 1.
    pub grad_rho: [f64; 2],
    /// In the free-surface region F_s.
    pub fs: bool,
}

/// What pass 2 reads of a ghost j: its own velocity `u` (continuity, AV), the velocity the
/// viscous term sees `u_visc` (no-slip or free-slip, module `walls`), pressure, volume m/ρ and ρ,
/// and the unit normal `n` of the wall surface nearest it, into the fluid (AV's wall-normal
/// part; f32 keeps the struct one cache line).
#[derive(Clone, Copy, Debug, Default)]
#[repr(C, align(64))]
pub struct GhostSide {
    pub u: [f64; 2],
    pub p: f64,
    pub vol: f64,
    pub rho: f64,
    pub u_visc: [f64; 2],
    pub n: [f32; 2],
}

/// Pass-2 results per fluid particle.
#[derive(Clone, Copy, Debug, Default)]
pub struct Rates {
    pub drho: f64,
    pub ax: f64,
    pub ay: f64,
    pub dtemp: f64,
    /// Shifting sum of eq. 12 (before scaling).
    pub shift: [f64; 2],
    /// ∇T_i = L_i Σ_j (T_j − T_i) ∇_i W_ij V_j, for the temperature correction of shifted
    /// particles (`numerics.shifting_temperature = "corrected"`; zero otherwise).
    pub grad_t: [f64; 2],
    /// Smallest and largest temperature of i, its fluid neighbours and the Dirichlet walls it
    /// sees: the bounds of the corrected temperature (module `shifting`).
    pub t_range: [f64; 2],
}

/// The sums of pass 2 for a shifted particle's temperature at particle i:
/// `Σ_j (T_j − T_i) ∇_i W_ij V_j` (renormalised by L_i into ∇T_i) and the range of the bounding
/// temperatures seen (T_i joins it at the end, `energy::Conduction::finish`).
#[derive(Clone, Copy, Debug)]
pub struct TemperatureSums {
    pub grad: [f64; 2],
    pub range: [f64; 2],
}

impl Default for TemperatureSums {
    fn default() -> Self {
        Self::new()
    }
}

impl TemperatureSums {
    #[inline(always)]
    pub fn new() -> Self {
        TemperatureSums { grad: [0.0; 2], range: [f64::INFINITY, f64::NEG_INFINITY] }
    }

    /// One pair: `dt = T_j − T_i` enters the gradient, `bound` the range (T_j for a fluid
    /// neighbour, T_w for a Dirichlet ghost, whose pair value is an extension beyond T_w).
    #[inline(always)]
    pub fn add(&mut self, dt: f64, bound: f64, gf: f64, dx: f64, dy: f64, vj: f64) {
        self.grad[0] += dt * gf * dx * vj;
        self.grad[1] += dt * gf * dy * vj;
        self.range = [self.range[0].min(bound), self.range[1].max(bound)];
    }
}

/// The sums of pass 2 at particle i: the rates, and the terms' own partial sums.
#[derive(Clone, Copy, Debug)]
pub struct Sums {
    pub rates: Rates,
    /// `D_i/2` of eq. 8 before its factor δ h c0.
    pub delta: f64,
    /// ∇T and the temperature range for a shifted particle's temperature.
    pub temperature: TemperatureSums,
}

impl Default for Sums {
    fn default() -> Sums {
        Sums { rates: Rates::default(), delta: 0.0, temperature: TemperatureSums::new() }
    }
}

/// One term of pass 2. `Own` is what the term computes once per particle i (its coefficient at
/// ρ_i, i's own values); the pair methods add into `Sums`. `ghost` also writes the reaction of
/// the pair on the ghost into `load` (force on the ghost, heat into the fluid): the rates pass
/// drops it, the loads pass keeps only it.
pub trait PairTerm: Sync {
    type Own: Copy;
    fn own(&self, i: &Particle) -> Self::Own;
    #[inline(always)]
    fn fluid(&self, _i: &Particle, _o: &Self::Own, _j: usize, _nj: &FluidSide, _p: &Pair, _s: &mut Sums) {}
    #[inline(always)]
    #[allow(clippy::too_many_arguments)]
    fn ghost(&self, _i: &Particle, _o: &Self::Own, _j: usize, _nj: &GhostSide, _p: &Pair, _s: &mut Sums, _load: &mut Load) {}
    #[inline(always)]
    fn finish(&self, _i: &Particle, _o: &Self::Own, _s: &mut Sums) {}
}

/// A term the case leaves off: nothing, at no cost.
#[derive(Clone, Copy, Debug, Default)]
pub struct Off;

impl PairTerm for Off {
    type Own = ();
    #[inline(always)]
    fn own(&self, _i: &Particle) {}
}

/// A tuple of terms is a term: its parts in order.
macro_rules! tuple_term {
    ($($t:ident $n:tt),+) => {
        impl<$($t: PairTerm),+> PairTerm for ($($t,)+) {
            type Own = ($($t::Own,)+);
            #[inline(always)]
            fn own(&self, i: &Particle) -> Self::Own {
                ($(self.$n.own(i),)+)
            }
            #[inline(always)]
            fn fluid(&self, i: &Particle, o: &Self::Own, j: usize, nj: &FluidSide, p: &Pair, s: &mut Sums) {
                $(self.$n.fluid(i, &o.$n, j, nj, p, s);)+
            }
            #[inline(always)]
            fn ghost(&self, i: &Particle, o: &Self::Own, j: usize, nj: &GhostSide, p: &Pair, s: &mut Sums, load: &mut Load) {
                $(self.$n.ghost(i, &o.$n, j, nj, p, s, load);)+
            }
            #[inline(always)]
            fn finish(&self, i: &Particle, o: &Self::Own, s: &mut Sums) {
                $(self.$n.finish(i, &o.$n, s);)+
            }
        }
    };
}

tuple_term!(A 0, B 1, C 2, D 3);
tuple_term!(A 0, B 1, C 2, D 3, E 4);
tuple_term!(A 0, B 1, C 2, D 3, E 4, F 5, G 6, H 7);

/// Calls `$obj.$method(&terms, $args…)` with the tuple of the terms whose flag is on and [`Off`]
/// in the place of each other, one monomorphised call per combination. An arm
/// `flag => { cond => A, _ => B };` chooses between two variants of one term.
macro_rules! with_terms {
    (@go $obj:ident . $method:ident ($($arg:expr),*) [$($t:expr),*]) => {
        $obj.$method(&($($t,)*), $($arg),*)
    };
    (@go $obj:ident . $method:ident ($($arg:expr),*) [$($t:expr),*] $on:expr => { $c:expr => $a:expr, _ => $b:expr }; $($rest:tt)*) => {
        if $on {
            if $c {
                with_terms!(@go $obj.$method($($arg),*) [$($t,)* $a] $($rest)*)
            } else {
                with_terms!(@go $obj.$method($($arg),*) [$($t,)* $b] $($rest)*)
            }
        } else {
            with_terms!(@go $obj.$method($($arg),*) [$($t,)* $crate::scheme::pair::Off] $($rest)*)
        }
    };
    (@go $obj:ident . $method:ident ($($arg:expr),*) [$($t:expr),*] $on:expr => $term:expr; $($rest:tt)*) => {
        if $on {
            with_terms!(@go $obj.$method($($arg),*) [$($t,)* $term] $($rest)*)
        } else {
            with_terms!(@go $obj.$method($($arg),*) [$($t,)* $crate::scheme::pair::Off] $($rest)*)
        }
    };
    (@go $obj:ident . $method:ident ($($arg:expr),*) [$($t:expr),*] always $term:expr; $($rest:tt)*) => {
        with_terms!(@go $obj.$method($($arg),*) [$($t,)* $term] $($rest)*)
    };
    ($obj:ident . $method:ident ($($arg:expr),*); $($rest:tt)*) => {
        with_terms!(@go $obj.$method($($arg),*) [] $($rest)*)
    };
}
pub(crate) use with_terms;
