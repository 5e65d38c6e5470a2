/* The subcommands' usage texts (usage.c). */
#ifndef PT_CLI_USAGE_H
#define PT_CLI_USAGE_H

#include <stdbool.h>
#include <stdio.h>

/* Print COMMAND's usage to f; false for a command without one. */
bool cli_usage(FILE *f, const char *command);
/* Print every command that has a usage text, "list | check | ...", to f. */
void cli_print_commands(FILE *f);

#endif
