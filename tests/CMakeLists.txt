# ctest: C++ unit tests (GoogleTest, linked to the PLANTCELL LAMMPS), pytest tiers, MPI tier.
find_package(GTest REQUIRED)

add_executable(test_plantcell_cpp cpp/test_pectin.cpp cpp/test_sph_kernel.cpp cpp/test_polygon.cpp
               cpp/test_wall_law.cpp cpp/test_registry.cpp cpp/test_schedule.cpp
               cpp/test_drying_progress.cpp)
add_dependencies(test_plantcell_cpp lammps)
target_include_directories(test_plantcell_cpp PRIVATE "${CMAKE_BINARY_DIR}/lammps-tree/src")
target_compile_definitions(test_plantcell_cpp PRIVATE LAMMPS_SMALLBIG LAMMPS_EXCEPTIONS LAMMPS_CXX11
                           OMPI_SKIP_MPICXX=1)
target_link_libraries(test_plantcell_cpp PRIVATE "${PLANTCELL_LAMMPS_BINARY_DIR}/liblammps.so"
                      GTest::gtest GTest::gtest_main MPI::MPI_CXX)
set_target_properties(test_plantcell_cpp PROPERTIES BUILD_RPATH "${PLANTCELL_LAMMPS_BINARY_DIR}")
add_test(NAME cpp.unit COMMAND test_plantcell_cpp)

# LAMMPS' force-style harness on our styles (tests/force-styles)
add_subdirectory(force-styles)

set(pyenv
    "PYTHONPATH=${PLANTCELL_PYTHONPATH}:${PROJECT_SOURCE_DIR}/tools"
    "PLANTCELL_PYTHON=${PLANTCELL_PYTHON}"
    "PLANTCELL_ROOT=${PROJECT_SOURCE_DIR}"
    "LD_LIBRARY_PATH=${PLANTCELL_LAMMPS_BINARY_DIR}"
    "PATH=${PLANTCELL_LAMMPS_BINARY_DIR}:$ENV{PATH}"
    "LAMMPS_POTENTIALS=${PROJECT_SOURCE_DIR}/potentials"
    "PLANTCELL_PLUGIN=${CMAKE_BINARY_DIR}/plantcellplugin.so"
    "PLANTCELL_BUILD=${CMAKE_BINARY_DIR}"
    "OMPI_ALLOW_RUN_AS_ROOT=1" "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
set(pytest ${PLANTCELL_PYTHON} -m pytest -q -p no:cacheprovider "${PROJECT_SOURCE_DIR}/tests/python")
add_test(NAME python.fast COMMAND ${pytest} -m "not mpi and not slow")
add_test(NAME python.mpi COMMAND ${pytest} -m "mpi and not slow")
set_tests_properties(python.fast python.mpi PROPERTIES ENVIRONMENT "${pyenv}")
