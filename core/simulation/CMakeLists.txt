rg_add_module(simulation
  SOURCES src/simulate.cpp
  PUBLIC_DEPS routegraph::drives routegraph::model)
