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
/* key: the members of the JSON object `text` (cJSON's or any), written into
 * the object open at j (nothing for an empty object). */
void cli_json_members(cli_json *j, const char *text);
/* key: `text` as it is (a JSON value). */
void cli_json_raw(cli_json *j, const char *key, const char *text);

/* The --json envelope every command prints (docs/cli.md):
 *   {"ok": true, "command": NAME, "input": {...}, "result": {...}, "warnings": [...]}
 * cli_envelope_begin writes "ok" and "command" and opens "input"; the command
 * writes its inputs; cli_envelope_result closes "input" and opens "result";
 * the command writes its results; cli_envelope_end closes "result", writes
 * the warnings of the documents loaded (cli_warnings_collect) and ends. */
void cli_envelope_begin(cli_json *j, const char *command);
/* as cli_envelope_begin with "ok": ok (a command that reports failures in its result) */
void cli_envelope_begin_ok(cli_json *j, const char *command, bool ok);
void cli_envelope_result(cli_json *j);
void cli_envelope_end(cli_json *j);
/* The warnings of the document just built (pt_warning_*), kept under its
 * name for the envelope; also on stderr at once unless quiet (--json). */
void cli_warnings_collect(const char *source);
void cli_warnings_quiet(bool quiet);
void cli_warnings_json(cli_json *j);

/* fuel_g over distance_m in L/100 km by the engine's fuel density
 * (pt_engine_properties); 0 without fuel, NaN (JSON null) without an engine
 * or distance. */
struct pt_powertrain;
double cli_fuel_l_per_100km(const struct pt_powertrain *p, double fuel_g, double distance_m);

/* A progress bar on stderr for a long run: "\rWHAT [#####     ]  45 % 2.1 s
 * left", redrawn when the percentage changes, a newline at the end. Only
 * when stderr is a terminal and the output is not --json
 * (cli_progress_wanted). */
typedef struct cli_progress {
    const char *what;
    double start_s;
    int last_pct;
} cli_progress;
bool cli_progress_wanted(bool json);
void cli_progress_begin(cli_progress *p, const char *what);
void cli_progress_update(cli_progress *p, double done, double total);

/* Print a string as a JSON string literal. */
void cli_print_json_string(FILE *f, const char *s);

#endif
