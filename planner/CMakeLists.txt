# porter_planner: stage I (reduced system, cooperative space, steering/, planners, trajectory). Depends on core.
add_library(porter_planner
  planner_module.cpp
  roadmap.cpp
  budget.cpp
  planner.cpp
  visibility_prm.cpp
  basic_prm.cpp
  rrt_connect.cpp
  path.cpp
  reduced_system.cpp
  cooperative_space.cpp
  reduced_space.cpp
  path_planning.cpp
  path_failure.cpp
  guide_path.cpp
  clearance_field.cpp
  steering/local_path.cpp
  steering/bezier_steering.cpp
  steering/reeds_shepp.cpp
  steering/straight_line.cpp
  steering/steering_registry.cpp
  steering/steering_memo.cpp
)
target_link_libraries(porter_planner PUBLIC porter_core)
