//! Initialisation from another run (`thermosph run CASE --init-from DIR`): the fluid and buffer
//! particles of a new scene, laid out by the case as usual, take the velocity, pressure and
//! temperature of the source run's checkpoint by Shepard interpolation
//! Σ_j f_j W_ij V_j / Σ_j W_ij V_j over the source's fluid and buffer particles, with the
//! source's kernel (`operators::shepard`); ρ = eos.density(p) (eq. 4 inverted) and the mass
//! keeps the particle's volume m/ρ of the layout. The clock starts at the source's time.

use crate::case::Case;
use crate::checkpoint::{self, Origin};
use crate::eos::Eos;
use crate::kernel::Kernel;
use crate::neighbours::CellGrid;
use crate::operators::{shepard, Source};
use crate::particles::Particles;
use crate::scene::Scene;
use rayon::prelude::*;
use std::path::Path;

/// Sets velocity, pressure, temperature (if `to` carries one), density and mass of every
/// particle of `to` from the particles of `src` (indexed by `grid`) seen through `k`. Err names
/// the first particle with no source particle within the support.
pub fn interpolate(src: &Particles, grid: &CellGrid, k: &Kernel, to: &mut Particles, eos: &Eos) -> Result<(), String> {
    let vol: Vec<f64> = (0..src.len()).map(|j| src.volume(j)).collect();
    let s = [Source { x: &src.x, y: &src.y, vol: &vol, grid }];
    let t_src = match (&to.temperature, &src.temperature) {
        (Some(_), Some(t)) => Some(t.as_slice()),
        (Some(_), None) => return Err("the source state has no temperature".into()),
        (None, _) => None,
    };
    let vals: Vec<Option<[f64; 4]>> = (0..to.len())
        .into_par_iter()
        .map(|i| {
            let (x, y) = (to.x[i], to.y[i]);
            let at = |f: &[f64]| shepard(k, x, y, &s, &[f]);
            Some([at(&src.vx)?, at(&src.vy)?, at(&src.p)?, t_src.map_or(Some(0.0), at)?])
        })
        .collect();
    for (i, v) in vals.into_iter().enumerate() {
        let Some([vx, vy, p, t]) = v else {
            return Err(format!("no source particle within the support 2h = {} of the new particle at ({}, {})", k.support(), to.x[i], to.y[i]));
        };
        let vol = to.volume(i);
        to.vx[i] = vx;
        to.vy[i] = vy;
        to.p[i] = p;
        to.rho[i] = eos.density(p);
        to.mass[i] = to.rho[i] * vol;
        if let Some(tt) = &mut to.temperature {
            tt[i] = t;
        }
    }
    Ok(())
}

/// Initialises `scene` (just built from `case`) from the checkpoint of the run in `dir`, which
/// must be of the same case up to `numerics.dx` and `output.t_end`; sets the clock to the
/// checkpoint's time. Err if the checkpoint is missing, the cases differ, or t_end ≤ t_src.
pub fn from_run(dir: &Path, case: &Case, scene: &mut Scene) -> Result<Origin, String> {
    let fail = |e: String| format!("cannot initialise from {}: {e}", dir.display());
    let text = std::fs::read_to_string(dir.join("case.toml")).map_err(|e| fail(format!("no case.toml ({e})")))?;
    let src_case = Case::parse(&text).map_err(|e| fail(format!("case.toml: {e}")))?;
    let (st, fluid) = checkpoint::read(dir).map_err(fail)?;
    if src_case.physics.heat != case.physics.heat {
        let on = |b: bool| if b { "on" } else { "off" };
        return Err(fail(format!("heat is {} in the source run and {} in the case", on(src_case.physics.heat), on(case.physics.heat))));
    }
    if st.with_temperature != src_case.physics.heat {
        return Err(fail("the checkpoint and its case.toml disagree on heat".into()));
    }
    if !case.same_setup(&src_case, true) {
        return Err(fail("the source's case differs from the case in more than numerics.dx and [output]".into()));
    }
    if case.output.t_end <= st.t {
        return Err(fail(format!("t_end = {} does not exceed the source's time t = {} (give a later --t-end)", case.output.t_end, st.t)));
    }
    let mut src = Scene::new(&src_case).map_err(fail)?;
    src.fluid = fluid;
    src.rebuild_fluid_grid().map_err(fail)?;
    interpolate(&src.fluid, &src.fluid_grid, &src.kernel, &mut scene.fluid, &scene.eos).map_err(fail)?;
    scene.t = st.t;
    Ok(Origin { dir: shown_path(dir), t: st.t, dx: src_case.numerics.dx })
}

/// `dir` as given, or relative to the working directory when it is an absolute path below it
/// (so that a run made inside a repository names no machine path).
fn shown_path(dir: &Path) -> String {
    let below = std::env::current_dir().ok().and_then(|cwd| dir.strip_prefix(cwd).ok().map(Path::to_path_buf));
    below.filter(|p| !p.as_os_str().is_empty()).unwrap_or_else(|| dir.to_path_buf()).display().to_string()
}
