# TESSERA_FUZZ: the libFuzzer targets (tests/fuzz). Clang only. Every target of
# the build gets AddressSanitizer, UndefinedBehaviorSanitizer and libFuzzer's
# coverage instrumentation (-fsanitize=fuzzer-no-link), so that the loaders,
# the engine and the rasterizer are all both checked and guided; only the fuzzer
# executables link libFuzzer's main (-fsanitize=fuzzer). Debian's tinygltf and
# OpenImageIO stay uninstrumented (ASan still intercepts their memory calls).
option(TESSERA_FUZZ "Build the libFuzzer targets (clang only; ASan + UBSan)" OFF)
if(TESSERA_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "TESSERA_FUZZ needs clang: configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  if(TESSERA_ASAN OR TESSERA_UBSAN OR TESSERA_TSAN)
    message(FATAL_ERROR "TESSERA_FUZZ brings its own sanitizers; do not combine it with TESSERA_ASAN/UBSAN/TSAN")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()
