# pipeline: the push from first sight to stop, the same for run, sim, demo,
# replay, eval and the benchmarks (docs/architecture.md: core <- modules <- pipeline <- apps).
file(GLOB CP_PIPELINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(pipeline ${CP_PIPELINE_SOURCES})
target_include_directories(pipeline PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(pipeline PUBLIC core control planning perception robot_io sim ui plots ${OpenCV_LIBS}
                      PRIVATE nlohmann_json::nlohmann_json spdlog::spdlog Threads::Threads cp_warnings)
target_compile_definitions(pipeline PRIVATE CP_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
