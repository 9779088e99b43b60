find_package(GTest REQUIRED)
include(GoogleTest)

# One test executable per component, mirroring plugin/.
# Every test runs in the default suite; those labelled `slow` (not `unit`)
# are left out of the sanitizer run. Those labelled `huge` (the fine insert's
# FE layer) are registered only with -DKNEEWEAR_HUGE_TESTS=ON.
function(kneewear_add_test name source)
  add_executable(${name} ${source})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE kneewear kneewear_rig_indenter kneewear_rig_cylinder kneewear_rigs GTest::gtest_main)
  target_compile_options(${name} PRIVATE -Wall -Wextra)
  target_compile_definitions(${name} PRIVATE
    KNEEWEAR_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}/tmp"
    KNEEWEAR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set(label unit)
  if(ARGN)
    set(label ${ARGN})
  endif()
  # Contact-evaluation budgets (suites named *Budget) are the perf label's.
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120 TEST_FILTER "-*Budget.*" PROPERTIES LABELS ${label})
endfunction()

# The *Budget suites of a test executable, as ctest tests labelled perf:
# bounds on contact evaluations that only a 2x regression trips; CI runs them.
function(kneewear_add_budget_tests name)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120 TEST_FILTER "*Budget.*" PROPERTIES LABELS perf)
endfunction()

file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/tmp)

# A command-line test script: bash SCRIPT KNEEWEAR SOURCE_DIR WORK_DIR [ARGS...],
# its work folder tmp/WORK, with its label and time limit (s).
function(kneewear_add_script_test name script work label timeout)
  add_test(NAME ${name}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${script} $<TARGET_FILE:kneewear_cli> ${PROJECT_SOURCE_DIR}
            ${CMAKE_CURRENT_BINARY_DIR}/tmp/${work} ${ARGN})
  set_tests_properties(${name} PROPERTIES LABELS "${label}" TIMEOUT ${timeout})
endfunction()

# The layer order of plugin/LAYERS: no include points upward.
add_test(NAME layer_order COMMAND ${PROJECT_SOURCE_DIR}/scripts/check_layers ${PROJECT_SOURCE_DIR})
set_tests_properties(layer_order PROPERTIES LABELS unit)
# No function in plugin/ or rigs/ over 120 lines.
add_test(NAME function_length COMMAND ${PROJECT_SOURCE_DIR}/scripts/check_function_length ${PROJECT_SOURCE_DIR})
set_tests_properties(function_length PROPERTIES LABELS unit)
kneewear_add_test(ndebug_guard_test common/ndebug_guard_test.cc)
kneewear_add_test(fork_join_test common/fork_join_test.cc)
kneewear_add_test(root_finding_test numerics/root_finding_test.cc)
kneewear_add_test(units_test units/units_test.cc)
kneewear_add_test(surface_mesh_test mesh/surface_mesh_test.cc)
kneewear_add_test(ply_header_test mesh/ply_header_test.cc)
kneewear_add_test(mesh_generators_test mesh/mesh_generators_test.cc)
kneewear_add_test(triangle_bvh_test mesh/triangle_bvh_test.cc)
kneewear_add_test(layer_thickness_test mesh/layer_thickness_test.cc)
kneewear_add_test(closed_solid_test mesh/closed_solid_test.cc)
kneewear_add_test(placement_test mesh/placement_test.cc)
kneewear_add_test(flexion_axis_test mesh/flexion_axis_test.cc)
kneewear_add_test(foundation_material_test material/foundation_material_test.cc)
kneewear_add_test(damage_field_test damage/damage_field_test.cc)
kneewear_add_test(archard_wear_test damage/archard_wear_test.cc)
kneewear_add_test(creep_test damage/creep_test.cc)
kneewear_add_test(cross_shear_test damage/cross_shear_test.cc)
kneewear_add_test(law_curve_test damage/law_curve_test.cc)
kneewear_add_test(wear_law_test damage/wear_law_test.cc)
kneewear_add_test(law_registry_test io/law_registry_test.cc)
kneewear_add_test(damage_analysis_test damage/damage_analysis_test.cc)
kneewear_add_test(evolution_rule_test evolution/evolution_rule_test.cc)
kneewear_add_test(checkpoint_test driver/checkpoint_test.cc)
kneewear_add_test(damage_driver_test driver/damage_driver_test.cc)
kneewear_add_test(cylinder_on_plate_closed_form_test rigs/cylinder/cylinder_on_plate_closed_form_test.cc)
kneewear_add_test(cylinder_validation_test rigs/cylinder/cylinder_validation_test.cc)
kneewear_add_test(cylinder_wear_laws_test rigs/cylinder/cylinder_wear_laws_test.cc)
kneewear_add_test(pin_on_plate_test rigs/pin_on_plate/pin_on_plate_test.cc)
kneewear_add_test(wear_calibration_test calibration/wear_calibration_test.cc)
kneewear_add_test(periodic_spline_test numerics/periodic_spline_test.cc)
kneewear_add_test(waveforms_test io/waveforms_test.cc)
kneewear_add_test(study_test io/study_test.cc)
kneewear_add_test(result_files_test io/result_files_test.cc)
kneewear_add_test(implant_geometry_test mesh/implant_geometry_test.cc)
kneewear_add_test(amti_station_test rigs/amti/amti_station_test.cc slow)
kneewear_add_budget_tests(amti_station_test)
kneewear_add_test(amti_study_test rigs/amti/amti_study_test.cc)
kneewear_add_test(amti_placement_test rigs/amti/amti_placement_test.cc slow)
kneewear_add_test(study_run_test run/study_run_test.cc)
kneewear_add_test(kinematics_comparison_test run/kinematics_comparison_test.cc)

# The .vtp files must open in a real VTK reader (python3-vtk9). The test
# reruns ResultFiles.* under its own root folder, so the discovered copy of
# that test (ctest -j) never rewrites the file VTK reads.
add_test(NAME vtp_reads_back_in_vtk
  COMMAND sh -c "$<TARGET_FILE:result_files_test> --gtest_filter=ResultFiles.* > /dev/null && /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/io/read_vtp.py ${CMAKE_CURRENT_BINARY_DIR}/tmp/vtp_reads_back_in_vtk/ResultFiles.VtpPvdAndStoAreWellFormed/result_files_test.vtp"
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(vtp_reads_back_in_vtk PROPERTIES LABELS unit ENVIRONMENT "KNEEWEAR_TEST_ROOT=${CMAKE_CURRENT_BINARY_DIR}/tmp/vtp_reads_back_in_vtk")
kneewear_add_test(elastic_foundation_contact_test contact/elastic_foundation_contact_test.cc)
kneewear_add_test(element_response_test contact/element_response_test.cc)
kneewear_add_test(rigid_shape_test contact/rigid_shape_test.cc)
kneewear_add_test(worn_surface_test measure/worn_surface_test.cc)
kneewear_add_test(scan_registration_test measure/scan_registration_test.cc)
kneewear_add_test(scan_depth_test measure/scan_depth_test.cc)
kneewear_add_test(scan_points_test measure/scan_points_test.cc)
kneewear_add_test(damage_comparison_test measure/damage_comparison_test.cc)
kneewear_add_test(gravimetric_test measure/gravimetric_test.cc)
kneewear_add_test(scan_measure_test measure/scan_measure_test.cc)
kneewear_add_test(layer_mesh_test fe/layer_mesh_test.cc)
kneewear_add_test(wedge_element_test fe/wedge_element_test.cc)
kneewear_add_test(linear_elastic_layer_test fe/linear_elastic_layer_test.cc)
kneewear_add_test(layer_contact_test fe/layer_contact_test.cc)
kneewear_add_test(layer_contact_validation_test fe/layer_contact_validation_test.cc slow)
kneewear_add_test(stress_invariants_test fe/stress_invariants_test.cc)
kneewear_add_test(fe_verification_test fe/fe_verification_test.cc)
# The test's counting operator new and delete (malloc and free) trip GCC's
# -Wmismatched-new-delete where they are inlined: a false positive.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(elastic_foundation_contact_test PRIVATE -Wno-mismatched-new-delete)
endif()

# The NDEBUG guard itself: a translation unit that includes kneewear's
# Simbody header with NDEBUG defined must not compile.
add_test(NAME ndebug_guard_rejects_NDEBUG
  COMMAND ${CMAKE_CXX_COMPILER} -std=c++17 -fsyntax-only -DNDEBUG
          -I${PROJECT_SOURCE_DIR}/plugin -I${Simbody_INCLUDE_DIR}
          ${PROJECT_SOURCE_DIR}/plugin/common/simbody.h)
# It must fail on the guard's own #error, not on any compile error.
set_tests_properties(ndebug_guard_rejects_NDEBUG PROPERTIES LABELS unit
  PASS_REGULAR_EXPRESSION "kneewear: NDEBUG is defined, but Debian's Simbody 3.7 is built without it")
kneewear_add_test(restraint_spring_test machine/restraint_spring_test.cc)
kneewear_add_test(quasi_static_equilibrium_test machine/quasi_static_equilibrium_test.cc)
kneewear_add_budget_tests(quasi_static_equilibrium_test)
kneewear_add_test(pseudo_transient_test machine/pseudo_transient_test.cc)
target_link_libraries(pseudo_transient_test PRIVATE Eigen3::Eigen)  # the kernel's interface (an internal header)
kneewear_add_test(equilibrium_step_test machine/equilibrium_step_test.cc)
target_link_libraries(equilibrium_step_test PRIVATE Eigen3::Eigen)
kneewear_add_test(equilibrium_line_search_test machine/equilibrium_line_search_test.cc)
# Plug-ins the registry must refuse: built for another version, registering
# nothing, a NULL version, a registration that throws an int, exit() in a
# constructor (tests/rigs/plugins/bad_plugins.cc).
set(bad_plugins other_version registers_nothing null_version throws_int exits)
foreach(kind ${bad_plugins})
  add_library(test_plugin_${kind} MODULE rigs/plugins/bad_plugins.cc)
  string(TOUPPER ${kind} define)
  target_compile_definitions(test_plugin_${kind} PRIVATE KNEEWEAR_TEST_${define}
    KNEEWEAR_TEST_THIS_VERSION="${PROJECT_VERSION}")
endforeach()
# A working plug-in (the AMTI station as rig "amti-alias"), for the command's tests.
add_library(test_plugin_alias MODULE rigs/plugins/alias_plugin.cc)
target_link_libraries(test_plugin_alias PRIVATE kneewear_rigs)
kneewear_add_test(registry_test rigs/registry_test.cc)
kneewear_add_test(rig_relative_kinematics_test rigs/relative_kinematics_test.cc)
foreach(kind ${bad_plugins})
  add_dependencies(registry_test test_plugin_${kind})
  string(TOUPPER ${kind} define)
  target_compile_definitions(registry_test PRIVATE KNEEWEAR_TEST_PLUGIN_${define}="$<TARGET_FILE:test_plugin_${kind}>")
endforeach()
kneewear_add_test(iso14243_station_test rigs/iso14243/iso14243_station_test.cc slow)
kneewear_add_test(study_inputs_test io/study_inputs_test.cc)
kneewear_add_test(osim_import_test io/osim_import_test.cc)
kneewear_add_test(knee_kinematics_test machine/knee_kinematics_test.cc)
kneewear_add_test(relative_kinematics_test machine/relative_kinematics_test.cc)
kneewear_add_test(knee_implant_test machine/knee_implant_test.cc)

# SIGKILL partway through `kneewear run`, then --resume: the same result files.
kneewear_add_script_test(kneewear_run_survives_sigkill cli/kill_resume.sh kill_resume slow 600)
# The variant-table row that stopped at 2.5 Mc (IE's stiffness negative along
# a worn low-conformity insert at 12 frames): it must complete 5 Mc.
kneewear_add_script_test(kneewear_run_low_conformity_iso_invivo_12fr cli/variant_run.sh low_conformity_iso_invivo_12fr
  slow 900 low-conformity iso14243 invivo_like_waveforms.csv --set run.frames_per_cycle=12)
kneewear_add_script_test(kneewear_run_output_folder_errors cli/output_folder.sh output_folder unit 300)
kneewear_add_script_test(kneewear_export_worn cli/export_worn.sh export_worn unit 300)
kneewear_add_script_test(kneewear_relative_kinematics cli/relative_kinematics.sh relative_kinematics unit 300)
kneewear_add_script_test(kneewear_measure cli/measure.sh measure unit 300)
kneewear_add_script_test(kneewear_scan_round_trip cli/scan_round_trip.sh scan_round_trip unit 900)
# slow: its verify fe runs take minutes each in the sanitizers' Debug build
# (Eigen at -O0); the FE library's own tests run there.
kneewear_add_script_test(kneewear_verify_fe cli/verify_fe.sh verify_fe slow 300)
# The fine insert's FE layer: minutes and about 7 GB, so only on request.
option(KNEEWEAR_HUGE_TESTS "Register the tests labelled huge (the fine insert's FE layer)" OFF)
if(KNEEWEAR_HUGE_TESTS)
  kneewear_add_script_test(kneewear_verify_fe_fine cli/verify_fe_fine.sh verify_fe_fine huge 1800)
endif()
kneewear_add_script_test(kneewear_plugin_consent cli/plugin_consent.sh plugin_consent unit 300 $<TARGET_FILE_DIR:test_plugin_registers_nothing>)
# It holds locks and stops sweeps with runs of 100 simulations: under the
# sanitizers those take minutes, so the sanitizer pass leaves it out.
kneewear_add_script_test(kneewear_one_writer cli/one_writer.sh one_writer "unit;nosanitizer" 300)
kneewear_add_script_test(kneewear_bounds cli/bounds.sh bounds unit 300)
# The default predictions against rigs/expected/ (scripts/regenerate_default_results).
kneewear_add_script_test(kneewear_default_prediction rigs/default_prediction.sh default_prediction unit 300)
kneewear_add_script_test(kneewear_check cli/check.sh check unit 300)
kneewear_add_script_test(kneewear_calibrate_wear cli/calibrate.sh calibrate unit 300)
kneewear_add_test(tibial_axes_test machine/tibial_axes_test.cc)
kneewear_add_test(waveform_axis_test machine/waveform_axis_test.cc)

# Simbody's ElasticFoundationForce and kneewear's contact, on the sphere and
# on the default implant: the bench stops if their forces differ by > 3 %.
add_test(NAME kneewear_bench_contact_matches_simbody
  COMMAND $<TARGET_FILE:kneewear_cli> bench contact --json --seconds 0.001)
set_tests_properties(kneewear_bench_contact_matches_simbody PROPERTIES LABELS unit TIMEOUT 600)
# A named variant goes through a study's placement (its femoral flexion axis)
# and completes its cycle: the bench stops on a solver failure.
add_test(NAME kneewear_bench_cycle_variant
  COMMAND $<TARGET_FILE:kneewear_cli> bench cycle --json --seconds 0.001 --variant coarse)
set_tests_properties(kneewear_bench_cycle_variant PROPERTIES LABELS unit TIMEOUT 600
  PASS_REGULAR_EXPRESSION "\"elements\":2940,.*\"variant\":\"coarse\"")
# The same on the force-controlled station (the rig's example study).
add_test(NAME kneewear_bench_cycle_iso_variant
  COMMAND $<TARGET_FILE:kneewear_cli> bench cycle --json --seconds 0.001 --rig iso14243-1 --variant coarse)
set_tests_properties(kneewear_bench_cycle_iso_variant PROPERTIES LABELS unit TIMEOUT 600
  PASS_REGULAR_EXPRESSION "\"elements\":2940,.*\"rig\":\"iso14243-1\",.*\"variant\":\"coarse\"")
# A rig that reads no [implant] is timed on its example study as it is.
add_test(NAME kneewear_bench_cycle_any_rig
  COMMAND $<TARGET_FILE:kneewear_cli> bench cycle --json --seconds 0.001 --rig pin-on-plate)
set_tests_properties(kneewear_bench_cycle_any_rig PROPERTIES LABELS unit TIMEOUT 600
  PASS_REGULAR_EXPRESSION "\"rig\":\"pin-on-plate\",.*\"variant\":\"example\"")
add_test(NAME kneewear_bench_cycle_variant_needs_an_implant
  COMMAND $<TARGET_FILE:kneewear_cli> bench cycle --seconds 0.001 --rig pin-on-plate --variant coarse)
set_tests_properties(kneewear_bench_cycle_variant_needs_an_implant PROPERTIES LABELS unit TIMEOUT 60
  PASS_REGULAR_EXPRESSION "reads no \\[implant\\]")
kneewear_add_script_test(kneewear_run_hardening cli/hardening.sh hardening unit 600)
add_test(NAME kneewear_installed_command
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/installed.sh ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/tmp/installed)
set_tests_properties(kneewear_installed_command PROPERTIES LABELS unit TIMEOUT 600)
# Slow (a whole outside build); left out of the sanitizer run, whose static
# libraries an unsanitized consumer cannot link.
add_test(NAME kneewear_outside_project
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/consumer.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/tmp/consumer)
set_tests_properties(kneewear_outside_project PROPERTIES LABELS slow TIMEOUT 900)
kneewear_add_test(sweep_design_test sweep/sweep_design_test.cc)
kneewear_add_test(sweep_runner_test sweep/sweep_runner_test.cc)
# A sweep on a real single-node Slurm cluster (needs root and Debian's
# Slurm and munge, which .ci/run installs; skipped otherwise).
add_test(NAME kneewear_sweep_on_slurm
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sweep/slurm_sweep.sh $<TARGET_FILE:kneewear_cli> ${PROJECT_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/tmp/slurm_sweep)
set_tests_properties(kneewear_sweep_on_slurm PROPERTIES LABELS "slow;slurm" TIMEOUT 900 SKIP_RETURN_CODE 77)
