//! Regression guards (docs/validation.md, "Regression guards"): short coarse runs of shipped
//! scenes whose observables (the metrics of summary.json, the step count, the series length and
//! chosen series columns) are compared with the baselines in tests/guards/<scene>.json, each by
//! the rule its baseline states. After an intended change,
//! `THERMOSPH_GUARDS_ACCEPT=1 cargo test --release --test guards` rewrites the baselines and
//! prints what moved.

// `!(x <= tol)` so that a NaN fails a guard; the accept report goes to stderr itself (the
// harness would capture `eprintln!`).
#![allow(clippy::neg_cmp_op_on_partial_ord, clippy::explicit_write)]

mod common;
use common::{column, opts, shipped};
use serde::{Deserialize, Serialize};
use std::io::Write;
use std::path::PathBuf;

/// Tolerance of the `relative` and `band` rules a new baseline is given.
const TOL: f64 = 1e-3;
/// A metric below this in magnitude is round-off (an error expected to vanish): compared by
/// `band` against this absolute floor instead of relative to itself.
const ROUND_OFF: f64 = 1e-9;

/// How an observable is compared with its baseline b.
#[derive(Serialize, Deserialize, Clone, Copy, Debug, PartialEq)]
#[serde(tag = "rule", rename_all = "lowercase")]
enum Rule {
    /// Bit-identical, row by row.
    Exact,
    /// |a − b| ≤ tol·|b|; for a series on its means over the steady part, the rows from
    /// `from_row` on (`steady_from` of the baseline).
    Relative {
        tol: f64,
        #[serde(default, skip_serializing_if = "Option::is_none")]
        from_row: Option<usize>,
    },
    /// |a − b| ≤ tol·scale at every row (scale: the baseline's largest magnitude, or a stated one).
    Band { tol: f64, scale: f64 },
}

/// A metric (`metrics.<key>`, one value) or a series column (`series.<column>`, one per row).
#[derive(Serialize, Deserialize, Clone, Debug)]
struct Observable {
    name: String,
    #[serde(flatten)]
    rule: Rule,
    values: Vec<f64>,
}

#[derive(Serialize, Deserialize, Debug)]
struct Baseline {
    scene: String,
    /// `git rev-parse --short HEAD` when accepted ("-dirty" with uncommitted changes), or "unknown".
    commit: String,
    dx: f64,
    t_end: f64,
    interval: f64,
    steps: u64,
    rows: usize,
    observables: Vec<Observable>,
}

/// How a series column is compared in a new baseline.
#[derive(Clone, Copy)]
enum Kind {
    Exact,
    Mean,
    Band,
}

/// A guarded scene: the shipped case at `dx`, to `t_end`, a series row every `interval`.
struct Guard {
    scene: &'static str,
    dx: f64,
    t_end: f64,
    interval: f64,
    columns: &'static [(&'static str, Kind)],
}

/// What a guard run produced.
struct Measured {
    steps: u64,
    t: Vec<f64>,
    observables: Vec<Observable>,
}

fn measure(g: &Guard, rules: &dyn Fn(&str) -> Option<Rule>) -> Measured {
    let mut case = shipped(g.scene);
    case.numerics.dx = g.dx;
    case.output.t_end = g.t_end;
    case.output.interval = g.interval;
    case.output.frame_every = 0;
    let dir = tempfile::tempdir().unwrap();
    let report = thermosph::run::run(&case, &opts(&dir)).unwrap_or_else(|e| panic!("{}: {e}", g.scene));
    let series = std::fs::read_to_string(report.out.join("series.csv")).unwrap();
    let mut observables = Vec::new();
    for (k, v) in report.summary.json()["metrics"].as_object().unwrap() {
        let Some(x) = v.as_f64() else { continue }; // null (not measured) and input echoes (arrays)
        let name = format!("metrics.{k}");
        let rule = rules(&name).unwrap_or(if v.is_u64() || v.is_i64() {
            Rule::Exact
        } else if x.abs() < ROUND_OFF {
            Rule::Band { tol: ROUND_OFF, scale: 1.0 }
        } else {
            Rule::Relative { tol: TOL, from_row: None }
        });
        observables.push(Observable { name, rule, values: vec![x] });
    }
    for &(c, kind) in g.columns {
        let values = column(&series, c);
        let name = format!("series.{c}");
        // the baseline's rule and tolerance, if it states one, with its steady part and scale anew
        let (kind, tol) = match rules(&name) {
            Some(Rule::Exact) => (Kind::Exact, TOL),
            Some(Rule::Relative { tol, .. }) => (Kind::Mean, tol),
            Some(Rule::Band { tol, .. }) => (Kind::Band, tol),
            None => (kind, TOL),
        };
        let rule = match kind {
            Kind::Exact => Rule::Exact,
            Kind::Mean => Rule::Relative { tol, from_row: Some(steady_from(&values)) },
            Kind::Band => Rule::Band { tol, scale: max_abs(&values) },
        };
        observables.push(Observable { name, rule, values });
    }
    Measured { steps: report.summary.json()["steps"].as_u64().unwrap(), t: column(&series, "t"), observables }
}

fn max_abs(v: &[f64]) -> f64 {
    v.iter().fold(0.0, |m: f64, x| m.max(x.abs()))
}

/// The first row of the steady part: the second half of the rows, extended back over the rows
/// before it that lie within the second half's range.
fn steady_from(v: &[f64]) -> usize {
    let half = v.len() / 2;
    let (lo, hi) = v[half..].iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), &x| (l.min(x), h.max(x)));
    let mut k = half;
    while k > 0 && v[k - 1] >= lo && v[k - 1] <= hi {
        k -= 1;
    }
    k
}

fn mean(v: &[f64]) -> f64 {
    v.iter().sum::<f64>() / v.len() as f64
}

/// Where a row is, for messages.
fn at(t: &[f64], i: usize) -> String {
    if t.len() > 1 {
        format!("row {i} (t = {})", t[i])
    } else {
        "value".into()
    }
}

/// How `a` compares with its baseline `b` by b's rule: None when within it, else where and by how much.
fn compare(b: &Observable, a: &[f64], t: &[f64]) -> Option<String> {
    let n = a.len().min(b.values.len());
    let (a, bv) = (&a[..n], &b.values[..n]);
    let t = if t.len() >= n { &t[..n] } else { t };
    match b.rule {
        Rule::Exact => {
            (0..n).find(|&i| a[i].to_bits() != bv[i].to_bits()).map(|i| format!("{} (exact): first differs at {}: {:e} against {:e} (Δ = {:e})", b.name, at(t, i), a[i], bv[i], a[i] - bv[i]))
        }
        Rule::Relative { tol, from_row } => {
            let k = from_row.unwrap_or(0).min(n.saturating_sub(1));
            let (ma, mb) = (mean(&a[k..]), mean(&bv[k..]));
            let rel = (ma - mb).abs() / mb.abs();
            let over = if n > 1 { format!("mean over the steady part from {}: ", at(t, k)) } else { String::new() };
            // a NaN fails too
            (!(rel <= tol)).then(|| format!("{} (relative, tol {tol:e}): {over}{ma:e} against {mb:e}, relative change {rel:.3e}", b.name))
        }
        Rule::Band { tol, scale } => {
            let excess: Vec<(usize, f64)> = (0..n).map(|i| (i, (a[i] - bv[i]).abs() / (tol * scale))).filter(|&(_, e)| !(e <= 1.0)).collect();
            let worst = excess.iter().copied().max_by(|x, y| x.1.total_cmp(&y.1))?;
            let i = worst.0;
            if n == 1 {
                return Some(format!("{} (band, |Δ| ≤ {tol:e} × {scale:e}): {:e} against {:e}, |Δ| = {:.2} × tol·scale", b.name, a[0], bv[0], worst.1));
            }
            Some(format!(
                "{} (band, |Δ| ≤ {tol:e} × {scale:e}): {} rows of {n} outside, the first at {}; worst at {}: {:e} against {:e}, |Δ| = {:.2} × tol·scale",
                b.name,
                excess.len(),
                at(t, excess[0].0),
                at(t, i),
                a[i],
                bv[i],
                worst.1
            ))
        }
    }
}

/// How far an observable moved from its old baseline, for the accept report (None: not at all).
fn moved(old: &Observable, new: &Observable) -> Option<String> {
    let n = old.values.len().min(new.values.len());
    let first = (0..n).find(|&i| old.values[i].to_bits() != new.values[i].to_bits());
    if first.is_none() && old.values.len() == new.values.len() {
        return None;
    }
    let scale = match old.rule {
        Rule::Band { scale, .. } => scale,
        _ => max_abs(&old.values),
    };
    let d = (0..n).map(|i| (new.values[i] - old.values[i]).abs()).fold(0.0, f64::max);
    let mut s = format!("{}: largest change {d:.3e} ({:.3e} of its scale {scale:.3e})", new.name, d / scale);
    if let (Rule::Relative { from_row: Some(k), .. }, true) = (old.rule, n > 0) {
        let k = k.min(n - 1);
        let (mo, mn) = (mean(&old.values[k..n]), mean(&new.values[k..n]));
        s += &format!(", steady mean {mo:e} → {mn:e} (relative {:.3e})", (mn - mo) / mo);
    }
    if let Some(i) = first.filter(|_| n > 1) {
        s += &format!(", first at row {i}");
    }
    Some(s)
}

fn commit() -> String {
    let git = |args: &[&str]| {
        let o = std::process::Command::new("git").args(args).current_dir(env!("CARGO_MANIFEST_DIR")).output().ok()?;
        o.status.success().then(|| String::from_utf8_lossy(&o.stdout).trim().to_string())
    };
    match git(&["rev-parse", "--short", "HEAD"]) {
        Some(h) if git(&["status", "--porcelain", "--untracked-files=no", "--", ".", ":!tests/guards"]).is_some_and(|s| !s.is_empty()) => format!("{h}-dirty"),
        Some(h) => h,
        None => "unknown".into(),
    }
}

/// Runs a guard and compares it with its baseline, or, with THERMOSPH_GUARDS_ACCEPT=1, rewrites
/// the baseline (keeping the rules and tolerances it states) and prints what moved.
fn guard(g: Guard) {
    let rel = format!("tests/guards/{}.json", g.scene);
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join(&rel);
    let accept = std::env::var("THERMOSPH_GUARDS_ACCEPT").is_ok_and(|v| v == "1");
    let old: Option<Baseline> = std::fs::read_to_string(&path).ok().map(|s| serde_json::from_str(&s).unwrap_or_else(|e| panic!("{rel}: {e}")));
    let find = |name: &str| old.as_ref().and_then(|b| b.observables.iter().find(|o| o.name == name));
    let m = measure(&g, &|name| find(name).map(|o| o.rule));
    let rows = m.t.len();
    if accept {
        let mut report = vec![format!("{}: baseline {} → {rel}", g.scene, old.as_ref().map_or("none", |b| b.commit.as_str()))];
        if let Some(b) = &old {
            if b.steps != m.steps {
                report.push(format!("steps: {} → {}", b.steps, m.steps));
            }
            if b.rows != rows {
                report.push(format!("series length: {} → {rows} rows", b.rows));
            }
            let mut same = 0;
            for o in &m.observables {
                match find(&o.name).map(|p| moved(p, o)) {
                    Some(Some(s)) => report.push(s),
                    Some(None) => same += 1,
                    None => report.push(format!("{}: new", o.name)),
                }
            }
            report.push(format!("{same} of {} observables unchanged", m.observables.len()));
        }
        let b = Baseline { scene: g.scene.into(), commit: commit(), dx: g.dx, t_end: g.t_end, interval: g.interval, steps: m.steps, rows, observables: m.observables };
        std::fs::create_dir_all(path.parent().unwrap()).unwrap();
        std::fs::write(&path, serde_json::to_string_pretty(&b).unwrap() + "\n").unwrap();
        // straight to stderr: the test harness does not capture it
        writeln!(std::io::stderr(), "{}\n", report.join("\n  ")).unwrap();
        return;
    }
    let b = old.unwrap_or_else(|| panic!("no baseline {rel}: make it with THERMOSPH_GUARDS_ACCEPT=1 cargo test --release --test guards"));
    let mut failures = Vec::new();
    if (b.dx, b.t_end, b.interval) != (g.dx, g.t_end, g.interval) {
        failures.push(format!("the guard's set-up changed: dx, t_end, interval = {}, {}, {} against {}, {}, {}", g.dx, g.t_end, g.interval, b.dx, b.t_end, b.interval));
    }
    if b.steps != m.steps {
        failures.push(format!("the time step changed: {} steps against {}", m.steps, b.steps));
    }
    if b.rows != rows {
        failures.push(format!("the series length changed: {rows} rows against {}", b.rows));
    }
    for o in &b.observables {
        match m.observables.iter().find(|x| x.name == o.name) {
            Some(x) => failures.extend(compare(o, &x.values, &m.t)),
            None => failures.push(format!("{}: no longer produced", o.name)),
        }
    }
    assert!(
        failures.is_empty(),
        "{}: {} of the baseline of commit {} ({}) moved:\n  {}\nif intended: THERMOSPH_GUARDS_ACCEPT=1 cargo test --release --test guards",
        g.scene,
        failures.len(),
        b.commit,
        rel,
        failures.join("\n  ")
    );
}

#[test]
fn guard_dam_break() {
    use Kind::*;
    guard(Guard {
        scene: "dam_break",
        dx: 0.0146,
        t_end: 0.1,
        interval: 0.005,
        columns: &[("mass", Exact), ("kinetic_energy", Band), ("potential_energy", Band), ("max_density_deviation", Band), ("front_x", Band)],
    });
}

#[test]
fn guard_taylor_green() {
    use Kind::*;
    guard(Guard { scene: "taylor_green", dx: 0.04, t_end: 0.2, interval: 0.01, columns: &[("kinetic_energy", Band), ("max_speed", Band), ("max_density_deviation", Band)] });
}

#[test]
fn guard_heat_slab() {
    use Kind::*;
    guard(Guard { scene: "heat_slab", dx: 0.025, t_end: 5.0, interval: 0.25, columns: &[("heat_content", Band), ("t_mean", Band), ("t_max", Band), ("q_walls", Band)] });
}

#[test]
fn guard_uniform_stream() {
    use Kind::*;
    guard(Guard {
        scene: "uniform_stream",
        dx: 0.05,
        t_end: 1.0,
        interval: 0.05,
        columns: &[("n_fluid", Exact), ("kinetic_energy", Mean), ("max_density_deviation", Mean), ("mass_in", Band), ("mass_out", Band)],
    });
}

#[test]
fn guard_dam_break_cylinder() {
    use Kind::*;
    guard(Guard {
        scene: "dam_break_cylinder",
        dx: 0.04,
        t_end: 0.3,
        interval: 0.01,
        columns: &[("kinetic_energy", Band), ("front_x", Band), ("fx_0", Band), ("fy_0", Band), ("q_0", Band), ("t_mean", Band)],
    });
}

#[test]
fn guard_dam_break_pysph() {
    use Kind::*;
    guard(Guard { scene: "dam_break_pysph", dx: 0.06, t_end: 0.8, interval: 0.05, columns: &[("kinetic_energy", Band), ("front_x", Band), ("max_density_deviation", Band), ("escaped_mass", Exact)] });
}

/// The rules on made-up series: a one-ulp change found by `exact` at its row, a band and a
/// steady mean just within and just beyond their tolerance, and the steady part's start.
#[test]
fn rules_find_what_moved() {
    let t: Vec<f64> = (0..6).map(|i| i as f64 * 0.1).collect();
    let v = vec![0.0, 2.0, 1.2, 0.9, 1.1, 1.0];
    assert_eq!(steady_from(&v), 3);
    let obs = |rule| Observable { name: "series.x".into(), rule, values: v.clone() };
    let mut a = v.clone();
    assert!(compare(&obs(Rule::Exact), &a, &t).is_none());
    a[4] = f64::from_bits(a[4].to_bits() + 1);
    let m = compare(&obs(Rule::Exact), &a, &t).unwrap();
    assert!(m.contains("row 4 (t = 0.4"), "{m}");
    let band = Rule::Band { tol: 1e-3, scale: 2.0 };
    a[4] = v[4] + 1.9e-3;
    assert!(compare(&obs(band), &a, &t).is_none());
    a[4] = v[4] + 2.1e-3;
    assert!(compare(&obs(band), &a, &t).unwrap().contains("worst at row 4"));
    // the mean over rows 3.. is 1.0: a shift of the transient's rows does not count
    let rel = Rule::Relative { tol: 1e-3, from_row: Some(3) };
    let mut a = v.clone();
    a[1] = 5.0;
    assert!(compare(&obs(rel), &a, &t).is_none());
    a[3] += 2.9e-3;
    assert!(compare(&obs(rel), &a, &t).is_none());
    a[3] += 0.2e-3;
    assert!(compare(&obs(rel), &a, &t).unwrap().contains("from row 3"));
}
