//! The one output writer: VTK XML UnstructuredGrid frames (`.vtu`, one vertex cell per
//! particle: meshio, pyvista and ParaView read it), the `frames.pvd` time index, `series.csv`,
//! `summary.json` and the resolved `case.toml` (SPEC §5).

use crate::scene::Scene;
use std::fmt::Write as _;
use std::fs;
use std::io::{self, BufWriter, Write};
use std::path::{Path, PathBuf};

/// An I/O error that names its file.
pub fn named(path: &Path) -> impl Fn(io::Error) -> io::Error + '_ {
    move |e| io::Error::new(e.kind(), format!("{}: {e}", path.display()))
}

/// Writes `bytes` to `path` through `path.tmp` and a rename, so that `path` is always either the
/// old or the new content; with `sync`, the file and its directory are flushed to the disk before
/// this returns (a commit point that survives a power loss).
pub fn write_atomic(path: &Path, bytes: &[u8], sync: bool) -> io::Result<()> {
    let mut tmp = path.as_os_str().to_owned();
    tmp.push(".tmp");
    let tmp = PathBuf::from(tmp);
    let mut f = fs::File::create(&tmp).map_err(named(&tmp))?;
    f.write_all(bytes).map_err(named(&tmp))?;
    if sync {
        f.sync_all().map_err(named(&tmp))?;
    }
    drop(f);
    fs::rename(&tmp, path).map_err(named(path))?;
    if sync {
        sync_dir(path)?;
    }
    Ok(())
}

/// Flushes the directory holding `path` (its entries: a rename, a new file).
fn sync_dir(path: &Path) -> io::Result<()> {
    let dir = path.parent().filter(|d| !d.as_os_str().is_empty()).unwrap_or(Path::new("."));
    fs::File::open(dir).and_then(|d| d.sync_all()).map_err(named(dir))
}

/// The files a run writes in its directory (besides `frames/`), and the checkpoint's binary
/// parts (`checkpoint*.bin`).
const RUN_FILES: [&str; 6] = ["frames.pvd", "series.csv", "summary.json", "nu_local.csv", "case.toml", "checkpoint.json"];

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
    write_vtu_to(path, d).map_err(named(path))
}

fn write_vtu_to(path: &Path, d: &FrameData) -> io::Result<()> {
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
        write_array(&mut o, "free_surface", "Int32", 1, fs.iter().map(|&b| b as i32).chain(std::iter::repeat_n(0, nw)))?;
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
    write_array(&mut o, "types", "UInt8", 1, std::iter::repeat_n(1u8, n))?;
    writeln!(o, "      </Cells>")?;
    writeln!(o, "    </Piece>")?;
    writeln!(o, "  </UnstructuredGrid>")?;
    writeln!(o, "</VTKFile>")?;
    o.into_inner().map_err(|e| e.into_error())?.sync_all()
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

/// `series.csv` in memory: its columns and its rows, as written (the run's metrics are computed
/// from it, not re-read from the file).
#[derive(Clone, Debug, Default)]
pub struct Series {
    pub columns: Vec<String>,
    pub rows: Vec<Vec<f64>>,
}

impl Series {
    /// The series of a CSV text as `write_series` writes it (a value that does not parse is NaN).
    pub fn parse(text: &str) -> Series {
        let mut lines = text.lines();
        let columns: Vec<String> = lines.next().unwrap_or("").split(',').map(str::to_string).collect();
        let rows = lines.map(|l| l.split(',').map(|v| v.parse().unwrap_or(f64::NAN)).collect()).filter(|r: &Vec<f64>| r.len() == columns.len()).collect();
        Series { columns, rows }
    }

    /// Index of the column `name`.
    pub fn column(&self, name: &str) -> Option<usize> {
        self.columns.iter().position(|c| c == name)
    }
}

/// The run directory and its files.
pub struct RunOutput {
    pub dir: PathBuf,
    frames: Vec<(f64, String)>,
    series: Option<BufWriter<fs::File>>,
    rows: usize,
    /// The rows written (and, resumed, the rows kept from the file).
    data: Series,
    /// Reopened for a resumed run: the next row's columns are checked against the file's once
    /// (`migrate_series`).
    reopened: bool,
}

/// The files of an earlier run in `dir`: its frames, run files and checkpoint bins, in that
/// order (the first names the run in messages).
pub fn earlier_run(dir: &Path) -> Vec<PathBuf> {
    let mut files = frame_files(dir);
    files.extend(RUN_FILES.iter().map(|f| dir.join(f)).filter(|p| p.exists()));
    files.extend(checkpoint_bins(dir));
    files
}

/// The frames of a run in `dir` (`frames/frame_*.vtu`).
fn frame_files(dir: &Path) -> Vec<PathBuf> {
    files_named(&dir.join("frames"), |n| n.starts_with("frame_") && n.ends_with(".vtu"))
}

/// The binary parts of checkpoints in `dir` (`checkpoint*.bin`, temporaries included).
pub fn checkpoint_bins(dir: &Path) -> Vec<PathBuf> {
    files_named(dir, |n| n.starts_with("checkpoint") && (n.ends_with(".bin") || n.ends_with(".bin.tmp")))
}

/// The files of `dir` whose names pass `keep`, sorted.
fn files_named(dir: &Path, keep: impl Fn(&str) -> bool) -> Vec<PathBuf> {
    let Ok(d) = fs::read_dir(dir) else { return Vec::new() };
    let mut v: Vec<PathBuf> = d.filter_map(|e| e.ok()).map(|e| e.path()).filter(|p| p.is_file() && p.file_name().and_then(|n| n.to_str()).is_some_and(&keep)).collect();
    v.sort();
    v
}

impl RunOutput {
    /// Creates `dir` and `dir/frames` for a new run. A directory holding an earlier run's
    /// outputs is refused unless `replace`, which removes them (the run's own files only).
    pub fn create(dir: &Path, replace: bool) -> Result<RunOutput, String> {
        let old = earlier_run(dir);
        if let Some(f) = old.first() {
            if !replace {
                return Err(format!(
                    "{} holds the outputs of an earlier run ({}): give --overwrite to replace them, --resume {} to continue that run, or another --out",
                    dir.display(),
                    f.display(),
                    dir.display()
                ));
            }
            for p in &old {
                fs::remove_file(p).map_err(|e| format!("cannot remove {} of the earlier run: {e}", p.display()))?;
            }
        }
        let frames = dir.join("frames");
        fs::create_dir_all(&frames).map_err(|e| format!("cannot create {}: {e}", frames.display()))?;
        Ok(RunOutput { dir: dir.to_path_buf(), frames: Vec::new(), series: None, rows: 0, data: Series::default(), reopened: false })
    }

    /// Flushes `series.csv` to the disk (before a checkpoint that counts its rows is committed).
    pub fn sync(&mut self) -> io::Result<()> {
        let path = self.dir.join("series.csv");
        match &mut self.series {
            Some(w) => {
                w.flush().map_err(named(&path))?;
                w.get_ref().sync_data().map_err(named(&path))
            }
            None => Ok(()),
        }
    }

    /// Reopens `dir` to continue a run from a checkpoint: `frames` are the frames written up to
    /// it (the index is rewritten with just these), and `series.csv` keeps its header and first
    /// `rows` rows (later rows, written after the checkpoint, are dropped).
    /// The file is rewritten through a temporary and a rename (`write_atomic`): a kill at any
    /// moment leaves the old file or the new one.
    pub fn reopen(dir: &Path, frames: Vec<(f64, String)>, rows: usize) -> io::Result<RunOutput> {
        let path = dir.join("series.csv");
        let bad = |m: String| io::Error::new(io::ErrorKind::InvalidData, format!("{}: {m}", path.display()));
        let text = fs::read_to_string(&path).map_err(named(&path))?;
        let mut lines = text.lines();
        let header = lines.next().ok_or_else(|| bad("empty (no header)".into()))?;
        let kept: Vec<&str> = lines.take(rows).collect();
        if kept.len() != rows {
            return Err(bad(format!("{} rows, the checkpoint expects {rows}", kept.len())));
        }
        let mut new = String::with_capacity(text.len());
        for l in std::iter::once(&header).chain(&kept) {
            new.push_str(l);
            new.push('\n');
        }
        write_atomic(&path, new.as_bytes(), true)?;
        let w = BufWriter::new(fs::OpenOptions::new().append(true).open(&path).map_err(named(&path))?);
        let out = RunOutput { dir: dir.to_path_buf(), frames, series: Some(w), rows, data: Series::parse(&new), reopened: true };
        out.write_pvd()?;
        Ok(out)
    }

    /// `series.csv` as written so far.
    pub fn series(&self) -> &Series {
        &self.data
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
        write_atomic(&self.dir.join("frames.pvd"), s.as_bytes(), false)
    }

    pub fn write_case(&self, toml_text: &str) -> io::Result<()> {
        write_atomic(&self.dir.join("case.toml"), toml_text.as_bytes(), true)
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
        let path = self.dir.join("series.csv");
        if self.series.is_none() {
            let mut w = BufWriter::new(fs::File::create(&path).map_err(named(&path))?);
            self.data.columns = row.iter().map(|(k, _)| k.to_string()).collect();
            writeln!(w, "{}", self.data.columns.join(",")).map_err(named(&path))?;
            self.series = Some(w);
        }
        let same = |cols: &[String]| row.len() == cols.len() && row.iter().zip(cols).all(|((k, _), c)| k == c);
        if std::mem::take(&mut self.reopened) && !same(&self.data.columns) {
            self.migrate_series(row)?;
        }
        debug_assert!(same(&self.data.columns), "series.csv columns changed within a run");
        let w = self.series.as_mut().unwrap();
        let line: Vec<String> = row.iter().map(|(_, v)| format!("{}", Num(*v))).collect();
        writeln!(w, "{}", line.join(",")).and_then(|_| w.flush()).map_err(named(&path))?;
        self.rows += 1;
        self.data.rows.push(row.iter().map(|(_, v)| *v).collect());
        Ok(())
    }

    /// Rewrites `series.csv` to the columns of `row` when a resumed run writes other columns
    /// than the file has (a checkpoint of an earlier version, which wrote fewer): the rows
    /// already written keep their values by column name, and a column they lack reads `nan`.
    /// A column of the file that this version no longer writes is an error (it would be lost).
    fn migrate_series(&mut self, row: &[(&str, f64)]) -> io::Result<()> {
        let names: Vec<String> = row.iter().map(|(k, _)| k.to_string()).collect();
        let lost: Vec<&str> = self.data.columns.iter().filter(|c| !names.contains(c)).map(String::as_str).collect();
        let path = self.dir.join("series.csv");
        if !lost.is_empty() {
            return Err(io::Error::new(io::ErrorKind::InvalidData, format!("{} has the columns {lost:?}, which this version does not write; resume with the version that wrote it", path.display())));
        }
        if let Some(mut w) = self.series.take() {
            w.flush().map_err(named(&path))?;
        }
        let text = fs::read_to_string(&path).map_err(named(&path))?;
        let map: Vec<Option<usize>> = names.iter().map(|n| self.data.columns.iter().position(|c| c == n)).collect();
        let mut new = names.join(",") + "\n";
        for l in text.lines().skip(1) {
            let old: Vec<&str> = l.split(',').collect();
            let line: Vec<&str> = map.iter().map(|k| k.and_then(|k| old.get(k).copied()).unwrap_or("nan")).collect();
            new.push_str(&line.join(","));
            new.push('\n');
        }
        write_atomic(&path, new.as_bytes(), true)?;
        let w = BufWriter::new(fs::OpenOptions::new().append(true).open(&path).map_err(named(&path))?);
        let added: Vec<&str> = names.iter().filter(|n| !self.data.columns.contains(n)).map(String::as_str).collect();
        if added.is_empty() {
            eprintln!("series.csv: its columns are put in this version's order");
        } else {
            eprintln!("series.csv: the rows before the checkpoint gain the columns this version adds ({}), as nan", added.join(", "));
        }
        for r in self.data.rows.iter_mut() {
            let moved: Vec<f64> = map.iter().map(|k| k.map_or(f64::NAN, |k| r[k])).collect();
            *r = moved;
        }
        self.data.columns = names;
        self.series = Some(w);
        Ok(())
    }

    /// Writes a small CSV table `name` (header `columns`, numbers as in `series.csv`).
    pub fn write_table(&self, name: &str, columns: &[&str], rows: impl Iterator<Item = Vec<f64>>) -> io::Result<()> {
        let mut s = columns.join(",") + "\n";
        for r in rows {
            debug_assert_eq!(r.len(), columns.len());
            let line: Vec<String> = r.iter().map(|v| format!("{}", Num(*v))).collect();
            s.push_str(&line.join(","));
            s.push('\n');
        }
        write_atomic(&self.dir.join(name), s.as_bytes(), true)
    }

    pub fn write_summary<T: serde::Serialize>(&self, summary: &T) -> io::Result<()> {
        write_atomic(&self.dir.join("summary.json"), (serde_json::to_string_pretty(summary).unwrap() + "\n").as_bytes(), true)
    }

    pub fn frame_count(&self) -> usize {
        self.frames.len()
    }
}
