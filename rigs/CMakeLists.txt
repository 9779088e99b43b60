add_subdirectory(indenter)
add_subdirectory(cylinder)
add_subdirectory(amti)
