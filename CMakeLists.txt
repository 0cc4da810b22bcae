# growphase: closed forms, Galerkin spectra and a material-mesh time-stepper for
# the growing active tissue model of Watwani, Kumar and Vasan.
cmake_minimum_required(VERSION 3.18)
project(growphase VERSION 0.2.0 LANGUAGES C)

set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(GP_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(GP_WERROR "Treat warnings as errors" OFF)
option(GP_MPI "Build `growphase sweep` with MPI (mpirun -np K growphase sweep ...)" OFF)
option(GP_STATIC_CLI_DEPS "Link the CLI to the static archives of OpenBLAS, LAPACKE, ARPACK, GSL and inih when they exist (process start-up ~4 ms instead of ~13 ms)" ON)

include(GNUInstallDirs)
find_package(PkgConfig REQUIRED)
pkg_check_modules(GSL REQUIRED IMPORTED_TARGET gsl)
# GSL's pkg-config adds its reference CBLAS (-lgslcblas), which would then win every cblas_* call
# over OpenBLAS; link libgsl alone and let OpenBLAS provide CBLAS.
find_library(GP_LIBGSL NAMES gsl REQUIRED)
add_library(gp_gsl INTERFACE)
target_include_directories(gp_gsl INTERFACE ${GSL_INCLUDE_DIRS})
target_link_libraries(gp_gsl INTERFACE ${GP_LIBGSL})
pkg_check_modules(LAPACKE REQUIRED IMPORTED_TARGET lapacke)
pkg_check_modules(OPENBLAS REQUIRED IMPORTED_TARGET openblas)
pkg_check_modules(ARPACK REQUIRED IMPORTED_TARGET arpack)
pkg_check_modules(CJSON REQUIRED IMPORTED_TARGET libcjson)
pkg_check_modules(INIH REQUIRED IMPORTED_TARGET inih)
# netCDF-4 output (simulate --fields FILE.nc, sweep --out FILE.nc): the CLI needs only the header;
# libnetcdf is loaded with dlopen on first use (src/cli/ncout.h says why).
pkg_check_modules(NETCDF REQUIRED netcdf)

add_compile_definitions(_XOPEN_SOURCE=700)
add_compile_options(-Wall -Wextra -Wshadow -Wstrict-prototypes -Wmissing-prototypes)
if(GP_WERROR)
  add_compile_options(-Werror)
endif()
if(GP_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# The library: every module under src/ except the CLI.  Each module is a folder
# with its sources and private headers; its public header is
# include/growphase/gp_<module>.h.
file(GLOB GP_LIB_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/*/*.c)
list(FILTER GP_LIB_SOURCES EXCLUDE REGEX "/src/cli/")
# Developer convenience: leave out sources matching a regex (a module under construction).
set(GP_SKIP_REGEX "" CACHE STRING "Regex of library sources to leave out (development only)")
if(GP_SKIP_REGEX)
  list(FILTER GP_LIB_SOURCES EXCLUDE REGEX "${GP_SKIP_REGEX}")
endif()
file(GLOB GP_PUBLIC_HEADERS CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/include/growphase/*.h)

set(GP_DEPS gp_gsl PkgConfig::OPENBLAS PkgConfig::LAPACKE PkgConfig::ARPACK PkgConfig::INIH m)
# Optional: SUNDIALS ARKODE for the accurate scheme's `--integrator arkode` (Debian libsundials-dev);
# without it that integrator is refused with a message saying so.
find_path(GP_ARKODE_INCLUDE_DIR arkode/arkode_arkstep.h)
find_library(GP_ARKODE_LIB sundials_arkode)
find_library(GP_NVECSERIAL_LIB sundials_nvecserial)
set(GP_PC_LIBS_PRIVATE "")
if(GP_ARKODE_INCLUDE_DIR AND GP_ARKODE_LIB AND GP_NVECSERIAL_LIB)
  list(APPEND GP_DEPS ${GP_ARKODE_LIB} ${GP_NVECSERIAL_LIB})
  set(GP_HAVE_ARKODE ON)
  set(GP_PC_LIBS_PRIVATE "-lsundials_arkode -lsundials_nvecserial")
  message(STATUS "growphase: SUNDIALS ARKODE found (--integrator arkode)")
else()
  message(STATUS "growphase: SUNDIALS ARKODE not found; --integrator arkode unavailable (install libsundials-dev)")
endif()
# Optional: SUNDIALS CVODE (BDF with the exact Jacobian) for the semi-discrete model's stiff orbit
# integrations (src/bifurcation/stiff.c); without it `orbit` integrates with GSL's explicit rk8pd.
find_path(GP_CVODE_INCLUDE_DIR cvode/cvode.h)
find_library(GP_CVODE_LIB sundials_cvode)
if(GP_CVODE_INCLUDE_DIR AND GP_CVODE_LIB AND GP_NVECSERIAL_LIB)
  list(APPEND GP_DEPS ${GP_CVODE_LIB} ${GP_NVECSERIAL_LIB})
  set(GP_HAVE_CVODE ON)
  string(APPEND GP_PC_LIBS_PRIVATE " -lsundials_cvode -lsundials_nvecserial")
endif()

add_library(growphase_obj OBJECT ${GP_LIB_SOURCES})
set_target_properties(growphase_obj PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(growphase_obj PUBLIC
  $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/include>
  PRIVATE ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(growphase_obj PUBLIC ${GP_DEPS})
target_compile_definitions(growphase_obj PRIVATE GP_VERSION_STRING="${PROJECT_VERSION}")
if(GP_HAVE_ARKODE)
  target_compile_definitions(growphase_obj PRIVATE GP_HAVE_ARKODE=1)
  target_include_directories(growphase_obj PRIVATE ${GP_ARKODE_INCLUDE_DIR})
endif()
if(GP_HAVE_CVODE)
  target_compile_definitions(growphase_obj PRIVATE GP_HAVE_CVODE=1)
  target_include_directories(growphase_obj PRIVATE ${GP_CVODE_INCLUDE_DIR})
endif()

add_library(growphase SHARED $<TARGET_OBJECTS:growphase_obj>)
add_library(growphase_static STATIC $<TARGET_OBJECTS:growphase_obj>)
foreach(t growphase growphase_static)
  target_include_directories(${t} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(${t} PUBLIC ${GP_DEPS})
endforeach()
set_target_properties(growphase PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION 0)
set_target_properties(growphase_static PROPERTIES OUTPUT_NAME growphase)
add_library(growphase::growphase ALIAS growphase)

# The command-line tool, linked statically to the library so that it runs
# from the build tree without LD_LIBRARY_PATH.
file(GLOB GP_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/cli/*.c)
add_executable(growphase_cli ${GP_CLI_SOURCES})
set_target_properties(growphase_cli PROPERTIES OUTPUT_NAME growphase)
target_include_directories(growphase_cli PRIVATE ${CMAKE_SOURCE_DIR}/src ${NETCDF_INCLUDE_DIRS})
target_link_libraries(growphase_cli PRIVATE ${CMAKE_DL_LIBS})
# Start-up: loading the 36 MB shared OpenBLAS (DYNAMIC_ARCH kernel tables to
# relocate) costs a process ~7 ms here, more than a short simulation; linked
# from the static archives Debian ships, `growphase` starts in ~4 ms
# (bench/bench_fenics.py measures the whole process).  The library itself,
# the tests and benchmarks link the shared system libraries as usual.
set(GP_CLI_STATIC_OK OFF)
if(GP_STATIC_CLI_DEPS AND NOT GP_SANITIZE)
  find_library(GP_A_LAPACKE NAMES liblapacke.a)
  find_library(GP_A_OPENBLAS NAMES libopenblas.a HINTS ${OPENBLAS_LIBDIR} NO_DEFAULT_PATH)
  find_library(GP_A_ARPACK NAMES libarpack.a)
  find_library(GP_A_GSL NAMES libgsl.a)
  find_library(GP_A_INIH NAMES libinih.a)
  foreach(a gfortran quadmath gomp)
    execute_process(COMMAND ${CMAKE_C_COMPILER} -print-file-name=lib${a}.a
      OUTPUT_VARIABLE GP_A_${a} OUTPUT_STRIP_TRAILING_WHITESPACE)
  endforeach()
  if(GP_A_LAPACKE AND GP_A_OPENBLAS AND GP_A_ARPACK AND GP_A_GSL AND GP_A_INIH
     AND IS_ABSOLUTE "${GP_A_gfortran}" AND EXISTS "${GP_A_gfortran}"
     AND IS_ABSOLUTE "${GP_A_quadmath}" AND EXISTS "${GP_A_quadmath}")
    set(GP_CLI_STATIC_OK ON)
  else()
    message(STATUS "growphase: static archives of the numerical libraries not all found; the CLI links the shared ones "
                   "(install libgfortran-12-dev and libopenblas-pthread-dev for the faster-starting CLI)")
  endif()
endif()
if(GP_CLI_STATIC_OK)
  find_package(Threads REQUIRED)
  target_sources(growphase_cli PRIVATE $<TARGET_OBJECTS:growphase_obj>)
  target_include_directories(growphase_cli PRIVATE ${CMAKE_SOURCE_DIR}/include ${GSL_INCLUDE_DIRS})
  target_link_libraries(growphase_cli PRIVATE ${GP_A_ARPACK} ${GP_A_LAPACKE} ${GP_A_GSL} ${GP_A_INIH}
    ${GP_A_OPENBLAS} ${GP_A_gfortran} ${GP_A_quadmath} Threads::Threads m PkgConfig::CJSON)
  # Start-up, further (bench/bench_spectrum_default.py, README "spectrum"): SUNDIALS and libgomp from
  # their archives too, libgcc statically, and a position-dependent executable (no 12k relative
  # relocations of OpenBLAS's kernel tables to apply at each start): 8.6 -> 6.3 ms CPU for --version.
  foreach(a arkode cvode nvecserial)
    find_library(GP_A_sun_${a} NAMES libsundials_${a}.a)
  endforeach()
  if(GP_HAVE_ARKODE)
    if(GP_A_sun_arkode AND GP_A_sun_nvecserial)
      target_link_libraries(growphase_cli PRIVATE ${GP_A_sun_arkode} ${GP_A_sun_nvecserial})
    else()
      target_link_libraries(growphase_cli PRIVATE ${GP_ARKODE_LIB} ${GP_NVECSERIAL_LIB})
    endif()
  endif()
  if(GP_HAVE_CVODE)
    if(GP_A_sun_cvode AND GP_A_sun_nvecserial)
      target_link_libraries(growphase_cli PRIVATE ${GP_A_sun_cvode} ${GP_A_sun_nvecserial})
    else()
      target_link_libraries(growphase_cli PRIVATE ${GP_CVODE_LIB} ${GP_NVECSERIAL_LIB})
    endif()
  endif()
  target_link_options(growphase_cli PRIVATE -no-pie -static-libgcc)
  # OpenBLAS's constructor starts its thread pool before main, and the idle worker spins (sched_yield)
  # for ~0.1 s: a second core busy through every short process (a third of `profile`'s CPU; on a loaded
  # machine it competes with the main thread).  The linker routes that one call (memory.o's reference)
  # to __wrap_blas_thread_init (src/cli/main.c), which does nothing before main; OpenBLAS's own lazy
  # start (exec_blas: "blas_server_avail == 0") then starts the pool at the first BLAS call that uses
  # threads.  Only with the pthread archive in which memory.o calls blas_server.o's blas_thread_init.
  execute_process(COMMAND nm -A ${GP_A_OPENBLAS} OUTPUT_VARIABLE GP_OPENBLAS_NM ERROR_QUIET)
  if(GP_OPENBLAS_NM MATCHES "memory\\.o: +U blas_thread_init" AND GP_OPENBLAS_NM MATCHES
     "blas_server\\.o:[0-9a-f]+ T blas_thread_init" AND GP_OPENBLAS_NM MATCHES "blas_server\\.o:[0-9a-f]+ T exec_blas\n")
    target_link_options(growphase_cli PRIVATE -Wl,--wrap=blas_thread_init)
    target_compile_definitions(growphase_cli PRIVATE GP_LAZY_BLAS_THREADS=1)
    message(STATUS "growphase: the CLI starts OpenBLAS's thread pool at its first threaded call")
  endif()
  message(STATUS "growphase: the CLI links the static OpenBLAS, LAPACKE, ARPACK, GSL and inih archives")
else()
  target_link_libraries(growphase_cli PRIVATE growphase_static PkgConfig::CJSON)
endif()
find_package(OpenMP)
if(OpenMP_C_FOUND AND GP_CLI_STATIC_OK AND OpenMP_C_FLAGS STREQUAL "-fopenmp" AND IS_ABSOLUTE "${GP_A_gomp}"
   AND EXISTS "${GP_A_gomp}")
  target_compile_options(growphase_cli PRIVATE -fopenmp)
  target_link_libraries(growphase_cli PRIVATE ${GP_A_gomp} Threads::Threads)
elseif(OpenMP_C_FOUND)
  target_link_libraries(growphase_cli PRIVATE OpenMP::OpenMP_C)
endif()
if(GP_MPI)
  find_package(MPI REQUIRED COMPONENTS C)
  target_link_libraries(growphase_cli PRIVATE MPI::MPI_C)
  target_compile_definitions(growphase_cli PRIVATE GP_HAVE_MPI=1)
endif()
target_compile_definitions(growphase_cli PRIVATE GP_DATADIR="${CMAKE_INSTALL_FULL_DATADIR}/growphase"
  GP_SOURCE_DATADIR="${CMAKE_SOURCE_DIR}/data")

# ---- The Python package `growphase` (python/growphase/): pure Python plus one cffi extension in
# API mode, its declarations in python/growphase/_build_ffi.py.  Built into build/python/growphase/
# (PYTHONPATH=build/python /usr/bin/python3 -c 'import growphase'), installed into Debian's layout
# ${prefix}/lib/python3/dist-packages/growphase.  The extension links the static libgrowphase.a and
# the shared system libraries.  Off under GP_SANITIZE (an ASan-built extension cannot be loaded into
# an interpreter built without it).
set(GP_PYTHON_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter the package is built for (Debian's, with python3-cffi)")
set(GP_PYTHON_FOUND OFF)
if(EXISTS ${GP_PYTHON_EXECUTABLE} AND NOT GP_SANITIZE)
  execute_process(COMMAND ${GP_PYTHON_EXECUTABLE} -c
    "import cffi, numpy, sysconfig, os; i = sysconfig.get_paths()['include']; assert os.path.exists(i + '/Python.h'); print(i + ';' + sysconfig.get_config_var('EXT_SUFFIX'))"
    RESULT_VARIABLE GP_PY_RC OUTPUT_VARIABLE GP_PY_INFO OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(GP_PY_RC EQUAL 0)
    set(GP_PYTHON_FOUND ON)
  endif()
endif()
option(GP_PYTHON "Build the Python package (needs python3-dev, python3-cffi, python3-numpy)" ${GP_PYTHON_FOUND})
if(GP_PYTHON)
  if(NOT GP_PYTHON_FOUND)
    message(FATAL_ERROR "GP_PYTHON: ${GP_PYTHON_EXECUTABLE} with cffi, numpy and Python.h not found (install python3-dev python3-cffi python3-numpy), or build without the sanitizers")
  endif()
  list(GET GP_PY_INFO 0 GP_PY_INCLUDE)
  list(GET GP_PY_INFO 1 GP_PY_SUFFIX)
  set(GP_PY_DIR ${CMAKE_BINARY_DIR}/python/growphase)
  file(GLOB GP_PY_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/python/growphase/*.py)
  list(FILTER GP_PY_SOURCES EXCLUDE REGEX "/_build_ffi\\.py$")
  add_custom_command(OUTPUT ${CMAKE_BINARY_DIR}/python/_gp.c
    COMMAND ${GP_PYTHON_EXECUTABLE} ${CMAKE_SOURCE_DIR}/python/growphase/_build_ffi.py ${CMAKE_BINARY_DIR}/python/_gp.c
    DEPENDS ${CMAKE_SOURCE_DIR}/python/growphase/_build_ffi.py ${GP_PUBLIC_HEADERS} VERBATIM)
  add_library(gp_python MODULE ${CMAKE_BINARY_DIR}/python/_gp.c)
  # cffi's generated code is not ours to make warning-free.
  target_compile_options(gp_python PRIVATE -w)
  target_include_directories(gp_python PRIVATE ${GP_PY_INCLUDE})
  target_link_libraries(gp_python PRIVATE growphase_static)
  set_target_properties(gp_python PROPERTIES PREFIX "" OUTPUT_NAME _gp SUFFIX ${GP_PY_SUFFIX}
    LIBRARY_OUTPUT_DIRECTORY ${GP_PY_DIR})
  # The pure-Python modules, copied next to the extension, and where the package finds the scenes.
  set(GP_PY_COPIES)
  foreach(f ${GP_PY_SOURCES})
    get_filename_component(n ${f} NAME)
    add_custom_command(OUTPUT ${GP_PY_DIR}/${n} COMMAND ${CMAKE_COMMAND} -E copy ${f} ${GP_PY_DIR}/${n} DEPENDS ${f})
    list(APPEND GP_PY_COPIES ${GP_PY_DIR}/${n})
  endforeach()
  file(WRITE ${CMAKE_BINARY_DIR}/python/_config.py.in
    "# Generated by CMake: where the package looks for scene files (as the CLI does).\n"
    "SOURCE_DATADIR = \"@CMAKE_SOURCE_DIR@/data\"\nDATADIR = \"@CMAKE_INSTALL_FULL_DATADIR@/growphase\"\n")
  configure_file(${CMAKE_BINARY_DIR}/python/_config.py.in ${GP_PY_DIR}/_config.py @ONLY)
  add_custom_target(gp_python_files ALL DEPENDS ${GP_PY_COPIES})
  add_dependencies(gp_python gp_python_files)
  install(DIRECTORY ${GP_PY_DIR} DESTINATION lib/python3/dist-packages
    FILES_MATCHING PATTERN "*.py" PATTERN "*${GP_PY_SUFFIX}")
  message(STATUS "growphase: the Python package is built into ${CMAKE_BINARY_DIR}/python")
endif()

# Tests (ctest) and benchmarks (print figures, never assert timings).
include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
add_subdirectory(bench)

# Installation: headers, libraries, the CLI, data, pkg-config and CMake package files.
install(TARGETS growphase growphase_static gp_gsl EXPORT growphaseTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS growphase_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${GP_PUBLIC_HEADERS} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/growphase)
install(DIRECTORY data/scenes data/reference DESTINATION ${CMAKE_INSTALL_DATADIR}/growphase)
install(EXPORT growphaseTargets NAMESPACE growphase:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/growphase)
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/growphaseConfig.cmake.in
  ${CMAKE_BINARY_DIR}/growphaseConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/growphase)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/growphaseConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_BINARY_DIR}/growphaseConfig.cmake ${CMAKE_BINARY_DIR}/growphaseConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/growphase)
configure_file(cmake/growphase.pc.in ${CMAKE_BINARY_DIR}/growphase.pc @ONLY)
install(FILES ${CMAKE_BINARY_DIR}/growphase.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
