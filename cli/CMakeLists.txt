add_executable(noisegen
  main.cpp)
target_link_libraries(noisegen PRIVATE noisegen::core noisegen_warnings CLI11::CLI11
                                       nlohmann_json::nlohmann_json)
