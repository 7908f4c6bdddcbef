rg_add_module(localization
  SOURCES src/generalizer.cpp src/width_estimator.cpp src/localizer.cpp src/trace.cpp src/view.cpp
  PUBLIC_DEPS routegraph::drives routegraph::model)
