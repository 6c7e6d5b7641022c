# Install the three libraries, their public headers and a CMake package, so that
# an application can say find_package(Tessera) and link tessera::loaders.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

install(TARGETS tessera_rasterizer tessera_engine tessera_loaders
        EXPORT TesseraTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY rasterizer/include/ engine/include/ loaders/include/
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT TesseraTargets NAMESPACE tessera::
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Tessera)
configure_package_config_file(cmake/TesseraConfig.cmake.in
        ${CMAKE_CURRENT_BINARY_DIR}/TesseraConfig.cmake
        INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Tessera)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/TesseraConfigVersion.cmake
        COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/TesseraConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/TesseraConfigVersion.cmake
              ${CMAKE_CURRENT_SOURCE_DIR}/cmake/TesseraFixOpenImageIO.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Tessera)
