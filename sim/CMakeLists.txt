# sim: the simulated world (Box2D), the object set, sensing models and the
# overhead camera renderer. Sources are globbed so that another file (the
# simulated REST server) joins without editing this list.
file(GLOB SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(sim ${SIM_SOURCES})
target_include_directories(sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(sim
  PUBLIC core box2d::box2d ${OpenCV_LIBS} apriltag::apriltag cp_httplib nlohmann_json::nlohmann_json
  PRIVATE cp_warnings)
