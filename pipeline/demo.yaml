description: >
  The README's main job: a reduced study. All 7 fines contents of the
  paper x 5 confining pressures from 10 to 1000 kPa on demo-size specimens
  (50 coarse spheres and their fines, R = 4), sheared at inertial numbers
  I <= 1e-3 (up to 10x the quasi-static bound of 1e-4 the paper keeps, the
  price of minutes instead of days), then the micro-analysis per fines
  content and the fitted criteria (Eqs. 9 and 10). Cells of 3.7 to 4.5
  coarse diameters are far below the study's 8: expect the trends, not the
  study's numbers.
vars:
  fines: [0.0, 0.05, 0.10, 0.15, 0.20, 0.25, 0.30]
  pressures: [10, 50, 100, 300, 1000]
config: presets/demo.yaml
stages:
  pack:
    program: triax-pack
    sections: [specimen, pack, material, numerics]
    foreach: {f: "${fines}"}
    set:
      specimen.fines_content: "${f}"
      specimen.coarse_count: 50
      # The frictionless pack is the slowest stage at high f_c (most fines
      # rattle and keep the unbalanced ratio up): 1e-3 instead of 1e-4.
      pack.unbalanced_ratio_limit: 1.0e-3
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
      # I = rate d / sqrt(p / rho) <= 1e-3, rho = 2530 kg/m^3, d the mean
      # diameter of the fractions present: 0.216 mm at f_c = 0 (I = 9.8e-4
      # at every pressure), 0.135 mm with fines (I = 6.1e-4). The number of
      # steps per test does not depend on density scaling (about 7.8e5 at
      # 10 kPa, 8e4 at 1000 kPa with fines).
      shear.strain_rate_schedule_kpa: [10, 50, 100, 300, 1000]
      shear.strain_rate_schedule_per_s: [9, 20, 28.5, 50, 91]
      shear.max_inertial_number: 1.0e-3
      shear.state_strains: [0.05, 0.2]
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
      fit.undetermined: skip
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
    peak_stress_ratio: {relative: 0.03}
  micro:
    /summary/skeleton_void_ratio: {relative: 1.0e-3}
  fit:
    /peaks/peak_stress_ratio: {relative: 0.03}
  report:
    /figures/series: {absolute: 0}
