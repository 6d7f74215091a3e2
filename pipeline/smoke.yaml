description: >
  Every stage end to end on tiny specimens (2 fines contents x 4 pressures:
  Eq. 9 needs 4 per fines content), for tests and CI, about a minute on 2
  cores. It exercises the code paths, not the physics: cells of ~4 coarse
  diameters, I ~ 1e-3 (presets/smoke.yaml).
vars:
  fines: [0.0, 0.1]
  pressures: [50, 100, 200, 400]
config: presets/smoke.yaml
stages:
  pack:
    program: triax-pack
    sections: [specimen, pack, material, numerics]
    foreach: {f: "${fines}"}
    set:
      specimen.fines_content: "${f}"
      specimen.coarse_count: 60     # f = 0.1: 60 coarse + 427 fines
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
    foreach: {f: "${fines}", p: "${pressures}"}
    inputs: [consolidate]
    set:
      shear.confining_pressure_kpa: "${p}"
  micro:
    program: triax-micro
    sections: [micro]
    foreach: {f: "${fines}"}
    inputs: [consolidate, shear]
  fit:
    program: triax-fit
    sections: [fit]
    inputs: [shear]
    set:
      fit.undetermined: skip   # noise-like smoke peaks: say what cannot be fitted, do not fail
  report:
    program: triax-report
    sections: [report]
    inputs: [pack, consolidate, shear, micro, fit]
check:
  pack:
    void_ratio: {relative: 1.0e-9}
  consolidate:
    /consolidation/void_ratio: {relative: 1.0e-9}
  shear:
    peak_stress_ratio: {relative: 1.0e-9}
    peak_axial_strain: {absolute: 1.0e-12}
  micro:
    /summary/skeleton_void_ratio: {relative: 1.0e-9}
  fit:
    /peaks/peak_stress_ratio: {relative: 1.0e-9}
  report:
    /peaks/peak_stress_ratio: {relative: 1.0e-9}
    /compared/run: {relative: 1.0e-9}
    /figures/series: {absolute: 0}
