# Test suites: unit, abi, python, examples (and fuzz when -Dfuzzers=true).
# Every test has a timeout; speed lives in benchmarks/, never in a test.
pt_unit_tests = {
  'table': ['unit/test_table.c'],
  'json': ['unit/test_json.c'],
  'status': ['unit/test_status.c'],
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
