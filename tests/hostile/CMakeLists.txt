# Hostile cases: what greenpack does under hostile but fair input and faults (damaged, foreign
# or unbalanced files, unsafe names and values, outputs onto inputs or devices, full disks,
# signals, concurrent runs). Each case is a bash script <name>.sh here, registered as the ctest
# `hostile.<name>` (label `hostile`) and run as
#   <name>.sh GREENPACK_BINARY SCRATCH_DIR
# It exits 0 when greenpack behaved as required, 77 when it cannot run here (ctest reports it
# skipped, e.g. a case that needs root for a mount), anything else on a defect. Helpers:
# lib/hostile.sh (sourced by every case); hostile_h5 (a small tool that writes malformed and
# tampered HDF5 files, passed as $GREENPACK_HOSTILE_H5). To add a case, add a .sh file: the
# glob below picks it up when cmake runs again. Small and fast: tiny packings, seconds each.
add_executable(hostile_h5 hostile_h5.cpp)
target_link_libraries(hostile_h5 PRIVATE greenpack_pipeline)

file(GLOB hostile_cases CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.sh)
foreach(case ${hostile_cases})
  get_filename_component(name ${case} NAME_WE)
  add_test(NAME hostile.${name}
           COMMAND bash ${case} $<TARGET_FILE:greenpack> ${CMAKE_CURRENT_BINARY_DIR}/scratch/${name})
  set_tests_properties(hostile.${name} PROPERTIES
                       LABELS hostile
                       SKIP_RETURN_CODE 77
                       TIMEOUT 180
                       ENVIRONMENT "GREENPACK_HOSTILE_H5=$<TARGET_FILE:hostile_h5>")
endforeach()
