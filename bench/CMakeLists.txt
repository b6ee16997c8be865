# hairline_bench_scene: hairline::Scene side by side with Embree 3 (optional: without Embree the
# binary prints hairline's own numbers only). Built only with -DHAIRLINE_BUILD_BENCH=ON; the
# library itself never depends on Embree.
find_package(embree 3 QUIET)
find_package(Threads REQUIRED)

add_executable(hairline_bench_scene bench_scene.cpp)
target_link_libraries(hairline_bench_scene PRIVATE hairline Threads::Threads)
target_compile_features(hairline_bench_scene PRIVATE cxx_std_20)
# -O3 but never -ffast-math (the solvers rely on IEEE semantics). -march=native by default: this
# is a benchmark of the machine it runs on; HAIRLINE_BENCH_NATIVE=OFF for portable code.
option(HAIRLINE_BENCH_NATIVE "Compile the scene benchmark with -march=native" ON)
set(HAIRLINE_BENCH_FLAGS "-O3 -fno-fast-math")
if(HAIRLINE_BENCH_NATIVE)
  string(APPEND HAIRLINE_BENCH_FLAGS " -march=native")
endif()
separate_arguments(_hl_bench_flags UNIX_COMMAND "${HAIRLINE_BENCH_FLAGS}")
target_compile_options(hairline_bench_scene PRIVATE ${_hl_bench_flags} -Wall -Wextra)
if(embree_FOUND)
  message(STATUS "hairline bench: Embree ${EMBREE_VERSION} found")
  target_link_libraries(hairline_bench_scene PRIVATE embree)
  target_compile_definitions(hairline_bench_scene PRIVATE HAIRLINE_BENCH_EMBREE=1)
  string(APPEND HAIRLINE_BENCH_FLAGS ", Embree ${EMBREE_VERSION}")
else()
  message(STATUS "hairline bench: Embree 3 not found (libembree-dev): hairline's own numbers only")
  target_compile_definitions(hairline_bench_scene PRIVATE HAIRLINE_BENCH_EMBREE=0)
endif()
target_compile_definitions(hairline_bench_scene PRIVATE "HAIRLINE_BENCH_FLAGS=\"${HAIRLINE_BENCH_FLAGS}\"")
