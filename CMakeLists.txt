# Tessera: an M3G-style retained-mode 3D engine on its own tile-based software
# rasterizer. Layers (see docs/architecture.md):
#   samples ──► loaders ──► engine ──► rasterizer      tests see everything.
cmake_minimum_required(VERSION 3.25)
project(Tessera VERSION 0.1.0 LANGUAGES CXX)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(ProjOptions)
include(ProjWarnings)
include(ProjSanitizers)
include(ProjFuzz)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_package(Threads REQUIRED)
find_package(glm REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(OpenImageIO REQUIRED)
include(TesseraFixOpenImageIO)

add_subdirectory(rasterizer)
add_subdirectory(engine)
add_subdirectory(loaders)
if(TESSERA_BUILD_SAMPLES)
  add_subdirectory(samples)
  add_subdirectory(assets) # the generator of assets/scenes
endif()
if(TESSERA_BUILD_TOOLS)
  add_subdirectory(tools) # developer tools: the documentation's figures
endif()
if(TESSERA_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(TESSERA_FUZZ)
  add_subdirectory(tests/fuzz) # the libFuzzer targets (clang, TESSERA_FUZZ=ON)
endif()

if(TESSERA_BUILD_EXAMPLES)
  add_subdirectory(docs/examples) # the programs docs/api.md quotes; after enable_testing() for their tests
endif()

include(ProjInstall)
