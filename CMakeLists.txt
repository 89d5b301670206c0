# PLANTCELL: SPH-DEM plant tissue drying for LAMMPS.
#
#   cmake -S . -B build [-DLAMMPS_SOURCE_DIR=/path/to/lammps] && cmake --build build
#
# Builds (1) LAMMPS with the PLANTCELL styles compiled in (build/lammps/lmp, liblammps.so),
# (2) plantcellplugin.so for any PLUGIN-enabled LAMMPS of the same version, (3) the tests (ctest).
cmake_minimum_required(VERSION 3.16)
project(plantcell VERSION 0.1 LANGUAGES C CXX)

if(CMAKE_SOURCE_DIR STREQUAL CMAKE_BINARY_DIR)
  message(FATAL_ERROR "PLANTCELL: build out of source, e.g. cmake -S . -B build")
endif()

set(CMAKE_CXX_STANDARD 11)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(LAMMPS_SOURCE_DIR "" CACHE PATH "LAMMPS source tree (default: Debian's source package)")
option(PLANTCELL_BUILD_LAMMPS "Build a LAMMPS with PLANTCELL compiled in" ON)
option(PLANTCELL_BUILD_TESTS "Build and register the tests" ON)
set(PLANTCELL_PYTHON "/usr/bin/python3" CACHE FILEPATH "Python used for LAMMPS and pytest")
# Sanitizer build (tools/sanitize.sh): e.g. -DPLANTCELL_SANITIZE=address,undefined compiles and
# links LAMMPS, the plugin and the tests with -fsanitize=<list>; empty (default): no change.
set(PLANTCELL_SANITIZE "" CACHE STRING "Sanitizers for LAMMPS, plugin and tests (-fsanitize=)")
# Further LAMMPS packages for the compiled-in LAMMPS, a ;-list of package names, e.g.
# -DPLANTCELL_EXTRA_PACKAGES="RHEO;BPM" (tools/check-lammps-api.sh: the RHEO reference of
# bench/rheo_reference.py); empty (default): only the packages PLANTCELL needs.
set(PLANTCELL_EXTRA_PACKAGES "" CACHE STRING "Further LAMMPS packages to build (;-list, -DPKG_<name>=on)")
if(PLANTCELL_SANITIZE)
  set(plantcell_san_flags
      "-fsanitize=${PLANTCELL_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=undefined")
  foreach(v CMAKE_C_FLAGS CMAKE_CXX_FLAGS CMAKE_EXE_LINKER_FLAGS CMAKE_SHARED_LINKER_FLAGS
            CMAKE_MODULE_LINKER_FLAGS)
    string(APPEND ${v} " ${plantcell_san_flags}")
  endforeach()
endif()
cmake_host_system_information(RESULT PLANTCELL_NPROC QUERY NUMBER_OF_LOGICAL_CORES)

list(APPEND CMAKE_MODULE_PATH "${PROJECT_SOURCE_DIR}/cmake")
include(PlantCellLAMMPS)

set(PLANTCELL_PACKAGE_DIR "${PROJECT_SOURCE_DIR}/src/USER-PLANTCELL")
file(GLOB PLANTCELL_SOURCES CONFIGURE_DEPENDS "${PLANTCELL_PACKAGE_DIR}/*.cpp")
file(GLOB PLANTCELL_HEADERS CONFIGURE_DEPENDS "${PLANTCELL_PACKAGE_DIR}/*.h")

plantcell_resolve_lammps_tree(PLANTCELL_LAMMPS_TREE)
plantcell_lammps_version("${PLANTCELL_LAMMPS_TREE}" PLANTCELL_LAMMPS_VERSION)
message(STATUS "PLANTCELL: LAMMPS ${PLANTCELL_LAMMPS_VERSION} from ${PLANTCELL_LAMMPS_TREE}")

find_package(MPI REQUIRED COMPONENTS CXX)

# --------------------------------------------------------------------------------------------
# (1) LAMMPS with PLANTCELL compiled in
set(PLANTCELL_LAMMPS_BINARY_DIR "${CMAKE_BINARY_DIR}/lammps")
if(PLANTCELL_BUILD_LAMMPS)
  set(overlay "${CMAKE_BINARY_DIR}/lammps-tree")
  plantcell_overlay("${PLANTCELL_LAMMPS_TREE}" "${overlay}" "${PLANTCELL_PACKAGE_DIR}"
                    ${PLANTCELL_LAMMPS_VERSION})
  set(plantcell_packages MOLECULE PLUGIN PYTHON SPH EXTRA-FIX)
  set(plantcell_extra_packages "")
  foreach(pkg IN LISTS PLANTCELL_EXTRA_PACKAGES)
    string(TOUPPER "${pkg}" pkg)
    if(NOT IS_DIRECTORY "${PLANTCELL_LAMMPS_TREE}/src/${pkg}")
      message(FATAL_ERROR "PLANTCELL: PLANTCELL_EXTRA_PACKAGES: no package ${pkg} in "
                          "${PLANTCELL_LAMMPS_TREE}/src")
    endif()
    list(APPEND plantcell_extra_packages ${pkg})
  endforeach()
  set(plantcell_package_options "")
  foreach(pkg IN LISTS plantcell_packages plantcell_extra_packages)
    list(APPEND plantcell_package_options -DPKG_${pkg}=on)
  endforeach()
  # a package dropped from the list since the last configure: off again (LAMMPS caches PKG_*)
  foreach(pkg IN LISTS PLANTCELL_EXTRA_PACKAGES_CONFIGURED)
    if(NOT pkg IN_LIST plantcell_extra_packages AND NOT pkg IN_LIST plantcell_packages)
      list(APPEND plantcell_package_options -DPKG_${pkg}=off)
    endif()
  endforeach()
  set(PLANTCELL_LAMMPS_OPTIONS
      -DCMAKE_BUILD_TYPE=Release -DBUILD_MPI=on -DBUILD_OMP=off -DBUILD_SHARED_LIBS=on
      -DLAMMPS_EXCEPTIONS=on -DLAMMPS_SIZES=smallbig
      ${plantcell_package_options}
      -DPython_EXECUTABLE=${PLANTCELL_PYTHON} -DPYTHON_EXECUTABLE=${PLANTCELL_PYTHON}
      -DWITH_PNG=on -DWITH_JPEG=off -DWITH_FFMPEG=off -DWITH_GZIP=on
      -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER} -DCMAKE_C_COMPILER=${CMAKE_C_COMPILER})
  # RHEO calls LAPACK (dpotrf, dpotri), but LAMMPS 4Feb2025's CMake links the LAPACK it finds only
  # for other packages, and Debian's source tree has no bundled lib/linalg to fall back on: link
  # the system's LAPACK into every LAMMPS target (reset when RHEO leaves the list).
  if("RHEO" IN_LIST plantcell_extra_packages)
    find_package(LAPACK)
    if(NOT LAPACK_FOUND)
      message(FATAL_ERROR "PLANTCELL: the RHEO package needs LAPACK and BLAS (Debian: liblapack-dev)")
    endif()
    string(REPLACE ";" " " plantcell_lapack "${LAPACK_LIBRARIES}")
    list(APPEND PLANTCELL_LAMMPS_OPTIONS "-DCMAKE_CXX_STANDARD_LIBRARIES=${plantcell_lapack}")
  elseif("RHEO" IN_LIST PLANTCELL_EXTRA_PACKAGES_CONFIGURED)
    list(APPEND PLANTCELL_LAMMPS_OPTIONS "-DCMAKE_CXX_STANDARD_LIBRARIES=")
  endif()
  if(PLANTCELL_SANITIZE)    # same flags and build type as ours (later -D wins)
    list(APPEND PLANTCELL_LAMMPS_OPTIONS -DCMAKE_BUILD_TYPE=${CMAKE_BUILD_TYPE}
         "-DCMAKE_C_FLAGS=${CMAKE_C_FLAGS}" "-DCMAKE_CXX_FLAGS=${CMAKE_CXX_FLAGS}"
         "-DCMAKE_EXE_LINKER_FLAGS=${CMAKE_EXE_LINKER_FLAGS}"
         "-DCMAKE_SHARED_LINKER_FLAGS=${CMAKE_SHARED_LINKER_FLAGS}")
  endif()
  message(STATUS "PLANTCELL: configuring LAMMPS in ${PLANTCELL_LAMMPS_BINARY_DIR}")
  execute_process(COMMAND ${CMAKE_COMMAND} -S "${overlay}/cmake" -B "${PLANTCELL_LAMMPS_BINARY_DIR}"
                          ${PLANTCELL_LAMMPS_OPTIONS}
                  OUTPUT_FILE "${CMAKE_BINARY_DIR}/lammps-configure.log"
                  ERROR_FILE "${CMAKE_BINARY_DIR}/lammps-configure.log"
                  RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "PLANTCELL: LAMMPS configure failed, see "
                        "${CMAKE_BINARY_DIR}/lammps-configure.log")
  endif()
  set(PLANTCELL_EXTRA_PACKAGES_CONFIGURED "${plantcell_extra_packages}" CACHE INTERNAL
      "PLANTCELL_EXTRA_PACKAGES of the last LAMMPS configure")
  add_custom_target(lammps ALL
    COMMAND ${CMAKE_COMMAND} --build "${PLANTCELL_LAMMPS_BINARY_DIR}" --parallel ${PLANTCELL_NPROC}
    COMMENT "Building LAMMPS with PLANTCELL compiled in"
    USES_TERMINAL)
  set(PLANTCELL_LMP "${PLANTCELL_LAMMPS_BINARY_DIR}/lmp")
  set(PLANTCELL_PYTHONPATH "${overlay}/python")
endif()

# --------------------------------------------------------------------------------------------
# (2) the plugin: same sources, registered by src/plugin/plantcellplugin.cpp
set(generated "${CMAKE_BINARY_DIR}/generated")
file(MAKE_DIRECTORY "${generated}")
plantcell_write_version_header("${generated}" ${PLANTCELL_LAMMPS_VERSION})
add_library(plantcellplugin MODULE src/plugin/plantcellplugin.cpp ${PLANTCELL_SOURCES})
target_include_directories(plantcellplugin PRIVATE "${PLANTCELL_PACKAGE_DIR}" "${generated}"
                           "${PLANTCELL_LAMMPS_TREE}/src")
target_compile_definitions(plantcellplugin PRIVATE LAMMPS_SMALLBIG LAMMPS_EXCEPTIONS LAMMPS_CXX11
                           OMPI_SKIP_MPICXX=1 MPICH_SKIP_MPICXX=1)
target_link_libraries(plantcellplugin PRIVATE MPI::MPI_CXX)
# Hidden symbols and -Bsymbolic: the plugin uses its own copy of each style even when loaded
# into a LAMMPS that has PLANTCELL compiled in.
set_target_properties(plantcellplugin PROPERTIES PREFIX "" CXX_VISIBILITY_PRESET hidden
                      VISIBILITY_INLINES_HIDDEN ON LINK_FLAGS "-rdynamic -Wl,-Bsymbolic")
target_compile_options(plantcellplugin PRIVATE -Wall -Wextra -Wno-unused-parameter)

# --------------------------------------------------------------------------------------------
# (3) tests
if(PLANTCELL_BUILD_TESTS AND PLANTCELL_BUILD_LAMMPS)
  enable_testing()
  add_subdirectory(tests)
endif()

# build/env.sh: lmp on PATH, import lammps, LAMMPS_POTENTIALS, plugin path
if(PLANTCELL_BUILD_LAMMPS)
  configure_file(cmake/env.sh.in "${CMAKE_BINARY_DIR}/env.sh" @ONLY)
endif()
