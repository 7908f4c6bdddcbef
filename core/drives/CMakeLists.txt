rg_add_module(drives
  SOURCES src/drive.cpp src/line_source.cpp src/carmen.cpp src/csv.cpp src/reader.cpp src/incremental.cpp
  PUBLIC_DEPS routegraph::model
  PRIVATE_DEPS ZLIB::ZLIB)
