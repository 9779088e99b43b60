add_library(kneewear_rig_amti amti_station.cc amti_study.cc)
target_include_directories(kneewear_rig_amti PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(kneewear_rig_amti PUBLIC kneewear)
target_compile_options(kneewear_rig_amti PRIVATE -Wall -Wextra)
