greenpack_add_test(test_kernels
  test_box.cpp
  test_lattice.cpp
  test_neighbour_list.cpp
  test_forces.cpp
  test_fire.cpp
  test_solver_stops.cpp
  test_newton_polish.cpp
  test_contact_law.cpp
  test_contacts.cpp
  test_stress_maps.cpp
  test_profiles.cpp
  test_plane_sum_rule.cpp
  test_response.cpp
  test_sources.cpp
  test_hessian.cpp
  test_generation.cpp
  LIBS greenpack_kernels)
