# Cross-checks of the material-mesh time-stepper, one ctest per check group.
add_executable(test_stepper test_stepper.c)
target_link_libraries(test_stepper PRIVATE growphase_static)
foreach(g reference relaxation growth two_part mixed active order properties stability)
  add_test(NAME stepper_${g} COMMAND test_stepper ${g})
  set_tests_properties(stepper_${g} PROPERTIES TIMEOUT 600 LABELS stepper)
endforeach()
