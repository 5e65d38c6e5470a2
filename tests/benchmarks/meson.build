# Speed is shown by these programs (meson benchmark), never asserted by a test.
# Run: meson test -C build --benchmark --verbose   (or ninja -C build benchmark)
# The callback routes against a hand-written solver of the same problem (dp_reference.c).
bench_dp = executable('bench_dp', 'bench_dp.c', 'dp_reference.c',
  dependencies: [libpowertrain_dep, m_dep],
  c_args: pt_test_c_args)
benchmark('dp_callback', bench_dp, timeout: 300)
bench_vehicle = executable('bench_vehicle', 'bench_vehicle.c', dependencies: [libpowertrain_dep])
benchmark('vehicle', bench_vehicle, timeout: 120)
bench_driveline = executable('bench_driveline', 'bench_driveline.c', dependencies: [libpowertrain_dep])
benchmark('driveline', bench_driveline, timeout: 120)
# Array fast paths of the motor and battery (ns per point).
bench_motor = executable('bench_motor', 'bench_motor.c',
  dependencies: [libpowertrain_dep])
benchmark('motor_battery_arrays', bench_motor, timeout: 300)
bench_engine = executable('bench_engine', 'bench_engine.c',
  dependencies: [libpowertrain_dep])
benchmark('engine', bench_engine, timeout: 300)
# A full performance evaluation (top speed, grade, 0-100, curves) of one vehicle.
bench_perf = executable('bench_perf', 'bench_perf.c', dependencies: [libpowertrain_dep])
benchmark('perf', bench_perf, args: [meson.project_source_root() / 'examples' / 'vehicles'], timeout: 120)
# Forward simulation of a WLTC at 10 ms steps (ms per run; aim <= 50 ms).
bench_sim = executable('bench_sim', 'bench_sim.c', dependencies: [libpowertrain_dep])
benchmark('sim', bench_sim, args: [meson.project_source_root() / 'tests/data'], timeout: 300)
# Backward cycle simulation: us per UDDS run of a parallel (p2) hybrid (aim <= 100 us).
bench_backward = executable('bench_backward', 'bench_backward.c', dependencies: [libpowertrain_dep])
benchmark('backward', bench_backward, args: [meson.project_source_root() / 'tests/data/powertrains'], timeout: 300)
# The built-in DP model (pt_dpmodel) against the issue's targets; ECMS vs DP.
bench_dpmodel = executable('bench_dpmodel', 'bench_dpmodel.c',
  dependencies: [libpowertrain_internal_dep, m_dep],  # the route switch is internal (analysis/dpmodel_route.h)
  c_args: pt_test_c_args)
benchmark('dpmodel', bench_dpmodel, args: [meson.project_source_root() / 'tests/data/powertrains'], timeout: 600)
# The sizing study of paper 002: one sweep point (DP, 61 x 41 x 5) and the 11-point sweep on 1 and 2 threads.
bench_sizing = executable('bench_sizing', 'bench_sizing.c', dependencies: [libpowertrain_dep])
benchmark('sizing', bench_sizing, args: [meson.project_source_root()], timeout: 300)
# The DP with a discrete state (engine starts, gear shifts priced) on paper 001's plug-in hybrid.
bench_dp_modes = executable('bench_dp_modes', 'bench_dp_modes.c', dependencies: [libpowertrain_dep])
benchmark('dp_modes', bench_dp_modes, args: [meson.project_source_root()], timeout: 300)
# A car from its spec sheet to its FTP and HWFET results (ms per car; aim <= 2 ms, issue 13).
bench_spec = executable('bench_spec', 'bench_spec.c', dependencies: [libpowertrain_dep])
benchmark('spec', bench_spec, args: [meson.project_source_root() / 'examples/vehicles/spec_acura_ilx_2022.json'], timeout: 120)
# the same with an 8-speed automatic: the torque converter's pump-point solution in the runs
benchmark('spec_automatic', bench_spec, args: [meson.project_source_root() / 'tests/data/spec/spec_chevrolet_camaro_2022_at8.json'], timeout: 120)
# and a CVT: the continuous ratio strategy with a converter
benchmark('spec_cvt', bench_spec, args: [meson.project_source_root() / 'tests/data/spec/spec_chevrolet_malibu_2022_cvt.json'], timeout: 120)
# Batch runs: runs/s of 1,000 and 10,000 backward UDDS runs of 100 varied vehicles on 1 and 2 threads (aim: 10,000 in <= 1 s on 2 cores).
bench_batch = executable('bench_batch', 'bench_batch.c', dependencies: [libpowertrain_dep])
benchmark('batch', bench_batch, args: [meson.project_source_root() / 'tests/data/powertrains'], timeout: 300)
# The batch's per-run cost from Python: in-process, on a process pool and on a local Dask cluster (powertrain.sweep.run).
if get_option('python_tests')
  benchmark('batch_routes', python3, args: [files('bench_batch_routes.py'), meson.project_source_root() / 'tests/data/powertrains'],
    env: pt_python_env, timeout: 600)
endif
# The FMU: a WLTC at 10 ms through fmi3DoStep against pt_sim (aim <= 1.2x), export time (<= 0.5 s), size (<= 2 MB).
bench_fmu = executable('bench_fmu', 'bench_fmu.c', dependencies: [libpowertrain_dep, cc.find_library('dl', required: false)],
  c_args: pt_test_c_args, include_directories: include_directories('../unit'))
benchmark('fmu', bench_fmu, args: [meson.project_source_root() / 'tests/data'], timeout: 300,
  depends: [pt_fmu_binaries['3'], pt_fmu_binaries['2']],
  env: {'PT_FMU_DIR': meson.project_build_root() / 'lib' / 'fmu'})
# EPA's FTP-75 with its cold start against a hot UDDS run; the thermal state's cost per run (ms).
bench_ftp75 = executable('bench_ftp75', 'bench_ftp75.c', dependencies: [libpowertrain_dep])
benchmark('ftp75', bench_ftp75, args: [meson.project_source_root() / 'examples/vehicles/spec_acura_ilx_2022.json'], timeout: 120)
