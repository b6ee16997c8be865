find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB HAIRLINE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(hairline_tests ${HAIRLINE_TEST_SOURCES})
target_link_libraries(hairline_tests PRIVATE hairline GTest::gtest GTest::gtest_main)
target_compile_options(hairline_tests PRIVATE -Wall -Wextra -Wpedantic)
if(HAIRLINE_SANITIZE)
  target_compile_options(hairline_tests PRIVATE -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(hairline_tests PRIVATE -fsanitize=address,undefined)
endif()
# The traversal's AVX2 paths (Bvh::traverse_packet's packet walk, the 8-lane node test) are compiled
# only where the compiler targets AVX2 and FMA, which the default flags do not: the BVH and scene
# tests again in a binary of their own built for them, where the compiler takes the flags and the
# build machine's CPU has both (a probe run at configure time; the tests run where they are built).
# Its main checks the CPU again (exit 0, saying so, without them); the plain binary above tests the
# portable paths everywhere.
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag("-mavx2 -mfma" HAIRLINE_CXX_HAS_AVX2)
set(HAIRLINE_CPU_HAS_AVX2 OFF)
if(HAIRLINE_CXX_HAS_AVX2 AND NOT CMAKE_CROSSCOMPILING)
  try_run(HAIRLINE_AVX2_PROBE_RUN HAIRLINE_AVX2_PROBE_BUILD ${CMAKE_CURRENT_BINARY_DIR}/avx2_probe
          ${CMAKE_CURRENT_SOURCE_DIR}/avx2_probe.cpp)
  if(HAIRLINE_AVX2_PROBE_BUILD AND HAIRLINE_AVX2_PROBE_RUN EQUAL 0)
    set(HAIRLINE_CPU_HAS_AVX2 ON)
  endif()
endif()
message(STATUS "hairline tests: AVX2 paths tested (hairline_tests_avx2): ${HAIRLINE_CPU_HAS_AVX2}")
if(HAIRLINE_CPU_HAS_AVX2)
  add_executable(hairline_tests_avx2 ${CMAKE_CURRENT_SOURCE_DIR}/bvh_test.cpp ${CMAKE_CURRENT_SOURCE_DIR}/avx2_main.cpp)
  target_link_libraries(hairline_tests_avx2 PRIVATE hairline GTest::gtest)
  target_compile_options(hairline_tests_avx2 PRIVATE -Wall -Wextra -Wpedantic -mavx2 -mfma)
  target_compile_definitions(hairline_tests_avx2 PRIVATE HAIRLINE_TEST_AVX2=1)
  if(HAIRLINE_SANITIZE)
    target_compile_options(hairline_tests_avx2 PRIVATE -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
    target_link_options(hairline_tests_avx2 PRIVATE -fsanitize=address,undefined)
  endif()
  gtest_discover_tests(hairline_tests_avx2 TEST_PREFIX "avx2.")
endif()
# Every header compiles on its own: one translation unit per header that includes only it.
file(GLOB HAIRLINE_PUBLIC_HEADERS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/include/hairline/*.hpp)
set(HAIRLINE_HEADER_CHECKS)
foreach(header ${HAIRLINE_PUBLIC_HEADERS})
  get_filename_component(name ${header} NAME_WE)
  set(check ${CMAKE_CURRENT_BINARY_DIR}/header_check/${name}.cpp)
  file(CONFIGURE OUTPUT ${check} CONTENT "#include \"hairline/${name}.hpp\"\n")
  list(APPEND HAIRLINE_HEADER_CHECKS ${check})
endforeach()
add_library(hairline_header_check OBJECT ${HAIRLINE_HEADER_CHECKS})
target_link_libraries(hairline_header_check PRIVATE hairline)
target_compile_options(hairline_header_check PRIVATE -Wall -Wextra -Wpedantic)
add_dependencies(hairline_tests hairline_header_check)

gtest_discover_tests(hairline_tests)
