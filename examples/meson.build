powertrain_cli = executable('powertrain',
  'cli/main.c', 'cli/out.c', 'cli/cmd_info.c', 'cli/cmd_sim.c',
  dependencies: [libpowertrain_dep],
  install: true)

# A test bench over the pt_sim API (examples/testbench.c), also a test.
testbench = executable('testbench', 'testbench.c',
  dependencies: [libpowertrain_dep, m_dep])
