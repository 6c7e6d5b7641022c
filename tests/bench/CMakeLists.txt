# Benchmark programs (STYLE.md §9.11): they print tables and are never run as
# tests. Built when TESSERA_BUILD_BENCHMARKS is ON.
add_executable(tessera-bench-denormal DenormalBench.cpp BenchUtil.h)
target_link_libraries(tessera-bench-denormal PRIVATE tessera::rasterizer)
tessera_set_warnings(tessera-bench-denormal)

add_executable(tessera-bench-threads ThreadsBench.cpp BenchUtil.h)
target_link_libraries(tessera-bench-threads PRIVATE tessera::rasterizer)
tessera_set_warnings(tessera-bench-threads)

add_executable(tessera-bench-programs FragmentProgramBench.cpp BenchUtil.h)
target_link_libraries(tessera-bench-programs PRIVATE tessera::rasterizer)
tessera_set_warnings(tessera-bench-programs)

add_executable(tessera-bench-effects EffectCostBench.cpp BenchUtil.h)
target_link_libraries(tessera-bench-effects PRIVATE tessera::engine)
tessera_set_warnings(tessera-bench-effects)

# The glTF load benchmark links tinygltf itself (bare tinygltf is what it compares with).
add_executable(tessera-bench-gltf-load GltfLoadBench.cpp BenchUtil.h)
target_link_libraries(tessera-bench-gltf-load PRIVATE tessera::loaders TinyGLTF::TinyGLTF)
target_compile_definitions(tessera-bench-gltf-load PRIVATE TESSERA_GLTF_CORPUS_DIR="${TESSERA_GLTF_CORPUS_DIR}")
tessera_set_warnings(tessera-bench-gltf-load)

# tessera-bench-perf: Tessera against Mesa's llvmpipe on the same workloads
# (docs/performance.md is its output). Needs the Mesa backend, built only with
# TESSERA_MESA_REFERENCE (tests/CMakeLists.txt adds tests/mesa before this folder).
if(TARGET tessera_test_mesa)
  add_executable(tessera-bench-perf
    perf/main.cpp
    perf/Workload.h perf/Workloads.cpp
    perf/GltfCapture.cpp
    perf/Measure.h perf/Measure.cpp
    perf/Report.h perf/Report.cpp
    perf/CpuLoad.h
    BenchUtil.h)
  target_include_directories(tessera-bench-perf PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(tessera-bench-perf PRIVATE tessera::rasterizer tessera::engine tessera::loaders
    tessera_test_mesa)
  target_compile_definitions(tessera-bench-perf PRIVATE TESSERA_GLTF_CORPUS_DIR="${TESSERA_GLTF_CORPUS_DIR}")
  tessera_set_warnings(tessera-bench-perf)
  # Not a timed test (STYLE.md §9.11): --short proves the program runs on every
  # workload, and exits 0 whatever the ratios. Its own shader cache in the build
  # tree, so llvmpipe's compilation is paid once per build tree.
  add_test(NAME "bench: perf (short)" COMMAND tessera-bench-perf --short)
  set_tests_properties("bench: perf (short)" PROPERTIES
    ENVIRONMENT "MESA_SHADER_CACHE_DIR=${CMAKE_CURRENT_BINARY_DIR}/shader-cache"
    LABELS "bench;mesa" TIMEOUT 300)
  if(TESSERA_ASAN)
    set_property(TEST "bench: perf (short)" APPEND PROPERTY
      ENVIRONMENT "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/mesa/lsan-mesa.supp:print_suppressions=0")
  endif()
endif()
