# Component models, one file per model.
pt_sources += files(
  'builtin.c',
  'component.c',
  'motor.c',
  'battery.c',
)

# Built-in component data (lib/components/data/*.json, with provenance in
# data/README.md) embedded as C strings. Add new files to this list.
pt_builtin_json = files(
  'data/battery_li7_saft.json',
  'data/battery_nimh6_insight.json',
  'data/motor_pm25_mannesmann_sachs.json',
)
pt_builtin_data_c = custom_target('builtin_data',
  input: ['data/embed.py'] + pt_builtin_json,
  output: 'builtin_data.c',
  command: [python3, '@INPUT@', '--output', '@OUTPUT@'])
