//! Sparse assembly of M, K, C on the free DOF, with the free–prescribed coupling blocks.

use faer::sparse::Triplet;
use nalgebra::{DMatrix, Matrix3};

use super::dof::DOF_PER_NODE;
use super::dof_map::DofMap;
use super::model::FeModel;
use super::rayleigh::Rayleigh;
use super::sparse::{from_triplets, lin_comb, symmetrised, SpMat};
use crate::error::Result;

/// Options of [`assemble`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AssemblyOptions {
    /// Rayleigh damping added to the discrete dampers: C = a0 M + a1 K + C_dampers (the K here
    /// is the whole stiffness, springs included). Default `None`.
    pub rayleigh: Option<Rayleigh>,
    /// Drop free DOF that have neither stiffness nor mass (e.g. the rotations of a node held only
    /// by translational springs): they carry no energy, and keeping them makes K singular.
    /// Dropped DOF behave as fixed and are listed in [`DofMap::dropped`]. Default `true`.
    pub drop_void_dofs: bool,
}

impl Default for AssemblyOptions {
    fn default() -> Self {
        AssemblyOptions {
            rayleigh: None,
            drop_void_dofs: true,
        }
    }
}

/// Assembled linear model. `k`, `m`, `c` act on the free equations (n_free × n_free, both
/// triangles stored); the `_fp` blocks (n_free × n_prescribed) couple free and prescribed DOF,
/// so the free equations read M ü + C u̇ + K u = f − (M_fp ü_p + C_fp u̇_p + K_fp u_p)
/// (thesis eq. 4.68).
#[derive(Debug, Clone)]
pub struct Assembled {
    /// Stiffness on free DOF, N/m (N·m/rad for rotations).
    pub k: SpMat,
    /// Mass on free DOF, kg (kg·m² for rotations).
    pub m: SpMat,
    /// Damping on free DOF, N·s/m.
    pub c: SpMat,
    /// Stiffness coupling free ← prescribed.
    pub k_fp: SpMat,
    /// Mass coupling free ← prescribed.
    pub m_fp: SpMat,
    /// Damping coupling free ← prescribed.
    pub c_fp: SpMat,
    /// Equation numbering.
    pub dofs: DofMap,
}

impl Assembled {
    /// Number of free equations.
    pub fn n_free(&self) -> usize {
        self.dofs.n_free()
    }
}

/// Triplets in "unknown" numbering (free then prescribed) for K, M, C.
#[derive(Default)]
struct Collector {
    k: Vec<Triplet<usize, usize, f64>>,
    m: Vec<Triplet<usize, usize, f64>>,
    c: Vec<Triplet<usize, usize, f64>>,
}

/// Scatters a dense element matrix over nodal DOF `gdofs` into triplets through the DOF map.
fn scatter(
    out: &mut Vec<Triplet<usize, usize, f64>>,
    map: &DofMap,
    gdofs: &[usize],
    ke: &DMatrix<f64>,
) {
    for (a, &ga) in gdofs.iter().enumerate() {
        for (b, &gb) in gdofs.iter().enumerate() {
            // symmetric part: Tᵀ K T leaves rounding-level asymmetry, exact symmetry keeps the
            // lower-triangle Matrix Market export and the Cholesky (lower side) consistent
            let v = 0.5 * (ke[(a, b)] + ke[(b, a)]);
            if v == 0.0 {
                continue;
            }
            for &(p, cp) in map.terms_flat(ga) {
                for &(q, cq) in map.terms_flat(gb) {
                    out.push(Triplet::new(p, q, cp * cq * v));
                }
            }
        }
    }
}

fn node_dofs(nodes: &[usize]) -> Vec<usize> {
    nodes
        .iter()
        .flat_map(|&n| (0..DOF_PER_NODE).map(move |d| n * DOF_PER_NODE + d))
        .collect()
}

/// 6 × 6 (grounded) or 12 × 12 (two nodes) matrix of a diagonal law `diag` in frame `r`.
fn spring_matrix(diag: &[f64; 6], r: &Matrix3<f64>, two_nodes: bool) -> DMatrix<f64> {
    let mut k6 = DMatrix::zeros(6, 6);
    for half in 0..2 {
        let d = Matrix3::from_diagonal(&nalgebra::Vector3::new(
            diag[3 * half],
            diag[3 * half + 1],
            diag[3 * half + 2],
        ));
        let g = r.transpose() * d * r;
        k6.view_mut((3 * half, 3 * half), (3, 3)).copy_from(&g);
    }
    if !two_nodes {
        return k6;
    }
    let mut k12 = DMatrix::zeros(12, 12);
    for (i, j, s) in [(0, 0, 1.0), (6, 6, 1.0), (0, 6, -1.0), (6, 0, -1.0)] {
        k12.view_mut((i, j), (6, 6)).copy_from(&(s * &k6));
    }
    k12
}

/// One element of a model, for selecting parts in [`part_matrices`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ElementRef {
    /// Beam number (index returned by `add_beam`).
    Beam(usize),
    /// Spring–damper number (index returned by `add_spring`).
    Spring(usize),
    /// Point mass number (index returned by `add_mass`).
    Mass(usize),
}

fn collect(model: &FeModel, map: &DofMap, keep: &dyn Fn(ElementRef) -> bool) -> Collector {
    let mut t = Collector::default();
    for (i, b) in model.beams.iter().enumerate() {
        if !keep(ElementRef::Beam(i)) {
            continue;
        }
        let g = node_dofs(&[b.n1, b.n2]);
        let to_d =
            |m: nalgebra::SMatrix<f64, 12, 12>| DMatrix::from_column_slice(12, 12, m.as_slice());
        scatter(&mut t.k, map, &g, &to_d(b.stiffness_global()));
        scatter(&mut t.m, map, &g, &to_d(b.mass_global()));
    }
    for (i, s) in model.springs.iter().enumerate() {
        if !keep(ElementRef::Spring(i)) {
            continue;
        }
        let nodes: Vec<usize> = std::iter::once(s.n1).chain(s.n2).collect();
        let g = node_dofs(&nodes);
        let r = s.laws.rotation();
        let kd: [f64; 6] = std::array::from_fn(|i| s.laws.springs[i].initial_stiffness());
        let cd: [f64; 6] = std::array::from_fn(|i| s.laws.dampers[i].initial_damping());
        scatter(&mut t.k, map, &g, &spring_matrix(&kd, &r, s.n2.is_some()));
        scatter(&mut t.c, map, &g, &spring_matrix(&cd, &r, s.n2.is_some()));
    }
    for (i, pm) in model.masses.iter().enumerate() {
        if !keep(ElementRef::Mass(i)) {
            continue;
        }
        let g = node_dofs(&[pm.node]);
        let d = [
            pm.mass,
            pm.mass,
            pm.mass,
            pm.inertia[0],
            pm.inertia[1],
            pm.inertia[2],
        ];
        scatter(
            &mut t.m,
            map,
            &g,
            &DMatrix::from_diagonal(&nalgebra::DVector::from_row_slice(&d)),
        );
    }
    t
}

/// Splits triplets in unknown numbering into the free–free and free–prescribed blocks,
/// renumbering through `renum` (dropped unknowns vanish).
fn split(
    t: &[Triplet<usize, usize, f64>],
    renum: &[Option<usize>],
    nf: usize,
    np: usize,
) -> Result<(SpMat, SpMat)> {
    let (mut ff, mut fp) = (Vec::with_capacity(t.len()), Vec::new());
    for e in t {
        if let (Some(r), Some(c)) = (renum[e.row], renum[e.col]) {
            if r < nf && c < nf {
                ff.push(Triplet::new(r, c, e.val));
            } else if r < nf {
                fp.push(Triplet::new(r, c - nf, e.val));
            }
        }
    }
    Ok((
        symmetrised(from_triplets(nf, nf, &ff)?),
        from_triplets(nf, np, &fp)?,
    ))
}

/// Assembles M, K, C of `model` (linearised: the initial tangent of every spring and damper law).
pub fn assemble(model: &FeModel, opt: &AssemblyOptions) -> Result<Assembled> {
    let mut map = DofMap::build(model)?;
    let t = collect(model, &map, &|_| true);
    let nu = map.n_free() + map.n_prescribed();
    let mut drop = vec![false; nu];
    if opt.drop_void_dofs {
        // a PSD matrix row with a zero diagonal is zero: zero diag in K and M = void DOF
        let mut diag = vec![0.0f64; nu];
        for e in t.k.iter().chain(&t.m) {
            if e.row == e.col {
                diag[e.row] += e.val.abs();
            }
        }
        drop.iter_mut().zip(&diag).for_each(|(d, v)| *d = *v == 0.0);
    }
    let renum = map.drop_free(&drop);
    let (nf, np) = (map.n_free(), map.n_prescribed());
    let (k, k_fp) = split(&t.k, &renum, nf, np)?;
    let (m, m_fp) = split(&t.m, &renum, nf, np)?;
    let (mut c, mut c_fp) = split(&t.c, &renum, nf, np)?;
    if let Some(r) = opt.rayleigh {
        c = lin_comb(1.0, &c, 1.0, &lin_comb(r.a0, &m, r.a1, &k)?)?;
        c_fp = lin_comb(1.0, &c_fp, 1.0, &lin_comb(r.a0, &m_fp, r.a1, &k_fp)?)?;
    }
    Ok(Assembled {
        k,
        m,
        c,
        k_fp,
        m_fp,
        c_fp,
        dofs: map,
    })
}

/// Stiffness and mass (free–free, same numbering as `dofs`, the map of the full assembly) of
/// the elements selected by `keep`, e.g. to compute the kinetic energy φᵀ M_part φ of a part in
/// a mode. Damping is not included.
pub fn part_matrices(
    model: &FeModel,
    dofs: &DofMap,
    keep: &dyn Fn(ElementRef) -> bool,
) -> Result<(SpMat, SpMat)> {
    let t = collect(model, dofs, keep);
    let (nf, np) = (dofs.n_free(), dofs.n_prescribed());
    let renum: Vec<Option<usize>> = (0..nf + np).map(Some).collect();
    let (k, _) = split(&t.k, &renum, nf, np)?;
    let (m, _) = split(&t.m, &renum, nf, np)?;
    Ok((k, m))
}

impl FeModel {
    /// Assembles this model; see [`assemble`].
    pub fn assemble(&self, opt: &AssemblyOptions) -> Result<Assembled> {
        assemble(self, opt)
    }
}
