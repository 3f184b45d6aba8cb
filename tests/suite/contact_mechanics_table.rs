//! Creep-force table: accuracy against its generator, continuity at the fall-back boundary,
//! symmetries, and the resumable builder (no entry lost or computed twice).

use railsafe::contact::creep_model::{CreepInput, CreepModel};
use railsafe::contact::mechanics::fastsim::{Fastsim, FastsimOptions};
use railsafe::contact::mechanics::table::build::{
    build_table, normalised_from_model, partial_path, BuildOptions, NormalisedPoint,
};
use railsafe::contact::mechanics::table::grid::TableGrid;
use railsafe::contact::mechanics::table::{phi_star_from_u, CreepTable};
use rand::{Rng, SeedableRng};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::OnceLock;

fn fastsim() -> Fastsim {
    Fastsim::new(FastsimOptions {
        nx: 10,
        ny: 10,
        ..Default::default()
    })
}

/// One thesis-grid table generated with FASTSIM 10×10, shared by the tests of this file.
fn thesis_table() -> &'static CreepTable {
    static T: OnceLock<CreepTable> = OnceLock::new();
    T.get_or_init(|| {
        let dir = tempfile::tempdir().unwrap();
        let model = fastsim();
        let f = normalised_from_model(&model);
        build_table(
            "fastsim",
            0.28,
            &TableGrid::thesis(10, 10),
            &f,
            &dir.path().join("t.rsct"),
            &BuildOptions::default(),
        )
        .unwrap()
    })
}

/// Largest |table − generator| (F_x*, F_y*) over random points; `phi_max` bounds the spin
/// coordinate |u| (table axis, `spin_coefficient`), `decades` |log10 a/b|.
fn worst_error(phi_max: f64, decades: f64, seed: u64) -> (f64, [f64; 4]) {
    let table = thesis_table();
    let model = fastsim();
    let f = normalised_from_model(&model);
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
    let mut worst = (0.0, [0.0; 4]);
    for _ in 0..2000 {
        let ab = 10f64.powf(rng.random_range(-decades..decades));
        let phi = if phi_max > 0.0 {
            rng.random_range(-phi_max..phi_max)
        } else {
            0.0
        };
        let p = [
            ab,
            rng.random_range(-1.5..1.5),
            rng.random_range(-1.5..1.5),
            phi,
        ];
        let t = table.lookup(p[0], p[1], p[2], p[3]).unwrap();
        let g = f(&NormalisedPoint {
            a_over_b: p[0],
            xi: p[1],
            eta: p[2],
            phi: phi_star_from_u(p[0], p[3], 0.28),
            nu: 0.28,
        });
        let e = (t[0] - g[0]).abs().max((t[1] - g[1]).abs());
        if e > worst.0 {
            worst = (e, p);
        }
    }
    worst
}

// Reference: the generator itself (FASTSIM 10×10) at random off-grid points.
// Issue 4 target: 1 % of μF_n. Thesis grid (10 linear + 10 log points per axis). With multilinear
// interpolation (quadratic first ξ*, η* cell) the worst error was 1.04 % over a/b ∈ [1e-4, 1e4]
// (linear cells of width 1/9 cannot follow the curvature 6 of the saturation curve
// F* = 1 − (1 − s)³); with the cubic Lagrange stencil in ξ*, η* (stencil.rs) it is 0.35 %
// (measured, same sampler). Tolerance: the 1 %.
#[test]
fn table_reproduces_generator_translational() {
    let (e, p) = worst_error(0.0, 4.0, 4);
    println!("translational: max |table − generator|/(μF_n) = {e:.4} at {p:?}");
    assert!(e < 0.01, "{e} at {p:?}");
}

// With spin, a/b ∈ [0.1, 10], |u| ≤ 3. The 1 % target is NOT met with spin. Measured worst error
// (2000 points, seed 5): thesis φ* on the fourth axis, multilinear 10.6 %; spin coordinate u
// (`spin_coefficient`), multilinear 6.3 %; u with cubic ξ*, η* (this table) 6.3 % (at a/b = 2.0,
// ξ* = 0.24, η* = −0.86, u = 0.49). Interpolation study (throw-away, same sampler): the error sits in
// the a/b and u directions, where the FASTSIM force with spin bends sharply where lateral creepage
// and spin cancel (η* ≈ −φ*): cubic in all four axes 3.8 %; a third axis η* + φ* instead of η*
// ("rotated", linear) 3.0 %, rotated and cubic in all axes 2.1 %; a smoother c_φ(a/b) 5.2 %.
// Grid refinement (multilinear): a/b 40 + 40 with ξ*, η*, u at 20 linear points gives 1.7 %.
// Second study (session 6, throw-away code, same sampler; in brackets the full a/b range of the
// next test): refining one axis of the thesis grid at a time shows the a/b axis dominates (a/b
// 60 + 60: 2.6 % (4.7 %); ξ*, η* or u at 30 points: 6.3 %, 6.3 %, 5.5 %); the generator itself is
// smooth (FASTSIM 40×40 as generator: 6.1 %). With 19 a/b nodes redistributed (13 in
// [0.1, 10], 3 per side outside) 2.9 % (5.2 %); plus cubic u 1.6 % (5.3 %); plus a rotated
// lateral axis η* + φ* 2.1 % (3.2 %). Cubic in all four axes: thesis 10 + 10 grid 3.8 % (2.7 %),
// 15 + 15 1.6 % (1.4 %), 20 + 20 1.2 % (0.7 %). The residual sits where lateral creepage and
// spin cancel (η* ≈ −φ*, |u| ≈ 0.5–0.9): reaching 1 % there needs about twice the thesis' nodes
// per axis (16× the entries) and cubic stencils on every axis (4× the lookup cost).
// Regression bound 7 %.
#[test]
fn table_reproduces_generator_with_spin() {
    let (e, p) = worst_error(3.0, 1.0, 5);
    println!("with spin, a/b in [0.1, 10]: max |table − generator|/(μF_n) = {e:.4} at {p:?}");
    assert!(e < 0.07, "{e} at {p:?}");
}

// With spin over the whole a/b range [1e-4, 1e4], |u| ≤ 3. Grid study (4000 points, seed 5):
// with the thesis φ* the worst error was 74 % of μF_n (a/b = 1.8e-4, ξ* = −1.28, η* = 0.51,
// φ* = 0.022), with u 7.2 % (a/b = 1.3e-4); this test (2000 points, seed 6) measured 5.4 %
// multilinear and 5.4 % with cubic ξ*, η* (study: cubic in all axes 2.7 %, rotated 3.9 %).
// Target 1 % not met (see above); regression bound 6.5 %.
#[test]
fn table_reproduces_generator_with_spin_full_range() {
    let (e, p) = worst_error(3.0, 4.0, 6);
    println!("with spin, a/b in [1e-4, 1e4]: max |table − generator|/(μF_n) = {e:.4} at {p:?}");
    assert!(e < 0.065, "{e} at {p:?}");
}

// At the nodes the table returns the generator values exactly (up to rounding).
#[test]
fn table_exact_at_nodes() {
    let table = thesis_table();
    let model = fastsim();
    let f = normalised_from_model(&model);
    let g = &table.header.grid;
    let (abn, xin, etan, phin) = (
        g.a_over_b.nodes(),
        g.xi.nodes(),
        g.eta.nodes(),
        g.phi.nodes(),
    );
    for (ia, ix, ie, ip) in [(0, 0, 0, 0), (9, 3, 12, 20), (18, 18, 18, 36), (4, 9, 2, 5)] {
        let p = NormalisedPoint {
            a_over_b: abn[ia],
            xi: xin[ix],
            eta: etan[ie],
            phi: phi_star_from_u(abn[ia], phin[ip], 0.28),
            nu: 0.28,
        };
        let t = table.lookup(p.a_over_b, p.xi, p.eta, phin[ip]).unwrap();
        let v = f(&p);
        for k in 0..3 {
            assert!(
                (t[k] - v[k]).abs() < 1e-9 * (1.0 + v[k].abs()),
                "{p:?}: {t:?} vs {v:?}"
            );
        }
    }
}

// Symmetries used by the layout: F(−ξ, η, φ) = (−F_x, F_y, M_z), F(ξ, −η, −φ) = (F_x, −F_y, −M_z),
// checked against the generator (not only the table's own mapping).
#[test]
fn symmetries_hold_for_generator_and_table() {
    let table = thesis_table();
    let model = fastsim();
    let f = normalised_from_model(&model);
    let p = |xi, eta, phi| NormalisedPoint {
        a_over_b: 0.7,
        xi,
        eta,
        phi,
        nu: 0.28,
    };
    let (a, b, c) = (
        f(&p(0.3, 0.2, 0.4)),
        f(&p(-0.3, 0.2, 0.4)),
        f(&p(0.3, -0.2, -0.4)),
    );
    for (x, y) in [
        (a[0], -b[0]),
        (a[1], b[1]),
        (a[2], b[2]),
        (a[0], c[0]),
        (a[1], -c[1]),
        (a[2], -c[2]),
    ] {
        assert!((x - y).abs() < 1e-12, "{a:?} {b:?} {c:?}");
    }
    let t = |xi, eta, phi| table.lookup(0.7, xi, eta, phi).unwrap();
    let (a, b) = (t(0.3, 0.2, 0.4), t(-0.3, -0.2, -0.4));
    for k in 0..3 {
        assert!((a[k] + b[k]).abs() < 1e-12);
    }
}

// Issue 4: the table is continuous at the fall-back boundary (Polach continuation outside).
#[test]
fn continuous_at_fallback_boundary() {
    let table = thesis_table();
    let eps = 1e-9;
    for (ab, xi, eta, phi) in [
        (1.0, 10.0, 0.3, 0.1),
        (0.5, 0.2, 10.0, -0.5),
        (2.0, 0.1, 0.2, 10.0),
        (1e4, 0.3, 0.2, 0.1),
        (1e-4, 0.3, 0.2, 0.1),
    ] {
        let inside = table.normalised(
            ab * (1.0 - eps * (ab > 1.0) as i32 as f64),
            xi * (1.0 - eps),
            eta * (1.0 - eps),
            phi * (1.0 - eps),
        );
        let outside = table.normalised(
            ab * (1.0 + eps * (ab > 1.0) as i32 as f64 - eps * (ab < 1.0) as i32 as f64),
            xi * (1.0 + eps),
            eta * (1.0 + eps),
            phi * (1.0 + eps),
        );
        for k in 0..3 {
            assert!(
                (inside[k] - outside[k]).abs() < 1e-6,
                "{ab} {xi} {eta} {phi}: {inside:?} vs {outside:?}"
            );
        }
        // Far outside still within the Coulomb bound and finite.
        let far = table.normalised(ab, 50.0 * xi, 50.0 * eta, 50.0 * phi);
        assert!(
            far.iter().all(|v| v.is_finite()) && far[0].hypot(far[1]) <= 1.0 + 1e-12,
            "{far:?}"
        );
    }
    // Through the CreepModel interface: F_n = 0 gives zero.
    let i = CreepInput {
        a: 6e-3,
        b: 6e-3,
        g: 82e9,
        nu: 0.28,
        mu: 0.3,
        fn_: 0.0,
        xi: 1e-3,
        eta: 0.0,
        phi: 0.0,
    };
    let f = table.forces(&i);
    assert_eq!((f.fx, f.fy, f.mz), (0.0, 0.0, 0.0));
}

// Resumability: a build killed part-way (generator panics after N evaluations) restarts from the
// partial file, computes only the missing entries (counted), and gives the same table as one run.
#[test]
fn build_resumes_without_loss_or_duplication() {
    let dir = tempfile::tempdir().unwrap();
    let grid = TableGrid::thesis(3, 3);
    let model = fastsim();
    let f = normalised_from_model(&model);
    let out = dir.path().join("r.rsct");
    let total = grid.entries();
    let calls = AtomicUsize::new(0);
    let limit = total / 2;
    let dying = |p: &NormalisedPoint| {
        if calls.fetch_add(1, Ordering::SeqCst) >= limit {
            panic!("simulated kill");
        }
        f(p)
    };
    let r = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
        build_table(
            "fastsim",
            0.28,
            &grid,
            &dying,
            &out,
            &BuildOptions::default(),
        )
    }));
    assert!(r.is_err(), "the simulated kill must interrupt the build");
    assert!(!out.exists() && partial_path(&out).exists());
    // Tear the last record to simulate a kill during a write.
    let part = partial_path(&out);
    let len = std::fs::metadata(&part).unwrap().len();
    let fh = std::fs::OpenOptions::new().write(true).open(&part).unwrap();
    fh.set_len(len - 5).unwrap();
    drop(fh);
    let second = AtomicUsize::new(0);
    let counting = |p: &NormalisedPoint| {
        second.fetch_add(1, Ordering::SeqCst);
        f(p)
    };
    let resumed = build_table(
        "fastsim",
        0.28,
        &grid,
        &counting,
        &out,
        &BuildOptions::default(),
    )
    .unwrap();
    let per_chunk = grid.dims()[2] * grid.dims()[3];
    let n2 = second.load(Ordering::SeqCst);
    assert!(
        n2 % per_chunk == 0 && n2 < total && n2 > 0,
        "recomputed {n2} of {total}"
    );
    assert!(!part.exists());
    let fresh = build_table(
        "fastsim",
        0.28,
        &grid,
        &f,
        &dir.path().join("fresh.rsct"),
        &BuildOptions::default(),
    )
    .unwrap();
    assert_eq!(resumed.values, fresh.values);
    let loaded = CreepTable::load(&out).unwrap();
    assert_eq!(loaded.values, fresh.values);
    assert_eq!(loaded.header.generator, "fastsim");
    // A partial file from another configuration is refused with an input error.
    let bad = dir.path().join("b.rsct");
    let _ = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
        build_table(
            "fastsim",
            0.28,
            &grid,
            &dying,
            &bad,
            &BuildOptions::default(),
        )
    }));
    let e = build_table("fastsim", 0.3, &grid, &f, &bad, &BuildOptions::default()).unwrap_err();
    assert_eq!(e.exit_code(), 2, "{e}");
}

// A corrupt or foreign file is an input error, never a panic.
#[test]
fn bad_table_files_are_input_errors() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("x.rsct");
    std::fs::write(&p, b"hello world, not a table").unwrap();
    let e = CreepTable::load(&p).unwrap_err();
    assert_eq!(e.exit_code(), 2);
    assert!(e.to_string().contains("x.rsct"), "{e}");
}
