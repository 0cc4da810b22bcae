add_subdirectory(closed)
