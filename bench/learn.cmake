# Benchmarks of the learner (included from bench/CMakeLists.txt). Timings only, never pass/fail.
# bench_learn runs the thesis problems (kb/) and scale series as whole processes, and Aleph
# on the same files when given --aleph path/to/aleph_orig.pl; see docs/learner.md.
if(TARGET onlooker_logic)
  add_executable(bench_learn ${CMAKE_CURRENT_LIST_DIR}/bench_learn.cpp)
  target_link_libraries(bench_learn PRIVATE onlooker_logic CLI11::CLI11 onlooker_warnings)
  target_compile_definitions(bench_learn PRIVATE ONLOOKER_KB_DIR="${PROJECT_SOURCE_DIR}/kb")
endif()
