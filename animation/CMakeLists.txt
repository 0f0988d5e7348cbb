# porter_animation: stage II and III (motion library, locomotion, ik/, tuning, pipeline, export).
add_library(porter_animation
  animation_module.cpp
  motion/bvh.cpp
  motion/clip_analysis.cpp
)
target_link_libraries(porter_animation PUBLIC porter_planner PRIVATE Qhull::qhull_r)
