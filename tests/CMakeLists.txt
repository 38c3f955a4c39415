find_package(GTest REQUIRED)
include(GoogleTest)

# greenpack_add_test(NAME src... LIBS lib...): one GoogleTest executable registered with ctest,
# each TEST() a separate ctest case.
function(greenpack_add_test name)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  add_executable(${name} ${ARG_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

# greenpack_add_script_tests(LABEL TIMEOUT ENVIRONMENT): every *.sh in the calling folder as the
# ctest LABEL.<name>, run as `<name>.sh GREENPACK_BINARY SCRATCH_DIR` (scratch below the build
# folder), with the label LABEL, exit status 77 meaning skipped, and ENVIRONMENT (VAR=value).
function(greenpack_add_script_tests label timeout environment)
  file(GLOB cases CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.sh)
  foreach(case ${cases})
    get_filename_component(name ${case} NAME_WE)
    add_test(NAME ${label}.${name}
             COMMAND bash ${case} $<TARGET_FILE:greenpack> ${CMAKE_CURRENT_BINARY_DIR}/scratch/${name})
    set_tests_properties(${label}.${name} PROPERTIES
                         LABELS ${label}
                         SKIP_RETURN_CODE 77
                         TIMEOUT ${timeout}
                         ENVIRONMENT "${environment}")
  endforeach()
endfunction()

foreach(part kernels pipeline analysis render hostile mpi docs python schema install)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
