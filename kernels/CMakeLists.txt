# The physics, with no I/O, in layers. Everything here is deterministic and multithreaded
# through kernels/core/parallel.hpp.
#
# Each layer is its own static library, greenpack_<layer>, and sees only its own headers and
# those of the layers it links: its include directory is a staging folder holding one link,
# kernels/<layer> -> this folder's <layer>/, so `#include "kernels/<layer>/x.hpp"` resolves for
# a layer's dependants and fails to compile anywhere below it. The repository root is on no
# kernel layer's include path. Order, lowest first:
#   core        vectors, the periodic box, SIMD lanes, the parallel loops, the Packing
#   neighbours  the Verlet list
#   interaction the contact law, forces, contact network, Hessian
#   stress      per-particle stress, face maps, profiles
#   minimise    FIRE 2.0, conjugate gradients, the Newton finish
#   generation  lattices, defects, the packing protocols
#   response    the source, the linear and nonlinear response
set(GREENPACK_KERNEL_HEADERS ${PROJECT_BINARY_DIR}/kernel-headers)

function(greenpack_kernel_layer layer)
  cmake_parse_arguments(ARG "" "" "SOURCES;LINKS" ${ARGN})
  set(stage ${GREENPACK_KERNEL_HEADERS}/${layer})
  file(MAKE_DIRECTORY ${stage}/kernels)
  file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/${layer} ${stage}/kernels/${layer} SYMBOLIC)
  add_library(greenpack_${layer} STATIC ${ARG_SOURCES})
  target_include_directories(greenpack_${layer} PUBLIC ${stage})
  target_link_libraries(greenpack_${layer} PUBLIC ${ARG_LINKS})
endfunction()

greenpack_kernel_layer(core
  SOURCES core/packing.cpp core/heap_reuse.cpp
  LINKS TBB::tbb Eigen3::Eigen)
greenpack_kernel_layer(neighbours
  SOURCES neighbours/neighbour_list.cpp
  LINKS greenpack_core)
greenpack_kernel_layer(interaction
  SOURCES interaction/contact_law.cpp interaction/forces.cpp interaction/contacts.cpp interaction/hessian.cpp
  LINKS greenpack_neighbours)
greenpack_kernel_layer(stress
  SOURCES stress/stress.cpp stress/stress_maps.cpp stress/profiles.cpp stress/plane_sum_rule.cpp
  LINKS greenpack_interaction)
greenpack_kernel_layer(minimise
  SOURCES minimise/conjugate_gradient.cpp minimise/newton_polish.cpp minimise/fire.cpp
  LINKS greenpack_interaction)
greenpack_kernel_layer(generation
  SOURCES generation/lattice.cpp generation/generation.cpp
  LINKS greenpack_minimise)
greenpack_kernel_layer(response
  SOURCES response/response_state.cpp response/source.cpp response/perturbation.cpp response/linear_response.cpp
  LINKS greenpack_minimise greenpack_stress)

# All layers at once, for the pipeline, the tests and the benchmarks.
add_library(greenpack_kernels INTERFACE)
target_link_libraries(greenpack_kernels INTERFACE greenpack_generation greenpack_response)
