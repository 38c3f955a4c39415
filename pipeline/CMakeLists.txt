# greenpack_pipeline: stages, file I/O and the command line on top of the kernels.
add_subdirectory(analysis)

add_library(greenpack_pipeline STATIC
  stages/packing_stages.cpp
  stages/response_stage.cpp
  stages/fit_stage.cpp
  stages/ensemble_stage.cpp
  io/atomic_file.cpp
  io/bounded_read.cpp
  io/export_extxyz.cpp
  io/export_lammps_dump.cpp
  io/export_xdmf.cpp
  io/file_lock.cpp
  io/hdf5_file.cpp
  io/import_extxyz.cpp
  io/import_lammps_data.cpp
  io/import_packing.cpp
  io/import_workflow_packing.cpp
  io/output_path.cpp
  io/packing_checks.cpp
  io/packing_file.cpp
  io/parameter_record.cpp
  io/particle_export.cpp
  io/particle_import.cpp
  io/response_file.cpp
  io/results_file.cpp
  io/serialisers.cpp
  io/stale_temporaries.cpp
  figures/figures.cpp
  figures/figure_common.cpp
  figures/figure_feature_errors.cpp
  figures/figure_fits.cpp
  figures/figure_manifest.cpp
  figures/figure_map_pages.cpp
  figures/figure_maps.cpp
  figures/figure_models.cpp
  figures/figure_particles.cpp
  figures/figure_profiles.cpp
  figures/figure_schematic.cpp
  figures/figure_table.cpp
  cli/render_command.cpp
  cli/common_options.cpp
  cli/parameter_flags.cpp
  cli/report.cpp
  cli/packing_command.cpp
  cli/respond_command.cpp
  cli/run_command.cpp
  cli/inspect_command.cpp
  cli/export_command.cpp
  workflow/accuracy.cpp
  workflow/derived_sizes.cpp
  workflow/names.cpp
  workflow/packing_protocol.cpp
  workflow/parameters.cpp
  workflow/tolerances.cpp
  workflow/workflow.cpp
  run/cache_dir.cpp
  run/stage_keys.cpp
  run/stage_cache.cpp
  run/interrupt.cpp
  run/progress.cpp
  run/outcome.cpp
  run/realisation_stages.cpp
  run/run_workflow.cpp
  run/run_outputs.cpp
  results/analysis_settings.cpp
  results/profiles_csv.cpp
  results/results_json.cpp
  run/rank_records.cpp
)
# The MPI job (run/ranks.hpp): one implementation or the other, chosen here.
if(GREENPACK_WITH_MPI)
  target_sources(greenpack_pipeline PRIVATE run/ranks_mpi.cpp)
  target_link_libraries(greenpack_pipeline PRIVATE MPI::MPI_C)
else()
  target_sources(greenpack_pipeline PRIVATE run/ranks_single.cpp)
endif()
target_include_directories(greenpack_pipeline PUBLIC
  ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/generated)
target_include_directories(greenpack_pipeline SYSTEM PUBLIC ${HDF5_INCLUDE_DIRS})
target_link_libraries(greenpack_pipeline PUBLIC greenpack_kernels greenpack_analysis
  ${HDF5_CXX_LIBRARIES} ${HDF5_LIBRARIES} CLI11::CLI11 nlohmann_json::nlohmann_json tomlplusplus::tomlplusplus greenpack_render)

add_executable(greenpack cli/main.cpp)
target_link_libraries(greenpack PRIVATE greenpack_pipeline)
set_target_properties(greenpack PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
