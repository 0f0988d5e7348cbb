# porter_animation: stage II and III (motion library, locomotion, ik/, tuning, pipeline, export).
add_library(porter_animation
  animation_module.cpp
  animation.cpp
  body_world.cpp
  residual_collisions.cpp
  tuning.cpp
  tuning/warp.cpp
  tuning/grasp_loops.cpp
  tuning/adaptability_tuning.cpp
  tuning/grasp_tuning.cpp
  pipeline.cpp
  generate_animation.cpp
  grasp_feasibility.cpp
  motion/bvh.cpp
  export/gltf_export.cpp
  export/bvh_export.cpp
  ik/human_arm_ik.cpp
  ik/robot_arm_ik.cpp
  ik/numeric_arm_ik.cpp
  ik/robot_ik.cpp
  motion/clip_analysis.cpp
  motion/retarget.cpp
  motion/gait_model.cpp
  locomotion/velocity_space.cpp
  locomotion/locomotion_controller.cpp
)
target_link_libraries(porter_animation PUBLIC porter_planner PRIVATE Qhull::qhull_r)
