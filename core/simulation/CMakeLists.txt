rg_add_module(simulation
  SOURCES src/simulate.cpp src/degrade.cpp
  PUBLIC_DEPS routegraph::drives routegraph::model)
