rg_add_module(routing
  SOURCES src/planner.cpp src/instructions.cpp src/assistant.cpp
  PUBLIC_DEPS routegraph::model)
