# A project outside greenpack that uses its kernels through the installed package.
cmake_minimum_required(VERSION 3.25)
project(greenpack_downstream LANGUAGES CXX)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

find_package(greenpack 0.1 REQUIRED)

# The package's promise, checked where a user sees it: the interface options of the lowest
# layer carry -ffp-contract=off to everything that links greenpack::kernels.
get_target_property(options greenpack::core INTERFACE_COMPILE_OPTIONS)
if(NOT "-ffp-contract=off" IN_LIST options)
  message(FATAL_ERROR "greenpack::core does not carry -ffp-contract=off (INTERFACE_COMPILE_OPTIONS: ${options})")
endif()

add_executable(greenpack_downstream main.cpp)
target_link_libraries(greenpack_downstream PRIVATE greenpack::kernels)
