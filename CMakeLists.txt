cmake_minimum_required(VERSION 3.18)
project(cdpr VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Ceres REQUIRED)
find_package(TBB REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Boost 1.74 REQUIRED)          # Boost.Math: distributions (ANOVA, Lenth); Boost.Random: Sobol points
find_package(tomlplusplus 3 REQUIRED)     # plan files
find_package(muparser REQUIRED)           # expression responses of plan files
find_package(tinyxml2 REQUIRED)           # JUnit files of plan expectations (cdpr run --junit), CASPR robots
find_package(md4c REQUIRED)               # report.html from report.md
find_package(MPI COMPONENTS CXX QUIET)    # `mpirun -np K cdpr run PLAN` (docs/cluster.md)
option(CDPR_WITH_MPI "run plans over MPI ranks (needs libopenmpi-dev)" ${MPI_CXX_FOUND})
if(CDPR_WITH_MPI AND NOT MPI_CXX_FOUND)
  message(FATAL_ERROR "CDPR_WITH_MPI is on but no MPI was found: apt-get install libopenmpi-dev openmpi-bin")
endif()
message(STATUS "cdpr: MPI ${CDPR_WITH_MPI}")
# The Python module (python/): Debian's python3 (its NumPy) unless told otherwise.
if(NOT Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module NumPy QUIET)
find_package(pybind11 CONFIG QUIET)
if(Python3_FOUND AND Python3_NumPy_FOUND AND pybind11_FOUND)
  set(cdpr_python_found ON)
else()
  set(cdpr_python_found OFF)
endif()
option(CDPR_WITH_PYTHON "build the Python module (needs python3-dev, python3-numpy, pybind11-dev)" ${cdpr_python_found})
if(CDPR_WITH_PYTHON AND NOT cdpr_python_found)
  message(FATAL_ERROR "CDPR_WITH_PYTHON is on but Python 3 with NumPy and pybind11 were not all found: "
                      "apt-get install python3-dev python3-numpy pybind11-dev")
endif()
message(STATUS "cdpr: Python module ${CDPR_WITH_PYTHON}")
# Position-independent code everywhere, so that the libraries link into the Python module.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

# Sanitized builds (README "Reliability"): ON (or address) builds every target with
# AddressSanitizer and UndefinedBehaviorSanitizer, stopping at the first report; thread with
# ThreadSanitizer (scripts/reliability.sh --only tsan).
option(CDPR_SANITIZE "build with -fsanitize=address,undefined (ON) or -fsanitize=thread (thread)" OFF)
if(CDPR_SANITIZE STREQUAL "thread")
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
elseif(CDPR_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# libFuzzer targets (tests/fuzz, README "Reliability"): clang only; every library built
# with coverage and the sanitizers so that the fuzzer sees inside the parsers.
option(CDPR_FUZZ "build the libFuzzer targets (CMAKE_CXX_COMPILER=clang++)" OFF)
if(CDPR_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "CDPR_FUZZ needs clang: CXX=clang++ cmake -DCDPR_FUZZ=ON ...")
  endif()
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
# One answer to "is this build sanitized" (checkpoints refuse another build's; the slowest
# tests take a smaller resolution, tests/sanitized.hpp).
if(CDPR_SANITIZE OR CDPR_FUZZ)
  set(CDPR_SANITIZED ON)
else()
  set(CDPR_SANITIZED OFF)
endif()

add_library(cdpr_warnings INTERFACE)
# -Werror=switch: a new enumerator (a joint, a status) must be handled by every switch.
target_compile_options(cdpr_warnings INTERFACE -Wall -Wextra -Wpedantic -Werror=switch)

foreach(folder core doe sensitivity engine studies paper app)
  if(EXISTS ${PROJECT_SOURCE_DIR}/${folder}/CMakeLists.txt)
    add_subdirectory(${folder})
  endif()
endforeach()

# libFuzzer's coverage goes to the code that reads the targets' inputs (tests/fuzz), not to
# the solvers: instrumenting every edge of the numerics made the sanitized suite, which
# shares these libraries, about three times slower (`cdpr check`: over 18 min against 6 min
# without it). Outside the unity batches, so that the option stays on these files alone.
if(CDPR_FUZZ)
  file(GLOB cdpr_fuzzed_plan_sources ${PROJECT_SOURCE_DIR}/studies/plan/*.cpp ${PROJECT_SOURCE_DIR}/studies/plan/responses/*.cpp)
  set(cdpr_fuzzed_sources
    ${PROJECT_SOURCE_DIR}/core/robot/robot_file.cpp ${PROJECT_SOURCE_DIR}/core/robot/robot.cpp
    ${PROJECT_SOURCE_DIR}/core/model/parameters.cpp ${PROJECT_SOURCE_DIR}/core/robot/presets.cpp
    ${PROJECT_SOURCE_DIR}/core/support/text_suggestion.cpp ${PROJECT_SOURCE_DIR}/engine/checkpoint.cpp
    ${PROJECT_SOURCE_DIR}/engine/stage_cache.cpp ${PROJECT_SOURCE_DIR}/engine/hash.cpp
    ${PROJECT_SOURCE_DIR}/studies/text_input.cpp ${cdpr_fuzzed_plan_sources})
  set_source_files_properties(${cdpr_fuzzed_sources}
    DIRECTORY ${PROJECT_SOURCE_DIR}/core ${PROJECT_SOURCE_DIR}/engine ${PROJECT_SOURCE_DIR}/studies
    PROPERTIES COMPILE_OPTIONS -fsanitize=fuzzer-no-link SKIP_UNITY_BUILD_INCLUSION ON)
endif()

include(cmake/install.cmake)
include(CTest)
if(CDPR_WITH_PYTHON)
  add_subdirectory(python)
endif()
if(BUILD_TESTING)
  find_package(Catch2 2 REQUIRED)
  add_subdirectory(tests)
elseif(CDPR_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
