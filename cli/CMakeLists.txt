add_executable(porter
  main.cpp
  info_command.cpp
  plan_command.cpp
  options.cpp
)
target_link_libraries(porter PRIVATE porter_animation)
target_compile_definitions(porter PRIVATE PORTER_VERSION="${PROJECT_VERSION}")
