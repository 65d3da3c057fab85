add_executable(noisegen
  main.cpp
  progress.cpp
  bench_command.cpp
  emit_command.cpp
  common.cpp
  compare_command.cpp
  eval_command.cpp
  list_command.cpp
  render_command.cpp
  split_options.cpp
  render_form_option.cpp
  matrix_options.cpp
  stats_command.cpp
  bake_command.cpp
  shaping_options.cpp)
target_include_directories(noisegen PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(noisegen PRIVATE noisegen::core noisegen_warnings CLI11::CLI11)
