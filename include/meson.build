subdir('powertrain')
# Covers include/ in the source tree and include/ in the build tree, where
# powertrain/version.h is generated.
pt_inc = include_directories('.')
install_headers('powertrain.h')
