# Hostile cases: what greenpack does under hostile but fair input and faults (damaged, foreign
# or unbalanced files, unsafe names and values, outputs onto inputs or devices, full disks,
# signals, concurrent runs). Each case is a bash script <name>.sh here, registered as the ctest
# `hostile.<name>` (label `hostile`) and run as
#   <name>.sh GREENPACK_BINARY SCRATCH_DIR
# It exits 0 when greenpack behaved as required, 77 when it cannot run here (ctest reports it
# skipped, e.g. a case that needs root for a mount), anything else on a defect. Helpers:
# lib/hostile.sh (sourced by every case); hostile_h5 (a small tool that writes malformed and
# tampered HDF5 files, passed as $GREENPACK_HOSTILE_H5). To add a case, add a .sh file: the
# glob of greenpack_add_script_tests (tests/CMakeLists.txt) picks it up when cmake runs
# again. Small and fast: tiny packings, seconds each.
add_executable(hostile_h5 hostile_h5.cpp)
target_link_libraries(hostile_h5 PRIVATE greenpack_pipeline)

greenpack_add_script_tests(hostile 180 "GREENPACK_HOSTILE_H5=$<TARGET_FILE:hostile_h5>")
