# vision/obs/: the observation files as typed data — states.json (what `vision extract`
# saw), truth.json (what `games render` recorded) and the clause set's bias choice — with
# their JSON codecs, and readers of what ilp learn, games check and games play print (a
# theory's clauses through logic's reader). A library of its own, without PCL or OctoMap, so
# that games/ (theory checking, the recorder) and the test tools use it without linking vision;
# the top-level CMakeLists.txt adds it whenever games/ or vision/ is built. It lives in
# vision/ because vision is the writer of the observations the others read.
add_library(onlooker_obs STATIC src/json_read.cpp src/states.cpp src/truth.cpp src/bias.cpp
                         src/results.cpp)
target_include_directories(onlooker_obs PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                        PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(onlooker_obs PRIVATE onlooker_logic nlohmann_json::nlohmann_json onlooker_warnings)
