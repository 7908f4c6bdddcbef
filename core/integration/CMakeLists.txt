rg_add_module(integration
  SOURCES src/integrator.cpp src/hypothesis.cpp src/sequence.cpp src/score.cpp
  PUBLIC_DEPS routegraph::localization routegraph::drives routegraph::model)
