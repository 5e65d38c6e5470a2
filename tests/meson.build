# Test suites: unit, abi, python, examples (and fuzz when -Dfuzzers=true).
# Every test has a timeout; speed lives in benchmarks/, never in a test.
pt_unit_tests = {
  'table': ['unit/test_table.c'],
  'json': ['unit/test_json.c'],
  'status': ['unit/test_status.c'],
  'engine': ['unit/test_engine.c'],
}
foreach name, srcs : pt_unit_tests
  exe = executable('test_' + name, srcs,
    dependencies: [libpowertrain_internal_dep],
    include_directories: include_directories('unit'))
  test(name, exe, suite: 'unit', timeout: 60)
endforeach

subdir('abi')
subdir('examples')
subdir('python')
subdir('benchmarks')

test_bad_inputs = executable('test_bad_inputs', 'unit/test_bad_inputs.c',
  dependencies: [libpowertrain_dep],
  include_directories: include_directories('unit'))
test('bad_inputs', test_bad_inputs,
  args: [meson.current_source_dir() / 'bad_inputs'],
  suite: 'unit', timeout: 120)
