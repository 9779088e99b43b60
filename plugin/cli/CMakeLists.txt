add_executable(kneewear_cli
  main.cc
  contact_demo.cc
  contact_bench.cc
)
set_target_properties(kneewear_cli PROPERTIES OUTPUT_NAME kneewear)
target_link_libraries(kneewear_cli PRIVATE kneewear kneewear_rig_indenter CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_options(kneewear_cli PRIVATE -Wall -Wextra)

install(TARGETS kneewear_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
