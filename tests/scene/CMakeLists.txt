add_executable(test_scene test_scene.c)
target_link_libraries(test_scene PRIVATE growphase_static)
add_test(NAME scene.files_and_errors COMMAND test_scene ${CMAKE_SOURCE_DIR}/data/scenes)
