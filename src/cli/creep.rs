//! `railsafe creep`: creep forces of one contact ellipse over a sweep of creepages, and the thesis
//! validation plots (Figs. 5.1–5.4).
use crate::contact::creep_model::{CreepInput, CreepModel};
use crate::contact::mechanics::cases::plot_cases;
use crate::contact::mechanics::fastsim::{FastsimOptions, TractionBound};
use crate::contact::mechanics::hertz::curvature_sum_from_patch;
use crate::contact::mechanics::registry::{creep_model, ModelOptions};
use crate::error::{Error, Result};
use crate::util::range::parse_list;
use std::io::Write;
use std::path::PathBuf;

const SIGN: &str = "Sign convention: forces act on the wheel, in the contact frame (x rolling, y lateral, z normal); \
creepages are wheel relative to rail, normalised by the rolling speed; a positive creepage gives a force of \
opposite sign (positive ξ gives negative F_x).\n\n\
Output columns: a_over_b,xi,eta,phi_per_m,xi_star,eta_star,phi_star,fx_over_mufn,fy_over_mufn,mz_over_mufn_c\n\
with ξ* = ρξ/(μc), η* = ρη/(μc), φ* = ρφ/μ, ρ = 2/(A+B) from Hertz (E = 2G(1+ν)), c = √(ab).\n\n\
Example:\n  railsafe creep --model fastsim --ab 1.0 --xi 0:0.005:0.0001 --out creep.csv\n  \
railsafe creep --plot-cases out/creep-cases";

#[derive(Debug, clap::Args)]
#[command(after_help = SIGN)]
pub struct Args {
    /// Creep model: linear, polach, fastsim, table.
    #[arg(long, default_value = "polach")]
    pub model: String,
    /// Creep-table file (for --model table, and added to --plot-cases).
    #[arg(long)]
    pub table: Option<PathBuf>,
    /// Semi-axis ratio a/b (a rolling direction).
    #[arg(long, default_value_t = 1.0)]
    pub ab: f64,
    /// Poisson's ratio.
    #[arg(long, default_value_t = 0.28)]
    pub nu: f64,
    /// Friction coefficient.
    #[arg(long, default_value_t = 0.3)]
    pub mu: f64,
    /// Combined shear modulus [Pa].
    #[arg(long, default_value_t = 82e9)]
    pub g_pa: f64,
    /// Normal force [N].
    #[arg(long, default_value_t = 100e3)]
    pub fn_n: f64,
    /// c = √(ab) [mm]; fixes a and b together with --ab.
    #[arg(long, default_value_t = 6.0)]
    pub c_mm: f64,
    /// Longitudinal creepages ξ [-]: `a:b:step` or `v1,v2,...`.
    #[arg(long, default_value = "0", allow_hyphen_values = true)]
    pub xi: String,
    /// Lateral creepages η [-]: `a:b:step` or `v1,v2,...`.
    #[arg(long, default_value = "0", allow_hyphen_values = true)]
    pub eta: String,
    /// Spin creepages φ [1/mm]: `a:b:step` or `v1,v2,...`.
    #[arg(long, default_value = "0", allow_hyphen_values = true)]
    pub phi_per_mm: String,
    /// FASTSIM grid NXxNY (elements per strip × strips).
    #[arg(long, default_value = "10x10")]
    pub fastsim_grid: String,
    /// FASTSIM traction bound: parabolic or elliptic.
    #[arg(long, default_value = "parabolic")]
    pub bound: String,
    /// Exact solver (--model exact): elements per semi-axis direction of the potential contact grid (N × N).
    #[arg(long, default_value_t = 40)]
    pub exact_grid: usize,
    /// Exact solver: write the traction field of the first creepage combination to this CSV (and a plot of pressure and adhesion/slip areas next to it, same name with .png)
    /// (x_mm,y_mm,p_mpa,tx_mpa,ty_mpa,slip with slip 0 exterior, 1 adhesion, 2 slip).
    #[arg(long)]
    pub traction: Option<PathBuf>,
    /// Output CSV file.
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Write the thesis cases (Figs. 5.1–5.4, a/b = 0.1, 1, 10, all --case-models) as PNG + CSV into DIR.
    #[arg(long)]
    pub plot_cases: Option<PathBuf>,
    /// Models drawn by --plot-cases (comma-separated; `table` is added when --table is given).
    #[arg(long, default_value = "linear,polach,fastsim")]
    pub case_models: String,
}

/// Parse `NXxNY` and the bound name into FASTSIM options.
pub fn fastsim_options(grid: &str, bound: &str) -> Result<FastsimOptions> {
    let bad = || {
        Error::input(
            "<cli>",
            "--fastsim-grid",
            format!("expected `NXxNY` with 1 ≤ NX, NY ≤ 1000 (e.g. 10x10), got `{grid}`"),
        )
    };
    let (x, y) = grid.split_once(['x', 'X']).ok_or_else(bad)?;
    let nx: usize = x.trim().parse().map_err(|_| bad())?;
    let ny: usize = y.trim().parse().map_err(|_| bad())?;
    if !(1..=1000).contains(&nx) || !(1..=1000).contains(&ny) {
        return Err(bad());
    }
    let bound = match bound {
        "parabolic" => TractionBound::Parabolic,
        "elliptic" => TractionBound::Elliptic,
        o => {
            return Err(Error::input(
                "<cli>",
                "--bound",
                format!("expected `parabolic` or `elliptic`, got `{o}`"),
            ))
        }
    };
    Ok(FastsimOptions { nx, ny, bound })
}

/// `--exact-grid`-like flag value: N elements per direction of the exact solver's potential
/// contact grid, 2 ≤ N ≤ 400 (an input error otherwise, not a silent clamp).
pub fn exact_grid_arg(n: usize, flag: &str) -> Result<usize> {
    if (2..=400).contains(&n) {
        Ok(n)
    } else {
        Err(Error::input(
            "<cli>",
            flag,
            format!("expected 2 ≤ N ≤ 400 elements per direction, got {n}"),
        ))
    }
}

fn positive(v: f64, flag: &str, what: &str) -> Result<f64> {
    if v > 0.0 && v.is_finite() {
        Ok(v)
    } else {
        Err(Error::input(
            "<cli>",
            flag,
            format!("expected {what} > 0, got {v}"),
        ))
    }
}

pub fn run(args: Args) -> Result<()> {
    let opts = ModelOptions {
        fastsim: fastsim_options(&args.fastsim_grid, &args.bound)?,
        table: args.table.clone(),
        exact: crate::contact::exact::ExactParams::square(exact_grid_arg(
            args.exact_grid,
            "--exact-grid",
        )?),
    };
    if !(0.0..=0.5).contains(&args.nu) {
        return Err(Error::input(
            "<cli>",
            "--nu",
            format!("expected Poisson's ratio in [0, 0.5], got {}", args.nu),
        ));
    }
    if args.out.is_none() && args.plot_cases.is_none() {
        return Err(Error::input(
            "<cli>",
            "--out",
            "give --out FILE.csv and/or --plot-cases DIR",
        ));
    }
    if let Some(dir) = &args.plot_cases {
        let mut models: Vec<Box<dyn CreepModel>> = Vec::new();
        let mut names: Vec<&str> = args
            .case_models
            .split(',')
            .map(str::trim)
            .filter(|n| !n.is_empty())
            .collect();
        if args.table.is_some() && !names.contains(&"table") {
            names.push("table");
        }
        for name in names {
            models.push(creep_model(name, &opts, "--case-models")?);
        }
        for f in plot_cases(dir, &models, args.nu)? {
            println!("wrote {}", f.display());
        }
    }
    let Some(out) = &args.out else { return Ok(()) };
    let model = creep_model(&args.model, &opts, "--model")?;
    let ab = positive(args.ab, "--ab", "a/b")?;
    let c = positive(args.c_mm, "--c-mm", "c [mm]")? * 1e-3;
    let (g, mu, fn_) = (
        positive(args.g_pa, "--g-pa", "G [Pa]")?,
        positive(args.mu, "--mu", "μ")?,
        positive(args.fn_n, "--fn-n", "F_n [N]")?,
    );
    let xs = parse_list(&args.xi, "--xi")?;
    let es = parse_list(&args.eta, "--eta")?;
    let ps: Vec<f64> = parse_list(&args.phi_per_mm, "--phi-per-mm")?
        .into_iter()
        .map(|p| p * 1e3)
        .collect();
    if xs.len() * es.len() * ps.len() > 10_000_000 {
        return Err(Error::input(
            "<cli>",
            "--xi/--eta/--phi-per-mm",
            "more than 1e7 combinations",
        ));
    }
    let young = 2.0 * g * (1.0 + args.nu);
    let rho = 2.0 / curvature_sum_from_patch(ab, c, fn_, young, args.nu);
    let (a, b) = (c * ab.sqrt(), c / ab.sqrt());
    if let Some(path) = &args.traction {
        let solver = crate::contact::exact::ExactSolver::new(opts.exact);
        let input = CreepInput {
            a,
            b,
            g,
            nu: args.nu,
            mu,
            fn_,
            xi: xs[0],
            eta: es[0],
            phi: ps[0],
        };
        let solution = solver.solve(&input)?;
        crate::contact::exact::traction_csv::write(path, &solution)?;
        let png = path.with_extension("png");
        crate::contact::exact::traction_plot::save(&png, &solution, mu)?;
        println!(
            "wrote {} and {} (exact traction field, ξ={}, η={}, φ={} 1/m)",
            path.display(),
            png.display(),
            xs[0],
            es[0],
            ps[0]
        );
    }
    let mut s = String::from("a_over_b,xi,eta,phi_per_m,xi_star,eta_star,phi_star,fx_over_mufn,fy_over_mufn,mz_over_mufn_c\n");
    for &xi in &xs {
        for &eta in &es {
            for &phi in &ps {
                let f = model.forces(&CreepInput {
                    a,
                    b,
                    g,
                    nu: args.nu,
                    mu,
                    fn_,
                    xi,
                    eta,
                    phi,
                });
                let m = mu * fn_;
                s.push_str(&format!(
                    "{ab},{xi},{eta},{phi},{},{},{},{},{},{}\n",
                    rho * xi / (mu * c),
                    rho * eta / (mu * c),
                    rho * phi / mu,
                    f.fx / m,
                    f.fy / m,
                    f.mz / (m * c)
                ));
            }
        }
    }
    if let Some(dir) = out.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).map_err(|e| Error::io(dir, e))?;
    }
    let mut fh = std::fs::File::create(out).map_err(|e| Error::io(out, e))?;
    fh.write_all(s.as_bytes()).map_err(|e| Error::io(out, e))?;
    println!(
        "wrote {} ({} rows, model {})",
        out.display(),
        xs.len() * es.len() * ps.len(),
        model.name()
    );
    Ok(())
}
