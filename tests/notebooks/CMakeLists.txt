# The notebooks run headless on the Python package of this build (build/python; skipped when it is not
# built, e.g. under GP_SANITIZE) and the committed CSVs under data/figures/ (written by
# notebooks/make_figure_data.sh); a cell that fails fails the test.  Figures go to the
# build tree, not to notebooks/figures/.
foreach(nb paper_figures movies work_precision stability_map eigenfunctions bifurcation)
  add_test(NAME notebooks.${nb}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_notebook.sh
                   ${PROJECT_SOURCE_DIR}/notebooks/${nb}.ipynb ${CMAKE_CURRENT_BINARY_DIR}/${nb})
  set_tests_properties(notebooks.${nb} PROPERTIES
                       SKIP_RETURN_CODE 77 TIMEOUT 900
                       ENVIRONMENT "GP_FIGURE_DATA=${PROJECT_SOURCE_DIR}/data/figures;MPLBACKEND=Agg;PYTHONPATH=${CMAKE_BINARY_DIR}/python")
endforeach()
