/* Opening the documents the subcommands take: a file, or the name of a
 * built-in entry ("paper001_tmed_phev", "WLTC_3b") when no such file exists. */
#ifndef PT_CLI_LOAD_H
#define PT_CLI_LOAD_H

#include <powertrain.h>

/* A powertrain file, a spec sheet file ("type": "spec_sheet"), a built-in
 * powertrain name or an inline document: pt_powertrain_open's rules. */
pt_status cli_load_powertrain(pt_powertrain **out, const char *file_or_name);
/* The whole file (NUL-terminated, free() it); 0 on success, -1 if unreadable. */
int cli_read_file(char **out, size_t *len, const char *path);
/* A cycle file (CSV or JSON), a built-in cycle name or an inline document:
 * pt_cycle_open's rules. */
pt_status cli_load_cycle(pt_cycle **out, const char *file_or_name);

#endif
