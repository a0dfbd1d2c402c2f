add_subdirectory(wizard)
