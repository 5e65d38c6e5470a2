powertrain_cli = executable('powertrain',
  'cli/main.c',
  'cli/out.c',
  'cli/svg.c',
  'cli/cmd_info.c',
  'cli/cmd_perf.c',
  dependencies: [libpowertrain_dep, m_dep],
  install: true)

# Paper 000's workflow on its Table 1 vehicle (also a test: tests/examples)
perf_paper000 = executable('perf_paper000', 'perf_paper000.c',
  dependencies: [libpowertrain_dep],
  install: false)
