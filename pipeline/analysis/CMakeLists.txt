# The analysis library: peak shapes, scaling fits with their significance, convection-wave,
# Boussinesq and centre-of-dilatation comparisons, the continuum field of a source's force dipole
# and a response's deviation from it, ensemble statistics and the bootstrap, and the
# coordination table. Pure computation on sampled profiles, no I/O.
add_library(greenpack_analysis STATIC
  profile.cpp
  least_squares.cpp
  student_t.cpp
  peaks.cpp
  fits.cpp
  convection_wave.cpp
  convection_wave_fit.cpp
  amplitude_fit.cpp
  boussinesq.cpp
  dilatation_centre.cpp
  ensemble.cpp
  bootstrap.cpp
  coordination_table.cpp
  realisation_scatter.cpp
  displacement_fluctuation.cpp
  displacement_coarse_graining.cpp
  dipole_continuum.cpp
  continuum_deviation.cpp
  jamming_scaling.cpp)
# Users include "analysis/<name>.hpp", so the include root is pipeline/. The bootstrap draws
# with the kernels' seeded generator and runs through their deterministic parallel loops.
target_include_directories(greenpack_analysis PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(greenpack_analysis PUBLIC Eigen3::Eigen greenpack_core)
