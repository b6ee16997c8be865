# A renderer-like project that takes hairline through find_package(): scripts/test.sh builds it
# against an installed copy to check the exported package.
cmake_minimum_required(VERSION 3.20)
project(hairline_consumer LANGUAGES CXX)
find_package(hairline 0.1 REQUIRED CONFIG)
add_executable(hairline_consumer main.cpp)
target_link_libraries(hairline_consumer PRIVATE hairline::hairline)
