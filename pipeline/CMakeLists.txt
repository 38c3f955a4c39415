# greenpack_pipeline: stages, file I/O and the command line on top of the kernels.
add_subdirectory(analysis)

add_library(greenpack_pipeline STATIC
  stages/packing_stages.cpp
  stages/response_stage.cpp
  io/hdf5_file.cpp
  io/packing_file.cpp
  io/response_file.cpp
  io/results_file.cpp
  io/parameter_record.cpp
  figures/figures.cpp
  figures/figure_common.cpp
  figures/figure_schematic.cpp
  figures/figure_maps.cpp
  figures/figure_profiles.cpp
  figures/figure_fits.cpp
  figures/figure_table.cpp
  cli/render_command.cpp
  cli/common_options.cpp
  cli/parameter_flags.cpp
  cli/report.cpp
  cli/packing_command.cpp
  cli/respond_command.cpp
  cli/run_command.cpp
  cli/inspect_command.cpp
  workflow/accuracy.cpp
  workflow/derived_sizes.cpp
  workflow/names.cpp
  workflow/parameters.cpp
  workflow/tolerances.cpp
  workflow/workflow.cpp
  run/cache_dir.cpp
  run/stage_keys.cpp
  run/progress.cpp
  run/ensemble.cpp
  run/run_workflow.cpp
  run/run_outputs.cpp
)
target_include_directories(greenpack_pipeline PUBLIC
  ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/generated)
target_include_directories(greenpack_pipeline SYSTEM PUBLIC ${HDF5_INCLUDE_DIRS})
target_link_libraries(greenpack_pipeline PUBLIC greenpack_kernels greenpack_analysis
  ${HDF5_CXX_LIBRARIES} ${HDF5_LIBRARIES} CLI11::CLI11 nlohmann_json::nlohmann_json tomlplusplus::tomlplusplus greenpack_render)

add_executable(greenpack cli/main.cpp)
target_link_libraries(greenpack PRIVATE greenpack_pipeline)
set_target_properties(greenpack PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
