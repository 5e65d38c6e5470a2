bench_driveline = executable('bench_driveline', 'bench_driveline.c', dependencies: [libpowertrain_dep])
benchmark('driveline', bench_driveline, timeout: 120)
