cmake_minimum_required(VERSION 3.20)
project(AgeWalk VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

option(AGEWALK_BUILD_TESTS "Build the tests" ON)
option(AGEWALK_BUILD_BENCH "Build the benchmarks" ON)
option(AGEWALK_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(AGEWALK_FUZZ "Build the libFuzzer targets (clang)" OFF)

if(AGEWALK_SANITIZE OR AGEWALK_FUZZ)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(AGEWALK_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# Our own code builds with warnings on and none tolerated in review; third-party headers are SYSTEM.
add_library(agewalk_warnings INTERFACE)
target_compile_options(agewalk_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
  -Wno-sign-conversion)

find_package(glm REQUIRED)
# Qt before VTK: VTK's imported targets name Qt's (its Qt support module), which must exist where they
# are imported. Only qt_ui/ uses Qt.
find_package(Qt5 5.15 REQUIRED COMPONENTS Widgets OpenGL Test)
# VTK and OpenCV for viz/ and the programs above it (engine and analysis use neither).
find_package(VTK COMPONENTS CommonCore CommonDataModel FiltersSources FiltersCore RenderingCore RenderingOpenGL2
  RenderingFreeType RenderingAnnotation InteractionStyle IOImage ChartsCore ViewsContext2D RenderingContext2D
  RenderingContextOpenGL2 ImagingCore GUISupportQt REQUIRED)
# viz and everything without Qt link VTK without its Qt module.
set(AGEWALK_VTK ${VTK_LIBRARIES})
list(REMOVE_ITEM AGEWALK_VTK VTK::GUISupportQt)
find_package(OpenCV REQUIRED COMPONENTS core imgproc videoio imgcodecs freetype)
find_package(nlohmann_json 3.10 REQUIRED)

include(cmake/Embed.cmake)

add_subdirectory(engine)
add_subdirectory(analysis)
add_subdirectory(viz)
add_subdirectory(qt_ui)
add_subdirectory(cli)

if(AGEWALK_BUILD_BENCH)
  add_subdirectory(bench)
endif()

if(AGEWALK_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(AGEWALK_FUZZ)
  add_subdirectory(fuzz)
endif()
