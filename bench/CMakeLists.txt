find_package(benchmark REQUIRED)

# bench_forces: force-kernel throughput against N and thread count (issue: foundation).
add_executable(bench_forces bench_forces.cpp)
target_link_libraries(bench_forces PRIVATE greenpack_kernels benchmark::benchmark)

# bench_relax: the relax stage (FIRE 2.0 to 1e-13) of C2 and C12 on 1 and 2 threads, and the
# force kernels on their start states.
add_executable(bench_relax bench_relax.cpp)
target_link_libraries(bench_relax PRIVATE greenpack_pipeline benchmark::benchmark)

# write_start: greenpack's unrelaxed start as a LAMMPS data file, and the Hookean pair table,
# for the peer comparison (bench/lammps/compare.sh, docs/benchmarks.md); with --delta-d the
# relaxed packing with the source as atom type 2 and the per-type-pair tables
# (bench/lammps/compare_response.sh, docs/response-benchmarks.md).
add_executable(write_start lammps/write_start.cpp)
target_link_libraries(write_start PRIVATE greenpack_pipeline)

# protocol_study: z, z_nr, rattlers, f_av of FCC and C2..C12 for each generation protocol,
# beside the paper's Table 1 (kernels/generation/generation.hpp, docs/protocols.md).
add_executable(protocol_study protocol_study.cpp)
target_link_libraries(protocol_study PRIVATE greenpack_kernels)

# bench_response: time and error of the linear and nonlinear response of C2 at delta_d = 1e-4
# against tight references, and the scoring of LAMMPS's final states (
# bench/lammps/compare_response.sh, docs/response-benchmarks.md). A plain harness: it prints
# Markdown tables of medians.
add_executable(bench_response bench_response.cpp)
target_link_libraries(bench_response PRIVATE greenpack_pipeline)

# stability_sweep: k over 5 orders, phi - phi_fcc over 3, delta_d 1e-6..1e-2 on cells = 8,
# M = 125: convergence, NaNs, FIRE iterations, z and the rescaled central cut against the
# k = 1, phi = 0.742 reference, linear and nonlinear (docs/stability.md).
add_executable(stability_sweep stability_sweep.cpp)
target_link_libraries(stability_sweep PRIVATE greenpack_pipeline greenpack_render)

# bench_scaling: force kernel and Hessian product against N = 2048..2^20 on 1 and 2 threads,
# and the memory per particle at 2^20 sites (docs/performance.md).
add_executable(bench_scaling bench_scaling.cpp)
target_link_libraries(bench_scaling PRIVATE greenpack_kernels benchmark::benchmark)

# machine_probe: peak mul + add, div and sqrt rates and memory bandwidth on 1 and 2 threads,
# the ceilings of docs/performance.md. No greenpack libraries.
find_package(Threads REQUIRED)
add_executable(machine_probe machine_probe.cpp)
target_link_libraries(machine_probe PRIVATE Threads::Threads)
# The kernels' floating-point and ISA options (kernels/CMakeLists.txt), whose ceilings it measures.
target_compile_options(machine_probe PRIVATE -ffp-contract=off ${GREENPACK_ARCH_OPTIONS})

# accuracy_study: wall time against error of the linear solve (CG tolerance, block Jacobi or
# not), the FIRE re-relaxation (f_tol) and the neighbour-list skin for C2 and C12, against tight
# references; the measurements behind the workflow's accuracy presets (
# docs/performance.md). Prints Markdown tables, optionally a CSV and the error-time plot.
add_executable(accuracy_study accuracy_study.cpp)
target_link_libraries(accuracy_study PRIVATE greenpack_pipeline greenpack_render)

# jamming_study: workflows/jamming.toml over phi into one cache: z_nr, Delta z and pressure per
# phi, phi_J and the scaling exponents with bootstrap intervals, and the response length scale
# l* beside the paper run's C-series, and l* against each realisation's own continuum field
# (docs/jamming.md).
add_executable(jamming_study jamming_study.cpp jamming_continuum.cpp)
target_link_libraries(jamming_study PRIVATE greenpack_pipeline greenpack_render)
