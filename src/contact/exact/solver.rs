//! The exact rolling-contact solver: normal problem (NORM) then steady-rolling tangential
//! problem, behind the [`CreepModel`] interface (model name `exact`).

use super::convolution::{Convolver, Spectrum};
use super::grid::Grid;
use super::hertz_gap::curvatures_from_semi_axes;
use super::influence::{normal_kernel, RollingScheme};
use super::normal::{solve_normal, NormalSolution};
use super::tangential::{
    solve_tangential, Creepages, RollingOperator, TangentialMethod, TangentialSolution,
};
use crate::contact::creep_model::{CreepForces, CreepInput, CreepModel};
use crate::error::{Error, Result};

/// Discretisation and iteration parameters of the exact solver.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ExactParams {
    /// Elements in the rolling direction x [-]; default 40 (as the thesis' CONTACT runs).
    pub grid_x: usize,
    /// Elements in the lateral direction y [-]; default 40.
    pub grid_y: usize,
    /// Smallest relative margin of the potential contact rectangle around the Hertz ellipse [-];
    /// the grid search adds up to 0.1 to match the discrete contact area to π a b; default 0.02.
    pub margin: f64,
    /// Tangential convergence: largest residual of the Coulomb law |τ − P(τ − R s)| relative to
    /// max(μp) [-]; default 1e-6 (forces within 4e-7 μF_n of a 1e-9 solve, measured on
    /// book chunks; the book builds ≈ 15 % faster).
    pub tol: f64,
    /// Maximum semi-smooth Newton iterations [-] (the transient fall-back gets 100× as many
    /// Gauss–Seidel sweeps); default 200.
    pub max_sweeps: usize,
    /// Iterative method of the tangential problem; default semi-smooth Newton.
    pub method: TangentialMethod,
    /// Largest Newton system (2 × contact elements) solved by dense LU [-]; larger ones use
    /// GMRES with FFT products and a line-block preconditioner; default 1000 (grids up to
    /// about 24 × 24 go dense).
    pub dense_limit: usize,
    /// Difference scheme of the steady-rolling derivative; default second order (BDF2).
    pub scheme: RollingScheme,
    /// Normal convergence: relative pressure change [-]; default 1e-10.
    pub normal_tol: f64,
    /// Maximum conjugate-gradient iterations of the normal problem [-]; default 2000.
    pub normal_max_iter: usize,
}

impl Default for ExactParams {
    fn default() -> Self {
        ExactParams {
            grid_x: 40,
            grid_y: 40,
            margin: 0.02,
            tol: 1e-6,
            max_sweeps: 200,
            method: TangentialMethod::Newton,
            dense_limit: 1000,
            scheme: RollingScheme::SecondOrder,
            normal_tol: 1e-10,
            normal_max_iter: 2000,
        }
    }
}

impl ExactParams {
    /// Default parameters on an `m × m` grid.
    pub fn square(m: usize) -> Self {
        ExactParams {
            grid_x: m,
            grid_y: m,
            ..Default::default()
        }
    }
}

/// Everything that depends only on (a, b, G, ν, grid): grid, FFT plans, influence spectra.
/// Build once and reuse for many creepages (book of tables).
pub struct ExactWorkspace {
    /// The potential contact grid.
    pub grid: Grid,
    conv: Convolver,
    normal_spectrum: Spectrum,
    rolling: RollingOperator,
    key: (f64, f64, f64, f64),
}

/// Full output of one exact solve.
#[derive(Debug, Clone)]
pub struct ExactSolution {
    /// The normal problem (pressures, approach).
    pub normal: NormalSolution,
    /// The tangential problem (tractions, slip, adhesion map, forces).
    pub tangential: TangentialSolution,
}

/// Kalker's exact theory for two elastic half-spaces of the same material in steady rolling.
#[derive(Debug, Clone, Copy, Default)]
pub struct ExactSolver {
    /// Discretisation and iteration parameters.
    pub params: ExactParams,
}

fn check_input(input: &CreepInput) -> Result<()> {
    let bad = |key: &str, expected: &str| {
        Err(Error::input(
            "<creep input>",
            key,
            format!("expected {expected}"),
        ))
    };
    let pos = |v: f64| v.is_finite() && v > 0.0;
    if !pos(input.a) {
        return bad("a", "a finite semi-axis a > 0 [m]");
    }
    if !pos(input.b) {
        return bad("b", "a finite semi-axis b > 0 [m]");
    }
    if !pos(input.g) {
        return bad("g", "a finite shear modulus G > 0 [Pa]");
    }
    if !(input.nu.is_finite() && (0.0..0.5).contains(&input.nu)) {
        return bad("nu", "Poisson's ratio in [0, 0.5)");
    }
    if !(input.mu.is_finite() && input.mu >= 0.0) {
        return bad("mu", "a friction coefficient ≥ 0");
    }
    if !(input.fn_.is_finite() && input.fn_ >= 0.0) {
        return bad("fn", "a normal force ≥ 0 [N]");
    }
    if !(input.xi.is_finite() && input.eta.is_finite() && input.phi.is_finite()) {
        return bad("creepage", "finite creepages");
    }
    Ok(())
}

impl ExactSolver {
    /// Solver with the given parameters.
    pub fn new(params: ExactParams) -> Self {
        ExactSolver { params }
    }

    /// Workspace for the contact geometry and material of `input`.
    pub fn workspace(&self, input: &CreepInput) -> Result<ExactWorkspace> {
        check_input(input)?;
        let p = &self.params;
        if p.grid_x < 2 || p.grid_y < 2 {
            return Err(Error::input(
                "<exact params>",
                "grid",
                "expected at least 2 × 2 elements",
            ));
        }
        let grid = Grid::fitted(input.a, input.b, p.grid_x, p.grid_y, p.margin);
        let mut conv = Convolver::new(&grid);
        let normal_spectrum = conv.spectrum_of_kernel(&normal_kernel(&grid, input.g, input.nu));
        let rolling = RollingOperator::new(&grid, input.g, input.nu, p.scheme, &mut conv);
        Ok(ExactWorkspace {
            grid,
            conv,
            normal_spectrum,
            rolling,
            key: (input.a, input.b, input.g, input.nu),
        })
    }

    fn check_workspace(ws: &ExactWorkspace, input: &CreepInput) -> Result<()> {
        if ws.key != (input.a, input.b, input.g, input.nu) {
            return Err(Error::Other(
                "exact solver: workspace built for another a, b, G, ν".into(),
            ));
        }
        Ok(())
    }

    /// Normal problem for the Hertz gap with semi-axes a, b and force F_n of `input`.
    pub fn normal(&self, ws: &mut ExactWorkspace, input: &CreepInput) -> Result<NormalSolution> {
        Self::check_workspace(ws, input)?;
        let e_star = input.g / (1.0 - input.nu);
        let curv = curvatures_from_semi_axes(input.a, input.b, input.fn_, e_star);
        solve_normal(
            &ws.grid,
            curv,
            input.fn_,
            &mut ws.conv,
            &ws.normal_spectrum,
            self.params.normal_tol,
            self.params.normal_max_iter,
        )
    }

    /// Tangential problem for the creepages and μ of `input`, on the pressures of `normal`.
    pub fn tangential(
        &self,
        ws: &mut ExactWorkspace,
        normal: &NormalSolution,
        input: &CreepInput,
    ) -> Result<TangentialSolution> {
        self.tangential_from(ws, normal, input, None)
    }

    /// [`ExactSolver::tangential`] with the Newton iteration started from the tractions of
    /// `initial` (a solution on the same workspace, e.g. a neighbouring table entry): the same
    /// fixed point to within the tolerance, in fewer iterations.
    pub fn tangential_from(
        &self,
        ws: &mut ExactWorkspace,
        normal: &NormalSolution,
        input: &CreepInput,
        initial: Option<&TangentialSolution>,
    ) -> Result<TangentialSolution> {
        Self::check_workspace(ws, input)?;
        let creep = Creepages {
            xi: input.xi,
            eta: input.eta,
            phi: input.phi,
        };
        solve_tangential(
            &ws.grid,
            &ws.rolling,
            &mut ws.conv,
            &normal.pressure,
            input.mu,
            creep,
            self.params.tol,
            self.params.max_sweeps,
            self.params.method,
            self.params.dense_limit,
            initial.map(|t| (&t.tx[..], &t.ty[..])),
        )
    }

    /// Normal and tangential problem for one input.
    pub fn solve(&self, input: &CreepInput) -> Result<ExactSolution> {
        let mut ws = self.workspace(input)?;
        if input.fn_ == 0.0 {
            return Err(Error::input(
                "<creep input>",
                "fn",
                "expected a positive normal force for a traction field",
            ));
        }
        let normal = self.normal(&mut ws, input)?;
        let tangential = self.tangential(&mut ws, &normal, input)?;
        Ok(ExactSolution { normal, tangential })
    }
}

/// Key of the per-thread cache: parameters and everything the normal problem depends on.
type CacheKey = (ExactParams, [f64; 5]);

/// Workspaces kept per thread: the book alternates between a few grids per contact ellipse.
const CACHE_SLOTS: usize = 4;

thread_local! {
    /// The last workspaces and normal solutions of this thread (most recent first): a sweep over
    /// creepages (the book of tables, a CLI sweep) solves the normal problem once per contact
    /// ellipse and grid.
    static CACHE: std::cell::RefCell<Vec<(CacheKey, ExactWorkspace, NormalSolution)>> =
        const { std::cell::RefCell::new(Vec::new()) };
}

impl ExactSolver {
    /// Tangential solution for `input`, reusing this thread's workspace and normal solution
    /// when a, b, G, ν, F_n and the parameters are those of a recent call.
    pub fn solve_cached(&self, input: &CreepInput) -> Result<TangentialSolution> {
        self.solve_cached_from(input, None)
    }

    /// [`ExactSolver::solve_cached`] with the Newton iteration started from `initial` (a
    /// solution on the same grid; see [`ExactSolver::tangential_from`]).
    pub fn solve_cached_from(
        &self,
        input: &CreepInput,
        initial: Option<&TangentialSolution>,
    ) -> Result<TangentialSolution> {
        let key: CacheKey = (
            self.params,
            [input.a, input.b, input.g, input.nu, input.fn_],
        );
        CACHE.with(|cell| {
            let mut cache = cell.borrow_mut();
            match cache.iter().position(|(k, ..)| k == &key) {
                Some(0) => {}
                Some(i) => {
                    let hit = cache.remove(i);
                    cache.insert(0, hit);
                }
                None => {
                    let mut ws = self.workspace(input)?;
                    let normal = self.normal(&mut ws, input)?;
                    cache.truncate(CACHE_SLOTS - 1);
                    cache.insert(0, (key, ws, normal));
                }
            }
            let (_, ws, normal) = &mut cache[0];
            let normal = normal.clone();
            self.tangential_from(ws, &normal, input, initial)
        })
    }
}

impl CreepModel for ExactSolver {
    fn name(&self) -> &str {
        "exact"
    }

    /// Forces of one exact solve; zero for F_n = 0 or μ = 0. A failed solve (bad input, no
    /// convergence) returns NaN forces so the caller detects it (use [`ExactSolver::solve`] for the error).
    fn forces(&self, input: &CreepInput) -> CreepForces {
        if input.fn_ == 0.0 || input.mu == 0.0 {
            return CreepForces::default();
        }
        match self.solve_cached(input) {
            Ok(t) => CreepForces {
                fx: t.fx,
                fy: t.fy,
                mz: t.mz,
                jacobian: None,
            },
            Err(_) => CreepForces {
                fx: f64::NAN,
                fy: f64::NAN,
                mz: f64::NAN,
                jacobian: None,
            },
        }
    }
}
