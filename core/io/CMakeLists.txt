rg_add_module(io
  SOURCES src/text.cpp src/files.cpp src/native_xml.cpp src/native_fast.cpp src/geojson.cpp src/geojson_typed.cpp src/json_stream.cpp src/svg.cpp src/dot.cpp src/xml_error.cpp
  PUBLIC_DEPS routegraph::model
  PRIVATE_DEPS routegraph::geo tinyxml2::tinyxml2 nlohmann_json::nlohmann_json)
