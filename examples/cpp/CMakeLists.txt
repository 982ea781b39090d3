# A project of your own that uses cdpr: build it against an installed cdpr with
#   cmake -S examples/cpp -B build-example -DCMAKE_PREFIX_PATH=/where/cdpr/is/installed
#   cmake --build build-example && ./build-example/plan_example && ./build-example/sobol_example
cmake_minimum_required(VERSION 3.18)
project(cdpr_example LANGUAGES CXX)

find_package(cdpr 0.1 REQUIRED)

add_executable(plan_example plan_example.cpp)
target_link_libraries(plan_example PRIVATE cdpr::core cdpr::doe)

add_executable(sobol_example sobol_example.cpp)
target_link_libraries(sobol_example PRIVATE cdpr::core cdpr::sensitivity)
