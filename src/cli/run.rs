//! `railsafe run`: one train passage by the direct method (thesis §4.6, §6.7); writes
//! `timeseries.csv`, `summary.json` and the plots of §6.7 (deck response, carbody vs wheelset
//! accelerations, contact forces).

use crate::dynamics::direct::{simulate_full, DirectRun};
use crate::dynamics::history::RunOptions;
use crate::error::{Error, Result};
use crate::excitation::config::Amplitude;
use crate::plot::{save_grid, Chart, Series};
use crate::scenario::solver::ContactSearch;
use crate::scenario::Scenario;
use std::path::{Path, PathBuf};

#[derive(Debug, clap::Args)]
#[command(
    after_help = "Examples:\n  railsafe run scenarios/alverca-shinkansen.toml --speed-kmh 350 --no-earthquake --cars 1 --out out/run\n  \
railsafe run scenarios/alverca-shinkansen.toml --pga-ms2 1.42 --offset-index 2 --seed 7 --out out/eq\n\n\
Writes DIR/timeseries.csv (t_s, then w{car}.{axle}{L|R}_{Q_N,Y_N,dy_mm,dz_mm,contact} per wheel, then body \
accelerations and deck responses), DIR/summary.json and DIR/*.png. Exit code 3 on a numerical failure \
(the files hold what was computed until then)."
)]
pub struct Args {
    /// Scenario file (TOML).
    pub scenario: PathBuf,
    /// Train speed, km/h.
    #[arg(long, default_value_t = 350.0)]
    pub speed_kmh: f64,
    /// Scale the earthquake to this peak ground acceleration, m/s² (0 = none).
    #[arg(long, conflicts_with = "no_earthquake")]
    pub pga_ms2: Option<f64>,
    /// Run without earthquake whatever the scenario says.
    #[arg(long)]
    pub no_earthquake: bool,
    /// Time-offset scenario (eq. 6.1), 0-based.
    #[arg(long, default_value_t = 0)]
    pub offset_index: usize,
    /// Number of time-offset scenarios (eq. 6.1).
    #[arg(long, default_value_t = 5)]
    pub offset_count: usize,
    /// Master seed of irregularities and accelerogram.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Realisation index under the seed.
    #[arg(long, default_value_t = 0)]
    pub realisation: u64,
    /// Number of cars (overrides `train.cars`).
    #[arg(long)]
    pub cars: Option<usize>,
    /// Output folder.
    #[arg(long, default_value = "out/run")]
    pub out: PathBuf,
    /// No progress bar.
    #[arg(long)]
    pub quiet: bool,
    /// Contact-search mode (overrides `solver.contact_search`): `table` (lookup table, one point
    /// per wheel) or `online` (contact search at each Newton iteration, up to three points per
    /// wheel: tread, a second tread lobe, flange).
    #[arg(long, value_enum)]
    pub contact_search: Option<ContactSearchArg>,
    /// Irregularity amplitude (overrides `excitation.irregularity.amplitude`): `psd` (as
    /// synthesised from the PSDs) or `thesis-table-6.5` (rescaled to the peaks of the thesis'
    /// Table 6.5 for the scenario's track quality, high or alert).
    #[arg(long, value_enum)]
    pub irregularity_amplitude: Option<Amplitude>,
}

/// Values of `--contact-search`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum ContactSearchArg {
    Table,
    Online,
}

/// Runs the command.
pub fn run(a: Args) -> Result<()> {
    let mut scenario = Scenario::load(&a.scenario)?;
    if let Some(c) = a.cars {
        if c == 0 {
            return Err(Error::input("<cli>", "--cars", "expected at least one car"));
        }
        scenario.train.cars = c;
    }
    match a.contact_search {
        Some(ContactSearchArg::Table) => scenario.solver.contact_search = ContactSearch::Table,
        Some(ContactSearchArg::Online) => scenario.solver.contact_search = ContactSearch::Online,
        None => {}
    }
    if let Some(amp) = a.irregularity_amplitude {
        scenario.excitation.irregularity.amplitude = amp;
    }
    let options = RunOptions {
        speed_kmh: a.speed_kmh,
        pga_ms2: a.pga_ms2,
        no_earthquake: a.no_earthquake,
        offset_index: a.offset_index,
        offset_count: a.offset_count,
        seed: a.seed,
        realisation: a.realisation,
    };
    let run = simulate_full(&scenario, &options, !a.quiet)?;
    write_outputs(&a.out, &run)?;
    let s = &run.summary;
    println!(
        "simulated {:.3} s in {:.1} s (real-time factor {:.2}); Newton iterations mean {:.2}, max {}; Q {:.1}..{:.1} kN, |Y| max {:.1} kN",
        s.simulated_time_s,
        s.wall_time_s,
        s.real_time_factor,
        s.newton_iterations_mean,
        s.newton_iterations_max,
        s.min_Q_N * 1e-3,
        s.max_Q_N * 1e-3,
        s.max_abs_Y_N * 1e-3
    );
    println!("wrote {}", a.out.display());
    match &s.failure {
        Some(f) => Err(Error::numerical(
            f.time_s,
            f.location.clone(),
            format!(
                "{}; results up to the failure written to {}",
                f.message,
                a.out.display()
            ),
        )),
        None => Ok(()),
    }
}

/// Writes `timeseries.csv`, `summary.json` and the plots of a run into `dir`.
pub fn write_outputs(dir: &Path, run: &DirectRun) -> Result<()> {
    std::fs::create_dir_all(dir).map_err(|e| Error::io(dir, e))?;
    let h = &run.history;
    let path = dir.join("timeseries.csv");
    let mut w = csv::Writer::from_path(&path)
        .map_err(|e| Error::Other(format!("{}: {e}", path.display())))?;
    let mut header = vec!["t_s".to_string()];
    for wh in &h.wheels {
        let n = wh.name();
        for c in ["Q_N", "Y_N", "dy_mm", "dz_mm", "contact"] {
            header.push(format!("{n}_{c}"));
        }
    }
    header.extend(run.channels.iter().map(|c| c.0.clone()));
    let csv_err = |e: csv::Error| Error::Other(format!("{}: {e}", path.display()));
    w.write_record(&header).map_err(csv_err)?;
    for (i, t) in h.t.iter().enumerate() {
        let mut row = vec![format!("{t:.6}")];
        for wh in &h.wheels {
            row.push(format!("{:.3}", wh.q_n[i]));
            row.push(format!("{:.3}", wh.y_n[i]));
            row.push(format!("{:.6}", wh.dy_m[i] * 1e3));
            row.push(format!("{:.6}", wh.dz_m[i] * 1e3));
            row.push(wh.contact[i].to_string());
        }
        for c in &run.channels {
            row.push(format!("{:.6e}", c.1[i]));
        }
        w.write_record(&row).map_err(csv_err)?;
    }
    w.flush().map_err(|e| Error::io(&path, e))?;

    #[derive(serde::Serialize)]
    struct Wheel {
        name: String,
        static_load_n: f64,
    }
    #[derive(serde::Serialize)]
    struct Summary<'a> {
        #[serde(flatten)]
        summary: &'a crate::dynamics::direct::RunSummary,
        wheels: Vec<Wheel>,
    }
    let js = Summary {
        summary: &run.summary,
        wheels: h
            .wheels
            .iter()
            .map(|w| Wheel {
                name: w.name(),
                static_load_n: w.static_load_n,
            })
            .collect(),
    };
    let p = dir.join("summary.json");
    let text = serde_json::to_string_pretty(&js).map_err(|e| Error::Other(e.to_string()))?;
    std::fs::write(&p, text).map_err(|e| Error::io(&p, e))?;
    plots(dir, run)
}

fn series(t: &[f64], v: &[f64], scale: f64, label: &str) -> Series {
    Series::line(
        label,
        t.iter().zip(v).map(|(a, b)| (*a, b * scale)).collect(),
    )
}

/// Plots of §6.7: deck response (Figs. 6.30–6.33), carbody vs wheelset lateral acceleration
/// (Figs. 6.36–6.38), contact forces of the leading wheelset (Figs. 6.39–6.42).
fn plots(dir: &Path, run: &DirectRun) -> Result<()> {
    let h = &run.history;
    if h.t.len() < 2 {
        return Ok(());
    }
    let ch = |name: &str| run.channels.iter().find(|c| c.0 == name).map(|c| &c.1);
    let mut deck_v = Chart::new("Deck midspan vertical displacement", "t [s]", "u_z [mm]");
    let mut deck_l = Chart::new("Deck midspan lateral displacement", "t [s]", "u_y [mm]");
    for c in &run.channels {
        if c.0.starts_with("deck_") && c.0.ends_with("_uz_mm") {
            deck_v = deck_v.with(series(&h.t, &c.1, 1.0, &c.0));
        }
        if c.0.starts_with("deck_") && c.0.ends_with("_uy_mm") {
            deck_l = deck_l.with(series(&h.t, &c.1, 1.0, &c.0));
        }
    }
    if !deck_v.series.is_empty() {
        save_grid(
            &dir.join("deck_response.png"),
            &[deck_v, deck_l],
            1,
            (900, 400),
        )?;
    }
    let mut acc = Chart::new("Lateral acceleration, car 1", "t [s]", "a_y [m/s²]");
    if let Some(v) = ch("car_1_wheelset_1_ay_ms2") {
        acc = acc.with(series(&h.t, v, 1.0, "wheelset 1"));
    }
    if let Some(v) = ch("car_1_carbody_ay_ms2") {
        acc = acc.with(series(&h.t, v, 1.0, "carbody"));
    }
    let mut disp = Chart::new("Lateral displacement, car 1", "t [s]", "u_y [mm]");
    if let Some(v) = ch("car_1_wheelset_1_uy_mm") {
        disp = disp.with(series(&h.t, v, 1.0, "wheelset 1"));
    }
    if let Some(v) = ch("car_1_carbody_uy_mm") {
        disp = disp.with(series(&h.t, v, 1.0, "carbody"));
    }
    save_grid(
        &dir.join("vehicle_response.png"),
        &[acc, disp],
        1,
        (900, 400),
    )?;
    let mut q = Chart::new(
        "Vertical contact forces, leading wheelset",
        "t [s]",
        "Q [kN]",
    );
    let mut y = Chart::new(
        "Lateral contact forces, leading wheelset",
        "t [s]",
        "Y [kN]",
    );
    for w in h.wheels.iter().take(2) {
        q = q.with(series(&h.t, &w.q_n, 1e-3, &w.name()));
        y = y.with(series(&h.t, &w.y_n, 1e-3, &w.name()));
    }
    save_grid(&dir.join("contact_forces.png"), &[q, y], 1, (900, 400))
}
