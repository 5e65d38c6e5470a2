# Speed is shown by these programs (meson benchmark), never asserted by a test.
# Run: meson test -C build --benchmark --verbose   (or ninja -C build benchmark)
bench_dp = executable('bench_dp', 'bench_dp.c',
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
# The built-in DP model (pt_dpmodel) against the issue's targets; ECMS vs DP.
bench_dpmodel = executable('bench_dpmodel', 'bench_dpmodel.c',
  dependencies: [libpowertrain_dep, m_dep],
  c_args: pt_test_c_args)
benchmark('dpmodel', bench_dpmodel, args: [meson.project_source_root() / 'tests/data/powertrains'], timeout: 600)
