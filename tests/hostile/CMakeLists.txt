# Hostile cases: each tests/hostile/<name>.sh is run as `<name>.sh GREENPACK_BINARY SCRATCH_DIR`
# and exits 0 when greenpack behaves as required (exit code, message, nothing written or lost
# outside what was named). Small and fast: tiny packings, seconds each.
file(GLOB cases ${CMAKE_CURRENT_SOURCE_DIR}/*.sh)
foreach(case ${cases})
  get_filename_component(stem ${case} NAME_WE)
  add_test(NAME hostile.${stem}
           COMMAND bash ${case} $<TARGET_FILE:greenpack> ${CMAKE_CURRENT_BINARY_DIR}/scratch/${stem})
  set_tests_properties(hostile.${stem} PROPERTIES LABELS hostile TIMEOUT 120)
endforeach()
