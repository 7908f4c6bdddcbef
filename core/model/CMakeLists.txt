rg_add_module(model
  SOURCES src/error.cpp src/graph.cpp src/topology.cpp src/edit.cpp
  PUBLIC_DEPS Eigen3::Eigen)
