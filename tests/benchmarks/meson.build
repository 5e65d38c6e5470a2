bench_engine = executable('bench_engine', 'bench_engine.c',
  dependencies: [libpowertrain_dep])
benchmark('engine', bench_engine, timeout: 300)
