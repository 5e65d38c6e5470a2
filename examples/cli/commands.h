/* Subcommands of the powertrain tool. Each returns the process exit code:
 * 0 success, 1 the input was refused (bad file, infeasible request), 2 usage. */
#ifndef PT_CLI_COMMANDS_H
#define PT_CLI_COMMANDS_H

#include <stdbool.h>

typedef struct cli_opts {
    bool json;           /* --json: one JSON object on stdout (the envelope of out.h) */
    const char *command; /* the subcommand's name ("demo" for none) */
} cli_opts;

int cmd_version(const cli_opts *o);
int cmd_list(const cli_opts *o, int argc, char **argv);
int cmd_check(const cli_opts *o, int argc, char **argv);
int cmd_show(const cli_opts *o, int argc, char **argv);
int cmd_demo(const cli_opts *o);
int cmd_perf(const cli_opts *o, int argc, char **argv);
int cmd_sim(const cli_opts *o, int argc, char **argv);
int cmd_cycle(const cli_opts *o, int argc, char **argv);
int cmd_ftp(const cli_opts *o, int argc, char **argv);
int cmd_dp(const cli_opts *o, int argc, char **argv);
int cmd_sweep(const cli_opts *o, int argc, char **argv);
int cmd_spec(const cli_opts *o, int argc, char **argv);
int cmd_batch(const cli_opts *o, int argc, char **argv);
int cmd_fmu(const cli_opts *o, int argc, char **argv);

/* Print the library's error for a failed call (stderr, or JSON on stdout). */
int cli_fail(const cli_opts *o, int status, const char *context);

#endif
