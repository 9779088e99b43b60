# The README's "use the plugin from your own Simbody model", as a complete
# project built against an installed kneewear only:
#   cmake -S examples/sphere_on_layer -B b -DCMAKE_PREFIX_PATH=PREFIX -DCMAKE_BUILD_TYPE=Release
#   cmake --build b && b/sphere_on_layer
# CI builds and runs it against a temporary install prefix (tests/cli/consumer.sh).
cmake_minimum_required(VERSION 3.18)
project(sphere_on_layer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(kneewear 0.1 REQUIRED CONFIG)
add_executable(sphere_on_layer main.cc)
# kneewear::kneewear brings Simbody and adds -UNDEBUG to this target's
# compile flags (Debian's Simbody is built without NDEBUG; see kneewear's
# README): assert() stays active in this target even in Release.
target_link_libraries(sphere_on_layer PRIVATE kneewear::kneewear)
