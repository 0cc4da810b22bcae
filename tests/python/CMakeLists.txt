# pytest on the Python package (Debian's python3-pytest), from the build tree, against the CLI.
if(GP_PYTHON)
  foreach(case eval spectrum simulate bad_input threads readme docstrings install)
    add_test(NAME python.${case}
             COMMAND ${GP_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_${case}.py)
    set_tests_properties(python.${case} PROPERTIES TIMEOUT 300
      ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;GROWPHASE_CLI=$<TARGET_FILE:growphase_cli>;GP_BUILD_DIR=${CMAKE_BINARY_DIR};PYTHONDONTWRITEBYTECODE=1")
  endforeach()
  # progress= callbacks (cffi def_extern): called with the run's own times, cancel, exceptions raised again;
  # track's result member by member against `growphase track --json`
  foreach(case progress track)
    add_test(NAME python.${case}
             COMMAND ${GP_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_${case}.py)
    set_tests_properties(python.${case} PROPERTIES TIMEOUT 300
      ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;GROWPHASE_CLI=$<TARGET_FILE:growphase_cli>;GP_BUILD_DIR=${CMAKE_BINARY_DIR};PYTHONDONTWRITEBYTECODE=1")
  endforeach()
endif()
# gp.orbit and gp.boundary (growphase/_bif.py) against the CLI's orbit and boundary --json.
if(GP_PYTHON)
  add_test(NAME python.bif
           COMMAND ${GP_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_bif.py)
  set_tests_properties(python.bif PROPERTIES TIMEOUT 600
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;GROWPHASE_CLI=$<TARGET_FILE:growphase_cli>;GP_BUILD_DIR=${CMAKE_BINARY_DIR};PYTHONDONTWRITEBYTECODE=1")
endif()
