# The full-size pipeline benchmark (included from bench/CMakeLists.txt): bench_pipeline runs
# games render, vision extract, ilp learn, games check and games play on each game and prints
# the time of every stage. Timings only, never pass/fail. `bench_pipeline --matrix N` runs the
# vision matrix's seeded configurations through the same stages (ilp learn under its run-wide
# limits) and prints how often the learned rules are the true ones (theory_equal) and right in
# every reachable state (games check), with each failure's class, by game and by factor.
if(TARGET games AND TARGET vision AND TARGET ilp)
  add_executable(bench_pipeline ${CMAKE_CURRENT_LIST_DIR}/bench_pipeline.cpp)
  target_link_libraries(bench_pipeline PRIVATE onlooker_logic onlooker_warnings)
  target_compile_definitions(bench_pipeline PRIVATE
    ONLOOKER_GAMES_BIN="$<TARGET_FILE:games>" ONLOOKER_VISION_BIN="$<TARGET_FILE:vision>"
    ONLOOKER_ILP_BIN="$<TARGET_FILE:ilp>" ONLOOKER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(bench_pipeline games vision ilp)
  # --matrix: the vision matrix's generator and truth check, and the e2e suite's theory_equal.
  if(TARGET vision_matrix_configs AND TARGET vision_truth_check AND TARGET theory_equal)
    target_compile_definitions(bench_pipeline PRIVATE
      ONLOOKER_MATRIX_CONFIGS_BIN="$<TARGET_FILE:vision_matrix_configs>"
      ONLOOKER_TRUTH_CHECK_BIN="$<TARGET_FILE:vision_truth_check>"
      ONLOOKER_THEORY_EQUAL_BIN="$<TARGET_FILE:theory_equal>"
      ONLOOKER_MATRIX_MPIXELS=${VISION_MATRIX_BENCH_MPIXELS})
    add_dependencies(bench_pipeline vision_matrix_configs vision_truth_check theory_equal)
  else()
    target_compile_definitions(bench_pipeline PRIVATE ONLOOKER_MATRIX_CONFIGS_BIN="" ONLOOKER_TRUTH_CHECK_BIN=""
      ONLOOKER_THEORY_EQUAL_BIN="" ONLOOKER_MATRIX_MPIXELS=200)
  endif()
endif()
