# greenpack_render: headless figures. Depends on no other greenpack target; its inputs are
# plain structs. 2D: PLplot through its extcairo device on cairo's PNG, PDF and SVG surfaces.
# 3D: instanced spheres on Mesa's llvmpipe through OSMesa and/or EGL (surfaceless).
find_package(PkgConfig REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
pkg_check_modules(LIBPNG REQUIRED IMPORTED_TARGET libpng)
pkg_check_modules(PLPLOT REQUIRED IMPORTED_TARGET GLOBAL plplot)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo cairo-pdf cairo-svg)

# GL backends: the default one is required; the other is built too wherever its library is
# installed, so the backend test can compare the two (docs/rendering.md).
set(GREENPACK_GL_BACKEND "osmesa" CACHE STRING "Default GL backend of the renderer: osmesa or egl")
set_property(CACHE GREENPACK_GL_BACKEND PROPERTY STRINGS osmesa egl)
if(NOT GREENPACK_GL_BACKEND MATCHES "^(osmesa|egl)$")
  message(FATAL_ERROR "GREENPACK_GL_BACKEND must be osmesa or egl, not '${GREENPACK_GL_BACKEND}'")
endif()
if(GREENPACK_GL_BACKEND STREQUAL "osmesa")
  pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
  pkg_check_modules(EGL IMPORTED_TARGET egl)
else()
  pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
  pkg_check_modules(OSMESA IMPORTED_TARGET osmesa)
endif()
message(STATUS "greenpack: GL backends osmesa=${OSMESA_FOUND} egl=${EGL_FOUND}, default ${GREENPACK_GL_BACKEND}")

add_library(greenpack_render STATIC
  atomic_file.cpp
  axes.cpp
  camera.cpp
  colour_maps.cpp
  culling.cpp
  gl_functions.cpp
  gl_program.cpp
  icosphere.cpp
  image.cpp
  line_plot.cpp
  map_plot.cpp
  markers.cpp
  offscreen_context.cpp
  page.cpp
  png_reader.cpp
  png_writer.cpp
  schematic.cpp
  sphere_scene.cpp
  table.cpp
  text_metrics.cpp
)
# Users include "render/<file>.hpp" from the repository root (PROJECT_SOURCE_DIR in the
# repo build; spelled relative to this file so a standalone build works too).
target_include_directories(greenpack_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_compile_features(greenpack_render PUBLIC cxx_std_20)
# As the kernels' interface options (kernels/CMakeLists.txt): no FMA contraction, so the
# renderer's pixels do not depend on the instruction set, and this build's ISA level.
target_compile_options(greenpack_render PUBLIC -ffp-contract=off ${GREENPACK_ARCH_OPTIONS})
target_link_libraries(greenpack_render
  PUBLIC Eigen3::Eigen PkgConfig::CAIRO
  PRIVATE PkgConfig::LIBPNG PkgConfig::PLPLOT)
target_compile_definitions(greenpack_render PRIVATE
  GREENPACK_DEFAULT_GL_BACKEND="${GREENPACK_GL_BACKEND}"
  GREENPACK_HAVE_OSMESA=$<BOOL:${OSMESA_FOUND}>
  GREENPACK_HAVE_EGL=$<BOOL:${EGL_FOUND}>)
# GL itself is reached through each backend's GetProcAddress (gl_functions.hpp), so only the
# backends' own entry points are linked: libOSMesa, libEGL.
if(OSMESA_FOUND)
  target_sources(greenpack_render PRIVATE osmesa_context.cpp)
  target_link_libraries(greenpack_render PRIVATE PkgConfig::OSMESA)
endif()
if(EGL_FOUND)
  target_sources(greenpack_render PRIVATE egl_context.cpp)
  target_link_libraries(greenpack_render PRIVATE PkgConfig::EGL)
endif()

if(GREENPACK_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_executable(greenpack_bench_render bench/bench_render.cpp)
  target_link_libraries(greenpack_bench_render PRIVATE greenpack_render benchmark::benchmark)
endif()
