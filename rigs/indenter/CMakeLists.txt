add_library(kneewear_rig_indenter sphere_indenter.cc)
target_include_directories(kneewear_rig_indenter PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(kneewear_rig_indenter PUBLIC kneewear)
target_compile_options(kneewear_rig_indenter PRIVATE -Wall -Wextra)
