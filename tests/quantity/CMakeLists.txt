# The quantity table (src/quantity/) and the closed forms linked alone.
file(GLOB GP_CLOSED_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/closed/*.c ${CMAKE_SOURCE_DIR}/src/core/*.c)
add_executable(test_quantity_closed_only test_closed_only.c ${GP_CLOSED_CORE_SOURCES})
target_include_directories(test_quantity_closed_only PRIVATE ${CMAKE_SOURCE_DIR}/include ${CMAKE_SOURCE_DIR}/src)
target_compile_definitions(test_quantity_closed_only PRIVATE GP_VERSION_STRING="${PROJECT_VERSION}")
# GSL (Brent, in mixed.c) and libm only: no LAPACKE, OpenBLAS, ARPACK, inih
target_link_libraries(test_quantity_closed_only PRIVATE gp_gsl m)
add_test(NAME quantity.closed_only_link COMMAND test_quantity_closed_only)
add_executable(test_quantity_table test_table.c)
target_link_libraries(test_quantity_table PRIVATE growphase_static)
add_test(NAME quantity.table COMMAND test_quantity_table)
