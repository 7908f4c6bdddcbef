# Wraps Debian's FindGeographicLib (variables only) into an imported target GeographicLib::GeographicLib.
if(NOT TARGET GeographicLib::GeographicLib)
  find_package(GeographicLib QUIET MODULE)
  if(NOT GeographicLib_FOUND)
    find_library(GeographicLib_LIBRARIES GeographicLib REQUIRED)
    find_path(GeographicLib_INCLUDE_DIRS GeographicLib/Config.h REQUIRED)
  endif()
  add_library(GeographicLib::GeographicLib UNKNOWN IMPORTED)
  set_target_properties(GeographicLib::GeographicLib PROPERTIES
    IMPORTED_LOCATION "${GeographicLib_LIBRARIES}"
    INTERFACE_INCLUDE_DIRECTORIES "${GeographicLib_INCLUDE_DIRS}")
endif()
