add_subdirectory(closed)
add_subdirectory(cli)
add_subdirectory(install)
add_subdirectory(scene)
