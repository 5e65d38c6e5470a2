# Test suites: unit, abi, python, examples (and fuzz when -Dfuzzers=true).
# `meson test --setup valgrind --suite unit` runs the C tests under memcheck.
# Every test has a timeout; speed lives in benchmarks/, never in a test.
# -Wdouble-promotion is for the library; tests use NAN and INFINITY (floats) freely.
add_test_setup('valgrind',
  exe_wrapper: ['valgrind', '--error-exitcode=1', '--leak-check=full', '--show-leak-kinds=definite,indirect,possible',
                '--errors-for-leak-kinds=definite,indirect,possible', '--quiet'],
  timeout_multiplier: 10)
pt_test_c_args = cc.get_supported_arguments('-Wno-double-promotion')
# tests that read files of the source tree (tests/data, examples/vehicles)
pt_test_c_args += '-DPT_SOURCE_ROOT="' + meson.project_source_root() + '"'
pt_unit_tests = {
  'table': ['unit/test_table.c'],
  'json': ['unit/test_json.c'],
  'status': ['unit/test_status.c'],
  'dp': ['unit/test_dp.c'],
  'dp_modes': ['unit/test_dp_modes.c'],
  'dp_callbacks': ['unit/test_dp_callbacks.c'],
  'vehicle': ['unit/test_vehicle.c'],
  'gearbox': ['unit/test_gearbox.c'],
  'clutch': ['unit/test_clutch.c'],
  'coupler': ['unit/test_coupler.c'],
  'planetary': ['unit/test_planetary.c'],
  'cycle': ['unit/test_cycle.c'],
  'motor': ['unit/test_motor.c'],
  'battery': ['unit/test_battery.c'],
  'engine': ['unit/test_engine.c'],
  'engine_generic': ['unit/test_engine_generic.c'],
  'engine_line': ['unit/test_engine_line.c'],
  'spec': ['unit/test_spec.c'],
  'perf': ['unit/test_perf.c'],
  'powertrain_op': ['unit/test_powertrain_op.c'],
  'backward': ['unit/test_backward.c'],
  'warnings': ['unit/test_warnings.c'],
  'open': ['unit/test_open.c'],
  'params': ['unit/test_params.c'],
  'torque_converter': ['unit/test_torque_converter.c'],
  'engine_thermal': ['unit/test_engine_thermal.c'],
}
foreach name, srcs : pt_unit_tests
  exe = executable('test_' + name, srcs,
    dependencies: [libpowertrain_internal_dep],
    c_args: pt_test_c_args,
    include_directories: include_directories('unit'))
  test(name, exe, suite: 'unit', timeout: 60)
endforeach
# longer ones, on the example documents (examples/vehicles, examples/cycles):
# the built-in DP (routes, modes, against the rule strategies, the planetary),
# the planetary's full-load performance, the sizing study of paper 002
foreach name : ['dpmodel', 'dpmodel_modes', 'dp_rules', 'dp_planetary', 'perf_planetary', 'sizing', 'forward_backward',
             'callbacks', 'limits']
  exe = executable('test_' + name, 'unit/test_' + name + '.c',
    dependencies: [libpowertrain_internal_dep],
    c_args: pt_test_c_args,
    include_directories: include_directories('unit'))
  test(name, exe, suite: 'unit', timeout: 120)
endforeach

subdir('abi')
subdir('examples')
subdir('python')
subdir('benchmarks')
subdir('fuzz')
subdir('browser')

# the tests that take a data folder as their argument: sim on the internal
# archive (and sim_bench: the bench modes), the others through the shared library (the public ABI only)
pt_data_tests = [
  {'name': 'sim', 'deps': [libpowertrain_internal_dep], 'data': 'data', 'timeout': 120},
  {'name': 'sim_bench', 'deps': [libpowertrain_internal_dep], 'data': 'data', 'timeout': 60},
  {'name': 'powertrain', 'deps': [libpowertrain_dep], 'data': 'data/powertrains', 'timeout': 60},
  {'name': 'threads', 'deps': [libpowertrain_dep, threads_dep, m_dep], 'data': 'data/powertrains', 'timeout': 120},
  {'name': 'bad_inputs', 'deps': [libpowertrain_dep], 'data': 'bad_inputs', 'timeout': 120},
]
foreach t : pt_data_tests
  exe = executable('test_' + t['name'], 'unit/test_' + t['name'] + '.c',
    dependencies: t['deps'],
    c_args: pt_test_c_args,
    include_directories: include_directories('unit'))
  test(t['name'], exe, args: [meson.current_source_dir() / t['data']], suite: 'unit', timeout: t['timeout'])
endforeach

test_batch = executable('test_batch', 'unit/test_batch.c',
  dependencies: [libpowertrain_dep, threads_dep, m_dep],
  c_args: pt_test_c_args,
  include_directories: include_directories('unit'))
test('batch', test_batch, suite: 'unit', timeout: 120)

subdir('fmu')
