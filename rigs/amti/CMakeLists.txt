add_library(kneewear_rig_amti amti_station.cc amti_study.cc)
target_include_directories(kneewear_rig_amti PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/..>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/kneewear/rigs>)
target_link_libraries(kneewear_rig_amti PUBLIC kneewear)
target_compile_options(kneewear_rig_amti PRIVATE -Wall -Wextra)
set_target_properties(kneewear_rig_amti PROPERTIES EXPORT_NAME rig_amti)
