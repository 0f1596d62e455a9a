# vision/: RGB-D recordings (PCD folders, TUM RGB-D folders) to observations. PCL is confined
# to two sources (frame_io.cpp, segment/plane.cpp) because its headers compile slowly; OctoMap keys
# only in track/track.cpp. Frames are read by vision's own readers (pcd_reader.cpp; png.cpp with
# libpng for TUM folders); PCL's reader and writer (frame_io.cpp) serve the tests and
# benchmarks.
find_package(PCL 1.13 REQUIRED COMPONENTS common io filters segmentation search kdtree
             sample_consensus features octree)
find_package(octomap REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(PNG REQUIRED)

# The pipeline's stages, a folder each (docs/vision.md, "The pipeline's stages"):
# src/source/: the frame sources (PCD folder, TUM RGB-D folder); PNG images through libpng.
# src/segment/: per-frame segmentation (crop, plane, colour, components, merging, surfaces,
# hand, measurement) and the camera scale.
# src/pipeline/: extract's driver, its thresholds, the per-frame worker pool, --trace events.
# src/track/: tracking, pieces, object permanence. src/states/: quiet runs, refusals, scene
# graphs, states and moves. src/board/: board discovery and the pieces' attributes.
file(GLOB ONLOOKER_VISION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/src/source/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/src/segment/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/src/pipeline/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/src/track/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/src/states/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/src/board/*.cpp)
add_library(onlooker_vision STATIC ${ONLOOKER_VISION_SOURCES})
target_include_directories(onlooker_vision PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                           PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_include_directories(onlooker_vision SYSTEM PRIVATE ${PCL_INCLUDE_DIRS}
                                                          ${OCTOMAP_INCLUDE_DIRS})
target_compile_definitions(onlooker_vision PRIVATE ${PCL_DEFINITIONS})
target_link_libraries(onlooker_vision
  PUBLIC onlooker_logic
  PRIVATE onlooker_obs ${PCL_IO_LIBRARIES} ${PCL_SEGMENTATION_LIBRARIES} ${PCL_SAMPLE_CONSENSUS_LIBRARIES}
          ${PCL_COMMON_LIBRARIES} ${OCTOMAP_LIBRARIES} Eigen3::Eigen PNG::PNG nlohmann_json::nlohmann_json
          Threads::Threads onlooker_warnings)

file(GLOB ONLOOKER_VISION_APP CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/app/*.cpp)
add_executable(vision ${ONLOOKER_VISION_APP})
target_link_libraries(vision PRIVATE onlooker_vision CLI11::CLI11 onlooker_warnings)
# The CLI uses nothing of PCL's I/O library, which loads some 60 shared libraries (VTK, Qt):
# leaving out the unused ones saves a fifth of a second at every start.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang" AND NOT APPLE)
  target_link_options(vision PRIVATE "LINKER:--as-needed")
endif()
