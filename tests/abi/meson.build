pt_abi_args = [
  '--include', meson.project_source_root() / 'include',
  '--map', pt_map_path,
  '--lib', libpowertrain.full_path(),
  '--python', meson.project_source_root() / 'bindings/python/powertrain/_native.py',
]
# The symbol and signature checks load the library into Python: not in a
# sanitizer build (an instrumented library cannot be loaded into an
# uninstrumented interpreter; the plain build's run checks the same ABI).
if get_option('b_sanitize') == 'none'
  test('abi_symbols', python3,
    args: [files('check_abi.py')] + pt_abi_args,
    depends: libpowertrain, suite: 'abi', timeout: 60)
  test('abi_checker_self_test', python3,
    args: [files('check_abi.py'), '--self-test'] + pt_abi_args,
    depends: libpowertrain, suite: 'abi', timeout: 60)
endif

cxx_prog = find_program('c++', 'g++', 'clang++')
pt_header_names = ['powertrain.h']
foreach h : pt_public_headers
  pt_header_names += 'powertrain/' + fs.name(h)
endforeach
pt_header_names += 'powertrain/version.h'
test('headers_standalone', python3,
  args: [files('check_headers.py'), '--cc', cc.cmd_array()[0], '--cxx', cxx_prog.full_path(),
         '-I', meson.project_source_root() / 'include',
         '-I', meson.project_build_root() / 'include'] + pt_header_names,
  suite: 'abi', timeout: 120)
test('api_docs_current', python3,
  args: [meson.project_source_root() / 'scripts/gen_api_docs.py', meson.project_source_root() / 'include',
         meson.project_source_root() / 'docs/api.md', '--check'],
  suite: 'abi', timeout: 60)
test('python_sigs_current', python3,
  args: [meson.project_source_root() / 'scripts/gen_python_sigs.py', meson.project_source_root() / 'include',
         meson.project_source_root() / 'bindings/python/powertrain/_signatures.py', '--check'],
  suite: 'abi', timeout: 60)
test('python_package_listed', python3,
  args: [files('check_package_list.py'), meson.project_source_root() / 'bindings/python/powertrain'] + pt_python_sources,
  suite: 'abi', timeout: 60)
# Enum constants are ABI: their values are frozen in enum_values.txt
# (X-macro lists checked as the compiler expands them).
pt_enum_args = [files('check_enums.py'), '--cc', cc.cmd_array()[0], '--values', files('enum_values.txt'),
                '-I', meson.project_source_root() / 'include', '-I', meson.project_build_root() / 'include']
test('enum_values', python3, args: pt_enum_args, suite: 'abi', timeout: 60)
test('enum_values_self_test', python3, args: pt_enum_args + ['--self-test'], suite: 'abi', timeout: 60)
# Internal names are visibly internal: every global symbol of the library's
# objects and every static inline of lib/'s headers is public or pt__.
pt_internal_args = [files('check_internal_names.py'), '--include', meson.project_source_root() / 'include',
                    '--lib-src', meson.project_source_root() / 'lib', '--archive', libpowertrain_internal.full_path()]
test('internal_names', python3, args: pt_internal_args, depends: libpowertrain_internal, suite: 'abi', timeout: 60)
test('internal_names_self_test', python3, args: pt_internal_args + ['--self-test'],
     depends: libpowertrain_internal, suite: 'abi', timeout: 60)
