# logic/: the Prolog engine (terms, reader, writer, solver, builtins), the JSON clause-set
# codec and the ILP learner. No PCL here: `ilp` must start in milliseconds.
file(GLOB_RECURSE ONLOOKER_LOGIC_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(onlooker_logic STATIC ${ONLOOKER_LOGIC_SOURCES})
target_include_directories(onlooker_logic PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                          PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# The solver's inner loop gains from -O3 (measured with bench/); only in optimised builds.
target_compile_options(onlooker_logic PRIVATE $<$<CONFIG:RelWithDebInfo,Release>:-O3>)
target_link_libraries(onlooker_logic PUBLIC Threads::Threads
                                     PRIVATE nlohmann_json::nlohmann_json onlooker_warnings)

file(GLOB ONLOOKER_ILP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/app/*.cpp)
add_executable(ilp ${ONLOOKER_ILP_SOURCES})
target_link_libraries(ilp PRIVATE onlooker_logic CLI11::CLI11 onlooker_warnings)
