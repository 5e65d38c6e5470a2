powertrain_cli = executable('powertrain',
  'cli/main.c', 'cli/out.c', 'cli/svg.c', 'cli/cmd_info.c',
  dependencies: [libpowertrain_dep, m_dep],
  install: true)
