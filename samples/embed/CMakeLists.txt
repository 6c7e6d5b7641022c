# tessera-embed: the smallest application embedding Tessera. Builds in the tree,
# or on its own against an installed Tessera:
#   cmake -S samples/embed -B build-embed -DCMAKE_PREFIX_PATH=<install prefix>
cmake_minimum_required(VERSION 3.25)
project(TesseraEmbed LANGUAGES CXX)
if(NOT TARGET tessera::loaders)
  find_package(Tessera REQUIRED)
endif()
add_executable(tessera-embed main.cpp)
target_compile_features(tessera-embed PRIVATE cxx_std_20)
target_link_libraries(tessera-embed PRIVATE tessera::loaders)
