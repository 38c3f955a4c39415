greenpack_add_test(test_analysis
  test_profile.cpp
  test_peaks.cpp
  test_fits.cpp
  test_student_t.cpp
  test_bootstrap.cpp
  test_convection_wave.cpp
  test_convection_wave_fit.cpp
  test_boussinesq.cpp
  test_ensemble.cpp
  test_coordination_table.cpp
  test_realisation_scatter.cpp
  test_displacement_fluctuation.cpp
  test_dipole_continuum.cpp
  test_continuum_deviation.cpp
  test_jamming_scaling.cpp
  LIBS greenpack_analysis)
