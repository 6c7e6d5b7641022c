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
