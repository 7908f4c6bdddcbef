rg_add_module(validation
  SOURCES src/issue.cpp src/registry.cpp src/validate.cpp src/ambiguity.cpp
          src/checks/common.cpp src/checks/references.cpp src/checks/geometry.cpp
          src/checks/corridors.cpp src/checks/topology.cpp src/checks/georef.cpp
          src/checks/levels.cpp src/checks/ambiguity.cpp src/localizability.cpp
  PUBLIC_DEPS routegraph::model
  PRIVATE_DEPS routegraph::geometry routegraph::geo)
