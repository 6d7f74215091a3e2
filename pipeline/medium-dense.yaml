description: >
  The study's Fig. 16 check (README, "How close to the paper"): medium-
  dense specimens (e0 = 0.50 at the 10 kPa pack, pack.target_void_ratio)
  at f_c = 20 % and a size ratio of 3, three seeds, consolidated and
  sheared at 20 and 200 kPa at I = 1e-4 on 8 d_max cells. The paper's
  claims to check: the peak rises with the pressure, and of the contact
  networks C-C carries the most and F-F the least. The convergence
  report groups the seeds (mean and sd of the peak) and draws every
  test's stress-ratio curves, the total and the C-C, C-F and F-F networks.
  ~0.6 core-hours.
vars:
  seeds: [1, 2, 3]
  pressures: [20, 200]
config: presets/reference.yaml
stages:
  pack:
    program: triax-pack
    sections: [specimen, pack, material, numerics]
    foreach: {seed: "${seeds}"}
    set:
      specimen.fines_content: 0.20
      specimen.size_ratio: 3
      specimen.cell_over_d_max: 8
      specimen.seed: "${seed}"
      pack.target_void_ratio: 0.50
      pack.friction: null   # the preset's 0: the search sets it
  consolidate:
    program: triax-consolidate
    sections: [consolidate, material, numerics]
    foreach: {seed: "${seeds}"}
    inputs: [pack]
    set:
      consolidate.pressures_kpa: "${pressures}"
  shear:
    program: triax-shear
    sections: [shear, material, numerics]
    foreach: {seed: "${seeds}", p: "${pressures}"}
    inputs: [consolidate]
    set:
      shear.confining_pressure_kpa: "${p}"
      shear.inertial_number: 1.0e-4
    resources: {cpus: 1, memory: "2G", time: "01:00:00"}
  report:
    program: triax-report
    sections: [report]
    inputs: [shear]
    set:
      report.layout: convergence
check:
  pack:
    void_ratio: {relative: 1.0e-3}
  shear:
    peak_stress_ratio: {relative: 0.01}
  report:
    /groups/peak_stress_ratio: {relative: 0.01}
