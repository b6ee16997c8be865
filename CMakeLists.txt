cmake_minimum_required(VERSION 3.20)
project(hairline VERSION 0.1.0 LANGUAGES CXX)
include(GNUInstallDirs)

# Header-first core: the intersectors are an INTERFACE library that a renderer can take through
# add_subdirectory() or find_package(hairline).
add_library(hairline INTERFACE)
add_library(hairline::hairline ALIAS hairline)
target_include_directories(hairline INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(hairline INTERFACE cxx_std_20)

# Scenes (scene.hpp, bvh.hpp) run batches and the BVH build in parallel: on oneTBB when it is
# there (Debian: libtbb-dev), else on std::thread with a serial build (parallel.hpp).
option(HAIRLINE_USE_TBB "Use oneTBB for the scene's parallel build and batch queries" ON)
set(HAIRLINE_HAS_TBB OFF)
if(HAIRLINE_USE_TBB)
  find_package(TBB CONFIG QUIET)
  if(TBB_FOUND)
    set(HAIRLINE_HAS_TBB ON)
    target_link_libraries(hairline INTERFACE TBB::tbb)
    target_compile_definitions(hairline INTERFACE HAIRLINE_HAS_TBB=1)
  else()
    message(STATUS "hairline: oneTBB not found; scenes use std::thread and a serial BVH build")
  endif()
endif()
find_package(Threads REQUIRED)
target_link_libraries(hairline INTERFACE Threads::Threads)

# scikit-build-core defines SKBUILD while it builds the wheel: then only the module is wanted.
if(DEFINED SKBUILD)
  set(HAIRLINE_WHEEL ON)
else()
  set(HAIRLINE_WHEEL OFF)
endif()

set(HAIRLINE_TESTS_DEFAULT OFF)
if(PROJECT_IS_TOP_LEVEL AND NOT HAIRLINE_WHEEL)
  set(HAIRLINE_TESTS_DEFAULT ON)
endif()
option(HAIRLINE_BUILD_TESTS "Build the C++ unit tests (GoogleTest)" ${HAIRLINE_TESTS_DEFAULT})
option(HAIRLINE_SANITIZE "Build the tests with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(HAIRLINE_BUILD_PYTHON "Build the nanobind module hairline._core" ${HAIRLINE_WHEEL})
option(HAIRLINE_BUILD_BENCH "Build bench/ (hairline_bench_scene, compared with Embree 3 when found)" OFF)
option(HAIRLINE_INSTALL "Install the headers and a CMake package config for find_package(hairline)"
       ${PROJECT_IS_TOP_LEVEL})

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release)
endif()

if(HAIRLINE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests/cpp)
endif()

if(HAIRLINE_BUILD_BENCH)
  add_subdirectory(bench)
endif()

if(HAIRLINE_BUILD_PYTHON)
  find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
  # Under scikit-build-core nanobind's config is on the prefix path; a plain CMake run asks the
  # interpreter where nanobind lives.
  find_package(nanobind CONFIG QUIET)
  if(NOT nanobind_FOUND)
    execute_process(COMMAND "${Python_EXECUTABLE}" -m nanobind --cmake_dir
                    OUTPUT_STRIP_TRAILING_WHITESPACE OUTPUT_VARIABLE HAIRLINE_NANOBIND_DIR)
    find_package(nanobind CONFIG REQUIRED PATHS "${HAIRLINE_NANOBIND_DIR}" NO_DEFAULT_PATH)
  endif()
  # One source, built as hairline._core (portable: a wheel may run on any x86-64 CPU) and, on
  # x86-64, as hairline._core_avx2 (AVX2 + FMA: the scene batches trace ray packets), which the
  # package imports instead where the CPU has AVX2 and FMA (hairline/__init__.py; HAIRLINE_ISA
  # overrides). -ffp-contract=off keeps the AVX2 build's arithmetic the portable one's (no fused
  # multiply-add the source does not ask for), so that the two answer bit for bit the same; its own
  # nanobind domain lets both be imported into one process (the tests compare them).
  function(hairline_python_module name isa)
    # NOMINSIZE: nanobind would otherwise compile for size (-Os); the solvers want speed.
    nanobind_add_module(${name} NOMINSIZE ${ARGN} src/python/module.cpp)
    target_link_libraries(${name} PRIVATE hairline)
    # -O3 but never -ffast-math: the root finders rely on IEEE semantics, NaN and inf included.
    target_compile_options(${name} PRIVATE -O3 -fno-fast-math -Wall -Wextra)
    target_compile_definitions(${name} PRIVATE HAIRLINE_MODULE_NAME=${name} HAIRLINE_MODULE_ISA="${isa}")
    install(TARGETS ${name} LIBRARY DESTINATION hairline)
  endfunction()
  hairline_python_module(_core portable)
  # The portable module built for this machine instead (not portable then):
  #   pip install . -C cmake.define.HAIRLINE_PYTHON_NATIVE=ON
  option(HAIRLINE_PYTHON_NATIVE "Compile the Python module _core with -march=native (not portable)" OFF)
  if(HAIRLINE_PYTHON_NATIVE)
    target_compile_options(_core PRIVATE -march=native)
  endif()
  if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$" AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    hairline_python_module(_core_avx2 avx2 NB_DOMAIN hairline_avx2)
    target_compile_options(_core_avx2 PRIVATE -mavx2 -mfma -ffp-contract=off)
  endif()
endif()

if(HAIRLINE_INSTALL AND NOT HAIRLINE_WHEEL)
  include(CMakePackageConfigHelpers)
  set(HAIRLINE_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/hairline)
  install(TARGETS hairline EXPORT hairlineTargets)
  install(DIRECTORY include/hairline DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.hpp")
  install(EXPORT hairlineTargets NAMESPACE hairline:: DESTINATION ${HAIRLINE_CMAKE_DIR})
  configure_package_config_file(cmake/hairlineConfig.cmake.in
    ${CMAKE_CURRENT_BINARY_DIR}/hairlineConfig.cmake INSTALL_DESTINATION ${HAIRLINE_CMAKE_DIR})
  # Header-only: the package fits any architecture.
  write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/hairlineConfigVersion.cmake
    COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/hairlineConfig.cmake
                ${CMAKE_CURRENT_BINARY_DIR}/hairlineConfigVersion.cmake
          DESTINATION ${HAIRLINE_CMAKE_DIR})
endif()
