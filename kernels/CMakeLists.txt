# greenpack_kernels: the physics, with no I/O. Everything here is deterministic and
# multithreaded through kernels/parallel.hpp.
add_library(greenpack_kernels STATIC
  packing.cpp
  lattice.cpp
  neighbour_list.cpp
  forces.cpp
  fire.cpp
  newton_polish.cpp
  contacts.cpp
  stress_maps.cpp
  profiles.cpp
  hessian.cpp
  conjugate_gradient.cpp
  stress.cpp
  perturbation.cpp
  linear_response.cpp
  response_state.cpp
  generation.cpp
  heap_reuse.cpp
)
target_include_directories(greenpack_kernels PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(greenpack_kernels PUBLIC TBB::tbb Eigen3::Eigen)
