greenpack_add_test(test_pipeline
  test_packing_file.cpp
  test_cli.cpp
  test_response_stage.cpp
  test_workflow.cpp
  test_parameters.cpp
  test_progress.cpp
  test_run.cpp
  test_random_run.cpp
  test_results_file.cpp
  test_figures.cpp
  test_figures_paper.cpp
  test_output_safety.cpp
  test_file_lock.cpp
  test_synthetic_fields.cpp
  test_rank_records.cpp
  test_profiles_csv.cpp
  test_serialisers.cpp
  test_fnv1a_hash.cpp
  LIBS greenpack_pipeline)
target_compile_definitions(test_pipeline PRIVATE GREENPACK_BINARY="$<TARGET_FILE:greenpack>"
                                                 GREENPACK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_pipeline greenpack)
