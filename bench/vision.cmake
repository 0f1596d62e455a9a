# Benchmarks of vision/ (included from bench/CMakeLists.txt). Timings only, never pass/fail.
if(TARGET onlooker_vision)
  add_executable(bench_vision ${CMAKE_CURRENT_LIST_DIR}/bench_vision.cpp)
  target_link_libraries(bench_vision PRIVATE onlooker_vision onlooker_warnings)
endif()
