# lib/pipeline: the pipeline file expanded into a plan of runs, and the
# runner's store, lock file and executor. Knows nothing of physics: it runs
# programs and hashes files (io only, for InputError, hashes and config).
add_library(triax_pipeline
  canonical_yaml.cpp
  commands.cpp
  config_diff.cpp
  config_overlay.cpp
  executor.cpp
  golden.cpp
  golden_file.cpp
  job.cpp
  launcher.cpp
  lock_file.cpp
  pipeline_file.cpp
  plan.cpp
  plan_dot.cpp
  plan_expansion.cpp
  program_lookup.cpp
  show_run.cpp
  run_key.cpp
  runs_file.cpp
  scalar_number.cpp
  slurm_client.cpp
  slurm_submit.cpp
  stage_order.cpp
  status.cpp
  store.cpp
  store_lock.cpp
  substitution.cpp
  yaml_source.cpp
)
target_include_directories(triax_pipeline PUBLIC ${CMAKE_SOURCE_DIR}/lib)
target_link_libraries(triax_pipeline PUBLIC triax_core triax_io_files yaml-cpp)
