# Samples: programs a user runs, each rendering headless to an image file.
add_subdirectory(tessera-render)   # the command-line renderer
add_subdirectory(embed)            # the smallest embedding application
