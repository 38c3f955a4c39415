# MPI cases: `greenpack run` under mpirun against the one-process run (run/ranks.hpp). Each is a
# bash script <name>.sh here, registered as the ctest `mpi.<name>` (label `mpi`) and run as
#   <name>.sh GREENPACK_BINARY SCRATCH_DIR
# It exits 0 when the job behaved as required, 77 (skipped) when mpirun is absent or greenpack
# was built without MPI. Helpers: lib/mpi.sh. Tiny workflows, seconds each.
if(GREENPACK_WITH_MPI)
  greenpack_add_script_tests(mpi 300 "GREENPACK_WITH_MPI=1")
else()
  greenpack_add_script_tests(mpi 300 "GREENPACK_WITH_MPI=0")
endif()
# Each job oversubscribes the cores with its ranks and the killed-rank case depends on when the
# kill lands: run them alone, not beside other tests.
get_property(mpi_tests DIRECTORY PROPERTY TESTS)
set_tests_properties(${mpi_tests} PROPERTIES RUN_SERIAL TRUE)
