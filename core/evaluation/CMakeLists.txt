rg_add_module(evaluation
  SOURCES src/evaluate.cpp src/pairing.cpp src/report.cpp
  PUBLIC_DEPS routegraph::localization routegraph::drives routegraph::model)
