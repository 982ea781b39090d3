cdpr_add_test_suite(app_tests
  SOURCES
    cli_test.cpp
    parameter_paths_test.cpp
    study_options_test.cpp
  LIBS cdpr::app)

# `cdpr run` over MPI ranks (docs/cluster.md): the same bits as one process, a killed rank
# resumed, a stuck rank timed out, other commands refused.
if(CDPR_WITH_MPI AND MPIEXEC_EXECUTABLE)
  foreach(case same-bits-2 same-bits-3 points-shared-3 killed-rank-resumes resumed-on-fewer-ranks stuck-rank-times-out other-commands-refused)
    add_test(NAME mpi_${case}
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/mpi_run_test.sh ${case} $<TARGET_FILE:cdpr> ${MPIEXEC_EXECUTABLE}
                     ${PROJECT_SOURCE_DIR})
    set_tests_properties(mpi_${case} PROPERTIES TIMEOUT 600 LABELS mpi)
  endforeach()
endif()

# The correction table's C header compiles and holds the CSV's values (docs/compensation.md),
# with the system's C compiler (the project itself is C++ only).
find_program(CDPR_C_COMPILER NAMES cc gcc clang)
if(CDPR_C_COMPILER)
  add_test(NAME compensate_c_header
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/c_header_test.sh $<TARGET_FILE:cdpr> ${CDPR_C_COMPILER})
endif()
