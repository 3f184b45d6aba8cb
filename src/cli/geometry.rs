//! `railsafe geometry`: wheel–rail contact points of a rigid wheelset over lateral positions.
use crate::contact::geometry::sweep::{sweep_rows, NormalModel, SweepRow};
use crate::contact::geometry::{ContactGeometryConfig, ElasticMaterial, SearchMode, Side};
use crate::error::{Error, Result};
use crate::plot::{save_grid, Chart, Series};
use crate::util::range::parse_list;
use std::io::Write;
use std::path::PathBuf;

/// Named set-ups.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Preset {
    /// Manchester benchmark A1.1: y = 0..10 mm by 0.5 mm, no yaw.
    ManchesterA11,
    /// Manchester benchmark A1.2: as A1.1 with yaw ψ = 0.0024·y (y in mm → rad), up to 24 mrad.
    ManchesterA12,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Mode {
    Online,
    Table,
}

/// Profile and track flags shared by `geometry` and `conicity`.
#[derive(Debug, Clone, clap::Args)]
pub struct SetupArgs {
    /// Wheel profile: s1002, cone40, cone20, shinkansen, or a file (.prw or two columns `y z` in mm).
    #[arg(long, default_value = "s1002")]
    pub wheel: String,
    /// Rail profile: uic60 (60e1) or a file (.prr or two columns `y z` in mm, installed position).
    #[arg(long, default_value = "uic60")]
    pub rail: String,
    /// Rail inclination 1:n (0 = vertical); applied to built-in rails.
    #[arg(long, default_value_t = 40.0)]
    pub inclination: f64,
    /// Track gauge [mm], measured 14 mm below the rail top.
    #[arg(long, default_value_t = 1435.0)]
    pub gauge_mm: f64,
    /// Flange-back spacing [mm].
    #[arg(long, default_value_t = 1360.0)]
    pub flange_back_mm: f64,
    /// Nominal rolling radius [mm].
    #[arg(long, default_value_t = 460.0)]
    pub r0_mm: f64,
}

impl SetupArgs {
    /// The scenario-section equivalent of the flags.
    pub fn config(&self) -> ContactGeometryConfig {
        ContactGeometryConfig {
            wheel: self.wheel.clone(),
            rail: self.rail.clone(),
            inclination: self.inclination,
            gauge_mm: self.gauge_mm,
            flange_back_mm: self.flange_back_mm,
            r0_mm: Some(self.r0_mm),
            ..Default::default()
        }
    }
}

#[derive(Debug, clap::Args)]
#[command(
    after_help = "Conventions (Manchester benchmark): y_mm is the wheelset lateral displacement towards the right rail; \
y_rail_mm and y_wheel_mm are lateral positions on each profile from its own origin (rail: highest point of the installed rail; \
wheel: nominal rolling circle), negative towards the gauge face / flange on both sides; z_rail_mm is the rail height at the contact \
below the rail's highest point; contact_angle_rad is relative to the track plane; roll_mrad is the wheelset roll (right side down \
positive); dz_mm is the rise of the wheelset centre above its centred position (same load); penetration_mm is 0 for the rigid model and the Hertz \
penetration with --load-kn. Rows: every wheel point within 1 µm of contact (two rows for a side at a double contact: tread or hollow and flange).\n\n\
Examples:\n  railsafe geometry --preset manchester-a11 --out a11.csv --plot a11.png\n  \
railsafe geometry --preset manchester-a11 --load-kn 10 --out a11_10kN.csv"
)]
pub struct Args {
    #[command(flatten)]
    pub setup: SetupArgs,
    /// Lateral displacements [mm]: `start:end:step` or `v1,v2,...`.
    #[arg(long, default_value = "-10:10:0.5")]
    pub y_mm: String,
    /// Yaw angles [mrad] (each combined with every y).
    #[arg(long, default_value = "0")]
    pub yaw_mrad: String,
    /// Online contact search or lookup-table interpolation.
    #[arg(long, value_enum, default_value_t = Mode::Online)]
    pub mode: Mode,
    /// Vertical load per wheel [kN] for elastic (Hertz) contact; without it the contact is rigid.
    /// Online mode only.
    #[arg(long)]
    pub load_kn: Option<f64>,
    /// Shear modulus of wheel and rail [GPa] (Hertz contact).
    #[arg(long, default_value_t = 82.0)]
    pub shear_modulus_gpa: f64,
    /// Poisson's ratio of wheel and rail (Hertz contact).
    #[arg(long, default_value_t = 0.28)]
    pub poisson: f64,
    /// Preset set-up (overrides --y-mm and --yaw-mrad).
    #[arg(long, value_enum)]
    pub preset: Option<Preset>,
    /// Output CSV file.
    #[arg(long)]
    pub out: PathBuf,
    /// Optional plot (.png or .svg): profiles with contact points, Δr(y), contact angles.
    #[arg(long)]
    pub plot: Option<PathBuf>,
}

pub fn run(a: Args) -> Result<()> {
    let mode = if a.mode == Mode::Table {
        SearchMode::Table
    } else {
        SearchMode::Online
    };
    let cfg = a.setup.config();
    let points = points(&a)?;
    let normal = normal_model(&a)?;
    let setup = cfg.setup()?;
    let rows = sweep_rows(&setup, &points, mode, normal, &cfg.search_settings())?;
    write_csv(&a.out, &rows)?;
    if let Some(p) = &a.plot {
        plot(p, &setup, &rows)?;
    }
    Ok(())
}

/// Rigid, or Hertz with the load and material flags.
fn normal_model(a: &Args) -> Result<NormalModel> {
    let Some(load) = a.load_kn else {
        return Ok(NormalModel::Rigid);
    };
    let bad = |flag: &str, msg: String| Err(Error::input("<cli>", flag, msg));
    if !(load > 0.0 && load.is_finite()) {
        return bad("--load-kn", format!("expected a positive load, got {load}"));
    }
    if !(a.shear_modulus_gpa > 0.0 && a.shear_modulus_gpa.is_finite()) {
        return bad(
            "--shear-modulus-gpa",
            format!("expected a positive modulus, got {}", a.shear_modulus_gpa),
        );
    }
    if !(0.0..0.5).contains(&a.poisson) {
        return bad(
            "--poisson",
            format!("expected a ratio in [0, 0.5), got {}", a.poisson),
        );
    }
    if a.mode == Mode::Table {
        return bad(
            "--load-kn",
            "the lookup table is rigid (Appendix A); use --mode online".into(),
        );
    }
    Ok(NormalModel::Hertz {
        load: load * 1e3,
        material: ElasticMaterial::from_shear(a.shear_modulus_gpa * 1e9, a.poisson),
    })
}

/// (y, yaw) points [m, rad] from the flags or the preset.
fn points(a: &Args) -> Result<Vec<(f64, f64)>> {
    let ys: Vec<f64> = match a.preset {
        Some(_) => (0..=20).map(|i| i as f64 * 0.5).collect(),
        None => parse_list(&a.y_mm, "--y-mm")?,
    };
    let mut out = Vec::new();
    match a.preset {
        Some(Preset::ManchesterA11) => out.extend(ys.iter().map(|&y| (y * 1e-3, 0.0))),
        Some(Preset::ManchesterA12) => out.extend(ys.iter().map(|&y| (y * 1e-3, 0.0024 * y))),
        None => {
            for yaw in parse_list(&a.yaw_mrad, "--yaw-mrad")? {
                if yaw.abs() > 100.0 {
                    return Err(Error::input(
                        "<cli>",
                        "--yaw-mrad",
                        format!("yaw {yaw} mrad is beyond ±100 mrad"),
                    ));
                }
                out.extend(ys.iter().map(|&y| (y * 1e-3, yaw * 1e-3)));
            }
        }
    }
    if let Some(y) = out.iter().find(|p| p.0.abs() > 0.03) {
        return Err(Error::input(
            "<cli>",
            "--y-mm",
            format!("lateral displacement {} mm is beyond ±30 mm", y.0 * 1e3),
        ));
    }
    Ok(out)
}

fn write_csv(path: &std::path::Path, rows: &[SweepRow]) -> Result<()> {
    let mut f =
        std::io::BufWriter::new(std::fs::File::create(path).map_err(|e| Error::io(path, e))?);
    let io = |e| Error::io(path, e);
    writeln!(f, "y_mm,yaw_mrad,side,patch,y_rail_mm,z_rail_mm,y_wheel_mm,rolling_radius_mm,contact_angle_rad,roll_mrad,dz_mm,penetration_mm").map_err(io)?;
    for r in rows {
        writeln!(
            f,
            "{:.4},{:.4},{},{},{:.6},{:.6},{:.6},{:.6},{:.8},{:.6},{:.6},{:.6}",
            r.y * 1e3,
            r.yaw * 1e3,
            r.side.name(),
            r.part.name(),
            r.y_rail * 1e3,
            r.z_rail * 1e3,
            r.y_wheel * 1e3,
            r.rolling_radius * 1e3,
            r.contact_angle,
            r.roll * 1e3,
            r.rise * 1e3,
            r.penetration * 1e3
        )
        .map_err(io)?;
    }
    f.flush().map_err(io)
}

fn plot(
    path: &std::path::Path,
    setup: &crate::contact::geometry::TrackSetup,
    rows: &[SweepRow],
) -> Result<()> {
    let mm = |v: f64| v * 1e3;
    // Profiles (right side, own frames, z up for drawing) with the contact points.
    let rail: Vec<(f64, f64)> = setup.rail.points().map(|(y, z)| (mm(y), -mm(z))).collect();
    let wheel: Vec<(f64, f64)> = setup
        .wheel
        .points()
        .map(|(y, z)| (mm(y), -mm(z) + 10.0))
        .collect();
    let right = |p: &&SweepRow| p.side == Side::Right;
    let rail_pts: Vec<(f64, f64)> = rows
        .iter()
        .filter(right)
        .map(|r| (mm(r.y_rail), -mm(r.z_rail)))
        .collect();
    let wheel_pts: Vec<(f64, f64)> = rows
        .iter()
        .filter(right)
        .map(|r| (mm(r.y_wheel), -mm(setup.wheel.z(r.y_wheel)) + 10.0))
        .collect();
    let profiles = Chart::new(
        "Right wheel (shifted up 10 mm) and rail",
        "lateral position (mm)",
        "height (mm)",
    )
    .with(Series::line("rail", rail))
    .with(Series::line("wheel", wheel))
    .with(Series::points("rail contacts", rail_pts))
    .with(Series::points("wheel contacts", wheel_pts));
    // Δr(y) from the deepest point per side: the largest rolling radius among a side's rows.
    let mut dr = Vec::new();
    let mut ang_l = Vec::new();
    let mut ang_r = Vec::new();
    for r in rows {
        let a = (mm(r.y), r.contact_angle);
        if r.side == Side::Left {
            ang_l.push(a)
        } else {
            ang_r.push(a)
        }
        if r.side == Side::Right {
            if let Some(l) = rows
                .iter()
                .find(|q| q.side == Side::Left && q.y == r.y && q.yaw == r.yaw)
            {
                dr.push((mm(r.y), mm(r.rolling_radius - l.rolling_radius)));
            }
        }
    }
    let charts = [
        profiles,
        Chart::new(
            "Rolling radius difference",
            "y (mm)",
            "r_right - r_left (mm)",
        )
        .with(Series::points("Δr", dr)),
        Chart::new("Contact angles", "y (mm)", "contact angle (rad)")
            .with(Series::points("left", ang_l))
            .with(Series::points("right", ang_r)),
    ];
    save_grid(path, &charts, 1, (900, 450))
}
