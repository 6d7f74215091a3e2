include(GoogleTest)

# One GoogleTest executable per library module:
#   triax_test(NAME LIBS lib... SOURCES file...)
function(triax_test name)
  cmake_parse_arguments(PARSE_ARGV 1 ARG "" "" "LIBS;SOURCES")
  if(NOT ARG_SOURCES OR ARG_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "triax_test(${name} LIBS ... SOURCES ...): unexpected '${ARG_UNPARSED_ARGUMENTS}'")
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE GTest::gtest_main ${ARG_LIBS})
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST)
endfunction()

# The direction of dependencies, read from the sources and from the link
# closure CMake writes (no library linked).
triax_test(structure_test SOURCES structure/include_layering_test.cpp structure/link_layering_test.cpp)
target_compile_definitions(structure_test PRIVATE TRIAX_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                                                  TRIAX_LINK_CLOSURE="${CMAKE_BINARY_DIR}/link_closure.txt")

triax_test(core_test LIBS triax_core SOURCES core/process_test.cpp)

triax_test(dem_test LIBS triax_dem SOURCES
  dem/contact_batch_test.cpp
  dem/contact_law_test.cpp
  dem/step_forces_test.cpp
  dem/collision_test.cpp
  dem/energy_test.cpp
  dem/neighbour_search_test.cpp
  dem/determinism_test.cpp
  dem/servo_test.cpp
  dem/measurements_test.cpp
  dem/share_plan_test.cpp
  dem/team_counting_sort_test.cpp
  dem/contact_list_test.cpp
  dem/space_order_test.cpp
  dem/touch_filter_test.cpp
  dem/input_validation_test.cpp
  dem/integration_test.cpp
)

# The analysis tests use the protocols to make packings.
triax_test(analysis_test LIBS triax_protocols SOURCES
  analysis/lattice_test.cpp
  analysis/rattlers_test.cpp
  analysis/subnetworks_test.cpp
)

triax_test(io_test LIBS triax_io SOURCES
  io/artifact_values_test.cpp
  io/config_test.cpp
  io/state_file_test.cpp
  io/text_file_test.cpp
  io/data_hash_test.cpp
)

triax_test(fit_test LIBS triax_fit Eigen3::Eigen SOURCES
  fit/covariance_test.cpp
  fit/criteria_test.cpp
  fit/degenerate_data_test.cpp
  fit/eq10_fit_test.cpp
  fit/eq9_fit_test.cpp
  fit/peaks_test.cpp
)

# The report tests run gnuplot (Debian: gnuplot-nox) and fail without it.
triax_test(report_test LIBS triax_report SOURCES
  report/convergence_test.cpp
  report/figure_test.cpp
  report/published_test.cpp
  report/report_tables_test.cpp
  report/study_figures_test.cpp
)

triax_test(protocols_test LIBS triax_protocols SOURCES
  protocols/checkpoint_refusal_test.cpp
  protocols/settings_error_test.cpp
)

triax_test(stage_test LIBS triax_stage SOURCES
  stages/consolidate_stage_test.cpp
  stages/micro_stage_test.cpp
  stages/fit_stage_test.cpp
  stages/pack_stage_test.cpp
  stages/bench_stage_test.cpp
  stages/pack_specimen_test.cpp
  stages/output_safety_test.cpp
  stages/settings_keys_test.cpp
  stages/checkpoint_file_test.cpp
  stages/progress_test.cpp
  stages/run_loop_test.cpp
  stages/shear_stage_test.cpp
  stages/stage_options_test.cpp
)

triax_test(pipeline_test LIBS triax_pipeline SOURCES
  pipeline/canonical_yaml_test.cpp
  pipeline/cli_test.cpp
  pipeline/config_overlay_test.cpp
  pipeline/executor_test.cpp
  pipeline/golden_test.cpp
  pipeline/interrupt_test.cpp
  pipeline/job_test.cpp
  pipeline/lock_file_test.cpp
  pipeline/plan_errors_test.cpp
  pipeline/plan_graph_test.cpp
  pipeline/plan_test.cpp
  pipeline/program_lookup_test.cpp
  pipeline/run_key_test.cpp
  pipeline/slurm_test.cpp
  pipeline/status_test.cpp
  pipeline/show_run_test.cpp
  pipeline/store_test.cpp
)

# The runner's tests run triax-fake-stage, a stand-in stage program that
# writes a small deterministic artifact in milliseconds.
add_executable(triax-fake-stage pipeline/fake_stage.cpp)
target_link_libraries(triax-fake-stage PRIVATE triax_stage)
add_dependencies(pipeline_test triax-fake-stage triax)
target_compile_definitions(pipeline_test PRIVATE TRIAX_FAKE_STAGE="$<TARGET_FILE:triax-fake-stage>"
                                                 TRIAX_RUNNER="$<TARGET_FILE:triax>"
                                                 TRIAX_ONE_NODE_CLUSTER="${CMAKE_CURRENT_SOURCE_DIR}/slurm/one_node_cluster.sh")

# The XDMF checker (io/xdmf_check.hpp) for every test that writes XDMF:
# parses the XML and checks each DataItem against its HDF5 dataset.
add_library(triax_xdmf_check STATIC io/xdmf_check.cpp)
target_include_directories(triax_xdmf_check PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(triax_xdmf_check PUBLIC triax_io)
target_sources(io_test PRIVATE io/xdmf_check_test.cpp)
target_link_libraries(io_test PRIVATE triax_xdmf_check)
target_link_libraries(stage_test PRIVATE triax_xdmf_check)

# The smoke pipeline end to end in a store under the build tree (README,
# "The pipeline"), then against golden/; its lock file is written into the
# checkout. The report tests read its artifacts. Label "smoke": minutes
# under the sanitizers, so that pass leaves these to the Release pass.
set(TRIAX_SMOKE_STORE ${CMAKE_BINARY_DIR}/smoke-store)
add_test(NAME SmokePipeline.Run
         COMMAND triax run ${CMAKE_SOURCE_DIR}/pipeline/smoke.yaml --store ${TRIAX_SMOKE_STORE} -j 2)
add_test(NAME SmokePipeline.Check COMMAND triax check ${CMAKE_SOURCE_DIR}/pipeline/smoke.yaml --store ${TRIAX_SMOKE_STORE})
set_tests_properties(SmokePipeline.Run PROPERTIES FIXTURES_SETUP smoke LABELS smoke
                     ENVIRONMENT_MODIFICATION "OMP_NUM_THREADS=unset:")
set_tests_properties(SmokePipeline.Check PROPERTIES FIXTURES_REQUIRED smoke LABELS smoke)
add_executable(report_smoke_test report/report_smoke_test.cpp)
target_link_libraries(report_smoke_test PRIVATE GTest::gtest_main triax_report triax_xdmf_check)
add_dependencies(report_smoke_test triax triax-pack triax-consolidate triax-shear triax-micro triax-fit triax-report)
target_compile_definitions(report_smoke_test PRIVATE TRIAX_SMOKE_STORE="${TRIAX_SMOKE_STORE}"
                                                     TRIAX_SMOKE_PIPELINE="${CMAKE_SOURCE_DIR}/pipeline/smoke.yaml"
                                                     TRIAX_REPORT_PROGRAM="$<TARGET_FILE:triax-report>")
gtest_discover_tests(report_smoke_test DISCOVERY_MODE PRE_TEST PROPERTIES FIXTURES_REQUIRED smoke LABELS smoke)

# The smoke pipeline through SLURM on a one-node cluster (issue 7), after
# the local run: every output hash equal, then `triax check`. Skipped (77)
# where the daemons cannot start (Debian: slurmctld slurmd slurm-client munge).
add_test(NAME SmokePipeline.ThroughSlurm
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm/smoke_through_slurm.sh $<TARGET_FILE:triax>
                 ${CMAKE_SOURCE_DIR}/pipeline/smoke.yaml ${TRIAX_SMOKE_STORE} ${CMAKE_BINARY_DIR}/smoke-slurm-store)
set_tests_properties(SmokePipeline.ThroughSlurm PROPERTIES FIXTURES_REQUIRED smoke LABELS "smoke;slurm"
                     SKIP_RETURN_CODE 77 ENVIRONMENT_MODIFICATION "OMP_NUM_THREADS=unset:")
