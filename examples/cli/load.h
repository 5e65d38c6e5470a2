/* Opening the documents the subcommands take: a file, or the name of a
 * built-in entry ("paper001_tmed_phev", "WLTC_3b") when no such file exists. */
#ifndef PT_CLI_LOAD_H
#define PT_CLI_LOAD_H

#include <powertrain.h>

pt_status cli_load_powertrain(pt_powertrain **out, const char *file_or_name);
pt_status cli_load_cycle(pt_cycle **out, const char *file_or_name);

#endif
