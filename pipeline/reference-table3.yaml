description: >
  The better tier beside pipeline/reference.yaml (README, "How close to the
  paper"): the study's own specimens (Table 3's exact counts, cells of
  10.6-22.8 d_max, above the 8-11 d_max the size convergence asks for)
  at the paper's 10 confining pressures, sheared at I = 1e-4 instead of
  Table 4's ~1e-5 (the rate convergence puts the 100 kPa peak within about
  0.01 of its slow limit there, and 10-20 kPa within about 0.1), with
  micro, fit and report. Cost, scaled from the reference study's measured
  runs (README): ~45 core-hours; on SLURM, 70 shear jobs of at most ~2 h
  after packs of ~1.5 h: `triax run pipeline/reference-table3.yaml
  --executor slurm`. Not run here.
vars:
  specimens:
    - {f: 0.00, coarse: 14169, fine: 0}
    - {f: 0.05, coarse: 3775, fine: 12699}
    - {f: 0.10, coarse: 3959, fine: 28122}
    - {f: 0.15, coarse: 3378, fine: 38111}
    - {f: 0.20, coarse: 1839, fine: 29408}
    - {f: 0.25, coarse: 1466, fine: 31260}
    - {f: 0.30, coarse: 1173, fine: 32159}
  pressures: [10, 20, 50, 100, 200, 300, 400, 600, 800, 1000]
config: presets/study.yaml
stages:
  pack:
    program: triax-pack
    sections: [specimen, pack, material, numerics]
    foreach: {specimen: "${specimens}"}
    set:
      specimen.coarse_count: "${coarse}"
      specimen.fine_count: "${fine}"
    resources: {cpus: 2, memory: "4G", time: "04:00:00"}
  consolidate:
    program: triax-consolidate
    sections: [consolidate, material, numerics]
    foreach: {specimen: "${specimens}"}
    inputs: [pack]
    set:
      consolidate.pressures_kpa: "${pressures}"
    resources: {cpus: 2, memory: "4G", time: "01:00:00"}
  shear:
    program: triax-shear
    sections: [shear, material, numerics]
    foreach: {specimen: "${specimens}", p: "${pressures}"}
    inputs: [consolidate]
    set:
      shear.confining_pressure_kpa: "${p}"
      shear.inertial_number: 1.0e-4
      shear.max_inertial_number: 1.0e-3
    resources: {cpus: 2, memory: "4G", time: "06:00:00"}
  micro:
    program: triax-micro
    sections: [micro]
    foreach: {specimen: "${specimens}"}
    inputs: [consolidate, shear]
    resources: {cpus: 1, memory: "8G", time: "01:00:00"}
  fit:
    program: triax-fit
    sections: [fit]
    inputs: [shear]
  report:
    program: triax-report
    sections: [report]
    inputs: [pack, consolidate, shear, micro, fit]
