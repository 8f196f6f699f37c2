//! The one output writer: VTK XML UnstructuredGrid frames (`.vtu`, one vertex cell per
//! particle: meshio, pyvista and ParaView read it), the `frames.pvd` time index, `series.csv`,
//! `summary.json` and the resolved `case.toml` (SPEC §5).

use crate::scene::Scene;
use std::fmt::Write as _;
use std::fs;
use std::io::{self, BufWriter, Write};
use std::path::{Path, PathBuf};

/// Point data of one frame, fluid first then ghosts.
pub struct FrameData<'a> {
    pub scene: &'a Scene,
    /// Free-surface flags of the fluid particles, when detection is on.
    pub free_surface: Option<&'a [bool]>,
}

fn write_array<W: Write, T: std::fmt::Display>(w: &mut W, name: &str, ty: &str, comps: usize, vals: impl Iterator<Item = T>) -> io::Result<()> {
    writeln!(w, r#"        <DataArray type="{ty}" Name="{name}" NumberOfComponents="{comps}" format="ascii">"#)?;
    let mut line = String::with_capacity(256);
    for (k, v) in vals.enumerate() {
        write!(line, "{v} ").unwrap();
        if k % 12 == 11 {
            writeln!(w, "{}", line.trim_end())?;
            line.clear();
        }
    }
    if !line.is_empty() {
        writeln!(w, "{}", line.trim_end())?;
    }
    writeln!(w, "        </DataArray>")
}

/// Writes one `.vtu` frame.
pub fn write_vtu(path: &Path, d: &FrameData) -> io::Result<()> {
    let s = d.scene;
    let f = &s.fluid;
    let w = &s.walls.set;
    let (nf, nw) = (f.len(), w.len());
    let n = nf + nw;
    let mut o = BufWriter::new(fs::File::create(path)?);
    writeln!(o, r#"<?xml version="1.0"?>"#)?;
    writeln!(o, r#"<VTKFile type="UnstructuredGrid" version="1.0" byte_order="LittleEndian" header_type="UInt64">"#)?;
    writeln!(o, r#"  <UnstructuredGrid>"#)?;
    writeln!(o, r#"    <Piece NumberOfPoints="{n}" NumberOfCells="{n}">"#)?;
    writeln!(o, "      <PointData>")?;
    let cat = |a: &[f64], b: &[f64]| a.iter().chain(b.iter()).map(|v| Num(*v)).collect::<Vec<_>>();
    let vel = (0..n).flat_map(|i| {
        let (u, v) = if i < nf { (f.vx[i], f.vy[i]) } else { (w.vx[i - nf], w.vy[i - nf]) };
        [Num(u), Num(v), Num(0.0)]
    });
    write_array(&mut o, "velocity", "Float64", 3, vel)?;
    write_array(&mut o, "pressure", "Float64", 1, cat(&f.p, &w.p).into_iter())?;
    write_array(&mut o, "density", "Float64", 1, cat(&f.rho, &w.rho).into_iter())?;
    write_array(&mut o, "mass", "Float64", 1, cat(&f.mass, &w.mass).into_iter())?;
    if let (Some(tf), Some(tw)) = (&f.temperature, &w.temperature) {
        write_array(&mut o, "temperature", "Float64", 1, cat(tf, tw).into_iter())?;
    }
    write_array(&mut o, "kind", "Int32", 1, f.kind.iter().chain(w.kind.iter()).map(|&k| k as i32))?;
    write_array(&mut o, "body", "Int32", 1, f.body.iter().chain(w.body.iter()).copied())?;
    if let Some(fs) = d.free_surface {
        write_array(&mut o, "free_surface", "Int32", 1, fs.iter().map(|&b| b as i32).chain(std::iter::repeat(0).take(nw)))?;
    }
    writeln!(o, "      </PointData>")?;
    writeln!(o, "      <Points>")?;
    let pts = (0..n).flat_map(|i| {
        let (x, y) = if i < nf { (f.x[i], f.y[i]) } else { (w.x[i - nf], w.y[i - nf]) };
        [Num(x), Num(y), Num(0.0)]
    });
    write_array(&mut o, "Points", "Float64", 3, pts)?;
    writeln!(o, "      </Points>")?;
    writeln!(o, "      <Cells>")?;
    write_array(&mut o, "connectivity", "Int64", 1, 0..n as i64)?;
    write_array(&mut o, "offsets", "Int64", 1, 1..=n as i64)?;
    write_array(&mut o, "types", "UInt8", 1, std::iter::repeat(1u8).take(n))?;
    writeln!(o, "      </Cells>")?;
    writeln!(o, "    </Piece>")?;
    writeln!(o, "  </UnstructuredGrid>")?;
    writeln!(o, "</VTKFile>")?;
    o.flush()
}

/// Round-trip formatting of an f64 (shortest representation that reads back exactly).
struct Num(f64);
impl std::fmt::Display for Num {
    fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        if self.0.is_finite() {
            write!(f, "{:?}", self.0)
        } else if self.0.is_nan() {
            write!(f, "nan")
        } else if self.0 > 0.0 {
            write!(f, "inf")
        } else {
            write!(f, "-inf")
        }
    }
}

/// The run directory and its files.
pub struct RunOutput {
    pub dir: PathBuf,
    frames: Vec<(f64, String)>,
    series: Option<BufWriter<fs::File>>,
    columns: Vec<String>,
    rows: usize,
    /// Reopened for a resumed run: the next row's columns are checked against the file's once
    /// (`migrate_series`).
    reopened: bool,
}

impl RunOutput {
    /// Creates `dir` and `dir/frames`.
    pub fn create(dir: &Path) -> io::Result<RunOutput> {
        fs::create_dir_all(dir.join("frames"))?;
        Ok(RunOutput { dir: dir.to_path_buf(), frames: Vec::new(), series: None, columns: Vec::new(), rows: 0, reopened: false })
    }

    /// Reopens `dir` to continue a run from a checkpoint: `frames` are the frames written up to
    /// it (the index is rewritten with just these), and `series.csv` keeps its header and first
    /// `rows` rows (later rows, written after the checkpoint, are dropped).
    pub fn reopen(dir: &Path, frames: Vec<(f64, String)>, rows: usize) -> io::Result<RunOutput> {
        let path = dir.join("series.csv");
        let text = fs::read_to_string(&path)?;
        let mut lines = text.lines();
        let header = lines.next().ok_or_else(|| io::Error::new(io::ErrorKind::InvalidData, "series.csv is empty"))?;
        let kept: Vec<&str> = lines.take(rows).collect();
        if kept.len() != rows {
            return Err(io::Error::new(io::ErrorKind::InvalidData, format!("series.csv has {} rows, the checkpoint expects {rows}", kept.len())));
        }
        let mut w = BufWriter::new(fs::File::create(&path)?);
        writeln!(w, "{header}")?;
        for l in &kept {
            writeln!(w, "{l}")?;
        }
        w.flush()?;
        let columns = header.split(',').map(str::to_string).collect();
        let out = RunOutput { dir: dir.to_path_buf(), frames, series: Some(w), columns, rows, reopened: true };
        out.write_pvd()?;
        Ok(out)
    }

    /// Rows of `series.csv` written so far.
    pub fn rows(&self) -> usize {
        self.rows
    }

    /// The frames written so far (time, file).
    pub fn frames(&self) -> &[(f64, String)] {
        &self.frames
    }

    fn write_pvd(&self) -> io::Result<()> {
        let mut s = String::new();
        s.push_str("<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n  <Collection>\n");
        for (t, f) in &self.frames {
            let _ = writeln!(s, "    <DataSet timestep=\"{t:?}\" group=\"\" part=\"0\" file=\"{f}\"/>");
        }
        s.push_str("  </Collection>\n</VTKFile>\n");
        fs::write(self.dir.join("frames.pvd"), s)
    }

    pub fn write_case(&self, toml_text: &str) -> io::Result<()> {
        fs::write(self.dir.join("case.toml"), toml_text)
    }

    /// Writes frame number `k` at time t and updates `frames.pvd`.
    pub fn write_frame(&mut self, t: f64, d: &FrameData) -> io::Result<()> {
        let name = format!("frames/frame_{:05}.vtu", self.frames.len());
        write_vtu(&self.dir.join(&name), d)?;
        self.frames.push((t, name));
        self.write_pvd()
    }

    /// Appends a row to `series.csv`; the first call fixes the columns.
    pub fn write_series(&mut self, row: &[(&str, f64)]) -> io::Result<()> {
        if self.series.is_none() {
            let mut w = BufWriter::new(fs::File::create(self.dir.join("series.csv"))?);
            self.columns = row.iter().map(|(k, _)| k.to_string()).collect();
            writeln!(w, "{}", self.columns.join(","))?;
            self.series = Some(w);
        }
        let same = |cols: &[String]| row.len() == cols.len() && row.iter().zip(cols).all(|((k, _), c)| k == c);
        if std::mem::take(&mut self.reopened) && !same(&self.columns) {
            self.migrate_series(row)?;
        }
        debug_assert!(same(&self.columns), "series.csv columns changed within a run");
        let w = self.series.as_mut().unwrap();
        let line: Vec<String> = row.iter().map(|(_, v)| format!("{}", Num(*v))).collect();
        writeln!(w, "{}", line.join(","))?;
        self.rows += 1;
        w.flush()
    }

    /// Rewrites `series.csv` to the columns of `row` when a resumed run writes other columns
    /// than the file has (a checkpoint of an earlier version, which wrote fewer): the rows
    /// already written keep their values by column name, and a column they lack reads `nan`.
    /// A column of the file that this version no longer writes is an error (it would be lost).
    fn migrate_series(&mut self, row: &[(&str, f64)]) -> io::Result<()> {
        let names: Vec<String> = row.iter().map(|(k, _)| k.to_string()).collect();
        let lost: Vec<&str> = self.columns.iter().filter(|c| !names.contains(c)).map(String::as_str).collect();
        if !lost.is_empty() {
            return Err(io::Error::new(io::ErrorKind::InvalidData, format!("series.csv has the columns {lost:?}, which this version does not write; resume with the version that wrote it")));
        }
        if let Some(mut w) = self.series.take() {
            w.flush()?;
        }
        let path = self.dir.join("series.csv");
        let text = fs::read_to_string(&path)?;
        let map: Vec<Option<usize>> = names.iter().map(|n| self.columns.iter().position(|c| c == n)).collect();
        let mut w = BufWriter::new(fs::File::create(&path)?);
        writeln!(w, "{}", names.join(","))?;
        for l in text.lines().skip(1) {
            let old: Vec<&str> = l.split(',').collect();
            let line: Vec<&str> = map.iter().map(|k| k.and_then(|k| old.get(k).copied()).unwrap_or("nan")).collect();
            writeln!(w, "{}", line.join(","))?;
        }
        let added: Vec<&str> = names.iter().filter(|n| !self.columns.contains(n)).map(String::as_str).collect();
        if added.is_empty() {
            eprintln!("series.csv: its columns are put in this version's order");
        } else {
            eprintln!("series.csv: the rows before the checkpoint gain the columns this version adds ({}), as nan", added.join(", "));
        }
        self.columns = names;
        self.series = Some(w);
        Ok(())
    }

    /// Writes a small CSV table `name` (header `columns`, numbers as in `series.csv`).
    pub fn write_table(&self, name: &str, columns: &[&str], rows: impl Iterator<Item = Vec<f64>>) -> io::Result<()> {
        let mut w = BufWriter::new(fs::File::create(self.dir.join(name))?);
        writeln!(w, "{}", columns.join(","))?;
        for r in rows {
            debug_assert_eq!(r.len(), columns.len());
            let line: Vec<String> = r.iter().map(|v| format!("{}", Num(*v))).collect();
            writeln!(w, "{}", line.join(","))?;
        }
        w.flush()
    }

    pub fn write_summary(&self, summary: &serde_json::Value) -> io::Result<()> {
        fs::write(self.dir.join("summary.json"), serde_json::to_string_pretty(summary).unwrap() + "\n")
    }

    pub fn frame_count(&self) -> usize {
        self.frames.len()
    }
}
