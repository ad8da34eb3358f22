cmake_minimum_required(VERSION 3.25)
project(scorpion VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(SCORPION_WERROR "Treat warnings in our code as errors" ON)
option(SCORPION_BUILD_TESTS "Build unit tests and benchmarks" ON)
option(SCORPION_BROWSER_TESTS "Register the browser (Chromium) tests" ON)
option(SCORPION_FUZZ "Build only the libFuzzer targets (clang; the fuzz preset)" OFF)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

# Boost 1.81 (Debian's libboost1.81-dev) for the newer Beast; header-only use.
find_package(Boost 1.81.0 EXACT REQUIRED CONFIG)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)
# Video: Debian's OpenCV 4.6 and GStreamer 1.22 (no hardware codecs on the Pi 5: x264, jpegenc).
find_package(OpenCV 4.6 REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(PkgConfig REQUIRED)
pkg_check_modules(GST REQUIRED IMPORTED_TARGET gstreamer-1.0>=1.22 gstreamer-app-1.0
                  gstreamer-video-1.0 gstreamer-webrtc-1.0 gstreamer-sdp-1.0)

# Warnings for our own targets only; third-party headers come in as SYSTEM.
add_library(scorpion_warnings INTERFACE)
target_compile_options(scorpion_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
                       -Wnon-virtual-dtor -Wold-style-cast -Wcast-align -Wunused -Woverloaded-virtual
                       -Wdouble-promotion -Wformat=2 -Wimplicit-fallthrough)
if(SCORPION_WERROR)
  target_compile_options(scorpion_warnings INTERFACE -Werror)
endif()

# The fuzz build compiles its targets' own sources with clang and nothing else.
if(SCORPION_FUZZ)
  enable_testing()
  add_subdirectory(tests/fuzz)
  return()
endif()

add_subdirectory(proto)
add_subdirectory(vehicle)
add_subdirectory(server)

if(SCORPION_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
