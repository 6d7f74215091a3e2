# study: the paper's protocol (PHYSICS.md) for one fines content, f_c = 5 %,
# with Table 3's particle counts, the ten confining pressures, Table 4's
# strain rates and no density scaling.
#
# Other fines contents: set specimen.coarse_count and specimen.fine_count
# from Table 3 (data/table3_specimens.csv), the exact counts; the fines
# content follows from them (4.99 % here). Table 3's counts are 15 to 41
# fines below round(f / (1 - f) N_coarse R^3) of the nominal f, so giving
# the nominal specimen.fines_content as well is refused.
#   coarse_count  fine_count   fines content of the counts
#   14169             0        0
#    3775         12699        4.99 %
#    3959         28122        9.99 %
#    3378         38111       14.99 %
#    1839         29408       19.99 %
#    1466         31260       24.99 %
#    1173         32159       29.99 %
#
# One file configures all stages; each reads its own sections (specimen and
# pack: triax-pack; consolidate: triax-consolidate; shear: triax-shear;
# material and numerics: all of them) and refuses unknown keys there.
#
# Cost on 2 cores at f_c = 5 % (16491 particles, dt = 2.78e-8 s), at
# 2e7 particle-steps/s (the engine's ~1e7 per core; measured 2.4e7 on one
# thread for the demo preset's 1311 particles at this f_c, 0.8-1e7 with 2
# threads on the loaded shared machine: take up to twice the times below):
#   shear to 20 %: 7.2e6 steps at 1 1/s = 1.2e11 particle-steps ~ 1.7 h per
#   test at 100-1000 kPa; 50 kPa (0.5 1/s) ~ 3.3 h, 20 kPa (0.25) ~ 6.6 h,
#   10 kPa (0.08) ~ 21 h; the ten pressures ~ 42 h. Other fines contents
#   have up to 41489 particles (f_c = 15 %) and denser contact networks:
#   up to 2.5x that, or more. Pack and consolidate add hours, not days.
specimen:
  coarse_diameter_mm: 0.216
  size_ratio: 4
  coarse_count: 3775
  fine_count: 12699
  size_spread: 0     # the paper gives the coarse mean diameter only (README, "How close to the paper")
  seed: 1
pack:
  pressure_kpa: 10
  friction: 0
  # The paper ends the pack at an unbalanced ratio of 1e-4. At its sizes
  # the final stage holds e to 2e-5 for millions of steps while the ratio
  # wanders at 2e-4 - 1.5e-3 (16,474 particles: not there after 2.1M steps
  # at 10 kPa), so a stage also ends once e has stayed within 1e-4 for
  # 100,000 steps with the ratio below 1e-3 (README, "The final stage's
  # plateau"); e0 then differs from the strict rule's by < 1e-4 where both
  # were measured. 0 restores the paper's rule alone.
  settle_window_steps: 100000
  settle_void_ratio_change: 1.0e-4
consolidate:
  pressures_kpa: [10, 20, 50, 100, 200, 300, 400, 600, 800, 1000]
shear:
  confining_pressure_kpa: 100   # the pipeline sets one per consolidated state
  # Table 4: 0.08, 0.25, 0.5 and 1 1/s at 10, 20, 50 and >= 100 kPa
  # (I = 0.56e-5 .. 2.2e-5); the rate follows the confining pressure.
  strain_rate_schedule_kpa: [10, 20, 50, 100]
  strain_rate_schedule_per_s: [0.08, 0.25, 0.5, 1.0]
  final_axial_strain: 0.20
  state_strains: [0.01, 0.05, 0.1, 0.2]
material:
  density_kg_m3: 2530
  stiffness_mpa: 400
  wall_stiffness_n_m: 1.0e+7
  friction: 0.5
  damping: 0.7
numerics:
  timestep_safety: 0.2
  density_scale: 1
