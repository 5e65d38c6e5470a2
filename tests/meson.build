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
  'spec': ['unit/test_spec.c'],
  'perf': ['unit/test_perf.c'],
  'powertrain_op': ['unit/test_powertrain_op.c'],
  'backward': ['unit/test_backward.c'],
  'warnings': ['unit/test_warnings.c'],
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

test_sim = executable('test_sim', 'unit/test_sim.c',
  dependencies: [libpowertrain_internal_dep],
  c_args: pt_test_c_args,
  include_directories: include_directories('unit'))
test('sim', test_sim, args: [meson.current_source_dir() / 'data'], suite: 'unit', timeout: 120)

subdir('abi')
subdir('examples')
subdir('python')
subdir('benchmarks')
subdir('fuzz')

test_powertrain = executable('test_powertrain', 'unit/test_powertrain.c',
  dependencies: [libpowertrain_dep],
  c_args: pt_test_c_args,
  include_directories: include_directories('unit'))
test('powertrain', test_powertrain,
  args: [meson.current_source_dir() / 'data/powertrains'],
  suite: 'unit', timeout: 60)

test_threads = executable('test_threads', 'unit/test_threads.c',
  dependencies: [libpowertrain_dep, threads_dep, m_dep],
  c_args: pt_test_c_args,
  include_directories: include_directories('unit'))
test('threads', test_threads,
  args: [meson.current_source_dir() / 'data/powertrains'],
  suite: 'unit', timeout: 120)

test_bad_inputs = executable('test_bad_inputs', 'unit/test_bad_inputs.c',
  dependencies: [libpowertrain_dep],
  c_args: pt_test_c_args,
  include_directories: include_directories('unit'))
test('bad_inputs', test_bad_inputs,
  args: [meson.current_source_dir() / 'bad_inputs'],
  suite: 'unit', timeout: 120)
