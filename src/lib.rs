//! thermosph: a verification-first 2D weakly-compressible SPH solver for non-isothermal liquid
//! flows past heated obstacles (SPEC §1: the δ-SPH scheme of Yu, Zhang & Zhou 2025).

// Comparisons are written `!(x > 0.0)` where a NaN must fail them (input checks, grid bounds).
#![allow(clippy::neg_cmp_op_on_partial_ord)]

pub mod boundary;
pub mod case;
pub mod cases;
pub mod checkpoint;
pub mod diagnostics;
pub mod eos;
pub mod geometry;
pub mod integrator;
pub mod kernel;
pub mod neighbours;
pub mod operators;
pub mod output;
pub mod particles;
pub mod random;
pub mod remap;
pub mod run;
pub mod scene;
pub mod scheme;
pub mod size;
pub mod summary;
