# Every example program is also a test; the CLI is tested through its
# exit codes, messages and --json output.
pt_cli_env = environment()
pt_cli_env.set('PT_CLI', powertrain_cli.full_path())
pt_cli_env.set('PYTHONDONTWRITEBYTECODE', '1')
test('cli', python3,
  args: ['-m', 'unittest', '-v', 'test_cli'],
  workdir: meson.current_source_dir(),
  env: pt_cli_env,
  depends: powertrain_cli,
  suite: 'examples', timeout: 120)
test('phev_wltc', phev_wltc,
  args: [meson.project_source_root() / 'examples/vehicles/paper001_tmed_phev.json'],
  suite: 'examples', timeout: 120)
