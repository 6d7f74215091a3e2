description: >
  Rate convergence (README, "How close to the paper"): one specimen at
  f_c = 0 and one at f_c = 20 % on 8 d_max cells (the reference preset:
  the study's physics and pack), consolidated to 10 and 100 kPa and sheared
  to 20 % at inertial numbers 1e-3, 3e-4 and 1e-4 (and 3e-5 and 1e-5 at
  f_c = 0, whose larger grains make it cheap), and a 4 d_max f_c = 20 %
  specimen from 1e-3 to 3e-5. The peak stress ratio, its strain and
  eta and eps_v at 20 % against I say where the peak stops moving.
vars:
  fines: [0.20, 0.0]
  pressures: [10, 100]
  inertial: [1.0e-4, 3.0e-4, 1.0e-3]
config: presets/reference.yaml
stages:
  pack:
    program: triax-pack
    sections: [specimen, pack, material, numerics]
    foreach: {f: "${fines}"}
    set:
      specimen.fines_content: "${f}"
  consolidate:
    program: triax-consolidate
    sections: [consolidate, material, numerics]
    foreach: {f: "${fines}"}
    inputs: [pack]
    set:
      consolidate.pressures_kpa: "${pressures}"
  shear:
    program: triax-shear
    sections: [shear, material, numerics]
    foreach: {f: "${fines}", p: "${pressures}", i: "${inertial}"}
    inputs: [consolidate]
    set:
      shear.confining_pressure_kpa: "${p}"
      shear.inertial_number: "${i}"
  shear_slowest:
    program: triax-shear
    sections: [shear, material, numerics]
    foreach: {f: [0.0], p: "${pressures}", i: [3.0e-5]}
    inputs: [consolidate]
    set:
      shear.confining_pressure_kpa: "${p}"
      shear.inertial_number: "${i}"
  # Slower still where it is cheap: f_c = 0 (567 spheres, an 8x larger
  # step) at I = 1e-5, and f_c = 20 % on a 4 d_max cell (~1200 particles)
  # from 1e-3 down to 3e-5, to see whether the peak stops moving at all.
  shear_f0_slowest:
    program: triax-shear
    sections: [shear, material, numerics]
    foreach: {f: [0.0], p: "${pressures}", i: [1.0e-5]}
    inputs: [consolidate]
    set:
      shear.confining_pressure_kpa: "${p}"
      shear.inertial_number: "${i}"
  pack_small:
    program: triax-pack
    sections: [specimen, pack, material, numerics]
    foreach: {f: [0.20], cell: [4]}
    set:
      specimen.fines_content: "${f}"
      specimen.cell_over_d_max: "${cell}"
  consolidate_small:
    program: triax-consolidate
    sections: [consolidate, material, numerics]
    foreach: {f: [0.20], cell: [4]}
    inputs: [pack_small]
    set:
      consolidate.pressures_kpa: "${pressures}"
  shear_small:
    program: triax-shear
    sections: [shear, material, numerics]
    foreach: {f: [0.20], cell: [4], p: "${pressures}", i: [3.0e-5, 1.0e-4, 3.0e-4, 1.0e-3]}
    inputs: [consolidate_small]
    set:
      shear.confining_pressure_kpa: "${p}"
      shear.inertial_number: "${i}"
  report:
    program: triax-report
    sections: [report]
    inputs: [shear, shear_slowest, shear_f0_slowest, shear_small]
    set:
      report.layout: convergence
check:
  pack:
    void_ratio: {relative: 1.0e-3}
  shear:
    peak_stress_ratio: {relative: 0.01}
  shear_slowest:
    peak_stress_ratio: {relative: 0.01}
  report:
    /groups/peak_stress_ratio: {relative: 0.01}
