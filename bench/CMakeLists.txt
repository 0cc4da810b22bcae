
add_executable(bench_closed bench_closed.c)
target_link_libraries(bench_closed PRIVATE growphase_static)
add_executable(bench_stepper bench_stepper.c)
target_link_libraries(bench_stepper PRIVATE growphase_static)
# Spectrum benchmark (prints figures; never asserts timings).
add_executable(bench_spectrum bench_spectrum.c)
target_link_libraries(bench_spectrum PRIVATE growphase_static)

# the private test knobs (src/stepper/stepper_test.h)
target_include_directories(bench_stepper PRIVATE ${CMAKE_SOURCE_DIR}/src)
target_include_directories(bench_spectrum PRIVATE ${CMAKE_SOURCE_DIR}/src) # gp_spectrum_solve_arpack_near
