//! The cases shipped in `cases/`, embedded in the binary.

pub const SHIPPED: &[(&str, &str)] = &[
    ("hydrostatic", include_str!("../cases/hydrostatic.toml")),
];

/// The default scene of `cargo run --release`.
pub const DEFAULT: &str = "hydrostatic";

pub fn shipped(name: &str) -> Option<&'static str> {
    SHIPPED.iter().find(|(n, _)| *n == name).map(|(_, t)| *t)
}
