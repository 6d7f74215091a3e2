# lib/stage: what each stage executable does, behind its thin main: read the
# config, run the protocol with progress and checkpoints, write the artifact.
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
)
target_include_directories(triax_stage PUBLIC ${CMAKE_SOURCE_DIR}/lib)
target_link_libraries(triax_stage PUBLIC triax_core triax_io triax_protocols triax_analysis triax_fit triax_report)
