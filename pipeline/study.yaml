description: >
  The paper's full study: 7 fines contents with Table 3's particle counts x
  the 10 confining pressures of PHYSICS.md, Table 4's strain rates, no
  density scaling; 70 drained triaxial tests, their micro-analysis and the
  fitted criteria. Days to weeks on a workstation (presets/study.yaml has
  the cost per test): run it on a cluster, or pick targets, e.g.
  `triax run pipeline/study.yaml 'shear[f=0.20,coarse=1839,fine=29408,p=100]'`.
vars:
  # Table 3 (data/table3_specimens.csv): the exact counts per fines content
  # (f names the run; the counts make the specimen).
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
