//! The exact book of tables (`creep-table build --method exact`): the generator's warm starts,
//! mirror symmetry and grid switch give the values of independent cold solves, and a build
//! killed part-way resumes to a file identical to an uninterrupted build.

use railsafe::contact::exact::book::{BookGrids, ExactBook};
use railsafe::contact::exact::{ExactParams, ExactSolver};
use railsafe::contact::mechanics::table::build::{
    build_table, normalised_from_model, partial_path, BuildOptions, NormalisedPoint,
};
use railsafe::contact::mechanics::table::file::{read_header, TABLE_MAGIC};
use railsafe::contact::mechanics::table::grid::TableGrid;
use std::sync::atomic::{AtomicUsize, Ordering};

/// A tiny book (3 × 3 × 3 × 5 entries) on small solver grids, with a grid switch at 1.
fn grids() -> BookGrids {
    BookGrids {
        base: 10,
        coarse: 8,
        coarse_from: 1.0,
    }
}

fn build(
    out: &std::path::Path,
    f: &(dyn Fn(&NormalisedPoint) -> [f64; 3] + Sync),
) -> railsafe::error::Result<()> {
    build_table(
        &grids().generator_name(),
        0.28,
        &TableGrid::thesis(2, 2),
        f,
        out,
        &BuildOptions::default(),
    )
    .map(|_| ())
}

/// (header, data bytes after the header) of a finished table file.
fn split(
    path: &std::path::Path,
) -> (
    railsafe::contact::mechanics::table::file::TableHeader,
    Vec<u8>,
) {
    let bytes = std::fs::read(path).unwrap();
    let (h, off) = read_header(&mut &bytes[..], TABLE_MAGIC, path).unwrap();
    (h, bytes[off as usize..].to_vec())
}

// Reference: an uninterrupted build with a fresh generator. A build interrupted after half the
// entries (the generator panics, as a kill would stop it) with a torn last record resumes,
// computes fewer entries than the whole table, and writes the same data bytes and header
// content (only the date may differ): tolerance zero.
#[test]
fn exact_book_resumes_to_an_identical_file() {
    let grid = TableGrid::thesis(2, 2);
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("book.rsct");
    let total = grid.entries();
    let calls = AtomicUsize::new(0);
    let book = ExactBook::new(grids(), ExactParams::default(), &grid, 0.28);
    let dying = |p: &NormalisedPoint| {
        if calls.fetch_add(1, Ordering::SeqCst) >= total / 2 {
            panic!("simulated kill");
        }
        book.entry(p)
    };
    let r = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| build(&out, &dying)));
    assert!(r.is_err(), "the simulated kill must interrupt the build");
    let part = partial_path(&out);
    assert!(!out.exists() && part.exists());
    let len = std::fs::metadata(&part).unwrap().len();
    let fh = std::fs::OpenOptions::new().write(true).open(&part).unwrap();
    fh.set_len(len - 7).unwrap();
    drop(fh);
    // The resumed process starts with a fresh generator (no warm-start state survives a kill).
    let second = AtomicUsize::new(0);
    let book2 = ExactBook::new(grids(), ExactParams::default(), &grid, 0.28);
    let counting = |p: &NormalisedPoint| {
        second.fetch_add(1, Ordering::SeqCst);
        book2.entry(p)
    };
    build(&out, &counting).unwrap();
    let n2 = second.load(Ordering::SeqCst);
    assert!(n2 > 0 && n2 < total, "recomputed {n2} of {total}");
    assert!(!part.exists());
    let fresh = dir.path().join("fresh.rsct");
    let book3 = ExactBook::new(grids(), ExactParams::default(), &grid, 0.28);
    build(&fresh, &|p: &NormalisedPoint| book3.entry(p)).unwrap();
    let (h1, d1) = split(&out);
    let (h2, d2) = split(&fresh);
    assert!(h1.same_content(&h2), "{h1:?} vs {h2:?}");
    assert_eq!(
        h1.generator,
        "exact 10x10 (8x8 where max(xi*, eta*, |u|) >= 1)"
    );
    assert!(d1 == d2, "resumed data differ from an uninterrupted build");
}

// Reference: each entry solved cold and alone by the exact solver (`normalised_from_model`) on
// the grid the book chooses for it. The warm starts (same fixed point, Newton tolerance 1e-9 of
// max μp) and the mirror image F(ξ, 0, −φ) = (F_x, −F_y, −M_z)(ξ, 0, φ) (discrete y-symmetry of
// the grid, round-off) must give the same normalised forces within 1e-6.
#[test]
fn exact_book_entries_equal_cold_solves() {
    let grid = TableGrid::thesis(2, 2);
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("book.rsct");
    // a tight tolerance, so the comparison tests the warm starts and the mirror, not the tolerance
    let tight = ExactParams {
        tol: 1e-9,
        ..Default::default()
    };
    let book = ExactBook::new(grids(), tight, &grid, 0.28);
    let f = |p: &NormalisedPoint| book.entry(p);
    let table = build_table(
        &grids().generator_name(),
        0.28,
        &grid,
        &f,
        &out,
        &BuildOptions::default(),
    )
    .unwrap();
    let nodes = [
        grid.a_over_b.nodes(),
        grid.xi.nodes(),
        grid.eta.nodes(),
        grid.phi.nodes(),
    ];
    let mut worst = 0.0f64;
    for (ia, &ab) in nodes[0].iter().enumerate() {
        let unit = railsafe::contact::mechanics::table::phi_star_from_u(ab, 1.0, 0.28);
        for (ix, &xi) in nodes[1].iter().enumerate() {
            for (ie, &eta) in nodes[2].iter().enumerate() {
                for (ip, &u) in nodes[3].iter().enumerate() {
                    let p = NormalisedPoint {
                        a_over_b: ab,
                        xi,
                        eta,
                        phi: unit * u,
                        nu: 0.28,
                    };
                    let m = grids().elements(&p, u);
                    let solver = ExactSolver::new(ExactParams {
                        tol: 1e-9,
                        ..ExactParams::square(m)
                    });
                    let cold = normalised_from_model(&solver)(&p);
                    let idx = grid.index([ia, ix, ie, ip]);
                    for k in 0..3 {
                        worst = worst.max((table.values[3 * idx + k] - cold[k]).abs());
                    }
                }
            }
        }
    }
    println!("largest |book − cold solve| {worst:.2e}");
    assert!(worst < 1e-6, "{worst}");
}
