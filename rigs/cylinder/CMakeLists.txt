add_library(kneewear_rig_cylinder cylinder_on_plate.cc cylinder_on_plate_closed_form.cc cylinder_validation.cc)
target_include_directories(kneewear_rig_cylinder PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/..>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/kneewear/rigs>)
target_link_libraries(kneewear_rig_cylinder PUBLIC kneewear)
target_compile_options(kneewear_rig_cylinder PRIVATE -Wall -Wextra)
set_target_properties(kneewear_rig_cylinder PROPERTIES EXPORT_NAME rig_cylinder)
