add_test(NAME cli.bad_input COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_bad_input.sh $<TARGET_FILE:growphase_cli>)
add_test(NAME cli.json COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_json.sh $<TARGET_FILE:growphase_cli>)
add_test(NAME cli.sweep COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_sweep.sh $<TARGET_FILE:growphase_cli>)
if(GP_MPI)
  add_test(NAME cli.sweep_mpi COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_sweep_mpi.sh $<TARGET_FILE:growphase_cli>)
endif()
add_test(NAME cli.run_least_model COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_run.sh $<TARGET_FILE:growphase_cli>)
add_test(NAME cli.validate COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_validate.sh $<TARGET_FILE:growphase_cli>)
add_test(NAME cli.sweep_spectrum COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_sweep_spectrum.sh $<TARGET_FILE:growphase_cli>)
add_test(NAME cli.signals COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_signals.sh $<TARGET_FILE:growphase_cli>)
# Every command's --json against the committed JSON Schema (Debian's python3-jsonschema).
add_test(NAME cli.json_schema COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_schema.py
  $<TARGET_FILE:growphase_cli> ${CMAKE_SOURCE_DIR}/data/schema/growphase.schema.json)
# netCDF-4 field output read back with xarray (Debian's python3-xarray, python3-netcdf4).
add_test(NAME cli.netcdf_fields COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_netcdf.py $<TARGET_FILE:growphase_cli>)
# The rule set of the option parser, command by command (tests/cli/test_table.py describes each case).
foreach(case help repeated inapplicable dash grids)
  add_test(NAME cli.${case} COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_table.py
           $<TARGET_FILE:growphase_cli> ${case})
endforeach()
add_test(NAME cli.readme_usage COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_table.py
         $<TARGET_FILE:growphase_cli> readme ${CMAKE_SOURCE_DIR}/README.md)
# The progress line: on a terminal's stderr only (util-linux script for the terminal; skipped without it).
add_test(NAME cli.progress COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_progress.sh $<TARGET_FILE:growphase_cli>)
set_tests_properties(cli.progress PROPERTIES SKIP_RETURN_CODE 77)
# track (neumann) that refuses in a later interval prints the path it completed, marked, and exits 3.
add_test(NAME cli.track_partial COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_track_partial.py
  $<TARGET_FILE:growphase_cli>)
