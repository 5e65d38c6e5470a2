powertrain_cli = executable('powertrain',
  'cli/main.c', 'cli/out.c', 'cli/cmd_info.c', 'cli/cmd_cycle.c',
  dependencies: [libpowertrain_dep],
  install: true)

# paper 001's PHEV on WLTC until charge sustaining; also a test (suite examples)
phev_wltc = executable('phev_wltc', 'phev_wltc.c', dependencies: [libpowertrain_dep, m_dep])
