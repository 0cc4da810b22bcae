# Cross-checks of the material-mesh time-stepper, one ctest per check group.
add_executable(test_stepper test_stepper.c)
target_link_libraries(test_stepper PRIVATE growphase_static)
target_include_directories(test_stepper PRIVATE ${CMAKE_SOURCE_DIR}/src) # the private test knobs (stepper_test.h)
foreach(g reference relaxation growth two_part mixed active order properties stability moduli paths ark arkode adaptive split ends timeerr timebound richardson)
  add_test(NAME stepper.${g} COMMAND test_stepper ${g})
  set_tests_properties(stepper.${g} PROPERTIES TIMEOUT 600 LABELS stepper)
endforeach()
# simulate [SCENE]: scenes by name or path, overrides, t_end from the scene.
add_test(NAME stepper.simulate_scene
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_simulate_scene.sh $<TARGET_FILE:growphase_cli>
                 ${CMAKE_SOURCE_DIR}/data/scenes)
set_tests_properties(stepper.simulate_scene PROPERTIES TIMEOUT 300 LABELS stepper)
# validate on the FEniCS peer's committed trajectories (bench/fenics_peer.py; no dolfin needed here).
add_test(NAME stepper.validate_fenics
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_validate_fenics.sh $<TARGET_FILE:growphase_cli>
                 ${CMAKE_SOURCE_DIR}/data/figures)
set_tests_properties(stepper.validate_fenics PROPERTIES TIMEOUT 300 LABELS stepper)
# GSL-using library functions from two threads at once equal the serial results (core/gsl_init.c).
find_package(Threads REQUIRED)
add_executable(test_gsl_threads test_gsl_threads.c)
target_link_libraries(test_gsl_threads PRIVATE growphase_static Threads::Threads)
add_test(NAME core.gsl_threads COMMAND test_gsl_threads)
set_tests_properties(core.gsl_threads PROPERTIES TIMEOUT 300 LABELS stepper)
