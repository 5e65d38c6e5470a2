# libFuzzer harnesses (clang, -Dfuzzers=true). `meson test --suite fuzz` runs
# each for PT_FUZZ_SECONDS (default 20) over seed corpora made of every JSON
# document in the repository; run by hand for hours with a larger value.
if get_option('fuzzers')
  pt_fuzz_seconds = '20'
  pt_fuzz_seeds = [
    meson.project_source_root() / 'tests/bad_inputs',
    meson.project_source_root() / 'lib/components/data',
    meson.project_source_root() / 'tests/fuzz/seeds',
  ]
  fuzz_check_json = executable('fuzz_check_json', 'fuzz_check_json.c',
    dependencies: [libpowertrain_internal_dep],
    c_args: ['-fsanitize=fuzzer'],
    link_args: ['-fsanitize=fuzzer'])
  test('fuzz_check_json', find_program('run_fuzzer.sh'),
    args: [fuzz_check_json.full_path(), pt_fuzz_seconds] + pt_fuzz_seeds,
    depends: fuzz_check_json,
    suite: 'fuzz', timeout: 300, is_parallel: false)
  # drive cycle CSV (seeds: the built-in cycles and the malformed CSV files)
  fuzz_cycle_csv = executable('fuzz_cycle_csv', 'fuzz_cycle_csv.c',
    dependencies: [libpowertrain_internal_dep],
    c_args: ['-fsanitize=fuzzer'],
    link_args: ['-fsanitize=fuzzer'])
  test('fuzz_cycle_csv', find_program('run_fuzzer.sh'),
    args: [fuzz_cycle_csv.full_path(), pt_fuzz_seconds,
           meson.project_source_root() / 'lib/components/data/cycles',
           meson.project_source_root() / 'tests/bad_inputs'],
    depends: fuzz_cycle_csv,
    suite: 'fuzz', timeout: 300, is_parallel: false)
  # issue 20: snapshot blobs into pt_sim_restore, call sequences on the
  # stepping API, mutated vehicles run through perf, backward, forward, DP
  # and structure-aware mutation of valid documents (fuzz_struct); the two
  # model harnesses share their runs and properties (fuzz_run.c)
  foreach name : ['sim_restore', 'sim_calls', 'model', 'struct']
    exe = executable('fuzz_' + name, 'fuzz_' + name + '.c',
      name in ['model', 'struct'] ? 'fuzz_run.c' : [],
      dependencies: [libpowertrain_internal_dep, cjson_dep],
      c_args: ['-fsanitize=fuzzer'],
      link_args: ['-fsanitize=fuzzer'])
    test('fuzz_' + name, find_program('run_fuzzer.sh'),
      args: [exe.full_path(), pt_fuzz_seconds]
        + (name == 'model' ? ['-entropic=0'] : [])
        + [meson.current_source_dir() / 'seeds_' + name.split('_')[-1]]
        + (name == 'struct' ? [meson.project_source_root() / 'examples/vehicles'] : []),
      depends: exe,
      suite: 'fuzz', timeout: 300, is_parallel: false)
  endforeach
endif
