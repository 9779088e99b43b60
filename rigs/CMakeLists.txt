add_subdirectory(indenter)
