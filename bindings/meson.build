# The Python package: pure Python over ctypes, installed into the
# interpreter's site-packages with a record of where the library went.
py_inst = import('python').find_installation('python3', required: false)
pt_python_sources = files(
  'python/powertrain/__init__.py',
  'python/powertrain/_arrays.py',
  'python/powertrain/_errors.py',
  'python/powertrain/_native.py',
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
)
if py_inst.found()
  pt_install_conf = configuration_data()
  pt_install_conf.set('LIBRARY', get_option('prefix') / get_option('libdir') / 'libpowertrain.so.' + pt_soversion)
  pt_install_py = configure_file(
    input: 'python/_install.py.in',
    output: '_install.py',
    configuration: pt_install_conf)
  py_inst.install_sources(pt_python_sources, pt_install_py, subdir: 'powertrain')
endif
