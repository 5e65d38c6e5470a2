# Component models, one file per model.
pt_sources += files(
  'builtin.c',
  'component.c',
  'engine.c',
  'engine_fit.c',
  'engine_line.c',
  'engine_scale.c',
)

# Built-in component data (lib/components/data/*.json, with provenance in
# data/README.md) embedded as C strings. Add new files to this list.
pt_builtin_json = files(
  'data/engine_ci60_mercedes_1p7l.json',
  'data/engine_si41_geo_1l.json',
)
pt_builtin_data_c = custom_target('builtin_data',
  input: ['data/embed.py'] + pt_builtin_json,
  output: 'builtin_data.c',
  command: [python3, '@INPUT@', '--output', '@OUTPUT@'])
