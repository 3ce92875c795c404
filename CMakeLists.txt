cmake_minimum_required(VERSION 3.22)
project(corridor_push VERSION 0.1.0 LANGUAGES CXX)

# Release by default: the control loop, the simulator and the evaluation are
# measured, and an unoptimised build would make every number meaningless.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(CP_WERROR "Treat warnings as errors (on in CI)" OFF)
option(CP_BUILD_TESTS "Build the GoogleTest suite" ON)
option(CP_BUILD_BENCH "Build the Google Benchmark programs" ON)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

# Warnings for our own targets only; third-party headers are SYSTEM includes.
add_library(cp_warnings INTERFACE)
target_compile_options(cp_warnings INTERFACE -Wall -Wextra -Wpedantic)
if(CP_WERROR)
  target_compile_options(cp_warnings INTERFACE -Werror)
endif()

find_package(Threads REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(spdlog REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio highgui calib3d objdetect aruco)
find_package(apriltag REQUIRED)
find_package(ompl REQUIRED)
find_package(box2d REQUIRED)

# OMPL 1.5 on Debian exports variables, not a target: wrap them once here.
add_library(cp_ompl INTERFACE)
target_include_directories(cp_ompl SYSTEM INTERFACE ${OMPL_INCLUDE_DIRS})
target_link_libraries(cp_ompl INTERFACE ${OMPL_LIBRARIES})

# Debian's cpp-httplib is a compiled library (libcpp-httplib.so) built with
# OpenSSL, zlib and Brotli support; every file including httplib.h must see
# the same CPPHTTPLIB_* macros (they change class layouts), so the target
# carries them.
find_library(CP_HTTPLIB_SO NAMES cpp-httplib REQUIRED)
add_library(cp_httplib INTERFACE)
target_compile_definitions(cp_httplib INTERFACE
  CPPHTTPLIB_OPENSSL_SUPPORT CPPHTTPLIB_ZLIB_SUPPORT CPPHTTPLIB_BROTLI_SUPPORT)
target_link_libraries(cp_httplib INTERFACE ${CP_HTTPLIB_SO} Threads::Threads)

# The modules (docs/architecture.md), in dependency order: checkworld
# (control's Box2D check world, for control's tests and bench only), plots
# (every figure, drawn from plain data), pipeline (the push, for every mode),
# eval (the batch harness), then the executable; fixtures (known inputs for
# the tests and the benchmarks) when either is built.
foreach(module core control checkworld planning perception robot_io sim ui calib plots pipeline eval)
  add_subdirectory(${module})
endforeach()

add_subdirectory(apps)

if(CP_BUILD_TESTS OR CP_BUILD_BENCH)
  add_subdirectory(fixtures)
endif()

if(CP_BUILD_TESTS)
  find_package(GTest REQUIRED)
  enable_testing()
  include(GoogleTest)
  add_subdirectory(tests)
endif()

if(CP_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
