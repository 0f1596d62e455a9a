# The full-size pipeline benchmark (included from bench/CMakeLists.txt): bench_pipeline runs
# games render, vision extract, ilp learn, games check and games play on each game and prints
# the time of every stage. Timings only, never pass/fail.
if(TARGET games AND TARGET vision AND TARGET ilp)
  add_executable(bench_pipeline ${CMAKE_CURRENT_LIST_DIR}/bench_pipeline.cpp)
  target_link_libraries(bench_pipeline PRIVATE onlooker_warnings)
  target_compile_definitions(bench_pipeline PRIVATE
    ONLOOKER_GAMES_BIN="$<TARGET_FILE:games>" ONLOOKER_VISION_BIN="$<TARGET_FILE:vision>"
    ONLOOKER_ILP_BIN="$<TARGET_FILE:ilp>" ONLOOKER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(bench_pipeline games vision ilp)
endif()
