add_library(kneewear_rig_iso14243 iso14243_station.cc iso14243_study.cc)
target_include_directories(kneewear_rig_iso14243 PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(kneewear_rig_iso14243 PUBLIC kneewear)
target_compile_options(kneewear_rig_iso14243 PRIVATE -Wall -Wextra)
