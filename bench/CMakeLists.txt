# Benchmarks: programs that measure and print figures; never pass/fail tests.
# Each module's benchmarks are defined in bench/<module>.cmake.
foreach(part logic syntax learn games vision pipeline)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}.cmake)
    include(${CMAKE_CURRENT_SOURCE_DIR}/${part}.cmake)
  endif()
endforeach()
