# Benchmarks of the reader, writer and clause-set codec (included from bench/CMakeLists.txt).
if(TARGET onlooker_logic)
  add_executable(bench_reader ${CMAKE_CURRENT_LIST_DIR}/bench_reader.cpp)
  target_link_libraries(bench_reader PRIVATE onlooker_logic onlooker_warnings)
endif()
