//! `railsafe creep-table build|info`: generate (resumably, in parallel) and inspect creep-force tables.
use crate::cli::creep::{exact_grid_arg, fastsim_options};
use crate::contact::exact::book::{BookGrids, ExactBook};
use crate::contact::mechanics::registry::{table_generator, ModelOptions};
use crate::contact::mechanics::table::build::{
    build_table, normalised_from_model, partial_path, BuildOptions, NormalisedPoint,
};
use crate::contact::mechanics::table::grid::TableGrid;
use crate::contact::mechanics::table::CreepTable;
use crate::error::{Error, Result};
use std::path::PathBuf;

#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(subcommand)]
    pub action: Action,
}

#[derive(Debug, clap::Subcommand)]
pub enum Action {
    /// Generate a table (resumes from FILE.partial if a previous build was interrupted).
    #[command(
        after_help = "Example:\n  railsafe creep-table build --method fastsim --grid 10,10 --out tables/fastsim.rsct"
    )]
    Build(BuildArgs),
    /// Print a table's header and value ranges.
    Info {
        /// Table file.
        file: PathBuf,
    },
}

#[derive(Debug, clap::Args)]
pub struct BuildArgs {
    /// Generator: fastsim or exact (Kalker's exact theory, `src/contact/exact/book.rs`).
    #[arg(long, default_value = "fastsim")]
    pub method: String,
    /// Points per half axis `LIN,LOG`: LIN linear in [lower, 1], LOG logarithmic in [1, upper] (thesis: 10,10).
    #[arg(long, default_value = "10,10")]
    pub grid: String,
    /// Poisson's ratio.
    #[arg(long, default_value_t = 0.28)]
    pub nu: f64,
    /// Exact generator (--method exact): potential contact grid N × N.
    #[arg(long, default_value_t = 40)]
    pub exact_grid: usize,
    /// Exact generator: coarser grid N × N used where max(ξ*, η*, |u|) ≥ --exact-coarse-from
    /// (default: the same as --exact-grid, i.e. no coarsening).
    #[arg(long)]
    pub exact_coarse_grid: Option<usize>,
    /// Exact generator: smallest max(ξ*, η*, |u|) at which --exact-coarse-grid is used.
    #[arg(long, default_value_t = f64::INFINITY)]
    pub exact_coarse_from: f64,
    /// FASTSIM grid NXxNY used as generator.
    #[arg(long, default_value = "40x40")]
    pub fastsim_grid: String,
    /// FASTSIM traction bound: parabolic or elliptic.
    #[arg(long, default_value = "parabolic")]
    pub bound: String,
    /// Hide the progress bar.
    #[arg(long)]
    pub no_progress: bool,
    /// Output table file.
    #[arg(long)]
    pub out: PathBuf,
}

/// Parse `LIN,LOG` into the thesis grid with those counts.
pub fn parse_grid(text: &str) -> Result<TableGrid> {
    let bad = || {
        Error::input(
            "<cli>",
            "--grid",
            format!("expected `LIN,LOG` with 2 ≤ LIN, LOG ≤ 100 (e.g. 10,10), got `{text}`"),
        )
    };
    let (l, g) = text.split_once(',').ok_or_else(bad)?;
    let l: usize = l.trim().parse().map_err(|_| bad())?;
    let g: usize = g.trim().parse().map_err(|_| bad())?;
    if !(2..=100).contains(&l) || !(2..=100).contains(&g) {
        return Err(bad());
    }
    Ok(TableGrid::thesis(l, g))
}

pub fn run(args: Args) -> Result<()> {
    match args.action {
        Action::Build(b) => build(b),
        Action::Info { file } => info(&file),
    }
}

fn build(b: BuildArgs) -> Result<()> {
    let grid = parse_grid(&b.grid)?;
    let opts = ModelOptions {
        fastsim: fastsim_options(&b.fastsim_grid, &b.bound)?,
        table: None,
        exact: crate::contact::exact::ExactParams::square(exact_grid_arg(
            b.exact_grid,
            "--exact-grid",
        )?),
    };
    let model = table_generator(&b.method, &opts)?;
    if let Some(dir) = b.out.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).map_err(|e| Error::io(dir, e))?;
    }
    if partial_path(&b.out).exists() {
        eprintln!("resuming from {}", partial_path(&b.out).display());
    }
    let t = std::time::Instant::now();
    let options = BuildOptions {
        progress: !b.no_progress,
    };
    let table = if b.method == "exact" {
        let grids = exact_book_grids(&b)?;
        let book = ExactBook::new(grids, opts.exact, &grid, b.nu);
        let f = |p: &NormalisedPoint| book.entry(p);
        build_table(&grids.generator_name(), b.nu, &grid, &f, &b.out, &options)?
    } else {
        let f = normalised_from_model(model.as_ref());
        build_table(model.name(), b.nu, &grid, &f, &b.out, &options)?
    };
    println!(
        "wrote {} ({} entries, generator `{}`, {:.1} s)",
        b.out.display(),
        table.header.grid.entries(),
        table.header.generator,
        t.elapsed().as_secs_f64()
    );
    Ok(())
}

/// The exact generator's grids from `--exact-grid`, `--exact-coarse-grid`, `--exact-coarse-from`.
fn exact_book_grids(b: &BuildArgs) -> Result<BookGrids> {
    let base = exact_grid_arg(b.exact_grid, "--exact-grid")?;
    let coarse = exact_grid_arg(b.exact_coarse_grid.unwrap_or(base), "--exact-coarse-grid")?;
    if !(b.exact_coarse_from > 0.0) {
        return Err(Error::input(
            "<cli>",
            "--exact-coarse-from",
            format!(
                "expected a normalised creepage > 0, got {}",
                b.exact_coarse_from
            ),
        ));
    }
    Ok(BookGrids {
        base,
        coarse,
        coarse_from: b.exact_coarse_from,
    })
}

fn info(file: &std::path::Path) -> Result<()> {
    let t = CreepTable::load(file)?;
    let h = &t.header;
    let d = h.grid.dims();
    println!("file        {}", file.display());
    println!("format      {} v{}", h.format, h.version);
    println!("generator   {}", h.generator);
    println!("nu          {}", h.nu);
    println!("date (UTC)  {}", h.date_utc);
    for (name, ax, n) in [
        ("a/b", &h.grid.a_over_b, d[0]),
        ("xi*", &h.grid.xi, d[1]),
        ("eta*", &h.grid.eta, d[2]),
        ("u(spin)", &h.grid.phi, d[3]),
    ] {
        println!(
            "axis {name:<6} {n:>4} nodes: {} linear in [{}, 1] + {} log in [1, {}]{}",
            ax.linear_points,
            ax.lower,
            ax.log_points,
            ax.upper,
            if ax.mirrored { ", mirrored" } else { "" }
        );
    }
    println!(
        "entries     {} ({} f64 values)",
        h.grid.entries(),
        t.values.len()
    );
    let mut ft_max: f64 = 0.0;
    let mut mz = (f64::INFINITY, f64::NEG_INFINITY);
    for v in t.values.chunks_exact(3) {
        ft_max = ft_max.max(v[0].hypot(v[1]));
        mz = (mz.0.min(v[2]), mz.1.max(v[2]));
    }
    println!("max |F_t|/(mu Fn)      {ft_max:.6}");
    println!("Mz/(mu Fn c) range     [{:.6}, {:.6}]", mz.0, mz.1);
    println!("layout      {}", h.layout);
    Ok(())
}
