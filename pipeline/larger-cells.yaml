description: >
  The study's Fig. 11 check (README, "How close to the paper"): the
  reference study's specimens at 200 kPa beside larger ones, 15 d_max
  (the paper's L / d_max = 15), at f_c = 0, 5 and 20 % (Fig. 10's fines
  contents). The reference cells are 15 d_max at f_c = 0, 8 at 5 % and 6
  at 20 %, so f_c = 5 and 20 % are each run on both. Everything else is
  reference.yaml's (the same consolidation pressures, I = 1e-4), so in
  the reference study's store its runs are fresh and only the larger
  cells run: ~1.3 core-hours, most of it the 20 % specimen (~59,000
  particles). The convergence report draws every test's stress-ratio
  curves (the total and the C-C, C-F and F-F networks) and the peaks
  against the cell size.
vars:
  specimens:
    - {f: 0.00, cell: 15}
    - {f: 0.05, cell: 8}
    - {f: 0.05, cell: 15}
    - {f: 0.20, cell: 6}
    - {f: 0.20, cell: 15}
  pressures: [20, 50, 100, 200, 500, 1000]
config: presets/reference.yaml
stages:
  pack:
    program: triax-pack
    sections: [specimen, pack, material, numerics]
    foreach: {specimen: "${specimens}"}
    set:
      specimen.fines_content: "${f}"
      specimen.cell_over_d_max: "${cell}"
    resources: {cpus: 2, memory: "4G", time: "02:00:00"}
  consolidate:
    program: triax-consolidate
    sections: [consolidate, material, numerics]
    foreach: {specimen: "${specimens}"}
    inputs: [pack]
    set:
      consolidate.pressures_kpa: "${pressures}"
  shear:
    program: triax-shear
    sections: [shear, material, numerics]
    foreach: {specimen: "${specimens}"}
    inputs: [consolidate]
    set:
      shear.confining_pressure_kpa: 200
      shear.inertial_number: 1.0e-4
    resources: {cpus: 2, memory: "4G", time: "02:00:00"}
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
