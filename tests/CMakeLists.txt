# One folder of tests per module; a folder is included once it has its CMakeLists.txt.
foreach(d core closed cli install quantity scene spectrum stepper notebooks python bifurcation)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${d}/CMakeLists.txt)
    add_subdirectory(${d})
  endif()
endforeach()
