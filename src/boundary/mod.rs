//! Boundaries: solid walls and bodies (Adami 2012 ghosts); periodic images live in the
//! neighbour grid.
pub mod walls;
