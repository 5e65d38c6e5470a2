# The FMU binaries, one per FMI version: the FMI entry points and the
# instance core, with the whole library linked in (the objects of
# libpowertrain_internal) so the binary needs only libc, libm and
# libcjson.so.1, which the exporter carries beside it (found through the
# $ORIGIN run path). Only the FMI functions are exported (fmiN.map), and
# the binary is linked stripped (no debug information, no local symbol
# table) to keep the archive small; debian/rules leaves it to dh_strip. The
# exporter (export.c, in the library) copies them into each FMU.
pt_fmu_binaries = {}
foreach v : ['3', '2']
  map = meson.current_source_dir() / 'fmi' + v + '.map'
  pt_fmu_binaries += {v: shared_module('pt_fmi' + v,
    'fmi' + v + '.c', 'instance.c',
    name_prefix: '',
    c_args: pt_lib_args,
    include_directories: [pt_inc, pt_internal_inc],
    link_whole: libpowertrain_internal,
    dependencies: [cjson_dep, m_dep, threads_dep],
    gnu_symbol_visibility: 'hidden',
    implicit_include_directories: false,
    link_args: ['-Wl,--version-script=' + map, '-Wl,--strip-all', '-Wl,--gc-sections'] + (get_option('b_sanitize') == 'none' ? ['-Wl,--no-undefined'] : []),
    link_depends: files('fmi' + v + '.map'),
    build_rpath: '$ORIGIN',
    install_rpath: '$ORIGIN',
    install: true,
    install_dir: get_option('libdir') / 'powertrain' / 'fmu')}
endforeach
