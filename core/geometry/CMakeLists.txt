# The only module that includes CGAL headers; keep CGAL in as few translation units as possible.
rg_add_module(geometry
  SOURCES src/intersect.cpp src/skeleton.cpp
  PUBLIC_DEPS routegraph::model
  PRIVATE_DEPS CGAL::CGAL)
