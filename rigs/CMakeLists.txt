add_subdirectory(indenter)
add_subdirectory(cylinder)
add_subdirectory(amti)
add_subdirectory(iso14243)
add_subdirectory(pin_on_plate)

# The registry: every study-driven rig, by name.
add_library(kneewear_rigs registry.cc)
target_include_directories(kneewear_rigs PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/kneewear/rigs>)
target_link_libraries(kneewear_rigs PUBLIC kneewear_rig_amti kneewear_rig_iso14243 kneewear_rig_pin_on_plate PRIVATE ${CMAKE_DL_LIBS})
target_compile_options(kneewear_rigs PRIVATE -Wall -Wextra)
set_target_properties(kneewear_rigs PROPERTIES EXPORT_NAME rigs)

# The registry and the shipped rigs, for programs outside this repository:
# kneewear::rigs (the registry with the AMTI and ISO 14243-1 stations and the
# pin-on-plate tester), kneewear::rig_amti, ::rig_iso14243, ::rig_pin_on_plate,
# ::rig_cylinder, ::rig_indenter.
install(TARGETS kneewear_rigs kneewear_rig_amti kneewear_rig_iso14243 kneewear_rig_pin_on_plate kneewear_rig_cylinder kneewear_rig_indenter
        EXPORT kneewearTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY ./ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/kneewear/rigs FILES_MATCHING PATTERN "*.h"
        PATTERN "expected" EXCLUDE)
