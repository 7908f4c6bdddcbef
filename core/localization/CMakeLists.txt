rg_add_module(localization
  SOURCES src/generalizer.cpp src/width_estimator.cpp
  PUBLIC_DEPS routegraph::drives)
