add_test(NAME cli.bad_input COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_bad_input.sh $<TARGET_FILE:growphase_cli>)
add_test(NAME cli.json COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_json.sh $<TARGET_FILE:growphase_cli>)
add_test(NAME cli.sweep COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_sweep.sh $<TARGET_FILE:growphase_cli>)
