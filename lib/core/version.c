/* Run-time version, from the header meson generates. */
#include <powertrain/version.h>

const char *pt_version_string(void) { return PT_VERSION_STRING; }
int32_t pt_version_number(void) { return PT_VERSION_NUMBER; }
