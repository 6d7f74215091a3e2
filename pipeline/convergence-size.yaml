description: >
  Size convergence (README, "How close to the paper"): specimens at
  f_c = 0 and f_c = 20 % on cells of 4, 6, 8, 11 and 15 d_max (15 is the
  study's Fig. 11 check), 3 seeds each (the reference preset: the study's
  physics and pack), consolidated to 100 kPa and sheared to 20 % at
  I = 1e-4, where convergence-rate.yaml puts the 100 kPa peak within about
  0.01 of its slow limit (and at 1e-3 at f_c = 0, whose larger grains make
  it cheap). The mean and standard deviation of the peak stress ratio
  against the cell size say which size gets within 0.02 of the largest and
  how the scatter shrinks with N. Long at f_c = 20 %: ~2 h a seed up to
  11 d_max on one core, 15 d_max ~5 h a seed; run it in pieces by target,
  e.g. `triax run pipeline/convergence-size.yaml 'shear_slow[f=0.20,cell=4,seed=1,i=1.0e-4]'`.
vars:
  fines: [0.0, 0.20]
  cells: [4, 6, 8, 11, 15]
  seeds: [1, 2, 3]
config: presets/reference.yaml
stages:
  pack:
    program: triax-pack
    sections: [specimen, pack, material, numerics]
    foreach: {f: "${fines}", cell: "${cells}", seed: "${seeds}"}
    set:
      specimen.fines_content: "${f}"
      specimen.cell_over_d_max: "${cell}"
      specimen.seed: "${seed}"
  consolidate:
    program: triax-consolidate
    sections: [consolidate, material, numerics]
    foreach: {f: "${fines}", cell: "${cells}", seed: "${seeds}"}
    inputs: [pack]
    set:
      consolidate.pressures_kpa: [10, 100]
  shear:
    program: triax-shear
    sections: [shear, material, numerics]
    foreach: {f: [0.0], cell: "${cells}", seed: "${seeds}", i: [1.0e-3]}
    inputs: [consolidate]
    set:
      shear.confining_pressure_kpa: 100
      shear.inertial_number: "${i}"
  shear_slow:
    program: triax-shear
    sections: [shear, material, numerics]
    foreach: {f: "${fines}", cell: "${cells}", seed: "${seeds}", i: [1.0e-4]}
    inputs: [consolidate]
    set:
      shear.confining_pressure_kpa: 100
      shear.inertial_number: "${i}"
  shear_slower:
    # The rate at the largest f_c = 0 cell: from I = 1e-3 to 1e-4 its peak
    # fell by 0.09, more than 8 d_max's 0.04, so 1e-4 is not shown to be
    # converged there.
    program: triax-shear
    sections: [shear, material, numerics]
    foreach: {f: [0.0], cell: [15], seed: "${seeds}", i: [3.0e-5]}
    inputs: [consolidate]
    set:
      shear.confining_pressure_kpa: 100
      shear.inertial_number: "${i}"
  report:
    program: triax-report
    sections: [report]
    inputs: [shear, shear_slow, shear_slower]
    set:
      report.layout: convergence
check:
  pack:
    void_ratio: {relative: 1.0e-3}
  shear:
    peak_stress_ratio: {relative: 0.01}
  shear_slow:
    peak_stress_ratio: {relative: 0.01}
  report:
    /groups/peak_stress_ratio: {relative: 0.01}
