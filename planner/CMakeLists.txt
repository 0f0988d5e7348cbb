# porter_planner: stage I (reduced system, cooperative space, steering/, planners, trajectory). Depends on core.
add_library(porter_planner
  planner_module.cpp
)
target_link_libraries(porter_planner PUBLIC porter_core)
