# The install exports a CMake package: install into a scratch prefix, then build
# samples/embed as an outside project with find_package(Tessera) and run it.
# Not in sanitizer builds: the installed static libraries are instrumented and a
# plain outside project cannot link them (the Release run covers the package).
if(TESSERA_ASAN OR TESSERA_UBSAN OR TESSERA_TSAN)
  return()
endif()
add_test(NAME "install: find_package(Tessera) builds and runs samples/embed"
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work
    -DGENERATOR=${CMAKE_GENERATOR}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/InstallConsumerTest.cmake)
set_tests_properties("install: find_package(Tessera) builds and runs samples/embed" PROPERTIES TIMEOUT 300)
