# reference: the study's physics and protocol (PHYSICS.md, as the study
# preset) on cells sized in coarse diameters, sheared at a fixed inertial
# number: the base of the convergence pipelines (convergence-rate.yaml,
# convergence-size.yaml) and of the reference study (reference.yaml), which
# set the fines content, the cell, the pressures and I.
#
# One file configures all stages; each reads its own sections (specimen and
# pack: triax-pack; consolidate: triax-consolidate; shear: triax-shear;
# material and numerics: all of them) and refuses unknown keys there.
specimen:
  fines_content: 0.0
  coarse_diameter_mm: 0.216
  size_ratio: 4
  size_spread: 0     # the paper gives the coarse mean diameter only
  cell_over_d_max: 8 # the study's Table 3 cells are 11 to 23 d_max
  seed: 1
pack:
  pressure_kpa: 10
  friction: 0
  # Table 3's rule (study preset): a stage also ends once e has stayed
  # within 1e-4 for 100,000 steps with the unbalanced ratio below 1e-3.
  settle_window_steps: 100000
  settle_void_ratio_change: 1.0e-4
consolidate:
  pressures_kpa: [10, 100]
shear:
  confining_pressure_kpa: 100   # the pipeline sets one per consolidated state
  # I = rate d / sqrt(p_c / rho), d Eq. 4's: the rate follows the pressure
  # and the specimen. The study's Table 4 rates give I = 0.56e-5 .. 2.2e-5;
  # the convergence pipelines measure what a larger I costs.
  inertial_number: 1.0e-3
  max_inertial_number: 1.0e-3   # warn only above the fastest rate studied
  final_axial_strain: 0.20
  state_strains: [0.05, 0.2]
material:
  density_kg_m3: 2530
  stiffness_mpa: 400
  wall_stiffness_n_m: 1.0e+7
  friction: 0.5
  damping: 0.7
numerics:
  timestep_safety: 0.2
  density_scale: 1
