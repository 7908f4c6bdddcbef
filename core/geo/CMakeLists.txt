rg_add_module(geo
  SOURCES src/local_frame.cpp
  PUBLIC_DEPS routegraph::model
  PRIVATE_DEPS GeographicLib::GeographicLib)
