# The study engine: parallel evaluation in chunks, checkpoints and resume, progress,
# interruption, stage cache and memory budget. Knows nothing about robots or the paper.
add_library(cdpr_engine
  build_id.cpp
  checkpoint.cpp
  cluster.cpp
  chunked_evaluation.cpp
  hash.cpp
  interruption.cpp
  memory_budget.cpp
  progress.cpp
  run_timing.cpp
  stage_cache.cpp
  version.cpp
)
add_library(cdpr::engine ALIAS cdpr_engine)
# The build of a checkpoint (build_id.cpp): version_info's facts, and whether it is sanitized.
if(CDPR_SANITIZED)
  set_source_files_properties(build_id.cpp PROPERTIES COMPILE_DEFINITIONS "CDPR_SANITIZED=1")
endif()
# `cdpr --version` and summary.json: the version, compiler and build type, and the git commit,
# looked up at every build (not in build_description: a new commit must not refuse checkpoints).
set_source_files_properties(version.cpp PROPERTIES COMPILE_DEFINITIONS
  "CDPR_VERSION=\"${PROJECT_VERSION}\";CDPR_COMPILER=\"${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}\";CDPR_BUILD_TYPE=\"${CMAKE_BUILD_TYPE}\"")
set(cdpr_generated ${PROJECT_BINARY_DIR}/generated)
add_custom_target(cdpr_git_commit
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${cdpr_generated}/engine/git_commit.hpp
          -P ${PROJECT_SOURCE_DIR}/cmake/git_commit.cmake
  BYPRODUCTS ${cdpr_generated}/engine/git_commit.hpp
  COMMENT "git commit for cdpr --version" VERBATIM)
add_dependencies(cdpr_engine cdpr_git_commit)
target_include_directories(cdpr_engine PRIVATE ${cdpr_generated})
target_include_directories(cdpr_engine PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(cdpr_engine
  PUBLIC TBB::tbb nlohmann_json::nlohmann_json
  PRIVATE fmt::fmt $<BUILD_INTERFACE:cdpr_warnings>)

# MPI ranks (engine/cluster.hpp): on when MPI is found, off gives the same binary as before.
if(CDPR_WITH_MPI)
  target_sources(cdpr_engine PRIVATE mpi_cluster.cpp)
  target_compile_definitions(cdpr_engine PRIVATE CDPR_WITH_MPI=1)
  target_link_libraries(cdpr_engine PRIVATE MPI::MPI_CXX)
endif()
