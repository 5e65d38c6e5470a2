/* Output helpers of the command-line tool: a tiny JSON writer for --json and
 * aligned tables for people. Uses only the C library. */
#ifndef PT_CLI_OUT_H
#define PT_CLI_OUT_H

#include <stdbool.h>
#include <stdio.h>

typedef struct cli_json {
    FILE *f;
    int depth;
    bool first[32];
} cli_json;

void cli_json_begin(cli_json *j, FILE *f);            /* "{" */
void cli_json_end(cli_json *j);                       /* "}\n" */
void cli_json_key(cli_json *j, const char *key);
void cli_json_str(cli_json *j, const char *key, const char *value);
void cli_json_num(cli_json *j, const char *key, double value);
void cli_json_int(cli_json *j, const char *key, long long value);
void cli_json_bool(cli_json *j, const char *key, bool value);
void cli_json_open(cli_json *j, const char *key, char bracket); /* key may be NULL in arrays */
void cli_json_close(cli_json *j, char bracket);
void cli_json_raw_value(cli_json *j, const char *text);          /* array element */
void cli_json_str_value(cli_json *j, const char *value);         /* array element */
/* Print a string as a JSON string literal. */
void cli_print_json_string(FILE *f, const char *s);

#endif
