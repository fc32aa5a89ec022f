# gnc-analyze's batch analyses over MPI ranks (test_mpi.py): the same results as the threaded run, whatever the rank
# count, and a failed rank ends the job with a reason instead of a hang. No DDS.
find_program(GNC_MPIRUN NAMES mpirun REQUIRED)
foreach(case montecarlo_opm montecarlo_eigenaxis beta_sweep rank_killed rank_failed)
  add_test(NAME analyze_mpi.${case}
           COMMAND ${GNC_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_mpi.py ${case} --analyze $<TARGET_FILE:gnc-analyze>
                   --mpirun ${GNC_MPIRUN})
  set_tests_properties(analyze_mpi.${case} PROPERTIES LABELS integration TIMEOUT 600)
endforeach()
