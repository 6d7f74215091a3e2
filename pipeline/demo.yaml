description: >
  The README's main job: a reduced study worth reading. Three fines
  contents (0, 10 and 20 %) x three confining pressures (20, 200 and
  1000 kPa: the paper's quoted 20 and 200 among them) with the study's
  physics and pack (presets/reference.yaml) on the cells the size
  convergence accepts (11 d_max at f_c = 0, whose coarse skeleton needs
  grains; 6 d_max with fines), sheared to 20 % at I = 3e-4, then the
  micro-analysis per fines content, the fitted criteria and the report,
  which sets every peak beside the reference study's
  (pipeline/reference.yaml: I = 1e-4, larger cells at 0-10 %). About
  5 minutes on 2 cores. What the cheaper rate and cells cost was measured
  (README, "How close to the paper"): I = 3e-4 raises the 100 kPa peak by
  about 0.02 and more at low pressure, and a 6 d_max cell scatters by
  about 0.04 from seed to seed.
vars:
  specimens:
    - {f: 0.00, cell: 11}
    - {f: 0.10, cell: 6}
    - {f: 0.20, cell: 6}
  pressures: [20, 200, 1000]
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
      shear.inertial_number: 3.0e-4
  micro:
    program: triax-micro
    sections: [micro]
    foreach: {specimen: "${specimens}"}
    inputs: [consolidate, shear]
  fit:
    program: triax-fit
    sections: [fit]
    inputs: [shear]
    set:
      # Three pressures per fines content leave Eq. 9 no degree of freedom.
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
