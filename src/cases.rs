//! The cases shipped in `cases/`, embedded in the binary.

pub const SHIPPED: &[(&str, &str)] = &[
    ("cylinder_re20", include_str!("../cases/cylinder_re20.toml")),
    ("cylinder_re40", include_str!("../cases/cylinder_re40.toml")),
    ("cylinder_re100", include_str!("../cases/cylinder_re100.toml")),
    ("dam_break", include_str!("../cases/dam_break.toml")),
    ("dam_break_cylinder", include_str!("../cases/dam_break_cylinder.toml")),
    ("dam_break_cylinder_square", include_str!("../cases/dam_break_cylinder_square.toml")),
    ("dam_break_two_cylinders", include_str!("../cases/dam_break_two_cylinders.toml")),
    ("dam_break_pysph", include_str!("../cases/dam_break_pysph.toml")),
    ("dam_break_sphinxsys", include_str!("../cases/dam_break_sphinxsys.toml")),
    ("heat_disk", include_str!("../cases/heat_disk.toml")),
    ("heat_film", include_str!("../cases/heat_film.toml")),
    ("heat_pool", include_str!("../cases/heat_pool.toml")),
    ("heat_strip_surge", include_str!("../cases/heat_strip_surge.toml")),
    ("heat_slab", include_str!("../cases/heat_slab.toml")),
    ("heated_cylinder_potential", include_str!("../cases/heated_cylinder_potential.toml")),
    ("heated_plate", include_str!("../cases/heated_plate.toml")),
    ("heated_plate_noslip", include_str!("../cases/heated_plate_noslip.toml")),
    ("heated_plate_u3", include_str!("../cases/heated_plate_u3.toml")),
    ("hydrostatic", include_str!("../cases/hydrostatic.toml")),
    ("poiseuille", include_str!("../cases/poiseuille.toml")),
    ("taylor_green", include_str!("../cases/taylor_green.toml")),
    ("uniform_stream", include_str!("../cases/uniform_stream.toml")),
];

/// The default scene of `cargo run --release`.
pub const DEFAULT: &str = "dam_break_cylinder";

pub fn shipped(name: &str) -> Option<&'static str> {
    SHIPPED.iter().find(|(n, _)| *n == name).map(|(_, t)| *t)
}
