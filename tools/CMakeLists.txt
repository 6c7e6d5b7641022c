# Developer tools (TESSERA_BUILD_TOOLS): programs that make the documentation's
# figures from the libraries' own code. Not installed.
add_subdirectory(plot-fog) # tessera-plot-fog: docs/images/fog-figure-3-20.{svg,png}
