# tessera-plot-fog: the chapter's Figure 3.20 (the fog factor over distance) from
# tessera::Fog::factor, as SVG and PNG (OpenImageIO). Run it to regenerate
#   docs/images/fog-figure-3-20.svg and .png   (or pass an output directory).
add_executable(tessera-plot-fog PlotFog.cpp)
target_link_libraries(tessera-plot-fog PRIVATE tessera::engine OpenImageIO::OpenImageIO)
target_compile_definitions(tessera-plot-fog PRIVATE TESSERA_DOCS_IMAGES="${PROJECT_SOURCE_DIR}/docs/images")
tessera_set_warnings(tessera-plot-fog)
