add_subdirectory(indenter)
add_subdirectory(cylinder)
add_subdirectory(amti)
add_subdirectory(iso14243)

# The registry: every study-driven rig, by name.
add_library(kneewear_rigs registry.cc)
target_include_directories(kneewear_rigs PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(kneewear_rigs PUBLIC kneewear_rig_amti kneewear_rig_iso14243)
target_compile_options(kneewear_rigs PRIVATE -Wall -Wextra)
