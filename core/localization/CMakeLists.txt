rg_add_module(localization
  SOURCES src/localizer.cpp src/estimate.cpp src/shape_localizer.cpp src/cross_check.cpp src/trace.cpp src/engine.cpp src/view.cpp
          src/levels.cpp
  PUBLIC_DEPS routegraph::corners routegraph::drives routegraph::model)
