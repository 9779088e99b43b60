add_library(kneewear_rig_indenter sphere_indenter.cc)
target_include_directories(kneewear_rig_indenter PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/..>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/kneewear/rigs>)
target_link_libraries(kneewear_rig_indenter PUBLIC kneewear)
target_compile_options(kneewear_rig_indenter PRIVATE -Wall -Wextra)
set_target_properties(kneewear_rig_indenter PROPERTIES EXPORT_NAME rig_indenter)
