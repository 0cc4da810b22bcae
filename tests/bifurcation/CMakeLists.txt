# Bifurcation tests: the semi-discrete model against the spectrum's closed forms,
# Lyapunov coefficients against the Hopf normal form and the Brusselator, orbits
# against long runs of the same ODE.
add_executable(test_bifurcation test_bifurcation.c)
target_link_libraries(test_bifurcation PRIVATE growphase_static)
foreach(c model neumann jacobian normal_form brusselator lyapunov_s3 orbit_brusselator orbit_tissue boundary bad_input integrator_bdf fold_bautin driver period_doubling torus damped_newton boundary_l1)
  add_test(NAME bifurcation.${c} COMMAND test_bifurcation ${c})
  set_tests_properties(bifurcation.${c} PROPERTIES TIMEOUT 600 LABELS bifurcation)
endforeach()
# The CLI: JSON shapes of orbit and boundary (orbit near onset from the Hopf guess, N = 24).
add_test(NAME bifurcation.cli_orbit_json COMMAND growphase_cli orbit zeta=2 kappa=0.15 --start hopf --mesh 24 --json)
set_tests_properties(bifurcation.cli_orbit_json PROPERTIES TIMEOUT 600 PASS_REGULAR_EXPRESSION
  "\"hopf\":.*\"criticality\":.\"supercritical\".*\"period\":.*\"floquet_multipliers\":.*\"re\":.*\"im\":.*\"trivial_multiplier_distance\":.*\"stable\":.true")
add_test(NAME bifurcation.cli_boundary_json COMMAND growphase_cli boundary --vary zeta=1.9:2:2 --along kappa --mesh 32 --json)
set_tests_properties(bifurcation.cli_boundary_json PROPERTIES TIMEOUT 600 PASS_REGULAR_EXPRESSION
  "\"points\":.*\"zeta\":.*\"kappa\":.*\"mode_index\":.*\"omega\":.*\"lyapunov\":.*\"events\":.*\"double_hopf\"")
add_test(NAME bifurcation.cli_orbit_imposed_refused COMMAND growphase_cli orbit sigma_b=0.5)
set_tests_properties(bifurcation.cli_orbit_imposed_refused PROPERTIES WILL_FAIL TRUE)
add_test(NAME bifurcation.cli_boundary_missing_along COMMAND growphase_cli boundary zeta=2 --vary zeta=1:2:3)
set_tests_properties(bifurcation.cli_boundary_missing_along PROPERTIES WILL_FAIL TRUE)
# the branch from the Hopf point over kappa (N = 24: four orbits, each with the square-root law beside it)
add_test(NAME bifurcation.cli_orbit_vary COMMAND growphase_cli orbit zeta=2 --vary kappa=0.13:0.16:4 --mesh 24 --json)
set_tests_properties(bifurcation.cli_orbit_vary PROPERTIES TIMEOUT 600 PASS_REGULAR_EXPRESSION
  "\"branch\":.*\"kappa\":.*\"L_amplitude\":.*\"sqrt_law_L_amplitude\":.*\"events\":")
# `run S3` answers where the unstable uniform state goes with the orbit (semi-discrete model, N = 48)
add_test(NAME bifurcation.cli_run_orbit COMMAND growphase_cli run S3)
set_tests_properties(bifurcation.cli_run_orbit PROPERTIES TIMEOUT 600 PASS_REGULAR_EXPRESSION
  "orbit +period 26\\.0[0-9]*, L 19\\.5[0-9.]* \\.\\. 21\\.0[0-9.]* \\(amplitude 0\\.73[0-9]*\\), a stable periodic orbit")
# The P1 time-stepper from a given state, and the orbit's cross-check by it (test_orbit_checks.c).
add_executable(test_orbit_checks test_orbit_checks.c)
target_link_libraries(test_orbit_checks PRIVATE growphase_static)
foreach(c initial_state check_run_s3)
  add_test(NAME bifurcation.orbit_checks_${c} COMMAND test_orbit_checks ${c})
  set_tests_properties(bifurcation.orbit_checks_${c} PROPERTIES TIMEOUT 600 LABELS bifurcation)
endforeach()
# `report` shows S3's orbit beside the trajectory (N = 48 from a start run on N = 32)
add_test(NAME bifurcation.cli_report_orbit COMMAND growphase_cli report --json)
set_tests_properties(bifurcation.cli_report_orbit PROPERTIES TIMEOUT 600 PASS_REGULAR_EXPRESSION
  "\"scene\":.\"S3\".*\"orbit\":.*\"status\":.\"ok\".*\"period\":.26\\.0[0-9]*.*\"L_amplitude\":.0\\.73[0-9]*.*\"stable\":.true.*\"mesh\":.48")
