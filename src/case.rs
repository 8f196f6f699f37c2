//! Case files (TOML): schema, parsing with errors that name the key, and validation of values
//! and geometry. The resolved case is written back as `case.toml` for provenance.

use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::fmt;

#[derive(Clone, Debug, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct Case {
    pub case: Meta,
    pub domain: Domain,
    #[serde(default)]
    pub fluid: Vec<FluidBlock>,
    #[serde(default)]
    pub body: Vec<Body>,
    /// Inflow and outflow buffers (module `boundary::open`).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub open_boundary: Vec<OpenBoundary>,
    pub material: Material,
    pub numerics: Numerics,
    #[serde(default)]
    pub physics: Physics,
    pub output: Output,
}

#[derive(Clone, Debug, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct Meta {
    pub name: String,
    #[serde(default)]
    pub description: String,
}

#[derive(Clone, Copy, Debug, Deserialize, Serialize, PartialEq, Eq, PartialOrd, Ord)]
#[serde(rename_all = "snake_case")]
pub enum Side {
    Left,
    Right,
    Bottom,
    Top,
}

#[derive(Clone, Copy, Debug, Deserialize, Serialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum Axis {
    X,
    Y,
}

/// Velocity condition of a wall (SPEC §1, Adami 2012).
#[derive(Clone, Copy, Debug, Deserialize, Serialize, PartialEq, Eq, Default)]
#[serde(rename_all = "snake_case")]
pub enum WallCondition {
    #[default]
    NoSlip,
    FreeSlip,
}

/// The rectangle `[0, width] × [0, height]` where fluid may be; tank walls stand outside it.
#[derive(Clone, Debug, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct Domain {
    pub width: f64,
    pub height: f64,
    #[serde(default)]
    pub walls: Vec<Side>,
    #[serde(default)]
    pub periodic: Vec<Axis>,
    #[serde(default)]
    pub wall_condition: WallCondition,
    /// Dirichlet temperature per tank wall; walls not listed are adiabatic.
    #[serde(default)]
    pub wall_temperature: BTreeMap<Side, f64>,
    /// Dirichlet temperature on a segment of a tank wall (the rest of that wall adiabatic).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub heated_strip: Vec<HeatedStrip>,
    /// Tangential velocity of a moving tank wall (e.g. Couette); others are at rest.
    #[serde(default)]
    pub wall_velocity: BTreeMap<Side, [f64; 2]>,
    /// Sides without a wall through which the liquid may leave (module `boundary::escape`):
    /// fluid past them is removed and counted. On other sides leaving stops the run.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub open_sides: Vec<Side>,
}

/// A Dirichlet segment `from ≤ s ≤ to` of a tank wall, `s` the coordinate along the wall
/// (x on the bottom and top, y on the left and right); a ghost is heated when its nearest point
/// of the wall lies on the segment.
#[derive(Clone, Debug, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct HeatedStrip {
    pub side: Side,
    pub from: f64,
    pub to: f64,
    pub temperature: f64,
}

impl Domain {
    /// The Dirichlet temperature of the tank wall on `side` at `s` along it (None: adiabatic).
    pub fn wall_temperature_at(&self, side: Side, s: f64) -> Option<f64> {
        self.wall_temperature.get(&side).copied().or_else(|| self.heated_strip.iter().find(|h| h.side == side && h.from <= s && s <= h.to).map(|h| h.temperature))
    }

    /// Every Dirichlet temperature of the tank walls, whole walls and strips.
    pub fn wall_temperatures(&self) -> impl Iterator<Item = f64> + '_ {
        self.wall_temperature.values().copied().chain(self.heated_strip.iter().map(|h| h.temperature))
    }
}

/// Initial velocity field of a fluid block.
#[derive(Clone, Copy, Debug, Deserialize, Serialize, PartialEq, Default)]
#[serde(rename_all = "snake_case")]
pub enum InitialFlow {
    #[default]
    Uniform,
    /// u = −U cos(2πx/L) sin(2πy/L), v = U sin(2πx/L) cos(2πy/L) on the domain (L = width),
    /// with the matching pressure (SPEC §3).
    TaylorGreen,
}

#[derive(Clone, Debug, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct FluidBlock {
    pub min: [f64; 2],
    pub max: [f64; 2],
    /// Leave out the lattice points inside bodies (a body inside the block is then allowed).
    #[serde(default)]
    pub exclude_bodies: bool,
    #[serde(default)]
    pub velocity: [f64; 2],
    #[serde(default)]
    pub flow: InitialFlow,
    /// Start from hydrostatic pressure below the block's top (free surface at `max[1]`).
    #[serde(default)]
    pub hydrostatic: bool,
    /// Initial temperature (required when heat is on).
    #[serde(default)]
    pub temperature: Option<f64>,
    /// Fill the annulus between two circles with concentric rings of particles instead of the
    /// square lattice of the box (which must contain it): a body-fitted fill for round walls.
    #[serde(default)]
    pub annulus: Option<Annulus>,
}

#[derive(Clone, Copy, Debug, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct Annulus {
    pub center: [f64; 2],
    pub inner_diameter: f64,
    pub outer_diameter: f64,
}

#[derive(Clone, Copy, Debug, Deserialize, Serialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum Shape {
    Circle,
    Square,
    /// A circular container (the solid outside the circle), e.g. the outer wall of an annulus.
    Ring,
}

/// A fixed solid body; its ghost particles fill it in layers inward from its surface.
#[derive(Clone, Debug, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct Body {
    pub shape: Shape,
    pub center: [f64; 2],
    /// Circle and ring.
    #[serde(default)]
    pub diameter: Option<f64>,
    /// Square only (axis-aligned).
    #[serde(default)]
    pub side: Option<f64>,
    #[serde(default)]
    pub condition: WallCondition,
    /// Dirichlet wall temperature (heat on); absent = adiabatic.
    #[serde(default)]
    pub temperature: Option<f64>,
}

/// Kind of an open boundary.
#[derive(Clone, Copy, Debug, Deserialize, Serialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum OpenKind {
    /// Prescribed uniform velocity (and temperature); pressure extrapolated from the fluid.
    Inflow,
    /// Velocity and temperature extrapolated from the fluid; pressure fixed at p0.
    Outflow,
}

/// A buffer of `layers` particle layers outside the domain on `side` (left or right).
#[derive(Clone, Debug, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct OpenBoundary {
    pub kind: OpenKind,
    pub side: Side,
    /// Inflow velocity (required for an inflow, not allowed for an outflow).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub velocity: Option<[f64; 2]>,
    /// Inflow temperature (required for an inflow when heat is on).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub temperature: Option<f64>,
    /// Buffer depth in particle layers; default and minimum ⌈(2 + SKIN)h/Δx⌉: a kernel support
    /// plus the travel allowed between two neighbour-list rebuilds (`neighbours::SKIN`), since
    /// the buffers are refilled and trimmed only at the rebuilds (module `boundary::open`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub layers: Option<usize>,
    /// Inflow start-up: the velocity rises as U (1 − cos(π t/T))/2 over this time T.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub ramp_time: Option<f64>,
    /// Inflow: a short velocity pulse added to the inflow (e.g. a transverse kick that breaks
    /// the symmetry of a wake).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub pulse: Option<Pulse>,
}

/// A velocity `velocity · sin²(π (t − start)/duration)` added over `start ≤ t ≤ start + duration`.
#[derive(Clone, Copy, Debug, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct Pulse {
    pub velocity: [f64; 2],
    pub start: f64,
    pub duration: f64,
}

#[derive(Clone, Debug, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct Material {
    /// Reference density ρ0 (kg/m³).
    pub rho0: f64,
    /// Kinematic viscosity ν (m²/s).
    pub nu: f64,
    /// Body acceleration (gravity, or a driving force per unit mass).
    #[serde(default)]
    pub gravity: [f64; 2],
    /// Specific heat c_p (heat on).
    #[serde(default)]
    pub cp: Option<f64>,
    /// Thermal conductivity k (heat on).
    #[serde(default)]
    pub conductivity: Option<f64>,
}

#[derive(Clone, Debug, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct Numerics {
    /// Particle spacing Δx (overridden by `--dx`).
    pub dx: f64,
    /// Smoothing length over spacing, h/Δx.
    pub h_over_dx: f64,
    /// Acoustic Courant number: dt ≤ cfl h/(c0 + U_max).
    #[serde(default = "default_cfl")]
    pub cfl: f64,
    /// Speed of sound; give either `c0` or `u_ref` (then c0 = c0_factor · u_ref).
    #[serde(default)]
    pub c0: Option<f64>,
    /// Reference (expected maximum) speed of the flow.
    #[serde(default)]
    pub u_ref: Option<f64>,
    #[serde(default = "default_c0_factor")]
    pub c0_factor: f64,
    /// Background pressure p0 of eq. 4 (0 for free-surface flows).
    #[serde(default)]
    pub p0: f64,
    /// δ of the density diffusion (eqs. 8–9).
    #[serde(default = "default_delta")]
    pub delta: f64,
    /// α of the artificial viscosity in the free-surface region (eqs. 10–11).
    #[serde(default = "default_alpha")]
    pub alpha: f64,
    /// The CFL factor of the shifting magnitude of eq. 12 at the reference Courant number 0.25;
    /// 1.5 as in δ⁺-SPH (Sun et al. 2017). The factor a step uses is in proportion to the
    /// step's Courant number (`Case::shift_cfl`), so the shift per unit of time does not
    /// depend on `cfl`.
    #[serde(default = "default_shifting_cfl")]
    pub shifting_cfl: f64,
    /// Time of the volume relaxation, in units of h/c0.
    #[serde(default = "default_volume_relaxation_time")]
    pub volume_relaxation_time: f64,
    /// Tolerance of the volume relaxation: |Γ_i/Γ0 − 1| below it is left alone.
    #[serde(default = "default_volume_tolerance")]
    pub volume_tolerance: f64,
    /// Largest allowed |ρ − ρ0|/ρ0 before a run stops as unstable.
    #[serde(default = "default_density_tolerance")]
    pub density_tolerance: f64,
    /// Form of the Laplacian of eq. 7: `normalised` (exact for quadratic fields on a full
    /// support, module `scheme::energy`) or `plain` (the paper's sum).
    #[serde(default)]
    pub heat_laplacian: HeatLaplacian,
    /// What a shifted particle's temperature does (module `scheme::shifting`): `carried`
    /// (kept, the paper's scheme), `corrected` (δ⁺-SPH's Taylor correction T_i + δr_i·∇T_i) or
    /// `isothermal` (kept, the shift moving the particle along its isotherm only).
    #[serde(default, skip_serializing_if = "ShiftedTemperature::is_carried")]
    pub shifting_temperature: ShiftedTemperature,
    /// What the wall guard does with a free-surface particle's shift into a wall (module
    /// `scheme::shifting`): `slide` (its inward part removed, the rest kept, along the wall) or
    /// `hold` (dropped: the shift does not move a contact line).
    #[serde(default, skip_serializing_if = "ContactLineShift::is_slide")]
    pub contact_line_shift: ContactLineShift,
    /// What the artificial viscosity between a free-surface particle and a ghost it approaches
    /// acts on (module `scheme::momentum`): `approach` (the whole velocity against the wall's)
    /// or `normal` (its wall-normal part: no braking of a particle sliding along the wall).
    #[serde(default, skip_serializing_if = "WallAv::is_approach")]
    pub wall_av: WallAv,
    /// Fixed time step (optional); it must satisfy every stability limit.
    #[serde(default)]
    pub dt: Option<f64>,
    /// Time integration (module `integrator`): `midpoint` (two evaluations of the rates per
    /// step), `verlet` (velocity Verlet, kick–drift–kick: one evaluation per step) or
    /// `position_verlet` (drift–kick–drift with ρ drifted as a position: two evaluations).
    #[serde(default, skip_serializing_if = "TimeIntegration::is_midpoint")]
    pub integrator: TimeIntegration,
}

#[derive(Clone, Copy, Debug, Deserialize, Serialize, PartialEq, Eq, Default)]
#[serde(rename_all = "snake_case")]
pub enum TimeIntegration {
    #[default]
    Midpoint,
    Verlet,
    PositionVerlet,
}

impl TimeIntegration {
    fn is_midpoint(&self) -> bool {
        *self == TimeIntegration::Midpoint
    }
}

#[derive(Clone, Copy, Debug, Deserialize, Serialize, PartialEq, Eq, Default)]
#[serde(rename_all = "snake_case")]
pub enum ShiftedTemperature {
    #[default]
    Carried,
    Corrected,
    Isothermal,
}

impl ShiftedTemperature {
    fn is_carried(&self) -> bool {
        *self == ShiftedTemperature::Carried
    }
}

#[derive(Clone, Copy, Debug, Deserialize, Serialize, PartialEq, Eq, Default)]
#[serde(rename_all = "snake_case")]
pub enum ContactLineShift {
    #[default]
    Slide,
    Hold,
}

impl ContactLineShift {
    fn is_slide(&self) -> bool {
        *self == ContactLineShift::Slide
    }
}

#[derive(Clone, Copy, Debug, Deserialize, Serialize, PartialEq, Eq, Default)]
#[serde(rename_all = "snake_case")]
pub enum WallAv {
    #[default]
    Approach,
    Normal,
}

impl WallAv {
    fn is_approach(&self) -> bool {
        *self == WallAv::Approach
    }
}

#[derive(Clone, Copy, Debug, Deserialize, Serialize, PartialEq, Eq, Default)]
#[serde(rename_all = "snake_case")]
pub enum HeatLaplacian {
    #[default]
    Normalised,
    Plain,
}

fn default_cfl() -> f64 {
    0.25
}
fn default_c0_factor() -> f64 {
    10.0
}
fn default_delta() -> f64 {
    0.1
}
fn default_alpha() -> f64 {
    0.03
}
/// Default τ of the volume relaxation (module `scheme::continuity`), in units of h/c0.
pub const VOLUME_RELAXATION_TIME: f64 = 100.0;

/// Default tolerance d of the volume relaxation.
pub const VOLUME_TOLERANCE: f64 = 5.0e-3;

fn default_volume_relaxation_time() -> f64 {
    VOLUME_RELAXATION_TIME
}

fn default_volume_tolerance() -> f64 {
    VOLUME_TOLERANCE
}

/// The Courant number at which `numerics.shifting_cfl` is the shift's CFL factor (the default
/// `cfl`, at which its 1.5 was validated).
pub const SHIFT_REFERENCE_CFL: f64 = 0.25;

fn default_shifting_cfl() -> f64 {
    1.5
}
fn default_density_tolerance() -> f64 {
    0.2
}

/// Terms beyond continuity and pressure: each is off unless the case declares it.
#[derive(Clone, Debug, Deserialize, Serialize, Default)]
#[serde(deny_unknown_fields)]
pub struct Physics {
    /// Morris viscous term (eq. 6).
    #[serde(default)]
    pub viscosity: bool,
    /// δ-SPH density diffusion (eqs. 8–9).
    #[serde(default)]
    pub delta_sph: bool,
    /// Artificial viscosity in the free-surface region (eqs. 10–11).
    #[serde(default)]
    pub artificial_viscosity: bool,
    /// Particle shifting (eq. 12).
    #[serde(default)]
    pub shifting: bool,
    /// Free-surface detection (λ criterion); needed by AV and by shifting near a surface.
    #[serde(default)]
    pub free_surface: bool,
    /// Energy equation (eq. 7).
    #[serde(default)]
    pub heat: bool,
    /// Volume relaxation of the density where the support holds fluid only (outside F_s, no
    /// ghost within 2h; module `scheme::continuity`).
    #[serde(default)]
    pub volume_relaxation: bool,
}

#[derive(Clone, Debug, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct Output {
    pub t_end: f64,
    /// Interval of `series.csv` rows and frames.
    pub interval: f64,
    /// Frame every `frame_every` intervals (0: only at `frame_times` and the ends).
    #[serde(default = "default_frame_every")]
    pub frame_every: u32,
    /// Extra exact output times for frames.
    #[serde(default)]
    pub frame_times: Vec<f64>,
    /// Length L of the dimensionless time t* = t √(g/L); adds a `t_star` column.
    #[serde(default)]
    pub t_star_length: Option<f64>,
    /// Frame times given as t* values instead of t.
    #[serde(default)]
    pub frame_times_are_t_star: bool,
}

fn default_frame_every() -> u32 {
    1
}

fn side_name(s: Side) -> &'static str {
    match s {
        Side::Left => "left",
        Side::Right => "right",
        Side::Bottom => "bottom",
        Side::Top => "top",
    }
}

/// An error in a case, naming the key.
#[derive(Clone, Debug, PartialEq)]
pub struct CaseError {
    pub key: String,
    pub message: String,
}

impl fmt::Display for CaseError {
    fn fmt(&self, f: &mut fmt::Formatter) -> fmt::Result {
        if self.key.is_empty() {
            write!(f, "{}", self.message)
        } else {
            write!(f, "`{}`: {}", self.key, self.message)
        }
    }
}

impl std::error::Error for CaseError {}

fn err<T>(key: impl Into<String>, message: impl Into<String>) -> Result<T, CaseError> {
    Err(CaseError { key: key.into(), message: message.into() })
}

/// Checks `lo < v ≤ hi` style ranges with a message stating the range.
fn in_range(key: &str, v: f64, lo: f64, hi: f64, lo_open: bool) -> Result<(), CaseError> {
    let ok_lo = if lo_open { v > lo } else { v >= lo };
    if !v.is_finite() || !ok_lo || v > hi {
        let l = if lo_open { "(" } else { "[" };
        return err(key, format!("{v} is outside the allowed range {l}{lo}, {hi}]"));
    }
    Ok(())
}

fn positive(key: &str, v: f64) -> Result<(), CaseError> {
    if !(v > 0.0) || !v.is_finite() {
        return err(key, format!("must be a positive number, got {v}"));
    }
    Ok(())
}

fn finite(key: &str, v: &[f64]) -> Result<(), CaseError> {
    if v.iter().any(|x| !x.is_finite()) {
        return err(key, format!("must be finite, got {v:?}"));
    }
    Ok(())
}

/// A temperature: finite and above absolute zero (temperatures are in kelvin).
fn temperature(key: &str, t: f64) -> Result<(), CaseError> {
    if !t.is_finite() || !(t > 0.0) {
        return err(key, format!("must be a finite temperature above 0 K, got {t}"));
    }
    Ok(())
}

/// The weak-compressibility rule of eq. 4: c0 at least this many times the largest speed.
pub const C0_OVER_SPEED: f64 = 10.0;

impl Case {
    /// Parses TOML text; unknown and missing keys, wrong types and non-TOML text are errors
    /// that name the key.
    pub fn parse(text: &str) -> Result<Case, CaseError> {
        let case = Case::parse_unvalidated(text)?;
        case.validate()?;
        Ok(case)
    }

    /// The case file read into a `Case` (unknown keys and wrong types refused) without the
    /// checks of `validate`, for a caller that changes keys first (the command line's `--dx`).
    pub fn parse_unvalidated(text: &str) -> Result<Case, CaseError> {
        let de = toml::Deserializer::new(text);
        let case: Case = serde_path_to_error::deserialize(de).map_err(|e| {
            let key = e.path().to_string();
            let inner = e.into_inner().to_string();
            let inner = inner.trim().replace('\n', "\n  ");
            CaseError { key: if key == "." { String::new() } else { key }, message: inner }
        })?;
        Ok(case)
    }

    /// Whether `other` is the same run set-up as `self` in every key but `output.t_end` (`--resume`)
    /// or, when `init`, in every key but `numerics.dx` and the `[output]` section (`--init-from`:
    /// a new run, which may write its rows and frames at other times).
    pub fn same_setup(&self, other: &Case, init: bool) -> bool {
        let mut o = other.clone();
        o.output.t_end = self.output.t_end;
        if init {
            o.numerics.dx = self.numerics.dx;
            o.output = self.output.clone();
        }
        o.to_toml() == self.to_toml()
    }

    pub fn to_toml(&self) -> String {
        toml::to_string(self).expect("a case always serialises")
    }

    pub fn h(&self) -> f64 {
        self.numerics.h_over_dx * self.numerics.dx
    }

    /// Speed of sound from `c0` or `c0_factor · u_ref` (eq. 4).
    pub fn c0(&self) -> f64 {
        self.numerics.c0.unwrap_or_else(|| self.numerics.c0_factor * self.numerics.u_ref.unwrap_or(0.0))
    }

    /// The acoustic Courant number of a step: `cfl`, or for a fixed `dt` the dt (c0 + U)/h it
    /// amounts to, U the largest declared speed (as in `dt_limits`).
    pub fn courant(&self) -> f64 {
        match self.numerics.dt {
            None => self.numerics.cfl,
            Some(dt) => dt * (self.c0() + self.largest_declared_speed()) / self.h(),
        }
    }

    /// The largest of `declared_speeds` (0 if none).
    pub fn largest_declared_speed(&self) -> f64 {
        self.declared_speeds().iter().map(|s| s.1).fold(0.0, f64::max)
    }

    /// The CFL factor of the shift a step makes (eq. 12): `shifting_cfl` at the Courant number
    /// `SHIFT_REFERENCE_CFL`, in proportion to the step's (`courant`): the same shift per unit
    /// of time at any step, as the δ⁺-SPH form CFL·Ma·4h² with the step's own CFL.
    pub fn shift_cfl(&self) -> f64 {
        self.numerics.shifting_cfl * (self.courant() / SHIFT_REFERENCE_CFL)
    }

    /// Buffer depth on `side` (0 where there is none): the extent of the buffer outside the domain.
    pub fn buffer_depth(&self, side: Side) -> f64 {
        self.open_boundary.iter().enumerate().find(|(_, o)| o.side == side).map_or(0.0, |(i, _)| self.buffer_layers(i) as f64 * self.numerics.dx)
    }

    /// Depth of the buffer of open boundary i, in layers.
    pub fn buffer_layers(&self, i: usize) -> usize {
        self.open_boundary[i].layers.unwrap_or_else(|| self.min_buffer_layers())
    }

    /// Fewest buffer layers: ⌈(2 + SKIN)h/Δx⌉, a kernel support plus the travel between two
    /// refills of the buffers (at the neighbour-list rebuilds, at most SKIN·h).
    pub fn min_buffer_layers(&self) -> usize {
        ((2.0 + crate::neighbours::SKIN) * self.numerics.h_over_dx - 1e-9).ceil() as usize
    }

    /// Number of ghost layers for a full kernel support: ⌈2h/Δx⌉.
    pub fn wall_layers(&self) -> usize {
        (2.0 * self.numerics.h_over_dx - 1e-9).ceil() as usize
    }

    /// Smallest cell of the neighbour grid: the kernel support 2h plus the skin (module
    /// `neighbours`); a periodic direction needs 3 cells.
    pub fn grid_cell(&self) -> f64 {
        2.0 * self.h() * (1.0 + crate::neighbours::SKIN)
    }

    /// The speeds the case declares, with their keys: initial fluid velocities (the amplitude of
    /// a Taylor–Green field), moving walls, inflows (with their pulse), `numerics.u_ref`.
    pub fn declared_speeds(&self) -> Vec<(String, f64)> {
        let mut v: Vec<(String, f64)> = Vec::new();
        for (i, b) in self.fluid.iter().enumerate() {
            v.push((format!("fluid[{i}].velocity"), b.velocity[0].hypot(b.velocity[1])));
        }
        for (s, u) in &self.domain.wall_velocity {
            v.push((format!("domain.wall_velocity.{}", side_name(*s)), u[0].hypot(u[1])));
        }
        for (i, ob) in self.open_boundary.iter().enumerate() {
            if let Some(u) = ob.velocity {
                let p = ob.pulse.map_or([0.0; 2], |p| p.velocity);
                v.push((format!("open_boundary[{i}].velocity"), u[0].hypot(u[1]) + p[0].hypot(p[1])));
            }
        }
        if let Some(u) = self.numerics.u_ref {
            v.push(("numerics.u_ref".into(), u));
        }
        v
    }

    /// The time-step limits (SPEC §1) of the case at smoothing length h and speed of sound c0, for the largest speed
    /// `u_max` and acceleration `a_max` (∞ where a term is absent). With `verlet` the diffusive
    /// limits are halved (and with `position_verlet`): on a decaying mode (z = λ dt < 0) the
    /// midpoint rule is stable for z ≥ −2, the two Verlets for z ≥ −1 (module `integrator`).
    pub fn limits(&self, h: f64, c0: f64, u_max: f64, a_max: f64) -> DtLimits {
        let m = &self.material;
        let kappa = match (m.conductivity, m.cp) {
            (Some(k), Some(cp)) if self.physics.heat => k / (m.rho0 * cp),
            _ => 0.0,
        };
        let inf = f64::INFINITY;
        let diffusive = match self.numerics.integrator {
            TimeIntegration::Midpoint => 0.125,
            TimeIntegration::Verlet | TimeIntegration::PositionVerlet => 0.0625,
        };
        DtLimits {
            acoustic: self.numerics.cfl * h / (c0 + u_max),
            viscous: if self.physics.viscosity && m.nu > 0.0 { diffusive * h * h / m.nu } else { inf },
            force: if a_max > 0.0 { 0.25 * (h / a_max).sqrt() } else { inf },
            thermal: if kappa > 0.0 { diffusive * h * h / kappa } else { inf },
        }
    }

    /// The bounds of the maximum principle: the smallest and largest of the initial fluid
    /// temperatures and the Dirichlet wall and body temperatures.
    pub fn temperature_bounds(&self) -> (f64, f64) {
        let vals = self.fluid.iter().filter_map(|b| b.temperature).chain(self.domain.wall_temperatures()).chain(self.body.iter().filter_map(|b| b.temperature));
        vals.fold((f64::INFINITY, f64::NEG_INFINITY), |a, v| (a.0.min(v), a.1.max(v)))
    }

    /// The time-step limits (SPEC §1, `limits`) the case alone decides, with their
    /// names: acoustic cfl h/(c0 + U) with U the largest declared speed, viscous 0.125 h²/ν,
    /// thermal 0.125 h²/κ (0.0625 with either Verlet), force 0.25 √(h/|g|) (the flow's acceleration
    /// is at least gravity's); absent terms are left out.
    pub fn dt_limits(&self) -> Vec<(&'static str, f64)> {
        let u = self.largest_declared_speed();
        let g = self.material.gravity[0].hypot(self.material.gravity[1]);
        let l = self.limits(self.h(), self.c0(), u, g);
        let (viscous, thermal) = match self.numerics.integrator {
            TimeIntegration::Midpoint => ("viscous 0.125 h²/ν", "thermal 0.125 h²/κ"),
            TimeIntegration::Verlet | TimeIntegration::PositionVerlet => ("viscous 0.0625 h²/ν (verlet)", "thermal 0.0625 h²/κ (verlet)"),
        };
        let named = [("acoustic cfl h/(c0 + U)", l.acoustic), (viscous, l.viscous), (thermal, l.thermal), ("force 0.25 √(h/|g|)", l.force)];
        named.into_iter().filter(|n| n.1 != f64::INFINITY).collect()
    }

    pub fn periodic(&self) -> [bool; 2] {
        [self.domain.periodic.contains(&Axis::X), self.domain.periodic.contains(&Axis::Y)]
    }

    /// Checks values, ranges and geometry.
    pub fn validate(&self) -> Result<(), CaseError> {
        self.validate_name()?;
        self.validate_domain()?;
        self.validate_numerics()?;
        self.validate_material()?;
        self.validate_output()?;
        self.validate_fluid()?;
        self.validate_open_boundaries()?;
        self.validate_bodies()?;
        self.validate_speeds_and_dt()
    }

    /// `case.name`: it names the default output directory out/<name>.
    fn validate_name(&self) -> Result<(), CaseError> {
        let name = &self.case.name;
        if name.trim().is_empty() {
            return err("case.name", "must not be empty");
        }
        // it names the default output directory out/<name>
        if name.contains(['/', '\\', '\0']) || name == "." || name == ".." || name.trim() != name {
            return err("case.name", format!("{name:?} must be a plain file name (no '/', '\\', \".\" or \"..\", no surrounding spaces): it names the output directory out/<name>"));
        }
        Ok(())
    }

    /// `[domain]`: sizes, walls, periodic and open sides, wall temperatures and strips.
    fn validate_domain(&self) -> Result<(), CaseError> {
        let d = &self.domain;
        positive("domain.width", d.width)?;
        positive("domain.height", d.height)?;
        for (i, &a) in d.periodic.iter().enumerate() {
            if d.periodic[..i].contains(&a) {
                return err("domain.periodic", format!("{a:?} listed twice"));
            }
            let sides = match a {
                Axis::X => [Side::Left, Side::Right],
                Axis::Y => [Side::Bottom, Side::Top],
            };
            if sides.iter().any(|s| d.walls.contains(s)) {
                return err("domain.walls", format!("a wall on a periodic side ({a:?} is periodic)"));
            }
        }
        for (i, s) in d.walls.iter().enumerate() {
            if d.walls[..i].contains(s) {
                return err("domain.walls", format!("{s:?} listed twice"));
            }
        }
        for (i, s) in d.open_sides.iter().enumerate() {
            if d.open_sides[..i].contains(s) {
                return err("domain.open_sides", format!("{s:?} listed twice"));
            }
            if d.walls.contains(s) {
                return err("domain.open_sides", format!("the {s:?} side has a wall (domain.walls)"));
            }
            let axis = if matches!(s, Side::Left | Side::Right) { Axis::X } else { Axis::Y };
            if d.periodic.contains(&axis) {
                return err("domain.open_sides", format!("the {s:?} side is periodic (domain.periodic)"));
            }
        }
        for s in d.wall_temperature.keys().chain(d.wall_velocity.keys()) {
            if !d.walls.contains(s) {
                return err("domain", format!("a wall temperature or velocity is given for side {s:?}, which has no wall"));
            }
        }
        for (s, &t) in &d.wall_temperature {
            temperature(&format!("domain.wall_temperature.{}", side_name(*s)), t)?;
        }
        for (s, u) in &d.wall_velocity {
            finite(&format!("domain.wall_velocity.{}", side_name(*s)), u)?;
        }
        for (i, h) in d.heated_strip.iter().enumerate() {
            let key = format!("domain.heated_strip[{i}]");
            if !d.walls.contains(&h.side) {
                return err(format!("{key}.side"), format!("the {} side has no wall (domain.walls)", side_name(h.side)));
            }
            if d.wall_temperature.contains_key(&h.side) {
                return err(format!("{key}.side"), format!("the {} wall has a temperature for its whole length (domain.wall_temperature): give either, not both", side_name(h.side)));
            }
            let len = if matches!(h.side, Side::Bottom | Side::Top) { d.width } else { d.height };
            if !(h.from.is_finite() && h.to.is_finite() && 0.0 <= h.from && h.from < h.to && h.to <= len) {
                return err(&key, format!("needs 0 ≤ from < to ≤ {len} (the wall's length), got from = {}, to = {}", h.from, h.to));
            }
            if let Some(j) = d.heated_strip[..i].iter().position(|o| o.side == h.side && o.from < h.to && h.from < o.to) {
                return err(&key, format!("overlaps domain.heated_strip[{j}] on the {} wall", side_name(h.side)));
            }
            temperature(&format!("{key}.temperature"), h.temperature)?;
        }
        Ok(())
    }

    /// `[numerics]`: spacing, smoothing length, speed of sound, constants, the periodic grid.
    fn validate_numerics(&self) -> Result<(), CaseError> {
        let n = &self.numerics;
        positive("numerics.dx", n.dx)?;
        let d = &self.domain;
        let lmin = d.width.min(d.height);
        if n.dx > lmin / 4.0 {
            return err("numerics.dx", format!("{} is too coarse: at least 4 particles must fit across the domain (dx ≤ {})", n.dx, lmin / 4.0));
        }
        in_range("numerics.h_over_dx", n.h_over_dx, 1.0, 3.0, false)?;
        in_range("numerics.cfl", n.cfl, 0.0, 1.0, true)?;
        finite("numerics.c0_factor", &[n.c0_factor])?;
        match (n.c0, n.u_ref) {
            (Some(c0), None) => positive("numerics.c0", c0)?,
            (None, Some(u)) => {
                positive("numerics.u_ref", u)?;
                in_range("numerics.c0_factor", n.c0_factor, 10.0, 1000.0, false)?;
            }
            (Some(_), Some(_)) => return err("numerics.c0", "give either `c0` or `u_ref` (with `c0_factor`), not both"),
            (None, None) => return err("numerics", "missing the speed of sound: give `c0`, or `u_ref` (c0 = c0_factor · u_ref, eq. 4)"),
        }
        if !self.c0().is_finite() {
            return err("numerics.u_ref", format!("c0 = c0_factor · u_ref = {} · {} is not a finite number", n.c0_factor, n.u_ref.unwrap_or(f64::NAN)));
        }
        if !n.p0.is_finite() || n.p0 < 0.0 {
            return err("numerics.p0", format!("must be ≥ 0, got {}", n.p0));
        }
        in_range("numerics.delta", n.delta, 0.0, 1.0, false)?;
        in_range("numerics.alpha", n.alpha, 0.0, 1.0, false)?;
        in_range("numerics.shifting_cfl", n.shifting_cfl, 0.0, 5.0, false)?;
        in_range("numerics.volume_relaxation_time", n.volume_relaxation_time, 1.0, 1.0e6, false)?;
        in_range("numerics.volume_tolerance", n.volume_tolerance, 0.0, 0.5, false)?;
        in_range("numerics.density_tolerance", n.density_tolerance, 0.0, 1.0, true)?;
        let cell = self.grid_cell();
        for &a in &d.periodic {
            let (len, what) = if a == Axis::X { (d.width, "domain.width") } else { (d.height, "domain.height") };
            if crate::neighbours::cells_along(len, cell) < 3 {
                return err(
                    what,
                    format!(
                        "{len} along the periodic axis {a:?} is shorter than 3 cells of the neighbour grid, 3·2h(1 + {}) = {}: use dx ≤ {}",
                        crate::neighbours::SKIN,
                        3.0 * cell,
                        len / (3.0 * cell) * n.dx
                    ),
                );
            }
        }
        Ok(())
    }

    /// `[material]` and the physics it must carry.
    fn validate_material(&self) -> Result<(), CaseError> {
        let (m, d) = (&self.material, &self.domain);
        positive("material.rho0", m.rho0)?;
        if !(m.nu >= 0.0) || !m.nu.is_finite() {
            return err("material.nu", format!("must be ≥ 0, got {}", m.nu));
        }
        if self.physics.viscosity && m.nu == 0.0 {
            return err("material.nu", "is 0 but physics.viscosity is on");
        }
        if m.gravity.iter().any(|g| !g.is_finite()) {
            return err("material.gravity", "must be finite");
        }
        if self.physics.heat {
            match (m.cp, m.conductivity) {
                (Some(cp), Some(k)) => {
                    positive("material.cp", cp)?;
                    positive("material.conductivity", k)?;
                }
                (None, _) => return err("material.cp", "is required when physics.heat is on"),
                (_, None) => return err("material.conductivity", "is required when physics.heat is on"),
            }
        } else if m.cp.is_some() || m.conductivity.is_some() || d.wall_temperatures().next().is_some() {
            return err("physics.heat", "is off, but thermal properties or wall temperatures are given: turn heat on or remove them");
        }
        if self.physics.artificial_viscosity && !self.physics.free_surface {
            return err("physics.artificial_viscosity", "acts in the free-surface region only (eq. 11): it needs physics.free_surface");
        }
        if self.numerics.wall_av != WallAv::Approach && !self.physics.artificial_viscosity {
            return err("numerics.wall_av", "chooses what the artificial viscosity does at walls: it needs physics.artificial_viscosity");
        }
        Ok(())
    }

    /// `[output]`.
    fn validate_output(&self) -> Result<(), CaseError> {
        let (o, m) = (&self.output, &self.material);
        if !(o.t_end >= 0.0) || !o.t_end.is_finite() {
            return err("output.t_end", format!("must be ≥ 0, got {}", o.t_end));
        }
        positive("output.interval", o.interval)?;
        if let Some(l) = o.t_star_length {
            positive("output.t_star_length", l)?;
            if m.gravity[0].hypot(m.gravity[1]) == 0.0 {
                return err("output.t_star_length", "t* = t √(g/L) needs gravity");
            }
        } else if o.frame_times_are_t_star {
            return err("output.frame_times_are_t_star", "needs output.t_star_length");
        }
        for (i, &t) in o.frame_times.iter().enumerate() {
            if !(t >= 0.0) || !t.is_finite() {
                return err(format!("output.frame_times[{i}]"), format!("must be ≥ 0, got {t}"));
            }
        }
        Ok(())
    }

    /// `[[fluid]]` blocks: inside the domain, not overlapping, with their temperature.
    fn validate_fluid(&self) -> Result<(), CaseError> {
        if self.fluid.is_empty() {
            return err("fluid", "no fluid block: a case needs at least one [[fluid]] table");
        }
        let (d, n) = (&self.domain, &self.numerics);
        let eps = 1e-12 * d.width.min(d.height);
        for (i, b) in self.fluid.iter().enumerate() {
            let key = format!("fluid[{i}]");
            finite(&format!("{key}.min"), &b.min)?;
            finite(&format!("{key}.max"), &b.max)?;
            finite(&format!("{key}.velocity"), &b.velocity)?;
            if let Some(t) = b.temperature {
                temperature(&format!("{key}.temperature"), t)?;
            }
            for a in 0..2 {
                if !(b.max[a] > b.min[a]) {
                    return err(format!("{key}.max"), format!("must exceed min along {} (zero or negative size)", ["x", "y"][a]));
                }
            }
            let inside = b.min[0] >= -eps && b.min[1] >= -eps && b.max[0] <= d.width + eps && b.max[1] <= d.height + eps;
            if !inside {
                return err(key, format!("block {:?}–{:?} leaves the domain [0, {}] × [0, {}]", b.min, b.max, d.width, d.height));
            }
            if self.physics.heat && b.temperature.is_none() {
                return err(format!("{key}.temperature"), "is required when physics.heat is on");
            }
            if !self.physics.heat && b.temperature.is_some() {
                return err(format!("{key}.temperature"), "is given but physics.heat is off");
            }
            if let Some(a) = &b.annulus {
                let k = format!("{key}.annulus");
                finite(&format!("{k}.center"), &a.center)?;
                if !(a.inner_diameter >= 0.0) || !(a.outer_diameter > a.inner_diameter) || !a.outer_diameter.is_finite() {
                    return err(k, format!("needs 0 ≤ inner_diameter < outer_diameter, got {} and {}", a.inner_diameter, a.outer_diameter));
                }
                let r = 0.5 * a.outer_diameter;
                if (0..2).any(|x| a.center[x] - r < b.min[x] - eps || a.center[x] + r > b.max[x] + eps) {
                    return err(k, "reaches outside the block's min..max");
                }
                if (a.outer_diameter - a.inner_diameter) < 2.0 * n.dx {
                    return err(k, format!("is thinner than one spacing dx = {} (no ring fits)", n.dx));
                }
            }
            for (j, c) in self.fluid[..i].iter().enumerate() {
                let overlap = (0..2).all(|a| b.min[a] < c.max[a] - eps && c.min[a] < b.max[a] - eps);
                if overlap {
                    return err(key, format!("overlaps fluid[{j}]"));
                }
            }
        }
        Ok(())
    }

    /// `[[body]]`: inside the domain, apart from each other and from the fluid blocks.
    fn validate_bodies(&self) -> Result<(), CaseError> {
        let (d, n) = (&self.domain, &self.numerics);
        let eps = 1e-12 * d.width.min(d.height);
        for (i, b) in self.body.iter().enumerate() {
            let key = format!("body[{i}]");
            finite(&format!("{key}.center"), &b.center)?;
            if let Some(t) = b.temperature {
                temperature(&format!("{key}.temperature"), t)?;
            }
            let g = self.body_geometry(i)?;
            let (lo, hi) = g.bounds();
            if lo[0] < -eps || lo[1] < -eps || hi[0] > d.width + eps || hi[1] > d.height + eps {
                return err(key, "reaches outside the domain or into a tank wall");
            }
            if !self.physics.heat && b.temperature.is_some() {
                return err(format!("{key}.temperature"), "is given but physics.heat is off");
            }
            for (j, _) in self.body[..i].iter().enumerate() {
                let o = self.body_geometry(j)?;
                if g.overlaps_box_of(&o) && g.gap_to(&o) < n.dx {
                    return err(key, format!("overlaps body[{j}] (or is closer than one spacing dx)"));
                }
            }
            for (j, f) in self.fluid.iter().enumerate() {
                if !f.exclude_bodies && g.intersects_box(f.min, f.max) {
                    return err(key, format!("overlaps fluid[{j}]: move one of them, or set fluid[{j}].exclude_bodies = true to fill around the body"));
                }
            }
        }
        Ok(())
    }

    /// Every declared speed well below c0 (c0 ≥ 10·|u|, eq. 4), and a fixed `numerics.dt`
    /// positive and within every limit the case alone decides.
    fn validate_speeds_and_dt(&self) -> Result<(), CaseError> {
        let c0 = self.c0();
        for (key, u) in self.declared_speeds() {
            if !(C0_OVER_SPEED * u <= c0) {
                return err(
                    key,
                    format!(
                        "a speed of {u} breaks the weak-compressibility limit with c0 = {c0}: eq. 4 needs c0 ≥ {C0_OVER_SPEED}·|u| (density errors grow as (|u|/c0)²), so |u| ≤ {} here, or c0 ≥ {}",
                        c0 / C0_OVER_SPEED,
                        C0_OVER_SPEED * u
                    ),
                );
            }
        }
        let limits = self.dt_limits();
        if let Some((name, lim)) = limits.iter().find(|l| !(l.1 > 0.0) || !l.1.is_finite()) {
            return err("numerics", format!("the {name} time-step limit is {lim}: dx = {} and c0 = {c0} leave no usable time step", self.numerics.dx));
        }
        if let Some(dt) = self.numerics.dt {
            positive("numerics.dt", dt)?;
            let stable = limits.iter().map(|l| l.1).fold(f64::INFINITY, f64::min);
            if let Some((name, lim)) = limits.iter().find(|l| dt > l.1) {
                return err("numerics.dt", format!("{dt} exceeds the {name} limit {lim:e}: a stable dt here is ≤ {stable:e} (or leave numerics.dt out: the run then takes the limits' minimum)"));
            }
        }
        Ok(())
    }

    fn validate_open_boundaries(&self) -> Result<(), CaseError> {
        let d = &self.domain;
        for (i, ob) in self.open_boundary.iter().enumerate() {
            let key = format!("open_boundary[{i}]");
            if !matches!(ob.side, Side::Left | Side::Right) {
                return err(format!("{key}.side"), format!("{:?}: open boundaries are supported on the left and right sides only", ob.side));
            }
            if d.walls.contains(&ob.side) {
                return err(format!("{key}.side"), format!("the {:?} side has a wall (domain.walls): a buffer would overlap its ghosts", ob.side));
            }
            if d.open_sides.contains(&ob.side) {
                return err(format!("{key}.side"), format!("the {:?} side is an open side (domain.open_sides): give one or the other", ob.side));
            }
            if d.periodic.contains(&Axis::X) {
                return err(format!("{key}.side"), "x is periodic (domain.periodic): an open boundary needs a non-periodic side");
            }
            if self.open_boundary[..i].iter().any(|o| o.side == ob.side) {
                return err(format!("{key}.side"), format!("a second open boundary on the {:?} side", ob.side));
            }
            let inward = if ob.side == Side::Left { 1.0 } else { -1.0 };
            match ob.kind {
                OpenKind::Inflow => {
                    let Some(u) = ob.velocity else { return err(format!("{key}.velocity"), "missing: an inflow needs its velocity [u, v]") };
                    if u.iter().any(|c| !c.is_finite()) || !(u[0] * inward > 0.0) {
                        return err(format!("{key}.velocity"), format!("{u:?} must be finite and point into the domain (across the {:?} side)", ob.side));
                    }
                    match (self.physics.heat, ob.temperature) {
                        (true, None) => return err(format!("{key}.temperature"), "is required for an inflow when physics.heat is on"),
                        (false, Some(_)) => return err(format!("{key}.temperature"), "is given but physics.heat is off"),
                        (true, Some(t)) => temperature(&format!("{key}.temperature"), t)?,
                        _ => {}
                    }
                    if let Some(t) = ob.ramp_time {
                        if !(t >= 0.0) || !t.is_finite() {
                            return err(format!("{key}.ramp_time"), format!("must be ≥ 0, got {t}"));
                        }
                    }
                    if let Some(p) = ob.pulse {
                        if p.velocity.iter().any(|c| !c.is_finite()) || !(p.start >= 0.0) || !p.start.is_finite() {
                            return err(format!("{key}.pulse"), "needs a finite velocity and start ≥ 0");
                        }
                        positive(&format!("{key}.pulse.duration"), p.duration)?;
                    }
                }
                OpenKind::Outflow => {
                    for (k, given) in [("velocity", ob.velocity.is_some()), ("temperature", ob.temperature.is_some()), ("ramp_time", ob.ramp_time.is_some()), ("pulse", ob.pulse.is_some())] {
                        if given {
                            return err(format!("{key}.{k}"), "is not allowed for an outflow (its values are extrapolated from the fluid)");
                        }
                    }
                }
            }
            let min = self.min_buffer_layers();
            if let Some(l) = ob.layers {
                if l < min {
                    return err(
                        format!("{key}.layers"),
                        format!("{l} layers are less than a kernel support plus the neighbour-list skin travel: at least ⌈(2 + {})h/Δx⌉ = {min}", crate::neighbours::SKIN),
                    );
                }
                if l > 100 {
                    return err(format!("{key}.layers"), format!("{l} layers: at most 100"));
                }
            }
        }
        if !self.open_boundary.is_empty() && self.physics.free_surface {
            return err("physics.free_surface", "must be off with open boundaries (a channel has no free surface)");
        }
        Ok(())
    }

    /// The geometry of body i, with its shape-specific keys checked.
    pub fn body_geometry(&self, i: usize) -> Result<crate::geometry::BodyShape, CaseError> {
        use crate::geometry::BodyShape;
        let b = &self.body[i];
        let key = format!("body[{i}]");
        match b.shape {
            Shape::Circle | Shape::Ring => {
                if b.side.is_some() {
                    return err(format!("{key}.side"), "a circle or ring takes `diameter`, not `side`");
                }
                let Some(dia) = b.diameter else { return err(format!("{key}.diameter"), "missing: a circle or ring needs a diameter") };
                positive(&format!("{key}.diameter"), dia)?;
                let (center, radius) = (b.center, 0.5 * dia);
                Ok(if b.shape == Shape::Ring { BodyShape::Ring { center, radius } } else { BodyShape::Circle { center, radius } })
            }
            Shape::Square => {
                if b.diameter.is_some() {
                    return err(format!("{key}.diameter"), "a square takes `side`, not `diameter`");
                }
                let Some(s) = b.side else { return err(format!("{key}.side"), "missing: a square needs a side") };
                positive(&format!("{key}.side"), s)?;
                Ok(BodyShape::Square { center: b.center, half: 0.5 * s })
            }
        }
    }
}

/// The limits of one step; `dt` is their minimum (or the case's fixed dt).
#[derive(Clone, Copy, Debug, Default)]
pub struct DtLimits {
    pub acoustic: f64,
    pub viscous: f64,
    pub force: f64,
    pub thermal: f64,
}

impl DtLimits {
    pub fn min(&self) -> f64 {
        self.acoustic.min(self.viscous).min(self.force).min(self.thermal)
    }
}
