# The workbench in a real browser (issue 18): skipped (exit 77) where
# chromium or bindings/python/powertrain/web/node_modules are missing.
# Screenshots: <build>/tests/browser/screenshots/. Like the Python suite, not
# in a sanitized build (-Dpython_tests=false: the server loads the library).
if get_option('python_tests')
pt_browser_env = environment()
pt_browser_env.set('PT_CLI', powertrain_cli.full_path())
pt_browser_env.set('PT_LIBRARY', libpowertrain.full_path())
pt_browser_env.set('PYTHONPATH', meson.project_source_root() / 'bindings/python')
pt_browser_env.set('PYTHON', python3.full_path())
pt_browser_env.set('PYTHONDONTWRITEBYTECODE', '1')
test('workbench_browser', find_program('bash'),
  args: [meson.current_source_dir() / 'run.sh', meson.current_build_dir() / 'screenshots'],
  env: pt_browser_env,
  depends: [libpowertrain, powertrain_cli],
  suite: 'browser', timeout: 300)

# the server's answer time to an edit (median / p90 / max), drive cycle and DP
benchmark('workbench_server', python3,
  args: [meson.current_source_dir() / 'bench_workbench.py'],
  env: pt_browser_env,
  depends: libpowertrain,
  timeout: 300)
endif

# every module of the workbench package is installed (as python_package_listed for the package)
test('python_web_listed', python3,
  args: [meson.project_source_root() / 'tests/abi/check_package_list.py',
         meson.project_source_root() / 'bindings/python/powertrain/web'] + pt_python_web_sources,
  suite: 'abi', timeout: 60)
