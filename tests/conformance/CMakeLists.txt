# The ISO conformance suite run against the engine. The suite's data is vendored in
# tests/data/inriasuite (a copy of shared/conformance/inriasuite, whose
# README there describes the entry format)
# so that the test runs wherever the repository is cloned.
# The test fails if fewer entries pass than the floor below; raise it as the engine improves.
add_executable(conformance conformance.cpp)
target_link_libraries(conformance PRIVATE onlooker_logic onlooker_warnings)
set(ONLOOKER_CONFORMANCE_DIR ${PROJECT_SOURCE_DIR}/tests/data/inriasuite)
add_test(NAME logic.conformance COMMAND conformance ${ONLOOKER_CONFORMANCE_DIR} --min 429 --verbose)
set_tests_properties(logic.conformance PROPERTIES LABELS logic)
