# The ISO conformance suite (shared/conformance/inriasuite) run against the engine.
# The test fails if fewer entries pass than the floor below; raise it as the engine improves.
add_executable(conformance conformance.cpp)
target_link_libraries(conformance PRIVATE onlooker_logic onlooker_warnings)
set(ONLOOKER_CONFORMANCE_DIR ${PROJECT_SOURCE_DIR}/../shared/conformance/inriasuite)
if(EXISTS ${ONLOOKER_CONFORMANCE_DIR})
  add_test(NAME logic.conformance COMMAND conformance ${ONLOOKER_CONFORMANCE_DIR} --min 429 --verbose)
  set_tests_properties(logic.conformance PROPERTIES LABELS logic)
endif()
