# tessera-fuzz-gltf: the libFuzzer target of the glTF importer (TESSERA_FUZZ=ON,
# clang). Configuring also prepares, in this build directory:
#   assets/  the folder the fuzzer's inputs pretend to live in (tests/fuzz/assets)
#   seeds/   the seed corpus: tests/fuzz/seeds, tests/loaders/data, and every
#            .gltf/.glb of at most 64 KiB in TESSERA_GLTF_CORPUS_DIR (when present)
#   corpus/  where the run writes the inputs it finds (kept between runs)
# scripts/fuzz-gltf.sh runs it (CI: a bounded run from scripts/test.sh).
add_executable(tessera-fuzz-gltf GltfFuzzer.cpp)
target_link_libraries(tessera-fuzz-gltf PRIVATE tessera::loaders)
target_link_options(tessera-fuzz-gltf PRIVATE -fsanitize=fuzzer)
set(_fuzz_assets "${CMAKE_CURRENT_BINARY_DIR}/assets")
target_compile_definitions(tessera-fuzz-gltf PRIVATE TESSERA_FUZZ_ASSET_DIR="${_fuzz_assets}")
tessera_set_warnings(tessera-fuzz-gltf)
tessera_fuzz_ubsan(tessera-fuzz-gltf tessera_loaders) # the code that reads the hostile bytes

file(MAKE_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/corpus")
file(REMOVE_RECURSE "${_fuzz_assets}" "${CMAKE_CURRENT_BINARY_DIR}/seeds")
file(COPY "${CMAKE_CURRENT_SOURCE_DIR}/assets/" DESTINATION "${_fuzz_assets}")

set(_seeds "${CMAKE_CURRENT_BINARY_DIR}/seeds")
file(MAKE_DIRECTORY "${_seeds}")
file(GLOB _own_seeds "${CMAKE_CURRENT_SOURCE_DIR}/seeds/*.gltf"
     "${PROJECT_SOURCE_DIR}/tests/loaders/data/*.gltf" "${PROJECT_SOURCE_DIR}/tests/loaders/data/*.glb")
file(COPY ${_own_seeds} DESTINATION "${_seeds}")
if(IS_DIRECTORY "${TESSERA_GLTF_CORPUS_DIR}")
  file(GLOB_RECURSE _corpus_files "${TESSERA_GLTF_CORPUS_DIR}/*.gltf" "${TESSERA_GLTF_CORPUS_DIR}/*.glb")
  set(_taken 0)
  foreach(_f IN LISTS _corpus_files)
    file(SIZE "${_f}" _size)
    if(_size LESS_EQUAL 65536)
      # Many corpus files share a name (Box.gltf in four variants): prefix a hash of the path.
      file(RELATIVE_PATH _rel "${TESSERA_GLTF_CORPUS_DIR}" "${_f}")
      string(MD5 _hash "${_rel}")
      string(SUBSTRING "${_hash}" 0 8 _hash)
      get_filename_component(_name "${_f}" NAME)
      configure_file("${_f}" "${_seeds}/${_hash}-${_name}" COPYONLY)
      math(EXPR _taken "${_taken} + 1")
    endif()
  endforeach()
  message(STATUS "tessera-fuzz-gltf: ${_taken} corpus files of at most 64 KiB in the seed corpus")
else()
  message(STATUS "tessera-fuzz-gltf: no glTF corpus at ${TESSERA_GLTF_CORPUS_DIR}; seeds from the repository only")
endif()
