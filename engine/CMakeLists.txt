# The study engine: parallel evaluation in chunks, checkpoints and resume, progress,
# interruption, stage cache and memory budget. Knows nothing about robots or the paper.
add_library(cdpr_engine
  checkpoint.cpp
  chunked_evaluation.cpp
  hash.cpp
  interruption.cpp
  memory_budget.cpp
  progress.cpp
  stage_cache.cpp
)
add_library(cdpr::engine ALIAS cdpr_engine)
target_include_directories(cdpr_engine PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(cdpr_engine
  PUBLIC TBB::tbb nlohmann_json::nlohmann_json
  PRIVATE fmt::fmt cdpr_warnings)
