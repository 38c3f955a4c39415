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
#   minimise    FIRE 2.0, L-BFGS, conjugate gradients, the Newton finish
#   generation  lattices, defects, the packing protocols
#   response    the source, the linear and nonlinear response
#
# A layer's public headers are its HEADERS file set (based at the staging folder), so that
#  - each header is compiled on its own against the layer's usage requirements alone
#    (VERIFY_INTERFACE_HEADER_SETS: the target greenpack_<layer>_verify_interface_header_sets,
#    run by the ctest kernels.headers_self_contained), which catches a header that leans on
#    an include of its includer or on a layer it does not link;
#  - `cmake --install` puts it at <prefix>/include/kernels/<layer>/, and the exported target
#    greenpack::<layer> (cmake/greenpackConfig.cmake.in) finds it there.
set(GREENPACK_KERNEL_HEADERS ${PROJECT_BINARY_DIR}/kernel-headers)

function(greenpack_kernel_layer layer)
  cmake_parse_arguments(ARG "" "" "SOURCES;LINKS" ${ARGN})
  set(stage ${GREENPACK_KERNEL_HEADERS}/${layer})
  file(MAKE_DIRECTORY ${stage}/kernels)
  file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/${layer} ${stage}/kernels/${layer} SYMBOLIC)
  file(GLOB headers CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/${layer} ${layer}/*.hpp)
  list(TRANSFORM headers PREPEND ${stage}/kernels/${layer}/)
  add_library(greenpack_${layer} STATIC ${ARG_SOURCES})
  add_library(greenpack::${layer} ALIAS greenpack_${layer})
  target_sources(greenpack_${layer} PUBLIC FILE_SET HEADERS BASE_DIRS ${stage} FILES ${headers})
  target_link_libraries(greenpack_${layer} PUBLIC ${ARG_LINKS})
  set_target_properties(greenpack_${layer} PROPERTIES EXPORT_NAME ${layer} VERIFY_INTERFACE_HEADER_SETS ON)
  install(TARGETS greenpack_${layer} EXPORT greenpack-targets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          FILE_SET HEADERS DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endfunction()

greenpack_kernel_layer(core
  SOURCES core/packing.cpp core/heap_reuse.cpp
  LINKS TBB::tbb Eigen3::Eigen)
# The kernels' bits rest on a * b + c never being contracted into an FMA (kernels/core/lanes.hpp):
# an interface option of the lowest layer, so every target that uses the kernels (the other
# layers, the pipeline, the tests, an installed package's users) compiles with it, and so do
# the inline and template kernels it instantiates.
target_compile_options(greenpack_core PUBLIC -ffp-contract=off $<BUILD_INTERFACE:${GREENPACK_ARCH_OPTIONS}>)
target_compile_features(greenpack_core PUBLIC cxx_std_20)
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
  SOURCES minimise/conjugate_gradient.cpp minimise/newton_polish.cpp minimise/lbfgs.cpp minimise/fire.cpp
  LINKS greenpack_interaction)
greenpack_kernel_layer(generation
  SOURCES generation/lattice.cpp generation/generation.cpp generation/random_packing.cpp
  LINKS greenpack_minimise)
greenpack_kernel_layer(response
  SOURCES response/response_state.cpp response/source.cpp response/perturbation.cpp response/linear_response.cpp
  LINKS greenpack_minimise greenpack_stress)

# All layers at once, for the pipeline, the tests, the benchmarks and installed users
# (greenpack::kernels).
add_library(greenpack_kernels INTERFACE)
add_library(greenpack::kernels ALIAS greenpack_kernels)
target_link_libraries(greenpack_kernels INTERFACE greenpack_generation greenpack_response)
set_target_properties(greenpack_kernels PROPERTIES EXPORT_NAME kernels)
install(TARGETS greenpack_kernels EXPORT greenpack-targets)
