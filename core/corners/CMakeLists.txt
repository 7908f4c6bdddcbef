# Corners from a drive (issue 13: out of localization, so that importers do not depend on the
# engine): the incremental route generalizer and its corridor-width estimate.
rg_add_module(corners
  SOURCES src/generalizer.cpp src/width_estimator.cpp
  PUBLIC_DEPS routegraph::drives routegraph::model)
