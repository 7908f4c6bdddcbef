rg_add_module(model
  SOURCES src/error.cpp src/graph.cpp src/topology.cpp src/edit.cpp src/simplify.cpp src/planar.cpp src/polyline.cpp src/corridor_index.cpp
  PUBLIC_DEPS Eigen3::Eigen)
