# Every example program is also a test; the CLI is tested through its
# exit codes, messages and --json output.
pt_cli_env = environment()
pt_cli_env.set('PT_CLI', powertrain_cli.full_path())
pt_cli_env.set('PYTHONDONTWRITEBYTECODE', '1')
# test_cli_hostile: refused hostile input (issue 20)
foreach t : ['cli', 'cli_hostile']
  test(t, python3,
    args: ['-m', 'unittest', '-v', 'test_' + t],
    workdir: meson.current_source_dir(),
    env: pt_cli_env,
    depends: powertrain_cli,
    suite: 'examples', timeout: 120)
endforeach

# paper 000's Table 2 workflow: exit status and its key lines
pt_perf_env = environment()
pt_perf_env.set('PT_PERF_PAPER000', perf_paper000.full_path())
pt_perf_env.set('PT_VEHICLES', meson.project_source_root() / 'examples' / 'vehicles')
pt_perf_env.set('PYTHONDONTWRITEBYTECODE', '1')
test('perf_paper000', python3,
  args: ['-m', 'unittest', '-v', 'test_perf_paper000'],
  workdir: meson.current_source_dir(),
  env: pt_perf_env,
  depends: perf_paper000,
  suite: 'examples', timeout: 60)
# The test bench example over the pt_sim API (exit 0: trace followed, replay identical).
test('testbench', testbench, suite: 'examples', timeout: 60)
test('phev_wltc', phev_wltc,
  args: [meson.project_source_root() / 'examples/vehicles/paper001_tmed_phev.json'],
  suite: 'examples', timeout: 120)

# The Dask sweep example (examples/python/sweep_dask.py): local processes
# when the interpreter has no Dask, a LocalCluster when it has.
pt_example_python = find_program('/usr/bin/python3', required: false)
if not pt_example_python.found()
  pt_example_python = python3
endif
pt_sweep_env = environment()
pt_sweep_env.set('PT_LIBRARY', libpowertrain.full_path())
pt_sweep_env.set('PYTHONPATH', meson.project_source_root() / 'bindings/python')
pt_sweep_env.set('PYTHONDONTWRITEBYTECODE', '1')
# (left out with the Python tests: an ASan library cannot load into Python)
if get_option('python_tests')
test('sweep_dask_example', pt_example_python,
  args: [meson.project_source_root() / 'examples/python/sweep_dask.py',
         '--vehicle', meson.project_source_root() / 'examples/vehicles/paper001_tmed_phev.json'],
  env: pt_sweep_env, depends: libpowertrain,
  suite: 'examples', timeout: 300, is_parallel: false)
endif

# memory at the input limits (docs/reliability.md "Limits"); not under
# sanitizers or valgrind, whose own memory would be measured
if get_option('python_tests')
test('cli_limits', python3,
  args: ['-m', 'unittest', '-v', 'test_cli_limits'],
  workdir: meson.current_source_dir(),
  env: pt_cli_env,
  depends: powertrain_cli,
  suite: 'examples', timeout: 300, is_parallel: false)
endif

# Every code block of the README and docs/ compiles and runs (tests/docs)
pt_docs_env = environment()
pt_docs_env.set('PT_CLI', powertrain_cli.full_path())
pt_docs_env.set('PT_LIBRARY', libpowertrain.full_path())
pt_docs_env.set('PT_SOURCE_ROOT', meson.project_source_root())
pt_docs_env.set('PT_BUILD_INCLUDE', meson.project_build_root() / 'include')
pt_docs_env.set('PT_CC', ' '.join(meson.get_compiler('c').cmd_array()))
pt_docs_env.set('PYTHONPATH', meson.project_source_root() / 'bindings/python')
pt_docs_env.set('PYTHONDONTWRITEBYTECODE', '1')
if get_option('python_tests')
test('doc_snippets', python3,
  args: ['-m', 'unittest', '-v', 'test_snippets'],
  workdir: meson.project_source_root() / 'tests/docs',
  env: pt_docs_env,
  depends: [powertrain_cli, libpowertrain],
  suite: 'examples', timeout: 600)
endif

# The Python tutorial (examples/python/tutorial.py) runs as written, its charts
# into the build folder when matplotlib is there
if get_option('python_tests')
test('tutorial', pt_example_python,
  args: [meson.project_source_root() / 'examples/python/tutorial.py', '--plots', meson.current_build_dir() / 'tutorial'],
  env: pt_sweep_env, depends: libpowertrain,
  suite: 'examples', timeout: 300)
endif
