pt_sources = files(
  'core/error.c',
  'core/json.c',
  'core/param.c',
  'core/status.c',
  'core/table.c',
  'core/table_json.c',
  'core/version.c',
  'core/warning.c',
  'analysis/dp.c',
  'analysis/dp_pool.c',
  'analysis/perf.c',
  'analysis/perf_match.c',
  'analysis/sim.c',
  'analysis/sim_step.c',
  'analysis/backward.c',
  'analysis/dp_powertrain.c',
  'analysis/sizing.c',
  'analysis/batch.c',
  'analysis/params.c',
  'check.c',
  'powertrain/operating_point.c',
  'powertrain/control.c',
  'powertrain/powertrain.c',
  'powertrain/shift.c',
  'powertrain/targets.c',
  'powertrain/candidate.c',
  'powertrain/audit.c',
  'powertrain/gear_range.c',
  'powertrain/traction_source.c',
  'powertrain/spec_sheet.c',
  'powertrain/open.c',
  'check_registry.c',
  'fmu/buf.c',
  'fmu/export.c',
  'fmu/model_description.c',
  'fmu/vars.c',
  'fmu/zip.c',
)
subdir('components')

pt_map = files('libpowertrain.map')
pt_map_path = meson.current_source_dir() / 'libpowertrain.map'

pt_lib_args = ['-DPT_BUILDING_LIBRARY']
# where pt_fmu_export finds the FMU binaries in this build tree (after
# $PT_FMU_DIR and the installed place beside the library)
pt_lib_args += '-DPT_FMU_BUILD_DIR="' + meson.current_build_dir() / 'fmu' + '"'
pt_internal_inc = include_directories('.')

# Every object is compiled once, with hidden visibility, into a static archive;
# the shared library takes it whole and the version script decides what is
# exported. Unit tests link the archive to reach internal functions.
libpowertrain_internal = static_library('powertrain_internal',
  pt_sources, pt_builtin_data_c,
  c_args: pt_lib_args,
  include_directories: [pt_inc, pt_internal_inc],
  dependencies: [cjson_dep, m_dep, threads_dep],
  gnu_symbol_visibility: 'hidden',
  pic: true,
  # public headers first: lib/powertrain/ must not shadow include/powertrain/
  implicit_include_directories: false,
  install: false)

pt_link_args = ['-Wl,--version-script=' + pt_map_path]
if get_option('b_sanitize') == 'none'
  # every symbol resolved at link time (sanitizer runtimes are not linked
  # into shared libraries by clang, so the check is left to normal builds)
  pt_link_args += '-Wl,--no-undefined'
endif

libpowertrain = library('powertrain',
  version: pt_version,
  soversion: pt_soversion,
  link_whole: libpowertrain_internal,
  dependencies: [cjson_dep, m_dep, threads_dep],
  link_args: pt_link_args,
  link_depends: pt_map,
  install: true)

# programs of this project that link the library also get libm (tests and
# examples use <math.h>; a debug build does not inline sqrt)
libpowertrain_dep = declare_dependency(
  link_with: libpowertrain,
  include_directories: pt_inc,
  dependencies: [m_dep])

libpowertrain_internal_dep = declare_dependency(
  link_with: libpowertrain_internal,
  include_directories: [pt_inc, pt_internal_inc],
  dependencies: [cjson_dep, m_dep, threads_dep])

subdir('fmu')

pkg = import('pkgconfig')
pkg.generate(libpowertrain,
  name: 'libpowertrain',
  filebase: 'libpowertrain',
  description: 'Vehicle powertrain simulation and hybrid energy management',
  requires_private: ['libcjson'])
