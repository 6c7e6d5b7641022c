# Debian 12's OpenImageIO CMake package (2.4.7.1+dfsg-2) lists /usr/include/opencv4
# among OpenImageIO::OpenImageIO's include directories although libopenimageio-dev
# does not depend on OpenCV; CMake then refuses to generate ("non-existent path").
# Drop include directories that do not exist. Included after find_package(OpenImageIO),
# by our build and by the installed TesseraConfig.cmake alike.
if(TARGET OpenImageIO::OpenImageIO)
  foreach(_tessera_prop INTERFACE_INCLUDE_DIRECTORIES INTERFACE_SYSTEM_INCLUDE_DIRECTORIES)
    get_target_property(_tessera_dirs OpenImageIO::OpenImageIO ${_tessera_prop})
    if(_tessera_dirs)
      set(_tessera_kept "")
      foreach(_tessera_dir IN LISTS _tessera_dirs)
        if(_tessera_dir MATCHES "^\\$<" OR EXISTS "${_tessera_dir}")
          list(APPEND _tessera_kept "${_tessera_dir}")
        endif()
      endforeach()
      set_target_properties(OpenImageIO::OpenImageIO PROPERTIES ${_tessera_prop} "${_tessera_kept}")
    endif()
  endforeach()
endif()
