add_executable(noisegen
  main.cpp
  field_options.cpp
  progress.cpp
  bench_command.cpp
  emit_command.cpp
  compare_command.cpp
  eval_command.cpp
  list_command.cpp
  render_command.cpp
  stats_command.cpp
  bake_command.cpp
  analyze_command.cpp)
target_include_directories(noisegen PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(noisegen PRIVATE noisegen::core noisegen_warnings CLI11::CLI11)
