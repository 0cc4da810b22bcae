# One folder of tests per module; a folder is included once it has its CMakeLists.txt.
foreach(d closed cli install scene spectrum stepper bifurcation notebooks)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${d}/CMakeLists.txt)
    add_subdirectory(${d})
  endif()
endforeach()
