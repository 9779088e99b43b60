add_subdirectory(indenter)
add_subdirectory(cylinder)
