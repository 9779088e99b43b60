cmake_minimum_required(VERSION 3.18)
project(kneewear VERSION 0.1.0 LANGUAGES CXX)

# Debian's Simbody 3.7 is built without NDEBUG and StateImpl's layout depends
# on it: a translation unit that includes Simbody with NDEBUG defined crashes in
# realizeTopology(). Strip it from every configuration before any target exists.
foreach(config RELEASE RELWITHDEBINFO MINSIZEREL DEBUG)
  foreach(lang CXX C)
    string(REGEX REPLACE "(^| )[-/]DNDEBUG( |$)" " "
      CMAKE_${lang}_FLAGS_${config} "${CMAKE_${lang}_FLAGS_${config}}")
    set(CMAKE_${lang}_FLAGS_${config} "${CMAKE_${lang}_FLAGS_${config}}"
      CACHE STRING "Flags for ${config} (NDEBUG stripped: Simbody ABI)" FORCE)
  endforeach()
endforeach()

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

option(KNEEWEAR_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(KNEEWEAR_TSAN "Build with ThreadSanitizer (the threaded contact search)" OFF)
option(KNEEWEAR_BUILD_TESTS "Build the GoogleTest suite" ON)
option(KNEEWEAR_FUZZ "Build only the library and the libFuzzer targets (clang; scripts/fuzz)" OFF)
# Shared libraries: one rig registry per process, which rig plug-ins loaded by
# the command (dlopen) register into (rigs/registry.h).
set(BUILD_SHARED_LIBS ON)

if(KNEEWEAR_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

if(KNEEWEAR_TSAN)
  add_compile_options(-fsanitize=thread)
  add_link_options(-fsanitize=thread)
endif()

if(KNEEWEAR_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "KNEEWEAR_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Simbody 3.7 REQUIRED CONFIG)
find_package(assimp REQUIRED CONFIG)
find_package(CLI11 REQUIRED CONFIG)
find_package(nlohmann_json 3 REQUIRED CONFIG)
find_package(Boost 1.74 REQUIRED)
find_package(tomlplusplus 3 REQUIRED CONFIG)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nanoflann 1.4 REQUIRED CONFIG)
list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
find_package(CHOLMOD REQUIRED)  # cmake/FindCHOLMOD.cmake: SuiteSparse 5.12 ships no CMake config

# Install directories for every subdirectory (before any target uses them).
include(GNUInstallDirs)
# The installed command and tests find the installed libraries beside them.
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
# The version for code built against kneewear (rig plug-ins check it).
configure_file(cmake/kneewear_version.h.in ${PROJECT_BINARY_DIR}/generated/kneewear_version.h @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/generated/kneewear_version.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/kneewear)

# The build tree's data directory, laid out as the installed one: links to
# the sources, so an edited study or script is seen without reconfiguring.
file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/share/kneewear)
foreach(dir scripts rigs meshes)
  file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${dir} ${PROJECT_BINARY_DIR}/share/kneewear/${dir} SYMBOLIC)
endforeach()

add_subdirectory(plugin)
if(KNEEWEAR_FUZZ)
  add_subdirectory(tests/fuzz)
  return()
endif()
add_subdirectory(rigs)
add_subdirectory(plugin/cli)

if(KNEEWEAR_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

include(CMakePackageConfigHelpers)
# The command's shipped files, in the source tree's layout so the example
# studies' relative paths resolve (plugin/common/installation.h).
set(KNEEWEAR_DATA_DESTINATION ${CMAKE_INSTALL_DATADIR}/kneewear)
install(FILES scripts/plot_knee.py scripts/plot_cylinder.py scripts/plot_check.py scripts/plot_sweep.py scripts/plot_measure.py scripts/plot_compare.py scripts/plot_verify_fe.py
        scripts/make_synthetic_scan.py DESTINATION ${KNEEWEAR_DATA_DESTINATION}/scripts)
install(FILES rigs/amti/default.toml rigs/amti/default_waveforms.csv rigs/amti/invivo_like_waveforms.csv DESTINATION ${KNEEWEAR_DATA_DESTINATION}/rigs/amti)
install(PROGRAMS rigs/amti/scan_round_trip.sh DESTINATION ${KNEEWEAR_DATA_DESTINATION}/rigs/amti)
install(FILES rigs/iso14243/default.toml rigs/iso14243/default_waveforms.csv rigs/iso14243/invivo_like_waveforms.csv
        DESTINATION ${KNEEWEAR_DATA_DESTINATION}/rigs/iso14243)
install(FILES rigs/pin_on_plate/default.toml DESTINATION ${KNEEWEAR_DATA_DESTINATION}/rigs/pin_on_plate)
install(DIRECTORY rigs/amti/sweeps/ DESTINATION ${KNEEWEAR_DATA_DESTINATION}/rigs/amti/sweeps FILES_MATCHING PATTERN "*.toml")
install(DIRECTORY meshes/default/ DESTINATION ${KNEEWEAR_DATA_DESTINATION}/meshes/default FILES_MATCHING PATTERN "*.stl")
install(DIRECTORY examples/ DESTINATION ${KNEEWEAR_DATA_DESTINATION}/examples)
install(FILES rigs/README.md DESTINATION ${KNEEWEAR_DATA_DESTINATION}/rigs)
install(EXPORT kneewearTargets NAMESPACE kneewear::
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/kneewear)
configure_package_config_file(cmake/kneewearConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/kneewearConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/kneewear)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/kneewearConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/kneewearConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/kneewearConfigVersion.cmake
              cmake/FindCHOLMOD.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/kneewear)
