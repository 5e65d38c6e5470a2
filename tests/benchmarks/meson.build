# Array fast paths of the motor and battery (ns per point).
bench_motor = executable('bench_motor', 'bench_motor.c',
  dependencies: [libpowertrain_dep])
benchmark('motor_battery_arrays', bench_motor, timeout: 300)
