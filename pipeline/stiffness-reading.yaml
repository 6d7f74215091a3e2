description: >
  The two readings of Table 2's "particle normal stiffness 400 MPa x r"
  (PHYSICS.md, material.stiffness_reading), measured on the specimens
  where triax overshoots the published Eq. 10 most: f_c = 0 on 8 and
  15 d_max cells, 3 seeds, consolidated to 100 kPa and sheared to 20 % at
  I = 1e-4 (convergence-size.yaml's shear_slow; its ball_property runs
  are the same configuration, run again here so that one file compares
  them). contact_property doubles the ball-ball stiffness and gives a
  wall contact the wall's 1e7 N/m, which shrinks the time step ~15x at
  f_c = 0: ~1 h a 15 d_max seed on one core. The third arm splits the two:
  the ball reading at k0 = 800 MPa has the contact reading's ball-ball
  stiffness and the ball reading's soft (series) walls. Run it by target,
  e.g. `triax run pipeline/stiffness-reading.yaml 'shear[cell=15,seed=1,reading=contact_property,k0=400]'`.
vars:
  cells: [8, 15]
  seeds: [1, 2, 3]
  arms:
    - {reading: ball_property, k0: 400}
    - {reading: contact_property, k0: 400}
    - {reading: ball_property, k0: 800}
config: presets/reference.yaml
stages:
  pack:
    program: triax-pack
    sections: [specimen, pack, material, numerics]
    foreach: {cell: "${cells}", seed: "${seeds}", arm: "${arms}"}
    set:
      specimen.fines_content: 0.0
      specimen.cell_over_d_max: "${cell}"
      specimen.seed: "${seed}"
      material.stiffness_reading: "${reading}"
      material.stiffness_mpa: "${k0}"
  consolidate:
    program: triax-consolidate
    sections: [consolidate, material, numerics]
    foreach: {cell: "${cells}", seed: "${seeds}", arm: "${arms}"}
    inputs: [pack]
    set:
      consolidate.pressures_kpa: [10, 100]
      material.stiffness_reading: "${reading}"
      material.stiffness_mpa: "${k0}"
  shear:
    program: triax-shear
    sections: [shear, material, numerics]
    foreach: {cell: "${cells}", seed: "${seeds}", arm: "${arms}"}
    inputs: [consolidate]
    set:
      shear.confining_pressure_kpa: 100
      shear.inertial_number: 1.0e-4
      material.stiffness_reading: "${reading}"
      material.stiffness_mpa: "${k0}"
  shear_switched:
    # The shear's share of the difference: the study's specimens (ball
    # reading, 400 MPa), sheared at 800 MPa on the very fabric they were
    # consolidated with (triax-shear warns and uses material.*: the
    # contacts' forces double, and the servo lets the walls out to 100 kPa
    # again before the strain grows).
    program: triax-shear
    sections: [shear, material, numerics]
    foreach: {cell: [8], seed: "${seeds}"}
    inputs: [{stage: consolidate, where: {reading: ball_property, k0: 400}}]
    set:
      shear.confining_pressure_kpa: 100
      shear.inertial_number: 1.0e-4
      material.stiffness_mpa: 800
  report:
    program: triax-report
    sections: [report]
    # shear_switched is left out: its runs would pool with the 800 MPa
    # arm's, whose specimens were packed at 800 MPa.
    inputs: [shear]
    set:
      report.layout: convergence
check:
  pack:
    void_ratio: {relative: 1.0e-3}
  shear:
    peak_stress_ratio: {relative: 0.01}
  shear_switched:
    peak_stress_ratio: {relative: 0.01}
  report:
    /groups/peak_stress_ratio: {relative: 0.01}
