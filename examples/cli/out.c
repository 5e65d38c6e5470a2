/* Output helpers of the command-line tool (see out.h). */
#include "out.h"

#include <locale.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

void cli_print_json_string(FILE *f, const char *s)
{
    fputc('"', f);
    for (const unsigned char *p = (const unsigned char *)s; *p; ++p) {
        if (*p == '"' || *p == '\\') fprintf(f, "\\%c", *p);
        else if (*p == '\n') fputs("\\n", f);
        else if (*p == '\t') fputs("\\t", f);
        else if (*p < 0x20) fprintf(f, "\\u%04x", *p);
        else fputc(*p, f);
    }
    fputc('"', f);
}

static void sep(cli_json *j)
{
    if (!j->first[j->depth]) fputc(',', j->f);
    j->first[j->depth] = false;
    fprintf(j->f, "\n%*s", 2 * j->depth, "");
}

void cli_json_key(cli_json *j, const char *key)
{
    sep(j);
    if (key) {
        cli_print_json_string(j->f, key);
        fputs(": ", j->f);
    }
}

void cli_json_begin(cli_json *j, FILE *f)
{
    j->f = f;
    j->depth = 0;
    fputc('{', f);
    j->depth = 1;
    j->first[1] = true;
}

void cli_json_end(cli_json *j)
{
    fputs("\n}\n", j->f);
    j->depth = 0;
}

void cli_json_str(cli_json *j, const char *key, const char *value)
{
    cli_json_key(j, key);
    cli_print_json_string(j->f, value);
}

/* Shortest round-trip text; JSON has no NaN/Inf, so those become null. The
 * tool runs in the C locale (main never calls setlocale), so "." is the
 * decimal point. */
void cli_json_num(cli_json *j, const char *key, double value)
{
    cli_json_key(j, key);
    if (!isfinite(value)) {
        fputs("null", j->f);
        return;
    }
    char buf[32];
    for (int p = 15; p <= 17; ++p) {
        snprintf(buf, sizeof buf, "%.*g", p, value);
        if (strtod(buf, NULL) == value) break;
    }
    fputs(buf, j->f);
}

void cli_json_int(cli_json *j, const char *key, long long value)
{
    cli_json_key(j, key);
    fprintf(j->f, "%lld", value);
}

void cli_json_bool(cli_json *j, const char *key, bool value)
{
    cli_json_key(j, key);
    fputs(value ? "true" : "false", j->f);
}

void cli_json_open(cli_json *j, const char *key, char bracket)
{
    cli_json_key(j, key);
    fputc(bracket, j->f);
    j->depth++;
    j->first[j->depth] = true;
}

void cli_json_close(cli_json *j, char bracket)
{
    bool empty = j->first[j->depth];
    j->depth--;
    if (!empty) fprintf(j->f, "\n%*s", 2 * j->depth, "");
    fputc(bracket, j->f);
}

void cli_json_raw_value(cli_json *j, const char *text)
{
    sep(j);
    fputs(text, j->f);
}

void cli_json_str_value(cli_json *j, const char *value)
{
    sep(j);
    cli_print_json_string(j->f, value);
}
