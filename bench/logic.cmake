# Benchmarks of logic/ (included from bench/CMakeLists.txt). Timings only, never pass/fail.
# bench_prolog runs bench/programs/*.pl on our engine and on swipl; with --swi-bench it runs
# SWI-Prolog's suite through `ilp run` and swipl child processes; see docs/bench-prolog.md.
if(TARGET onlooker_logic)
  add_executable(bench_prolog ${CMAKE_CURRENT_LIST_DIR}/bench_prolog.cpp
                              ${CMAKE_CURRENT_LIST_DIR}/swi_suite.cpp)
  target_link_libraries(bench_prolog PRIVATE onlooker_logic CLI11::CLI11 onlooker_warnings)
  target_compile_definitions(bench_prolog PRIVATE
    ONLOOKER_BENCH_PROGRAMS="${CMAKE_CURRENT_LIST_DIR}/programs")
  if(TARGET ilp)
    target_compile_definitions(bench_prolog PRIVATE ONLOOKER_BENCH_ILP="$<TARGET_FILE:ilp>")
    add_dependencies(bench_prolog ilp)
  endif()
endif()
