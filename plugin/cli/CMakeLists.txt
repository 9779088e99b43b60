add_executable(kneewear_cli
  main.cc
  contact_demo.cc
  contact_bench.cc
  validate_cylinder.cc
  cylinder_bench.cc
  run_study.cc
  check_study.cc
  import_osim.cc
  export_worn.cc
  measure_scan.cc
  compare_run.cc
  verify_fe.cc
  mesh_implant.cc
  list_rigs.cc
  cycle_bench.cc
  sweep.cc
  calibrate.cc
)
set_target_properties(kneewear_cli PROPERTIES OUTPUT_NAME kneewear)
target_link_libraries(kneewear_cli PRIVATE kneewear kneewear_rig_indenter kneewear_rig_cylinder kneewear_rigs CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_options(kneewear_cli PRIVATE -Wall -Wextra)
# build/bin/kneewear finds build/share/kneewear as an installed one finds
# PREFIX/share/kneewear (plugin/common/installation.h).
set_target_properties(kneewear_cli PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

install(TARGETS kneewear_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
