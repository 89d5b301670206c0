# LAMMPS' own force-style harness (unittest/force-styles of the LAMMPS source tree) run on the
# PLANTCELL styles compiled into build/lammps/liblammps.so, with the YAML references of this
# folder. The harness sources are compiled from the LAMMPS tree at build time (never copied into
# this repository). ctest names: harness.<bond|angle|pair>.<yaml name>.
#
# Works with LAMMPS 29Sep2021 and 4Feb2025 (their harnesses differ: 4Feb2025 adds numdiff and
# angle extract stages, its bond harness writes the data file with 'nofix'; the YAML files and
# in.cells cover both, see README.md).
# Needs libyaml (libyaml-dev) and GoogleTest with GoogleMock; without them the harness is
# skipped with a warning (PLANTCELL_HARNESS=OFF skips it on purpose).

option(PLANTCELL_HARNESS "Build and run LAMMPS' force-style harness on the PLANTCELL styles" ON)
if(NOT PLANTCELL_HARNESS)
  return()
endif()

set(harness_dir "${PLANTCELL_LAMMPS_TREE}/unittest/force-styles")
set(harness_tools test_main.cpp test_config_reader.cpp yaml_writer.cpp error_stats.cpp)
foreach(f ${harness_tools} test_bond_style.cpp test_angle_style.cpp test_pair_style.cpp)
  if(NOT EXISTS "${harness_dir}/${f}")
    message(WARNING "PLANTCELL: ${harness_dir}/${f} not found: force-style harness skipped")
    return()
  endif()
endforeach()

# libyaml (Debian: libyaml-dev)
find_path(PLANTCELL_YAML_INCLUDE_DIR yaml.h)
find_library(PLANTCELL_YAML_LIBRARY yaml)
if(NOT PLANTCELL_YAML_INCLUDE_DIR OR NOT PLANTCELL_YAML_LIBRARY)
  message(WARNING "PLANTCELL: libyaml not found (apt-get install libyaml-dev): "
                  "force-style harness skipped")
  return()
endif()

# GoogleMock: Debian's libgmock-dev, else compiled from the googletest sources package
if(TARGET GTest::gmock)
  set(harness_gmock GTest::gmock)
elseif(EXISTS /usr/src/googletest/googlemock/src/gmock-all.cc)
  set(gmock_src /usr/src/googletest/googlemock)
  add_library(plantcell_gmock STATIC "${gmock_src}/src/gmock-all.cc")
  target_include_directories(plantcell_gmock SYSTEM PUBLIC "${gmock_src}/include"
                             PRIVATE "${gmock_src}")
  target_link_libraries(plantcell_gmock PUBLIC GTest::gtest)
  set(harness_gmock plantcell_gmock)
else()
  message(WARNING "PLANTCELL: GoogleMock not found (libgmock-dev or googletest): "
                  "force-style harness skipped")
  return()
endif()

# Compiled like test_plantcell_cpp: the library's defines, headers of the overlay tree (which
# holds the PLANTCELL headers too). TEST_INPUT_FOLDER: in.cells and data.* of this folder.
set(harness_defs LAMMPS_SMALLBIG LAMMPS_EXCEPTIONS OMPI_SKIP_MPICXX=1 MPICH_SKIP_MPICXX=1)
add_library(plantcell_style_tests STATIC EXCLUDE_FROM_ALL)
list(TRANSFORM harness_tools PREPEND "${harness_dir}/")
target_sources(plantcell_style_tests PRIVATE ${harness_tools})
target_compile_definitions(plantcell_style_tests PUBLIC ${harness_defs}
                           PRIVATE TEST_INPUT_FOLDER=${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(plantcell_style_tests PUBLIC "${harness_dir}"
                           "${CMAKE_BINARY_DIR}/lammps-tree/src" "${PLANTCELL_YAML_INCLUDE_DIR}")
target_link_libraries(plantcell_style_tests PUBLIC
                      "${PLANTCELL_LAMMPS_BINARY_DIR}/liblammps.so" ${harness_gmock}
                      GTest::gtest "${PLANTCELL_YAML_LIBRARY}" MPI::MPI_CXX)
add_dependencies(plantcell_style_tests lammps)

set(harness_env "LD_LIBRARY_PATH=${PLANTCELL_LAMMPS_BINARY_DIR}"
    "OMPI_ALLOW_RUN_AS_ROOT=1" "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1"
    "OMPI_MCA_rmaps_base_oversubscribe=1")
# Cases that find a reported, not yet fixed bug: registered but DISABLED, so that ctest lists
# them ("Not Run (Disabled)") without failing CI. Drop a name when its fix is in
# (README.md: bugs found). Run one anyway: test_<kind>_style <yaml> in build/tests/force-styles.
set(harness_known_failures)    # cases registered as DISABLED (none: every case passes)
set(harness_work "${CMAKE_CURRENT_BINARY_DIR}/work")
file(MAKE_DIRECTORY "${harness_work}")

foreach(kind bond angle pair)
  set(exe test_${kind}_style)
  add_executable(${exe} "${harness_dir}/${exe}.cpp")
  target_link_libraries(${exe} PRIVATE plantcell_style_tests)
  # the 2021 and 2025 harness sources build as C++17 (LAMMPS' own default)
  set_target_properties(${exe} plantcell_style_tests PROPERTIES CXX_STANDARD 17
                        BUILD_RPATH "${PLANTCELL_LAMMPS_BINARY_DIR}")
  file(GLOB yamls CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${kind}-*.yaml")
  foreach(yaml ${yamls})
    get_filename_component(name "${yaml}" NAME_WE)
    string(REGEX REPLACE "^${kind}-" "" name "${name}")
    # "# skip_tests_after_20210929: <tests>": stages that later LAMMPS versions cannot run; the
    # test then reads a copy of the YAML with those added to skip_tests
    file(STRINGS "${yaml}" newer_skip REGEX "^# skip_tests_after_20210929:")
    if(newer_skip AND PLANTCELL_LAMMPS_VERSION GREATER 20210929)
      string(REGEX REPLACE "^# skip_tests_after_20210929: *([a-z_ ]*).*" "\\1" extra
             "${newer_skip}")
      string(STRIP "${extra}" extra)
      file(READ "${yaml}" text)
      string(REGEX REPLACE "\nskip_tests:([^\n]*)" "\nskip_tests:\\1 ${extra}" text "${text}")
      get_filename_component(yaml_name "${yaml}" NAME)
      set(yaml "${CMAKE_CURRENT_BINARY_DIR}/yaml/${yaml_name}")
      file(WRITE "${yaml}" "${text}")
      set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
                   "${CMAKE_CURRENT_SOURCE_DIR}/${yaml_name}")
    endif()
    add_test(NAME harness.${kind}.${name} COMMAND ${exe} "${yaml}"
             WORKING_DIRECTORY "${harness_work}")
    set_tests_properties(harness.${kind}.${name} PROPERTIES ENVIRONMENT "${harness_env}"
                         LABELS harness TIMEOUT 300)
    if(harness.${kind}.${name} IN_LIST harness_known_failures)
      set_tests_properties(harness.${kind}.${name} PROPERTIES DISABLED TRUE)
    endif()
  endforeach()
endforeach()

# The YAML references against their independent sources, recomputed (make_references.py
# check: the numpy models of reference_models.py, and LAMMPS' stock bond harmonic through this
# harness' test_bond_style -g for plantcell/pectin): a reference edited by hand, or a model
# changed without new references, fails here. About 1 s.
add_test(NAME harness.references
         COMMAND ${PLANTCELL_PYTHON} "${CMAKE_CURRENT_SOURCE_DIR}/make_references.py" check
                 --harness "${CMAKE_CURRENT_BINARY_DIR}"
         WORKING_DIRECTORY "${harness_work}")
set_tests_properties(harness.references PROPERTIES ENVIRONMENT "${harness_env}"
                     LABELS harness TIMEOUT 300)
