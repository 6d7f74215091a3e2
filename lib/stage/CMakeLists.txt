# lib/stage: what each stage executable does, behind its thin main: read the
# config, run the protocol with progress and checkpoints, write the artifact;
# and the runtime they share (program, run_loop, checkpoint_file, progress,
# stop_signal, stage_run).
add_library(triax_stage
  bench_stage.cpp
  consolidate_stage.cpp
  micro_stage.cpp
  fit_stage.cpp
  pack_stage.cpp
  report_stage.cpp
  shear_stage.cpp
  checkpointed_run.cpp
  stage_options.cpp
  checkpoint_file.cpp
  program.cpp
  progress.cpp
  run_loop.cpp
  stage_run.cpp
  stop_signal.cpp
)
target_include_directories(triax_stage PUBLIC ${CMAKE_SOURCE_DIR}/lib)
target_link_libraries(triax_stage PUBLIC triax_core triax_io triax_protocols triax_analysis triax_fit triax_report OpenMP::OpenMP_CXX)
# The version every artifact's provenance carries (stage_run.cpp only).
target_compile_definitions(triax_stage PRIVATE TRIAX_VERSION="${TRIAX_GIT_DESCRIBE}")
