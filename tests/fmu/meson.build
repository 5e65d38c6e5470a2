# The FMU: importer tests written from the FMI standard (FMI 3.0 and 2.0),
# the model descriptions against the standard's schemas (xmllint), and the
# binaries' exported symbols (nm -D). Suite "fmu"; the importers are also
# in "unit", so they run under valgrind (scripts/memcheck.sh) and ASan.
pt_fmu_env = {'PT_FMU_DIR': meson.project_build_root() / 'lib' / 'fmu'}
dl_dep = cc.find_library('dl', required: false)
foreach v : ['3', '2']
  exe = executable('test_fmu' + v, 'test_fmu' + v + '.c',
    dependencies: [libpowertrain_dep, dl_dep],
    c_args: pt_test_c_args,
    include_directories: include_directories('../unit'))
  test('fmu' + v, exe, args: [meson.current_source_dir() / '..' / 'data'], env: pt_fmu_env,
    depends: [pt_fmu_binaries['3'], pt_fmu_binaries['2']], suite: ['fmu', 'unit'], timeout: 120)
endforeach
foreach what : ['schema', 'symbols']
  test('fmu_' + what, find_program('check_fmu.sh'),
    args: [what, powertrain_cli.full_path(), meson.project_source_root(), get_option('b_sanitize')],
    env: pt_fmu_env, depends: [powertrain_cli, pt_fmu_binaries['3'], pt_fmu_binaries['2']],
    suite: 'fmu', timeout: 120)
endforeach
# the Python export and a ctypes bench (python3 on the PATH; standard library only)
if get_option('python_tests')
  test('fmu_python', python3, args: ['-m', 'unittest', '-v', 'test_fmu_python'],
    workdir: meson.current_source_dir(),
    env: pt_fmu_env + {'PT_LIBRARY': libpowertrain.full_path(),
                       'PYTHONPATH': meson.project_source_root() / 'bindings/python',
                       'PYTHONDONTWRITEBYTECODE': '1'},
    depends: [libpowertrain, pt_fmu_binaries['3'], pt_fmu_binaries['2']],
    suite: ['fmu', 'python'], timeout: 120)
endif
