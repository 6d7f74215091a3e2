description: >
  The reference study (README, "How close to the paper"): all 7 fines
  contents x 6 confining pressures from 20 to 1000 kPa (the paper's quoted
  20 and 200 kPa among them) with the study's physics and pack
  (presets/reference.yaml), sheared to 20 % at I = 1e-4, then the
  micro-analysis per fines content, the fitted criteria (Eqs. 9 and 10)
  and the report beside the published values. The tier that fits in about
  two hours on 2 cores: I = 1e-4 is where convergence-rate.yaml puts the
  100 kPa peak within about 0.01 of its slow limit; the cells are the
  smallest that convergence-size.yaml does not reject, larger where the
  coarse skeleton carries the load (few coarse grains make a small cell
  scatter): 15 d_max at f_c = 0 (Table 3's e0), 8 at 5 and 10 %, 6 from
  15 %. pipeline/reference-converged.yaml is the slower, better tier.
vars:
  specimens:
    - {f: 0.00, cell: 15}
    - {f: 0.05, cell: 8}
    - {f: 0.10, cell: 8}
    - {f: 0.15, cell: 6}
    - {f: 0.20, cell: 6}
    - {f: 0.25, cell: 6}
    - {f: 0.30, cell: 6}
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
    foreach: {specimen: "${specimens}", p: "${pressures}"}
    inputs: [consolidate]
    set:
      shear.confining_pressure_kpa: "${p}"
      shear.inertial_number: 1.0e-4
    resources: {cpus: 1, memory: "2G", time: "01:00:00"}
  micro:
    program: triax-micro
    sections: [micro]
    foreach: {specimen: "${specimens}"}
    inputs: [consolidate, shear]
  fit:
    program: triax-fit
    sections: [fit]
    inputs: [shear]
  report:
    program: triax-report
    sections: [report]
    inputs: [pack, consolidate, shear, micro, fit]
check:
  pack:
    void_ratio: {relative: 1.0e-3}
  consolidate:
    /consolidation/void_ratio: {relative: 1.0e-3}
  shear:
    peak_stress_ratio: {relative: 0.01}
  micro:
    /summary/skeleton_void_ratio: {relative: 1.0e-3}
  fit:
    /peaks/peak_stress_ratio: {relative: 0.01}
  report:
    /figures/series: {absolute: 0}
