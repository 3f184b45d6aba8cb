//! Rigid links (master–slave elimination).

use railsafe::fe::{
    modal_with, solve_static, AssemblyOptions, BeamSection, Dof, FeModel, ModalOptions,
    SpringDamper, SpringLaw,
};

/// Springs in all six directions from node `n` to the ground.
fn six_springs(k: [f64; 6]) -> SpringDamper {
    let mut s = SpringDamper::default();
    for (law, k) in s.springs.iter_mut().zip(k) {
        *law = SpringLaw::Linear { k };
    }
    s
}

#[test]
fn two_linked_masses_behave_as_one_rigid_body() {
    // Reference: a rigid body of mass 2m with centre of mass C held by six uncoupled springs at
    // C has ω_i² = k_i / M_i with M = (2m, 2m, 2m, 2 I0x, 2 I0y + 2 m r², 2 I0z + 2 m r²)
    // for two point masses at C ± r x̂ (parallel-axis theorem). Tolerance 1e-9 relative.
    let (m, r, i0) = (1500.0, 1.25, [80.0, 120.0, 150.0]);
    let k = [1.0e6, 2.0e6, 3.0e6, 4.0e5, 5.0e5, 6.0e5];
    let mut model = FeModel::new();
    let c = model.add_node([10.0, 0.5, 1.0]);
    let a = model.add_node([10.0 - r, 0.5, 1.0]);
    let b = model.add_node([10.0 + r, 0.5, 1.0]);
    model.add_spring(c, None, six_springs(k)).unwrap();
    model.add_mass(a, m, i0).unwrap();
    model.add_mass(b, m, i0).unwrap();
    // a chain C → A → B exercises the resolution of slaves of slaves
    model.add_rigid_link(c, a).unwrap();
    model.add_rigid_link(a, b).unwrap();
    let asm = model.assemble(&AssemblyOptions::default()).unwrap();
    assert_eq!(asm.n_free(), 6, "the slaves' DOF are eliminated");
    let modes = modal_with(
        &asm,
        &ModalOptions {
            n_modes: 6,
            ..ModalOptions::default()
        },
    )
    .unwrap();
    let inertia = [
        2.0 * m,
        2.0 * m,
        2.0 * m,
        2.0 * i0[0],
        2.0 * i0[1] + 2.0 * m * r * r,
        2.0 * i0[2] + 2.0 * m * r * r,
    ];
    let mut want: Vec<f64> = (0..6).map(|i| k[i] / inertia[i]).collect();
    want.sort_by(f64::total_cmp);
    for (got, want) in modes.omega2.iter().zip(&want) {
        assert!((got / want - 1.0).abs() < 1e-9, "{got} vs {want}");
    }
    // slave motion from the master's: pure yaw θz moves B by +r θz in y
    let yaw = asm.dofs.free_eq(c, Dof::Rz).unwrap();
    let mut q = vec![0.0; 6];
    q[yaw] = 1e-3;
    let ub = asm.dofs.node_values(b, &q, &[]);
    assert!((ub[1] - r * 1e-3).abs() < 1e-15 && ub[5] == 1e-3);
}

#[test]
fn rigid_arm_transmits_a_torque_to_a_cantilever() {
    // Reference: a lateral tip load P applied at the end of a rigid arm of length e (along z)
    // gives the cantilever tip twist φ = P e L / GJ and tip deflection δ_y = P L³/3EI_z (beam
    // theory, exact for the cubic element; tolerance 1e-9).
    let (l, e) = (6.0, 0.8);
    let s = BeamSection::new(210e9, 81e9, 0.01, 2e-4, 5e-5, 1e-4, 100.0);
    let mut model = FeModel::new();
    let n0 = model.add_node([0.0; 3]);
    let n1 = model.add_node([l, 0.0, 0.0]);
    let arm = model.add_node([l, 0.0, e]);
    model.add_beam(n0, n1, &s, [0.0, 0.0, 1.0]).unwrap();
    model.fix(n0, &Dof::ALL);
    model.add_rigid_link(n1, arm).unwrap();
    let asm = model.assemble(&AssemblyOptions::default()).unwrap();
    // a load on a slave acts on the master through the transpose of the link: here the
    // equivalent load on n1 is Fy = P, Mx = −P e, obtained here through the DOF map
    let p = 1.0e3;
    let mut f = vec![0.0; asm.n_free()];
    for &(u, coef) in asm.dofs.terms(arm, Dof::Uy) {
        f[u] += coef * p;
    }
    let u = solve_static(&asm, &f).unwrap();
    let tip = asm.dofs.node_values(n1, &u, &[]);
    let twist = -p * e * l / (s.g * s.j);
    let defl = p * l.powi(3) / (3.0 * s.e * s.iz);
    assert!(
        (tip[3] / twist - 1.0).abs() < 1e-9,
        "twist {} vs {twist}",
        tip[3]
    );
    assert!(
        (tip[1] / defl - 1.0).abs() < 1e-9,
        "deflection {} vs {defl}",
        tip[1]
    );
}

#[test]
fn invalid_links_are_input_errors() {
    let mut model = FeModel::new();
    let a = model.add_node([0.0; 3]);
    let b = model.add_node([1.0, 0.0, 0.0]);
    let c = model.add_node([2.0, 0.0, 0.0]);
    assert!(model.add_rigid_link(a, a).is_err());
    model.add_rigid_link(a, b).unwrap();
    assert!(model.add_rigid_link(c, b).is_err(), "a node has one master");
    model.add_rigid_link(b, c).unwrap();
    model.add_rigid_link(c, a).unwrap();
    let e = model.assemble(&AssemblyOptions::default()).unwrap_err();
    assert_eq!(e.exit_code(), 2, "cycle: {e}");
    let mut m2 = FeModel::new();
    let a = m2.add_node([0.0; 3]);
    let b = m2.add_node([1.0, 0.0, 0.0]);
    m2.add_rigid_link(a, b).unwrap();
    m2.fix(b, &[Dof::Uz]);
    assert_eq!(
        m2.assemble(&AssemblyOptions::default())
            .unwrap_err()
            .exit_code(),
        2,
        "constrained slave"
    );
}

// The assembled M, C and K of the default passage model (viaduct, track and a car on rigid
// links) are exactly symmetric, entry for entry: the Cholesky reads one triangle and the fused
// HHT right-hand side then stores only the upper one. Before `fe::sparse::symmetrised`, 32
// entries of K (the car's rigid-link sums, added in different orders for (i, j) and (j, i))
// differed by one ulp and the product ran on the full pattern.
#[test]
fn default_passage_matrices_are_exactly_symmetric() {
    use railsafe::dynamics::direct::setup::{build_model, passage_of};
    use railsafe::dynamics::hht::FusedMatrices;
    use railsafe::dynamics::history::RunOptions;
    let mut sc = railsafe::scenario::Scenario::builtin();
    sc.structure.viaduct.spans = 1;
    sc.train.cars = 1;
    let model = build_model(&sc).unwrap();
    let o = RunOptions {
        speed_kmh: 300.0,
        no_earthquake: true,
        ..Default::default()
    };
    let p = passage_of(&sc, &o, &model).unwrap();
    for (name, a) in [
        ("M", &p.sys.mass),
        ("C", &p.sys.damping),
        ("K", &p.sys.stiffness),
    ] {
        let r = a.as_ref();
        for j in 0..r.ncols() {
            for (i, v) in r.row_idx_of_col(j).zip(r.val_of_col(j)) {
                let t = r.get(j, i).copied();
                assert_eq!(t.map(f64::to_bits), Some(v.to_bits()), "{name}[{i}, {j}]");
            }
        }
    }
    let f = FusedMatrices::new(&p.sys.mass, &p.sys.damping, &p.sys.stiffness);
    assert!(f.is_symmetric());
}
