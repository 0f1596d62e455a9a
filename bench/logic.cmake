# Benchmarks of logic/ (included from bench/CMakeLists.txt). Timings only, never pass/fail.
# bench_prolog runs bench/programs/*.pl on our engine and on swipl; see docs/bench-prolog.md.
if(TARGET onlooker_logic)
  add_executable(bench_prolog ${CMAKE_CURRENT_LIST_DIR}/bench_prolog.cpp)
  target_link_libraries(bench_prolog PRIVATE onlooker_logic CLI11::CLI11 onlooker_warnings)
  target_compile_definitions(bench_prolog PRIVATE
    ONLOOKER_BENCH_PROGRAMS="${CMAKE_CURRENT_LIST_DIR}/programs")
endif()
