//! `railsafe validate [CASE…] --out DIR`: runs validation cases and writes `DIR/validation.json`,
//! `DIR/report.md` and the plots. Exit code 0 whether or not every check passes (pass/fail is in
//! the report); an unknown case name or a malformed case configuration is an input error (exit 2).

use crate::error::{Error, Result};
use crate::validate::{registry, report, CaseContext};
use std::path::PathBuf;

#[derive(Debug, clap::Args)]
#[command(
    after_help = "Cases (all by default; `--list` names them): moving_force, sprung_mass, hunting, static_equilibrium, convergence, default_scenario, rtri. Each reads \
`<config-dir>/<case>.toml` when present (defaults otherwise; the files in scenarios/validation/ document every key).\n\n\
Example:\n  railsafe validate --out out/validation\n  railsafe validate hunting --out out/hunting"
)]
pub struct Args {
    /// Cases to run, in this order (default: all).
    pub cases: Vec<String>,
    /// Output folder: validation.json, report.md, plots.
    #[arg(long, required_unless_present = "list")]
    pub out: Option<PathBuf>,
    /// Folder with the case configurations `<case>.toml`.
    #[arg(long, default_value = "scenarios/validation")]
    pub config_dir: PathBuf,
    /// List the cases and exit.
    #[arg(long)]
    pub list: bool,
}

pub fn run(a: Args) -> Result<()> {
    if a.list {
        for c in registry::CASES {
            println!("{:<20} {}", c.name, c.summary);
        }
        return Ok(());
    }
    let cases = registry::select(&a.cases)?;
    let out = a.out.expect("clap requires --out without --list");
    let default_dir = PathBuf::from("scenarios/validation");
    if !a.config_dir.is_dir() && a.config_dir != default_dir {
        return Err(Error::input(
            "<cli>",
            "--config-dir",
            format!(
                "{} is not a folder; expected the folder of the <case>.toml files",
                a.config_dir.display()
            ),
        ));
    }
    if !a.config_dir.is_dir() {
        eprintln!(
            "note: {} not found; using the built-in case configurations",
            a.config_dir.display()
        );
    }
    let ctx = CaseContext {
        config_dir: a.config_dir.is_dir().then_some(a.config_dir.clone()),
        out_dir: Some(out.clone()),
    };
    std::fs::create_dir_all(&out).map_err(|e| Error::io(&out, e))?;
    let results = registry::run_cases(&cases, &ctx, |case, done| match done {
        None => eprintln!("validate: {} …", case.name),
        Some(r) => {
            let ((n, p), _) = report::count(&r.output.records);
            eprintln!("validate: {} {p}/{n} pass ({:.1} s)", case.name, r.wall_s);
        }
    })?;
    report::write(&out, &results)?;
    let all = report::records(&results);
    let ((n, p), reported) = report::count(&all);
    println!(
        "{p} of {n} checks pass ({reported} values reported without a tolerance); wrote {} and {}",
        out.join("validation.json").display(),
        out.join("report.md").display()
    );
    for r in all.iter().filter(|r| !r.pass) {
        println!(
            "  FAIL {} {}: {} vs {} {}",
            r.case, r.quantity, r.value, r.reference, r.unit
        );
    }
    Ok(())
}
