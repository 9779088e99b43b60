add_library(kneewear_rig_pin_on_plate pin_on_plate.cc)
target_include_directories(kneewear_rig_pin_on_plate PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/..>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/kneewear/rigs>)
target_link_libraries(kneewear_rig_pin_on_plate PUBLIC kneewear)
target_compile_options(kneewear_rig_pin_on_plate PRIVATE -Wall -Wextra)
set_target_properties(kneewear_rig_pin_on_plate PROPERTIES EXPORT_NAME rig_pin_on_plate)
