# TESSERA_FUZZ: the libFuzzer targets (tests/fuzz). Clang only. Every target of
# the build gets AddressSanitizer and libFuzzer's coverage instrumentation
# (-fsanitize=fuzzer-no-link), so that the loaders, the engine and the
# rasterizer are all checked and guide the fuzzer; only the fuzzer executables
# link libFuzzer's main (-fsanitize=fuzzer). UndefinedBehaviorSanitizer is added
# to the code that reads the hostile bytes — the loaders and the fuzzer, see
# tessera_fuzz_ubsan() — and not to the engine and the rasterizer: it doubles
# their compile time and the CI stage must stay under six minutes on 2 cores.
# Debian's tinygltf and OpenImageIO stay uninstrumented (ASan still intercepts
# their memory calls).
option(TESSERA_FUZZ "Build the libFuzzer targets (clang only; ASan + UBSan)" OFF)
if(TESSERA_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "TESSERA_FUZZ needs clang: configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  if(TESSERA_ASAN OR TESSERA_UBSAN OR TESSERA_TSAN)
    message(FATAL_ERROR "TESSERA_FUZZ brings its own sanitizers; do not combine it with TESSERA_ASAN/UBSAN/TSAN")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# tessera_fuzz_ubsan(target...): UBSan on these targets, every report fatal.
function(tessera_fuzz_ubsan)
  foreach(t IN LISTS ARGN)
    target_compile_options(${t} PRIVATE -fsanitize=undefined -fno-sanitize-recover=all)
  endforeach()
endfunction()
