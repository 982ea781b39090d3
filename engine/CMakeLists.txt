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
  stage_cache.cpp
)
add_library(cdpr::engine ALIAS cdpr_engine)
set(cdpr_build "cdpr ${PROJECT_VERSION}, ${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}, ${CMAKE_BUILD_TYPE}")
if(CDPR_SANITIZE)
  string(APPEND cdpr_build ", sanitized")
endif()
set_source_files_properties(build_id.cpp PROPERTIES COMPILE_DEFINITIONS "CDPR_BUILD_DESCRIPTION=\"${cdpr_build}\"")
target_include_directories(cdpr_engine PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(cdpr_engine
  PUBLIC TBB::tbb nlohmann_json::nlohmann_json
  PRIVATE fmt::fmt cdpr_warnings)

# MPI ranks (engine/cluster.hpp): on when MPI is found, off gives the same binary as before.
if(CDPR_WITH_MPI)
  target_sources(cdpr_engine PRIVATE mpi_cluster.cpp)
  target_compile_definitions(cdpr_engine PRIVATE CDPR_WITH_MPI=1)
  target_link_libraries(cdpr_engine PRIVATE MPI::MPI_CXX)
endif()
