# lib/report: what triax-report draws and writes: the study's artifacts read
# (study_inputs), the paper's numbers (published, from data/), figures as
# plain values (figure, study_figures) and their gnuplot scripts and
# pictures (gnuplot), the comparison tables, the page and report.h5.
#
# data/ is compiled in (published.hpp): CMake reads the files into a
# generated source, and reconfigures when one of them changes.
set(TRIAX_DATA_DIR ${CMAKE_SOURCE_DIR}/data)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
  ${TRIAX_DATA_DIR}/table3_specimens.csv
  ${TRIAX_DATA_DIR}/eq10_published_fit.yaml
  ${TRIAX_DATA_DIR}/published_quotes.csv)
file(READ ${TRIAX_DATA_DIR}/table3_specimens.csv TRIAX_TABLE3_CSV)
file(READ ${TRIAX_DATA_DIR}/eq10_published_fit.yaml TRIAX_EQ10_YAML)
file(READ ${TRIAX_DATA_DIR}/published_quotes.csv TRIAX_QUOTES_CSV)
# A committed result compiled in: VARIABLE gets the file's text, or HEADER
# alone while the file is not there yet; CMake reconfigures when it changes.
function(triax_read_golden VARIABLE FILE HEADER)
  if(EXISTS ${FILE})
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${FILE})
    file(READ ${FILE} text)
  else()
    set(text "${HEADER}")
  endif()
  set(${VARIABLE} "${text}" PARENT_SCOPE)
endfunction()
# Table 3 packed by triax at its counts (pipeline/table3.sh), shown beside
# the paper's e0.
triax_read_golden(TRIAX_TABLE3_MEASURED_CSV ${CMAKE_SOURCE_DIR}/golden/table3.csv
  "fines_content,coarse_count,fine_count,cell_over_d_max,void_ratio,void_ratio_paper,steps,seed,size_spread\n")
# The reference study's peaks (its report's peaks.csv, committed with it):
# a study report sets its own beside them.
triax_read_golden(TRIAX_REFERENCE_PEAKS_CSV ${CMAKE_SOURCE_DIR}/golden/reference/peaks.csv
  "fines_content,confining_pressure_kpa,peak_stress_ratio,peak_axial_strain\n")
configure_file(published_data.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/published_data.cpp @ONLY)

add_library(triax_report STATIC
  figure.cpp
  gnuplot.cpp
  published.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/published_data.cpp
  convergence.cpp
  report_artifact.cpp
  report_page.cpp
  report_tables.cpp
  study_figures.cpp
  study_inputs.cpp
  subnetwork_shares.cpp
)
target_include_directories(triax_report PUBLIC ${CMAKE_SOURCE_DIR}/lib)
# fit for the criteria's formulas (the fitted curves), io for the artifacts.
target_link_libraries(triax_report PUBLIC triax_core triax_io_files triax_fit yaml-cpp)
