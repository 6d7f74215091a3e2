# lib/report: what triax-report draws and writes: figures as plain values
# (figure.hpp) and their gnuplot scripts and pictures (gnuplot.hpp).
add_library(triax_report STATIC
  figure.cpp
  gnuplot.cpp
)
target_include_directories(triax_report PUBLIC ${CMAKE_SOURCE_DIR}/lib)
# triax_io for write_text_atomically (gnuplot.cpp only).
target_link_libraries(triax_report PRIVATE triax_io)
