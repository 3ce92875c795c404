# libFuzzer harnesses (fuzz/README.md), a CMake project of its own so that the
# normal gcc build is untouched:
#   cmake -S fuzz -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ && cmake --build build-fuzz
# (scripts/fuzz.sh does this and runs each harness for a bounded time).
# The project's libraries are built again here, instrumented like the
# harnesses: AddressSanitizer, UndefinedBehaviorSanitizer (every finding
# aborts) and libFuzzer's coverage.
cmake_minimum_required(VERSION 3.22)
project(corridor_push_fuzz LANGUAGES CXX)

if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "fuzz/ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

set(CP_FUZZ_SANITIZERS -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
add_compile_options(${CP_FUZZ_SANITIZERS} -fsanitize=fuzzer-no-link)
add_link_options(${CP_FUZZ_SANITIZERS})

# The project itself, without its tests and benchmarks.
set(CP_BUILD_TESTS OFF CACHE BOOL "" FORCE)
set(CP_BUILD_BENCH OFF CACHE BOOL "" FORCE)
add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/.. corridor_push EXCLUDE_FROM_ALL)

# One executable per reader; fuzz/corpus/<name>/ holds its seeds.
set(CP_FUZZERS
  yaml_reader:core
  camera_info:core
  tag_layout:perception
  robot_config:robot_io
  skill_params:control
  map:planning
  robotino_json:robot_io
  mjpeg_parser:perception
  frame_check:perception)
set(CP_FUZZER_NAMES "")
foreach(entry ${CP_FUZZERS})
  string(REPLACE ":" ";" parts ${entry})
  list(GET parts 0 name)
  list(GET parts 1 lib)
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE ${lib} cp_warnings)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  list(APPEND CP_FUZZER_NAMES ${name})
endforeach()
add_custom_target(fuzzers)
foreach(name ${CP_FUZZER_NAMES})
  add_dependencies(fuzzers fuzz_${name})
endforeach()
