# The output schema speaks for itself: scripts run as `<name>.sh GREENPACK_BINARY SCRATCH_DIR`
# (ctest `schema.<name>`, label `schema`; 77 = skipped). walk_units.py reads the files with
# h5py, not with greenpack's reader, so the checks do not share the writer's code.
greenpack_add_script_tests(schema 300 "GREENPACK_WALK_UNITS=${CMAKE_CURRENT_SOURCE_DIR}/walk_units.py")
