add_executable(kneewear_cli
  main.cc
  contact_demo.cc
  contact_bench.cc
  validate_cylinder.cc
  cylinder_bench.cc
  run_study.cc
  mesh_implant.cc
  list_rigs.cc
  cycle_bench.cc
  figures.cc
)
set_target_properties(kneewear_cli PROPERTIES OUTPUT_NAME kneewear)
target_link_libraries(kneewear_cli PRIVATE kneewear kneewear_rig_indenter kneewear_rig_cylinder kneewear_rigs CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_options(kneewear_cli PRIVATE -Wall -Wextra)
target_compile_definitions(kneewear_cli PRIVATE
  KNEEWEAR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

install(TARGETS kneewear_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
