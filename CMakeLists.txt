cmake_minimum_required(VERSION 3.20)
project(hairline VERSION 0.1.0 LANGUAGES CXX)

# Header-first core: the intersectors are an INTERFACE library that a renderer can take through
# add_subdirectory() or find_package(hairline).
add_library(hairline INTERFACE)
add_library(hairline::hairline ALIAS hairline)
target_include_directories(hairline INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_compile_features(hairline INTERFACE cxx_std_20)

option(HAIRLINE_BUILD_TESTS "Build the C++ unit tests (GoogleTest)" ${PROJECT_IS_TOP_LEVEL})
option(HAIRLINE_SANITIZE "Build the tests with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release)
endif()

if(HAIRLINE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests/cpp)
endif()
