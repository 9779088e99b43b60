# A rig of your own, outside kneewear, against its installed package only:
# a pin-on-disc wear tester as a plug-in for the `kneewear` command and as a
# program using the library directly.
#   cmake -S examples/out_of_tree_rig -B b -DCMAKE_PREFIX_PATH=PREFIX -DCMAKE_BUILD_TYPE=Release
#   cmake --build b
#   PREFIX/bin/kneewear rigs --plugin b/libpin_on_disc.so
#   PREFIX/bin/kneewear run examples/out_of_tree_rig/pin_on_disc.toml --plugin b/libpin_on_disc.so --out out
#   b/pin_on_disc_archard examples/out_of_tree_rig/pin_on_disc.toml out-library
# CI builds and runs all three against a temporary prefix (tests/cli/consumer.sh).
cmake_minimum_required(VERSION 3.18)
project(pin_on_disc LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

find_package(kneewear 0.1 REQUIRED CONFIG)

# The rig itself, shared by the plug-in and the program.
add_library(pin_on_disc_rig OBJECT pin_on_disc.cc)
# kneewear::rigs: the registry (and kneewear::kneewear, the library).
target_link_libraries(pin_on_disc_rig PUBLIC kneewear::rigs)

# The plug-in the command loads (dlopen): it registers into the command's
# registry, which lives in kneewear's shared libraries.
add_library(pin_on_disc MODULE plugin.cc)
target_link_libraries(pin_on_disc PRIVATE pin_on_disc_rig)

add_executable(pin_on_disc_archard archard_check.cc)
target_link_libraries(pin_on_disc_archard PRIVATE pin_on_disc_rig)
