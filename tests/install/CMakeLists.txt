# install.downstream: `cmake --install` of this build into a folder below it, then a small
# project (downstream/) configured with find_package(greenpack), built and run against the
# installed package alone. It checks that the package exports greenpack::kernels with the
# floating-point flag the kernels' bits rest on, that the installed headers compile on their
# own, and that the kernels give the known forces of a crystal for every contact law.
add_test(NAME install.downstream
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/downstream.sh ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/downstream
                 ${CMAKE_CURRENT_BINARY_DIR}/scratch ${CMAKE_CXX_COMPILER})
set_tests_properties(install.downstream PROPERTIES LABELS install TIMEOUT 900 RUN_SERIAL TRUE)

# install.headers_self_contained: every public kernel header compiled on its own, as the only
# include of a translation unit, against its layer's usage requirements alone (the
# VERIFY_INTERFACE_HEADER_SETS targets of kernels/CMakeLists.txt): a header that needs an
# include it does not make, or a layer its layer does not link, fails here.
add_test(NAME install.headers_self_contained
         COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target all_verify_interface_header_sets -j2)
set_tests_properties(install.headers_self_contained PROPERTIES LABELS install TIMEOUT 900 RUN_SERIAL TRUE)
