# The Python package: pure Python over ctypes, installed where the system's
# python3 looks (issue 19 item 1) with a record of where the library went.
# Debian's python3 (its sysconfig has the deb_system scheme) searches
# /usr/lib/python3/dist-packages, for the distribution's packages (prefix /usr),
# and <prefix>/lib/python3.X/dist-packages for prefix /usr/local (its
# posix_local scheme); any other prefix gets that layout too and must be added
# to PYTHONPATH. Elsewhere: the interpreter's own scheme under the prefix.
py_inst = import('python').find_installation(
  fs.exists('/usr/bin/python3') ? '/usr/bin/python3' : 'python3', required: false)
pt_python_sources = files(
  'python/powertrain/__init__.py',
  'python/powertrain/_arrays.py',
  'python/powertrain/_errors.py',
  'python/powertrain/_native.py',
  'python/powertrain/_params.py',
  'python/powertrain/core.py',
  'python/powertrain/dp.py',
  'python/powertrain/sweep.py',
  'python/powertrain/plot.py',
  'python/powertrain/vehicle.py',
  'python/powertrain/driveline.py',
  'python/powertrain/cycle.py',
  'python/powertrain/motor.py',
  'python/powertrain/battery.py',
  'python/powertrain/engine.py',
  'python/powertrain/powertrain_.py',
  'python/powertrain/sim.py',
  'python/powertrain/backward.py',
  'python/powertrain/dpmodel.py',
  'python/powertrain/sizing.py',
  'python/powertrain/_handle.py',
  'python/powertrain/_signatures.py',
  'python/powertrain/spec.py',
  'python/powertrain/batch.py',
  'python/powertrain/results.py',
  'python/powertrain/fmu.py',
)
# The workbench (python3 -m powertrain.web, docs/workbench.md): its modules, the
# npm manifest of its chart library, and the page
pt_python_web_sources = files(
  'python/powertrain/web/__init__.py',
  'python/powertrain/web/__main__.py',
  'python/powertrain/web/api.py',
  'python/powertrain/web/fields.py',
  'python/powertrain/web/server.py',
  'python/powertrain/web/package.json',
  'python/powertrain/web/package-lock.json',
)
pt_python_web_static = files(
  'python/powertrain/web/static/index.html',
  'python/powertrain/web/static/app.js',
  'python/powertrain/web/static/app.css',
)
if py_inst.found()
  pt_python_dir = get_option('python_sitedir')
  if pt_python_dir == ''
    debian = run_command(py_inst, '-c',
      'import sysconfig; print("deb_system" in sysconfig.get_scheme_names())',
      check: true).stdout().strip() == 'True'
    if not debian
      pt_python_dir = py_inst.get_install_dir()
    elif get_option('prefix') == '/usr'
      pt_python_dir = 'lib/python3/dist-packages'
    else
      pt_python_dir = 'lib' / ('python' + py_inst.language_version()) / 'dist-packages'
    endif
  endif
  pt_python_dir = get_option('prefix') / pt_python_dir
  # Under /usr the loader finds the library by its soname (so the package is
  # the same on every architecture); elsewhere by its installed path.
  pt_library = 'libpowertrain.so.' + pt_soversion
  if get_option('prefix') != '/usr'
    pt_library = get_option('prefix') / get_option('libdir') / pt_library
  endif
  pt_install_conf = configuration_data()
  pt_install_conf.set('LIBRARY', pt_library)
  pt_install_py = configure_file(
    input: 'python/_install.py.in',
    output: '_install.py',
    configuration: pt_install_conf)
  install_data(pt_python_sources, pt_install_py, install_dir: pt_python_dir / 'powertrain')
  install_data(pt_python_web_sources, install_dir: pt_python_dir / 'powertrain' / 'web')
  install_data(pt_python_web_static, install_dir: pt_python_dir / 'powertrain' / 'web' / 'static')
endif
