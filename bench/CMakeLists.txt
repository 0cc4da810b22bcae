
add_executable(bench_closed bench_closed.c)
target_link_libraries(bench_closed PRIVATE growphase_static)
