# The command-line tool: one source file per subcommand.
powertrain_cli = executable('powertrain',
  'cli/main.c',
  'cli/out.c',
  'cli/svg.c',
  'cli/cmd_info.c',
  'cli/cmd_spec.c',
  'cli/cmd_perf.c',
  'cli/cmd_sim.c',
  'cli/cmd_fmu.c',
  'cli/cmd_cycle.c',
  'cli/cmd_ftp.c',
  'cli/load.c',
  'cli/cmd_demo.c',
  'cli/cmd_dp.c',
  'cli/charts.c',
  'cli/cmd_sweep.c',
  'cli/usage.c',
  'cli/cmd_batch.c',
  dependencies: [libpowertrain_dep, m_dep],
  install: true,
  install_rpath: pt_install_rpath)

# Paper 000's workflow on its Table 1 vehicle (also a test: tests/examples)
perf_paper000 = executable('perf_paper000', 'perf_paper000.c',
  dependencies: [libpowertrain_dep],
  install: false)

# A test bench over the pt_sim API (examples/testbench.c), also a test.
testbench = executable('testbench', 'testbench.c',
  dependencies: [libpowertrain_dep, m_dep])

# paper 001's PHEV on WLTC until charge sustaining; also a test (suite examples)
phev_wltc = executable('phev_wltc', 'phev_wltc.c', dependencies: [libpowertrain_dep, m_dep])
