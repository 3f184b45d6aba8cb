//! Parity of the GPU kernels (f32 WGSL) with their f64 CPU twins on random inputs: kernels 3–4
//! (irregularity, accelerogram) below, kernels 1–2 (contact table, Hertz + creep table) at the end.
//! Reference: the CPU backend, i.e. `excitation::irregularity::spectral::sum_of_cosines` (eq. 3.8)
//! and `excitation::seismic::sinusoids::sum_of_sinusoids` (eq. 3.1). Metric (issue 8, kernel
//! benchmark): max |gpu − cpu| ÷ max |cpu|. Tolerance 1e-5: f32 rounding of the cosine/sine
//! (≈ 6e-8 relative each, the phase being exact fixed point) summed over a few hundred lines
//! gives ~1e-6; 1e-5 leaves room for hardware transcendentals, while an f32 phase Ω·x at
//! x ≈ 2000 m would already be off by ~1e-4 rad per term (≈ 1e-3 of the output).
//! With no adapter the tests print "GPU parity skipped: no adapter" and pass.

use railsafe::ensemble::kernel_bench::max_rel_diff;
use railsafe::ensemble::{AccelerogramBatch, CpuBackend, IrregularityBatch, KernelBackend};
use railsafe::gpu::GpuBackend;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::f64::consts::TAU;

const TOL: f64 = 1e-5;

fn gpu() -> Option<GpuBackend> {
    let g = GpuBackend::new().expect("an adapter exists but the GPU backend failed");
    if g.is_none() {
        println!("GPU parity skipped: no adapter");
    }
    g
}

#[test]
fn irregularity_kernel_matches_cpu_over_a_1000_m_profile_far_down_the_line() {
    let Some(g) = gpu() else { return };
    let mut rng = ChaCha8Rng::seed_from_u64(8);
    // 1000 m at 0.25 m, wavelengths 1–120 m, 5 realisations; starting 1 km and 100 km down the
    // line, where an f32 argument Ω·x would be hopeless (ulp(2π·1e5) ≈ 0.06 rad).
    let (n_lines, k, m) = (150, 5, 4001);
    let omega: Vec<f64> = (0..n_lines)
        .map(|_| TAU / rng.random_range(1.0..120.0))
        .collect();
    let amp: Vec<f64> = (0..n_lines).map(|_| rng.random_range(0.0..1e-3)).collect();
    let phase: Vec<f64> = (0..k * n_lines)
        .map(|_| rng.random_range(0.0..TAU))
        .collect();
    for x0 in [1.0e3, 1.0e5] {
        let batch = IrregularityBatch {
            x0,
            dx: 0.25,
            n_samples: m,
            omega: &omega,
            amp: &amp,
            phase: &phase,
        };
        let (mut cpu, mut out) = (vec![0.0; k * m], vec![0.0; k * m]);
        CpuBackend.irregularity(&batch, &mut cpu).unwrap();
        g.irregularity(&batch, &mut out).unwrap();
        let d = max_rel_diff(&out, &cpu);
        println!(
            "irregularity (x0 = {x0} m) on {}: max rel diff {d:.3e}",
            g.adapter()
        );
        assert!(
            d < TOL,
            "irregularity at x0 = {x0} m: max rel diff {d:.3e} ≥ {TOL:e}"
        );
    }
}

#[test]
fn accelerogram_kernel_matches_cpu() {
    let Some(g) = gpu() else { return };
    let mut rng = ChaCha8Rng::seed_from_u64(4);
    // 30 s at 0.01 s, 0.25–45 Hz, 6 realisations with their own amplitudes, phases and baselines.
    let (n_lines, k, m, dt) = (300, 6, 3001, 0.01);
    let freqs: Vec<f64> = (0..n_lines).map(|i| 0.25 + i as f64 * 0.15).collect();
    let amps: Vec<f64> = (0..k * n_lines)
        .map(|_| rng.random_range(0.0..0.2))
        .collect();
    let phases: Vec<f64> = (0..k * n_lines)
        .map(|_| rng.random_range(0.0..TAU))
        .collect();
    let baseline: Vec<[f64; 2]> = (0..k)
        .map(|_| [rng.random_range(-0.05..0.05), rng.random_range(-0.05..0.05)])
        .collect();
    let envelope: Vec<f64> = (0..m)
        .map(|j| (j as f64 * dt / 2.0).min(1.0) * (-(j as f64 * dt - 10.0).max(0.0) / 8.0).exp())
        .collect();
    let batch = AccelerogramBatch {
        dt,
        freqs_hz: &freqs,
        amps: &amps,
        phases: &phases,
        baseline: &baseline,
        envelope: &envelope,
    };
    let (mut cpu, mut out) = (vec![0.0; k * m], vec![0.0; k * m]);
    CpuBackend.accelerogram(&batch, &mut cpu).unwrap();
    g.accelerogram(&batch, &mut out).unwrap();
    let d = max_rel_diff(&out, &cpu);
    println!("accelerogram on {}: max rel diff {d:.3e}", g.adapter());
    assert!(d < TOL, "accelerogram: max rel diff {d:.3e} ≥ {TOL:e}");
}

#[test]
fn wrong_lengths_are_errors_not_panics() {
    let (omega, amp, phase) = (vec![1.0; 3], vec![1.0; 3], vec![0.0; 7]);
    let batch = IrregularityBatch {
        x0: 0.0,
        dx: 1.0,
        n_samples: 4,
        omega: &omega,
        amp: &amp,
        phase: &phase,
    };
    assert!(CpuBackend.irregularity(&batch, &mut [0.0; 8]).is_err());
    let phase = vec![0.0; 6];
    let batch = IrregularityBatch {
        phase: &phase,
        ..batch
    };
    assert!(CpuBackend.irregularity(&batch, &mut [0.0; 5]).is_err());
    if let Some(g) = gpu() {
        assert!(g.irregularity(&batch, &mut [0.0; 5]).is_err());
    }
}

/// Max |gpu − cpu| ÷ max |cpu| over field `f` of rows of `width` values.
fn field_rel_diff(gpu: &[f64], cpu: &[f64], width: usize, f: usize) -> f64 {
    let pick = |v: &[f64]| {
        v.iter()
            .skip(f)
            .step_by(width)
            .copied()
            .collect::<Vec<f64>>()
    };
    max_rel_diff(&pick(gpu), &pick(cpu))
}

// Kernel 1, reference `ContactTable::interpolate` (f64) on a synthetic table of the real layout.
// Tolerance 1e-5 per field: the f32 table values and weights round at ~6e-8 relative; the f32
// pose (ulp(8 mm) ≈ 5e-10 m) moves a weight by ≤ 1e-5 of a cell times a field change per cell of
// ≤ 20 % of its scale (≤ 2e-6).
#[test]
fn contact_table_kernel_matches_cpu() {
    use railsafe::ensemble::kernel_bench::{random_poses, synthetic_contact_table};
    let Some(g) = gpu() else { return };
    for n_yaw in [1, 5] {
        let table = synthetic_contact_table(n_yaw as u64, n_yaw);
        let n = 20_000;
        // Beyond both ends of the grid too: the kernel clamps like the CPU.
        let (y, yaw) = random_poses(n_yaw as u64, n);
        let b = railsafe::ensemble::ContactBatch {
            table: &table,
            y: &y,
            yaw: &yaw,
        };
        let nf = railsafe::contact::geometry::FIELDS;
        let (mut cpu, mut out) = (vec![0.0; n * nf], vec![0.0; n * nf]);
        CpuBackend.contact_geometry(&b, &mut cpu).unwrap();
        g.contact_geometry(&b, &mut out).unwrap();
        for f in 0..nf {
            let d = field_rel_diff(&out, &cpu, nf, f);
            assert!(
                d < TOL,
                "contact table (n_yaw {n_yaw}) field {f}: {d:.3e} ≥ {TOL:e}"
            );
        }
        println!(
            "contact table (n_yaw {n_yaw}) on {}: max rel diff {:.3e}",
            g.adapter(),
            max_rel_diff(&out, &cpu)
        );
    }
}

// Kernel 2, reference `ensemble::contact_kernels::hertz_creep` (f64: Hertz, cached Kalker
// coefficients, `CreepTable::lookup` at the clamped point) on a synthetic table of the thesis
// grid 10 + 10 and random contacts (some without contact, creepages beyond the grid). Tolerance
// 1e-4 per output: the normalised creepages pass f32 log/pow/sqrt (≈ 1e-7 relative each); the
// table slope is ≤ ≈ 10 per unit, so a 1e-6 error in ξ* gives 1e-5; the cubic Lagrange weights
// of ξ*, η* (stencil.rs) are formed in f32 from node differences ≥ 1/9 (≈ 1e-6 relative, Σ|w| ≤ 1.3)
// and the f32 sum runs over 64 products (~1e-6). Measured on llvmpipe with the former multilinear
// stencil: ≤ 1.6e-6; not yet re-measured with the cubic stencil (no adapter on the helper machine).
#[test]
fn creep_table_kernel_matches_cpu() {
    use railsafe::ensemble::kernel_bench::{random_contacts, synthetic_creep_table, STEEL};
    let Some(g) = gpu() else { return };
    let table = synthetic_creep_table(2);
    let n = 20_000;
    let (hertz, state) = random_contacts(2, n);
    let b = railsafe::ensemble::CreepBatch {
        table: &table,
        young: STEEL.0,
        nu: STEEL.1,
        shear: STEEL.2,
        hertz: &hertz,
        state: &state,
    };
    let (mut cpu, mut out) = (vec![0.0; n * 4], vec![0.0; n * 4]);
    CpuBackend.hertz_creep(&b, &mut cpu).unwrap();
    g.hertz_creep(&b, &mut out).unwrap();
    for (f, name) in ["F_n", "F_x", "F_y", "M_z"].iter().enumerate() {
        let d = field_rel_diff(&out, &cpu, 4, f);
        println!(
            "creep table {name} on {}: max rel diff {d:.3e}",
            g.adapter()
        );
        assert!(d < 1e-4, "creep table {name}: {d:.3e} ≥ 1e-4");
    }
    // Kernel-2 outputs are not trivially zero: most contacts carry load and creep force.
    assert!(
        cpu.chunks(4)
            .filter(|c| c[0] > 0.0 && c[2].abs() > 0.0)
            .count()
            > n / 2
    );
}
