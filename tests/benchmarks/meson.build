bench_vehicle = executable('bench_vehicle', 'bench_vehicle.c', dependencies: [libpowertrain_dep])
benchmark('vehicle', bench_vehicle, timeout: 120)
