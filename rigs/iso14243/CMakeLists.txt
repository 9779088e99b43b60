add_library(kneewear_rig_iso14243 iso14243_station.cc iso14243_study.cc)
target_include_directories(kneewear_rig_iso14243 PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/..>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/kneewear/rigs>)
target_link_libraries(kneewear_rig_iso14243 PUBLIC kneewear)
target_compile_options(kneewear_rig_iso14243 PRIVATE -Wall -Wextra)
set_target_properties(kneewear_rig_iso14243 PROPERTIES EXPORT_NAME rig_iso14243)
