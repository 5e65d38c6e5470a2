project('libpowertrain', 'c',
  version: '0.1.0',
  license: 'MIT',
  meson_version: '>= 1.0.0',
  default_options: [
    'c_std=c11',
    'warning_level=3',
    'werror=true',
    'buildtype=debugoptimized',
    'b_ndebug=if-release',
  ])

# The soname is the major version from 1.0 on; in the 0.x series every minor
# release may break the ABI, so the soname carries "0" and the version script
# gets one node per minor release (PT_0.1, PT_0.2, ...).
pt_version = meson.project_version()
pt_version_parts = pt_version.split('.')
pt_soversion = '0'

cc = meson.get_compiler('c')
add_project_arguments(
  cc.get_supported_arguments(
    '-Wshadow', '-Wstrict-prototypes', '-Wmissing-prototypes',
    '-Wdouble-promotion', '-Wformat=2', '-Wvla', '-Wcast-qual',
    '-ffp-contract=off',   # keep IEEE results identical across compilers (dp-notes)
    '-Wno-format-truncation', # messages are truncated on purpose at their buffer size
  ),
  '-D_POSIX_C_SOURCE=200809L',
  language: 'c')

if get_option('fuzzers')
  # coverage instrumentation for the library objects; the harnesses add
  # -fsanitize=fuzzer themselves (tests/fuzz/meson.build)
  add_project_arguments('-fsanitize=fuzzer-no-link', language: 'c')
endif

cjson_dep = dependency('libcjson')
m_dep = cc.find_library('m', required: false)
threads_dep = dependency('threads')
python3 = find_program('python3')
fs = import('fs')

# Installed programs find the installed library through their run path
# (issue 19 item 1): $ORIGIN/<bindir to libdir>, so the prefix may move and its
# lib need not be on the loader's path. Prefix /usr needs none: its libdir is
# on the loader's search path, and Debian policy forbids a run path there.
pt_libdir = get_option('libdir')
pt_bindir = get_option('bindir')
if get_option('prefix') == '/usr'
  pt_install_rpath = ''
elif pt_libdir.startswith('/') or pt_bindir.startswith('/')
  pt_install_rpath = get_option('prefix') / pt_libdir
else
  pt_install_rpath = '$ORIGIN'
  foreach part : pt_bindir.split('/')
    pt_install_rpath = pt_install_rpath / '..'
  endforeach
  pt_install_rpath = pt_install_rpath / pt_libdir
endif

subdir('include')
subdir('lib')
subdir('examples')
subdir('bindings')
subdir('tests')
subdir('docs')
