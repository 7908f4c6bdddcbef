rg_add_module(simulation
  SOURCES src/simulate.cpp src/degrade.cpp src/detour.cpp
  PUBLIC_DEPS routegraph::drives routegraph::model
  PRIVATE_DEPS routegraph::routing)
