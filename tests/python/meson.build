# The binding's tests, run by the python3 on the PATH and by Debian's
# /usr/bin/python3 when that is a different interpreter.
pt_python_env = environment()
pt_python_env.set('PT_LIBRARY', libpowertrain.full_path())
pt_python_env.set('PYTHONPATH', meson.project_source_root() / 'bindings/python')
pt_python_env.set('PYTHONDONTWRITEBYTECODE', '1')
pt_python_env.set('PT_CLI', powertrain_cli.full_path())
pt_pythons = {'path': python3}
system_python = find_program('/usr/bin/python3', required: false)
if system_python.found() and system_python.full_path() != python3.full_path()
  pt_pythons += {'system': system_python}
endif
pt_python_tests = [
  'test_core',
  'test_dp',
  'test_vehicle',
  'test_driveline',
  'test_cycle',
  'test_motor',
  'test_battery',
  'test_engine',
  'test_sweep',
  'test_plot',
  'test_perf',
  'test_sim',
  'test_forward_backward',
  'test_backward',
  'test_dpmodel',
  'test_sizing',
  'test_params',
  'test_spec',
  'test_ownership',
  'test_batch',
  'test_results',
  'test_web_server',
  'test_web_fields',
  'test_cold_start',
]
if get_option('python_tests')
  foreach pyname, py : pt_pythons
    foreach t : pt_python_tests
      test('py_' + t + '_' + pyname, py,
        args: ['-m', 'unittest', '-v', t],
        workdir: meson.current_source_dir(),
        env: pt_python_env,
        depends: libpowertrain,
        suite: 'python', timeout: 120)
    endforeach
  endforeach
endif
