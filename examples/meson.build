powertrain_cli = executable('powertrain',
  'cli/main.c', 'cli/out.c', 'cli/cmd_info.c', 'cli/cmd_dp.c',
  dependencies: [libpowertrain_dep],
  install: true)
