pt_version_conf = configuration_data()
pt_version_conf.set('PT_VERSION_MAJOR', pt_version_parts[0])
pt_version_conf.set('PT_VERSION_MINOR', pt_version_parts[1])
pt_version_conf.set('PT_VERSION_PATCH', pt_version_parts[2])
pt_version_conf.set('PT_VERSION_STRING', pt_version)
pt_version_h = configure_file(
  input: 'version.h.in',
  output: 'version.h',
  configuration: pt_version_conf)

# Public headers, one per object. The abi suite checks that each is included
# by powertrain.h, compiles alone as C99 and C++, and that its PT_API
# declarations match the version script and the exported symbols.
pt_public_headers = files(
  'builtin.h',
  'check.h',
  'dp.h',
  'dpmodel.h',
  'sizing.h',
  'batch.h',
  'clutch.h',
  'coupler.h',
  'cycle.h',
  'engine.h',
  'export.h',
  'gearbox.h',
  'planetary.h',
  'powertrain.h',
  'motor.h',
  'battery.h',
  'status.h',
  'param.h',
  'table.h',
  'vehicle.h',
  'perf.h',
  'sim.h',
  'backward.h',
  'spec.h',
  'fmu.h',
)

install_headers(pt_public_headers, pt_version_h, subdir: 'powertrain')
