//! Fragility outputs of a finished (or merged) ensemble folder, refitted from
//! `realisations.csv` and `ensemble.json` alone (`railsafe fragility DIR --out DIR`):
//!
//! * `fragility.csv`: `criterion,speed_kmh,im,theta,beta,theta_ci_low,theta_ci_high,n` — per
//!   criterion (the six of [`CRITERIA`] and `all`) and speed, the MLE lognormal median θ and
//!   dispersion β ([`super::fragility`]), the bootstrap confidence interval of θ, the number of
//!   realisations; `im` names the intensity measure (`pga_ms2` or `sa_t1_ms2`). θ, β are NaN
//!   where no fit exists (no or only unsafe realisations).
//! * `fragility_points.csv`: `criterion,speed_kmh,im_level,n,unsafe,p_unsafe,se` (binomial
//!   standard error √(p(1−p)/n)).
//! * `convergence.csv`: `criterion,speed_kmh,n_per_cell,theta,beta,se_ln_theta,se_beta` —
//!   the fit with the first N realisations of every cell and its bootstrap standard errors.
//! * `fragility.png/svg`, `probabilistic_chart.png/svg` (iso-probability 1/10/50 % curves of
//!   IM over speed), `convergence.png/svg`, `report.md`.

use super::config::OnFailure;
use super::driver::Manifest;
use super::fragility::{
    bootstrap, fit_lognormal, im_at, percentile, probability, std_dev, Fit, LevelCount,
};
use super::record::{read, Row, CRITERIA};
use crate::error::{Error, Result};
use crate::plot::{save_grid, Chart, Series};
use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::Path;

/// Iso-probability levels of the probabilistic chart.
pub const ISO_PROBABILITIES: [f64; 3] = [0.01, 0.10, 0.50];

/// Criterion names of the outputs: the six criteria and `all` (any criterion violated).
pub fn criteria_names() -> Vec<&'static str> {
    let mut v = CRITERIA.to_vec();
    v.push("all");
    v
}

/// One fitted group.
#[derive(Debug, Clone, PartialEq)]
pub struct GroupFit {
    pub criterion: String,
    pub speed_kmh: f64,
    pub levels: Vec<LevelCount>,
    pub fit: Option<Fit>,
    pub theta_ci: (f64, f64),
    pub n: usize,
}

fn key(v: f64) -> i64 {
    (v * 1e6).round() as i64
}

/// Level counts per (criterion index, speed) from rows with `within_cell < n_max`.
fn counts(
    rows: &BTreeMap<u64, Row>,
    n_max: usize,
) -> BTreeMap<(usize, i64), BTreeMap<i64, LevelCount>> {
    let mut m: BTreeMap<(usize, i64), BTreeMap<i64, LevelCount>> = BTreeMap::new();
    for r in rows.values().filter(|r| r.within_cell < n_max) {
        for c in 0..7 {
            let l = m
                .entry((c, key(r.speed_kmh_cell)))
                .or_default()
                .entry(key(r.im))
                .or_insert(LevelCount {
                    im: r.im,
                    n: 0,
                    unsafe_: 0,
                });
            l.n += 1;
            l.unsafe_ += (!r.safe[c]) as usize;
        }
    }
    m
}

/// Fits every group of `rows` with `replicates` bootstrap samples at `confidence`.
pub fn fit_groups(
    rows: &BTreeMap<u64, Row>,
    replicates: usize,
    confidence: f64,
    seed: u64,
) -> Vec<GroupFit> {
    let names = criteria_names();
    counts(rows, usize::MAX)
        .into_iter()
        .map(|((c, s), lv)| {
            let levels: Vec<LevelCount> = lv.into_values().collect();
            let fit = fit_lognormal(&levels);
            let thetas: Vec<f64> = if fit.is_some() {
                bootstrap(&levels, replicates, seed)
                    .iter()
                    .map(|f| f.theta)
                    .collect()
            } else {
                Vec::new()
            };
            // Percentile interval, when at least half of the replicates have a fit.
            let ci = if thetas.len() * 2 >= replicates && !thetas.is_empty() {
                let a = (1.0 - confidence) / 2.0;
                (percentile(&thetas, a), percentile(&thetas, 1.0 - a))
            } else {
                (f64::NAN, f64::NAN)
            };
            GroupFit {
                criterion: names[c].to_string(),
                speed_kmh: s as f64 / 1e6,
                n: levels.iter().map(|l| l.n).sum(),
                levels,
                fit,
                theta_ci: ci,
            }
        })
        .collect()
}

fn num(v: f64) -> String {
    if v.is_finite() {
        format!("{v:.6e}")
    } else {
        "NaN".into()
    }
}

/// Writes every fragility output of `dir` (realisations.csv + ensemble.json) into `out`.
pub fn write_fragility(dir: &Path, out: &Path) -> Result<Vec<GroupFit>> {
    let man = Manifest::load(dir)?;
    let (_, all_rows, _) = read(&dir.join("realisations.csv"))?;
    let cfg = &man.ensemble;
    // numerically failed passages: left out of the fits (exclude) or counted unsafe (unsafe)
    let failed: Vec<&Row> = all_rows.values().filter(|r| r.failed).collect();
    let rows: BTreeMap<u64, Row> = all_rows
        .iter()
        .filter(|(_, r)| !(r.failed && cfg.on_numerical_failure == OnFailure::Exclude))
        .map(|(k, r)| (*k, r.clone()))
        .collect();
    if rows.is_empty() {
        return Err(Error::input(
            dir.join("realisations.csv").display().to_string(),
            "",
            "no realisations",
        ));
    }
    std::fs::create_dir_all(out).map_err(|e| Error::io(out, e))?;
    let im_label = cfg.intensity.label();
    let groups = fit_groups(&rows, cfg.bootstrap, cfg.confidence, cfg.seed);
    let write = |name: &str, text: String| {
        let p = out.join(name);
        std::fs::write(&p, text).map_err(|e| Error::io(&p, e))
    };

    let mut f = String::from("criterion,speed_kmh,im,theta,beta,theta_ci_low,theta_ci_high,n\n");
    let mut pts = String::from("criterion,speed_kmh,im_level,n,unsafe,p_unsafe,se\n");
    for g in &groups {
        let (t, b) = g.fit.map_or((f64::NAN, f64::NAN), |x| (x.theta, x.beta));
        let _ = writeln!(
            f,
            "{},{},{im_label},{},{},{},{},{}",
            g.criterion,
            g.speed_kmh,
            num(t),
            num(b),
            num(g.theta_ci.0),
            num(g.theta_ci.1),
            g.n
        );
        for l in &g.levels {
            let p = l.unsafe_ as f64 / l.n as f64;
            let _ = writeln!(
                pts,
                "{},{},{},{},{},{},{}",
                g.criterion,
                g.speed_kmh,
                l.im,
                l.n,
                l.unsafe_,
                num(p),
                num((p * (1.0 - p) / l.n as f64).sqrt())
            );
        }
    }
    write("fragility.csv", f)?;
    write("fragility_points.csv", pts)?;

    let conv = convergence(&rows, cfg.realisations, cfg.bootstrap.min(100), cfg.seed);
    let mut c = String::from("criterion,speed_kmh,n_per_cell,theta,beta,se_ln_theta,se_beta\n");
    for r in &conv {
        let _ = writeln!(
            c,
            "{},{},{},{},{},{},{}",
            r.0,
            r.1,
            r.2,
            num(r.3),
            num(r.4),
            num(r.5),
            num(r.6)
        );
    }
    write("convergence.csv", c)?;
    plots(&groups, &conv, im_label, out)?;
    let mut md = report(&man, &rows, &groups, im_label);
    failures(&mut md, &failed, cfg.on_numerical_failure);
    write("report.md", md)?;
    Ok(groups)
}

type ConvRow = (String, f64, usize, f64, f64, f64, f64);

/// Fits with the first N realisations per cell, N = 2, 4, 8, … and the full count.
fn convergence(
    rows: &BTreeMap<u64, Row>,
    per_cell: usize,
    replicates: usize,
    seed: u64,
) -> Vec<ConvRow> {
    let mut ns: Vec<usize> = std::iter::successors(Some(2usize), |n| Some(n * 2))
        .take_while(|n| *n < per_cell)
        .collect();
    ns.push(per_cell.max(1));
    let names = criteria_names();
    let mut out = Vec::new();
    for &n in &ns {
        for ((c, s), lv) in counts(rows, n) {
            let levels: Vec<LevelCount> = lv.into_values().collect();
            let Some(fit) = fit_lognormal(&levels) else {
                continue;
            };
            let reps = bootstrap(&levels, replicates, seed);
            let lt: Vec<f64> = reps.iter().map(|f| f.theta.ln()).collect();
            let b: Vec<f64> = reps.iter().map(|f| f.beta).collect();
            out.push((
                names[c].to_string(),
                s as f64 / 1e6,
                n,
                fit.theta,
                fit.beta,
                std_dev(&lt),
                std_dev(&b),
            ));
        }
    }
    out
}

fn save_both(out: &Path, stem: &str, charts: &[Chart], cols: usize) -> Result<()> {
    for ext in ["png", "svg"] {
        save_grid(&out.join(format!("{stem}.{ext}")), charts, cols, (560, 400))?;
    }
    Ok(())
}

fn plots(groups: &[GroupFit], conv: &[ConvRow], im_label: &str, out: &Path) -> Result<()> {
    let names = criteria_names();
    let im_max = groups
        .iter()
        .flat_map(|g| g.levels.iter().map(|l| l.im))
        .fold(0.0f64, f64::max)
        .max(1e-9);
    let mut frag = Vec::new();
    let mut prob = Vec::new();
    let mut convc = Vec::new();
    for name in &names {
        let mine: Vec<&GroupFit> = groups.iter().filter(|g| g.criterion == *name).collect();
        let mut ch = Chart::new(format!("Fragility: {name}"), im_label, "P(unsafe | IM)");
        ch.y_range = Some((0.0, 1.0));
        ch.x_range = Some((0.0, im_max * 1.05));
        for g in &mine {
            let label = format!("{} km/h", g.speed_kmh);
            ch.series.push(Series::points(
                label.clone(),
                g.levels
                    .iter()
                    .map(|l| (l.im, l.unsafe_ as f64 / l.n as f64))
                    .collect(),
            ));
            if let Some(fit) = g.fit {
                let curve = (0..=100)
                    .map(|i| {
                        let x = im_max * 1.05 * i as f64 / 100.0;
                        (x, probability(&fit, x))
                    })
                    .collect();
                ch.series.push(Series::line(format!("{label} fit"), curve));
            }
        }
        frag.push(ch);
        let mut pc = Chart::new(format!("Iso-probability: {name}"), "speed [km/h]", im_label);
        pc.y_range = Some((0.0, im_max * 1.5));
        for p in ISO_PROBABILITIES {
            let pts: Vec<(f64, f64)> = mine
                .iter()
                .filter_map(|g| g.fit.map(|f| (g.speed_kmh, im_at(&f, p))))
                .filter(|(_, y)| y.is_finite())
                .collect();
            if !pts.is_empty() {
                pc.series
                    .push(Series::line(format!("P = {} %", p * 100.0), pts));
            }
        }
        prob.push(pc);
        let mut cc = Chart::new(
            format!("Convergence: {name}"),
            "realisations per cell",
            "SE of ln θ",
        );
        cc.log_x = true;
        let speeds: Vec<f64> = mine.iter().map(|g| g.speed_kmh).collect();
        for s in speeds {
            let pts: Vec<(f64, f64)> = conv
                .iter()
                .filter(|r| r.0 == *name && r.1 == s && r.5.is_finite())
                .map(|r| (r.2 as f64, r.5))
                .collect();
            if !pts.is_empty() {
                cc.series.push(Series::line(format!("{s} km/h"), pts));
            }
        }
        convc.push(cc);
    }
    save_both(out, "fragility", &frag, 3)?;
    save_both(out, "probabilistic_chart", &prob, 3)?;
    save_both(out, "convergence", &convc, 3)
}

fn report(
    man: &Manifest,
    rows: &BTreeMap<u64, Row>,
    groups: &[GroupFit],
    im_label: &str,
) -> String {
    let cfg = &man.ensemble;
    let mut s = String::new();
    let _ = writeln!(s, "# Monte Carlo running-safety study\n");
    let _ = writeln!(
        s,
        "Scenario `{}`; {} realisations ({} per cell) over {} speeds × {} intensity levels ({im_label}); master seed {}; \
         excitation synthesised on `{}`.\n",
        man.scenario_name,
        rows.len(),
        cfg.realisations,
        cfg.speeds_kmh.len(),
        cfg.im_levels.len(),
        cfg.seed,
        man.backend
    );
    inputs(&mut s, man);
    level_table(&mut s, groups);
    let _ = writeln!(
        s,
        "Fragility P(unsafe | IM) = Φ(ln(IM/θ)/β), maximum-likelihood fit of the binomial likelihood over the IM levels \
         (Baker 2015); θ interval: {} % bootstrap percentile interval ({} replicates). NaN: no fit (no unsafe, or only \
         unsafe realisations).\n",
        cfg.confidence * 100.0,
        cfg.bootstrap
    );
    let _ = writeln!(
        s,
        "| criterion | speed [km/h] | θ | β | θ interval | n | unsafe |"
    );
    let _ = writeln!(s, "|---|---|---|---|---|---|---|");
    for g in groups {
        let (t, b) = g.fit.map_or((f64::NAN, f64::NAN), |f| (f.theta, f.beta));
        let z: usize = g.levels.iter().map(|l| l.unsafe_).sum();
        let _ = writeln!(
            s,
            "| {} | {} | {:.3} | {:.3} | {:.3} – {:.3} | {} | {} |",
            g.criterion, g.speed_kmh, t, b, g.theta_ci.0, g.theta_ci.1, g.n, z
        );
    }
    let _ = writeln!(
        s,
        "\n![fragility](fragility.png)\n\n![probabilistic chart](probabilistic_chart.png)\n\n![convergence](convergence.png)\n\n\
         Files: `realisations.csv`, `fragility.csv`, `fragility_points.csv`, `convergence.csv`, `ensemble.json`."
    );
    s
}

/// What each realisation is: the scenario keys that shape every passage.
fn inputs(s: &mut String, man: &Manifest) {
    let cfg = &man.ensemble;
    let v: Option<toml::Value> = toml::from_str(&man.scenario_toml).ok();
    let get = |path: &[&str]| -> String {
        let mut n = v.as_ref();
        for p in path {
            n = n.and_then(|x| x.get(*p));
        }
        n.map_or("?".into(), |x| x.to_string().trim_matches('"').to_string())
    };
    let speeds: Vec<String> = cfg.speeds_kmh.iter().map(|x| x.to_string()).collect();
    let levels: Vec<String> = cfg.im_levels.iter().map(|x| x.to_string()).collect();
    let _ = writeln!(
        s,
        "Each realisation: one passage of {} car(s) at the cell's speed ({} km/h) over the \
         viaduct, its own track-irregularity profile (quality `{}`, amplitude `{}`), its own artificial \
         accelerogram scaled to the cell's intensity ({} m/s²; spectrum shape of T = {} years), \
         and a time offset drawn uniformly over the feasible range of eq. (6.1) ({} steps); \
         {}. Safety rules `{}`.\n",
        get(&["train", "cars"]),
        speeds.join(", "),
        get(&["excitation", "irregularity", "quality"]),
        get(&["excitation", "irregularity", "amplitude"]),
        levels.join(", "),
        get(&["excitation", "seismic", "return_period_years"]),
        cfg.offset_resolution,
        if cfg.common_random_numbers {
            "common random numbers: realisation j of every cell shares its profile, accelerogram \
             shape and offset, so the cells differ only by speed and intensity"
        } else {
            "independent streams in every cell"
        },
        get(&["safety", "preset"]),
    );
}

/// Unsafe realisations per speed and level: any criterion, then each criterion.
fn level_table(s: &mut String, groups: &[GroupFit]) {
    let names = criteria_names();
    let _ = write!(
        s,
        "Unsafe realisations / n per cell:\n\n| speed [km/h] | IM [m/s²] |"
    );
    for n in &names {
        let _ = write!(s, " {n} |");
    }
    let _ = writeln!(s, "\n|---|---|{}", "---|".repeat(names.len()));
    let mut speeds: Vec<f64> = groups.iter().map(|g| g.speed_kmh).collect();
    speeds.sort_by(f64::total_cmp);
    speeds.dedup();
    for v in speeds {
        let of = |c: &str| groups.iter().find(|g| g.speed_kmh == v && g.criterion == c);
        let Some(all) = of("all") else { continue };
        for l in &all.levels {
            let _ = write!(s, "| {v} | {} |", l.im);
            for n in &names {
                let c = of(n).and_then(|g| g.levels.iter().find(|x| x.im == l.im));
                let _ = match c {
                    Some(c) => write!(s, " {}/{} |", c.unsafe_, c.n),
                    None => write!(s, " – |"),
                };
            }
            let _ = writeln!(s);
        }
    }
    let _ = writeln!(s);
}

/// The numerically failed passages (their error was printed on stderr when they ran).
fn failures(s: &mut String, failed: &[&Row], mode: OnFailure) {
    if failed.is_empty() {
        return;
    }
    let _ = writeln!(
        s,
        "\n\n## Numerical failures\n\n{} realisation(s) failed numerically and are {} \
         (`on_numerical_failure = \"{}\"`; the error with its time, location and inputs was \
         printed when it ran; `railsafe run` with the listed inputs reproduces it):\n",
        failed.len(),
        match mode {
            OnFailure::Unsafe => "counted unsafe for every criterion",
            _ => "left out of the fits (n above counts the converged passages)",
        },
        match mode {
            OnFailure::Unsafe => "unsafe",
            OnFailure::Abort => "abort",
            OnFailure::Exclude => "exclude",
        }
    );
    for r in failed {
        let _ = writeln!(
            s,
            "* realisation {} ({} km/h, IM {}): `{}`",
            r.realisation, r.speed_kmh_cell, r.im, r.line
        );
    }
}
