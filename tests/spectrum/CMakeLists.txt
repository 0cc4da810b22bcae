# Spectrum tests: Galerkin pencils against independent exact references.
foreach(t imposed_homogeneous active_rho0 active_neumann_exact two_part_exact dense_arpack bad_input scaling track banded_arpack)
  add_executable(test_spectrum_${t} test_${t}.c)
  target_link_libraries(test_spectrum_${t} PRIVATE growphase_static)
  add_test(NAME spectrum.${t} COMMAND test_spectrum_${t})
endforeach()

# The CLI: JSON shape, exit codes of refusals.
add_test(NAME spectrum.cli_json COMMAND growphase_cli spectrum sigma_b=0.5 --modes 3 --json)
set_tests_properties(spectrum.cli_json PROPERTIES
  PASS_REGULAR_EXPRESSION "\"eigenvalues\":.*\"re\":.*-0\\.01203993208463.*\"err\":.*\"mode_index\":.1.*\"neutral_modes\":.1.*\"stable\":.true.*\"oscillatory\":.false.*\"solver\":.\"exact\".*\"method\":.\"closed_form\"")
add_test(NAME spectrum.cli_s3_oscillatory COMMAND growphase_cli spectrum zeta=2 kappa=0.1 --json)
set_tests_properties(spectrum.cli_s3_oscillatory PROPERTIES
  PASS_REGULAR_EXPRESSION "\"stable\":.false,.*\"oscillatory\":.true")
add_test(NAME spectrum.cli_rho_bc_zero_refused COMMAND growphase_cli spectrum zeta=2 rho_bc=zero)
set_tests_properties(spectrum.cli_rho_bc_zero_refused PROPERTIES WILL_FAIL TRUE)
add_test(NAME spectrum.cli_bad_modes_refused COMMAND growphase_cli spectrum sigma_b=0.5 --modes 0)
set_tests_properties(spectrum.cli_bad_modes_refused PROPERTIES WILL_FAIL TRUE)
add_test(NAME spectrum.cli_exact_two_part COMMAND growphase_cli spectrum sigma_b=0.5 E_l=1 E_r=1 eta_l=1.5 gamma_l=1.5 eta_r=1 gamma_r=1 L_l0=10 L_r0=20 --solver exact --json)
set_tests_properties(spectrum.cli_exact_two_part PROPERTIES
  PASS_REGULAR_EXPRESSION "-0\\.00113262132378098.*\"roots_counted\"")
# a small basis on two parts: the drift check at 2N asks for no more modes than that pencil has
# (it asked for 16 of 15 and failed); the modes are then flagged unresolved, as they should be
add_test(NAME spectrum.cli_small_basis_two_part COMMAND growphase_cli spectrum sigma_b=0.5 E_l=1 E_r=1 eta_l=1.5 gamma_l=1.5 L_l0=10 L_r0=20 --basis 8 --json)
set_tests_properties(spectrum.cli_small_basis_two_part PROPERTIES PASS_REGULAR_EXPRESSION "\"resolved\":.false")
add_test(NAME spectrum.cli_scaling COMMAND growphase_cli scaling --eps 0.5:1e-8:8 --json)
set_tests_properties(spectrum.cli_scaling PROPERTIES PASS_REGULAR_EXPRESSION "\"coefficient\":.*\"points\":")
# spectrum.certificates, spectrum.neumann_plane: error bounds and the exact relation on the plane
foreach(t certificates neumann_plane neumann_modes track_no_missed track_neumann scaling_bound)
  add_executable(test_spectrum_${t} test_${t}.c)
  target_link_libraries(test_spectrum_${t} PRIVATE growphase_static)
  add_test(NAME spectrum.${t} COMMAND test_spectrum_${t})
endforeach()
# the bound on the neumann relation's non-real eigenvalues (a private function of count.c)
add_executable(test_spectrum_neumann_complex_bound test_neumann_complex_bound.c)
target_link_libraries(test_spectrum_neumann_complex_bound PRIVATE growphase_static)
target_include_directories(test_spectrum_neumann_complex_bound PRIVATE ${CMAKE_SOURCE_DIR}/src)
add_test(NAME spectrum.neumann_complex_bound COMMAND test_spectrum_neumann_complex_bound)
# the disc about mu* proven to hold only real roots (a private function of count.c)
add_executable(test_spectrum_neumann_real_disc test_neumann_real_disc.c)
target_link_libraries(test_spectrum_neumann_real_disc PRIVATE growphase_static)
target_include_directories(test_spectrum_neumann_real_disc PRIVATE ${CMAKE_SOURCE_DIR}/src)
add_test(NAME spectrum.neumann_real_disc COMMAND test_spectrum_neumann_real_disc)
# track's complex pair counts and merges for rho_bc = neumann against the pencil (uses count.h)
add_executable(test_spectrum_track_neumann_pairs test_track_neumann_pairs.c)
target_link_libraries(test_spectrum_track_neumann_pairs PRIVATE growphase_static)
target_include_directories(test_spectrum_track_neumann_pairs PRIVATE ${CMAKE_SOURCE_DIR}/src)
add_test(NAME spectrum.track_neumann_pairs COMMAND test_spectrum_track_neumann_pairs)
add_executable(test_faults test_faults.c)
target_link_libraries(test_faults PRIVATE growphase_static)
add_test(NAME spectrum.faults COMMAND test_faults)
# Reported losses of stability are where their eigenvalue crosses; count changes from resolution are flagged.
add_test(NAME spectrum.track_located COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_track_located.py
  $<TARGET_FILE:growphase_cli>)
# c >= 0.95: the default against mpmath (rho0) and its suggested command for the neumann cluster
add_test(NAME spectrum.clusters_c095 COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_clusters_c095.py
  $<TARGET_FILE:growphase_cli>)
# the neumann relation's err against its roots by mpmath at 40 digits (a bound, not an estimate)
add_test(NAME spectrum.neumann_err_mp COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_neumann_err_mp.py
  $<TARGET_FILE:growphase_cli>)
# the ladder's ARPACK levels (no certified exact relation) against the dense pencil, complete and by rank
add_test(NAME spectrum.arpack_complete COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_arpack_complete.py
  $<TARGET_FILE:growphase_cli>)
# near the threshold (c = 1 - 1e-3 .. 1e-7), every forced solver and family: err bounds the error (mpmath, exact)
add_test(NAME spectrum.threshold_err_mp COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_threshold_err_mp.py
  $<TARGET_FILE:growphase_cli>)
