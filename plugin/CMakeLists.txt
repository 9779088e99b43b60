add_library(kneewear
  common/fork_join.cc
  numerics/root_finding.cc
  common/fnv1a.cc
  common/subprocess.cc
  common/installation.cc
  common/message_text.cc
  common/folder_lock.cc
  common/peak_memory.cc
  units/units.cc
  mesh/surface_mesh.cc
  mesh/ply_header.cc
  mesh/mesh_writer.cc
  mesh/mesh_generators.cc
  mesh/triangle_bvh.cc
  mesh/layer_thickness.cc
  mesh/placement.cc
  mesh/flexion_axis.cc
  material/foundation_material.cc
  damage/damage_field.cc
  damage/creep.cc
  damage/cross_shear.cc
  damage/law_curve.cc
  damage/wear_law.cc
  io/law_registry.cc
  damage/damage_analysis.cc
  evolution/evolution_rule.cc
  driver/damage_driver.cc
  driver/checkpoint.cc
  numerics/periodic_spline.cc
  io/waveforms.cc
  io/study.cc
  io/study_section.cc
  io/study_inputs.cc
  io/osim/osim_import.cc
  io/result_files.cc
  machine/waveform_axis.cc
  machine/quasi_static_equilibrium.cc
  machine/equilibrium_step.cc
  machine/equilibrium_line_search.cc
  machine/equilibrium_fallbacks.cc
  machine/equilibrium_continuation.cc
  machine/pseudo_transient.cc
  machine/knee_kinematics.cc
  machine/relative_kinematics.cc
  machine/restraint_spring.cc
  machine/tibial_axes.cc
  machine/knee_implant.cc
  machine/knee_study.cc
  mesh/closed_solid.cc
  mesh/implant_geometry.cc
  contact/contact_report.cc
  contact/rigid_shape.cc
  contact/elastic_foundation_contact.cc
  run/figures.cc
  run/study_run.cc
  run/kinematics_comparison.cc
  run/study_check.cc
  sweep/sweep_design.cc
  sweep/sweep_runner.cc
  calibration/wear_calibration.cc
  measure/worn_surface.cc
  measure/point_index.cc
  measure/scan_points.cc
  measure/scan_registration.cc
  measure/scan_depth.cc
  measure/scan_measure.cc
  measure/damage_comparison.cc
  measure/gravimetric.cc
  measure/run_damage.cc
  fe/layer_mesh.cc
  fe/wedge_element.cc
  fe/linear_elastic_layer.cc
  fe/layer_contact.cc
  fe/stress_invariants.cc
  fe/fe_verification.cc
)
add_library(kneewear::kneewear ALIAS kneewear)
target_include_directories(kneewear PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/kneewear>)
# Eigen is in the interface: the FE layer's and the solver kernels' headers take its types.
target_link_libraries(kneewear PUBLIC SimTKsimbody SimTKmath SimTKcommon nlohmann_json::nlohmann_json Eigen3::Eigen PRIVATE assimp::assimp tomlplusplus::tomlplusplus Boost::headers nanoflann::nanoflann CHOLMOD::CHOLMOD ${CMAKE_DL_LIBS})
# Every consumer of kneewear includes Simbody: undo any -DNDEBUG its build
# type adds (the option follows the flags on the command line, so it wins).
target_compile_options(kneewear PUBLIC -UNDEBUG)
# Calls inside the shared library bind directly (no interposition through the PLT).
target_compile_options(kneewear PRIVATE -Wall -Wextra -fno-semantic-interposition)
# The contact's ray casts and candidate gathering, most of a run's time, are
# about 9 % faster at -O3 than at the optimized build types' -O2, with
# byte-identical results (no -ffast-math: the same operations in the same
# order). Later on the command line, so it wins.
set_source_files_properties(contact/elastic_foundation_contact.cc contact/contact_report.cc mesh/triangle_bvh.cc PROPERTIES
  COMPILE_OPTIONS "$<$<OR:$<CONFIG:Release>,$<CONFIG:RelWithDebInfo>>:-O3>")
set_source_files_properties(common/installation.cc PROPERTIES COMPILE_DEFINITIONS
  "KNEEWEAR_INSTALL_DATA_DIR=\"${CMAKE_INSTALL_FULL_DATADIR}/kneewear\"")

install(TARGETS kneewear EXPORT kneewearTargets
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
# The solver's kernels stay internal: their interface is Eigen's, a private dependency.
install(DIRECTORY ./ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/kneewear
        FILES_MATCHING PATTERN "*.h" PATTERN "cli" EXCLUDE PATTERN "pseudo_transient.h" EXCLUDE
        PATTERN "equilibrium_step.h" EXCLUDE PATTERN "equilibrium_support.h" EXCLUDE)
