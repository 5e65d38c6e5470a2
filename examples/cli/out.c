/* Output helpers of the command-line tool (see out.h). */
#include "out.h"

#include <locale.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include <powertrain.h>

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


static const char *skip_blanks(const char *p, const char *end)
{
    while (p < end && (*p == ' ' || *p == '\n' || *p == '\t' || *p == '\r')) ++p;
    return p;
}

/* JSON text [p, end) re-indented at the writer's depth (strings copied as
 * they are), so embedded library output reads like the rest. */
static void write_reindented(cli_json *j, const char *p, const char *end)
{
    int depth = j->depth;
    while ((p = skip_blanks(p, end)) < end) {
        char c = *p++;
        if (c == '"') {
            const char *q = p;
            while (q < end && *q != '"') q += *q == '\\' ? 2 : 1;
            fputc('"', j->f);
            fwrite(p, 1, (size_t)(q - p), j->f);
            fputc('"', j->f);
            p = q + 1;
        } else if (c == '{' || c == '[') {
            const char *q = skip_blanks(p, end);
            fputc(c, j->f);
            if (q < end && (*q == '}' || *q == ']')) { /* empty */
                fputc(*q, j->f);
                p = q + 1;
            } else {
                ++depth;
                fprintf(j->f, "\n%*s", 2 * depth, "");
            }
        } else if (c == '}' || c == ']') {
            --depth;
            fprintf(j->f, "\n%*s%c", 2 * depth, "", c);
        } else if (c == ',') {
            fprintf(j->f, ",\n%*s", 2 * depth, "");
        } else if (c == ':') {
            fputs(": ", j->f);
        } else {
            fputc(c, j->f);
        }
    }
}

void cli_json_raw(cli_json *j, const char *key, const char *text)
{
    cli_json_key(j, key);
    write_reindented(j, text, text + strlen(text));
}

void cli_json_members(cli_json *j, const char *text)
{
    const char *a = strchr(text, '{'), *b = strrchr(text, '}');
    if (!a || !b || b <= a) return;
    a = skip_blanks(a + 1, b);
    if (a == b) return;
    sep(j);
    write_reindented(j, a, b);
}

/* ---- the envelope ---------------------------------------------------------- */

#define CLI_WARNINGS_MAX 64
static struct {
    char source[256], pointer[256], text[512];
} warnings[CLI_WARNINGS_MAX];
static size_t warning_count;
static bool warnings_quiet;

void cli_warnings_quiet(bool quiet) { warnings_quiet = quiet; }

void cli_warnings_collect(const char *source)
{
    for (size_t i = 0; i < pt_warning_count(); ++i) {
        if (!warnings_quiet) fprintf(stderr, "powertrain: warning: %s: %s\n", source, pt_warning_text(i));
        if (warning_count == CLI_WARNINGS_MAX) continue;
        snprintf(warnings[warning_count].source, sizeof warnings[0].source, "%s", source);
        snprintf(warnings[warning_count].pointer, sizeof warnings[0].pointer, "%s", pt_warning_pointer(i));
        snprintf(warnings[warning_count].text, sizeof warnings[0].text, "%s", pt_warning_text(i));
        ++warning_count;
    }
}

void cli_warnings_json(cli_json *j)
{
    cli_json_open(j, "warnings", '[');
    for (size_t i = 0; i < warning_count; ++i) {
        cli_json_open(j, NULL, '{');
        cli_json_str(j, "source", warnings[i].source);
        cli_json_str(j, "pointer", warnings[i].pointer);
        cli_json_str(j, "message", warnings[i].text);
        cli_json_close(j, '}');
    }
    cli_json_close(j, ']');
}

void cli_envelope_begin(cli_json *j, const char *command) { cli_envelope_begin_ok(j, command, true); }

void cli_envelope_begin_ok(cli_json *j, const char *command, bool ok)
{
    cli_json_begin(j, stdout);
    cli_json_bool(j, "ok", ok);
    cli_json_str(j, "command", command);
    cli_json_open(j, "input", '{');
}

void cli_envelope_result(cli_json *j)
{
    cli_json_close(j, '}');
    cli_json_open(j, "result", '{');
}

void cli_envelope_end(cli_json *j)
{
    cli_json_close(j, '}');
    cli_warnings_json(j);
    cli_json_end(j);
}

double cli_fuel_l_per_100km(const pt_powertrain *p, double fuel_g, double distance_m)
{
    const pt_engine *e = NULL;
    double density_g_l = 0.0;
    if (pt_powertrain_components(NULL, &e, NULL, NULL, NULL, p) != PT_OK || !e ||
        pt_engine_properties(NULL, NULL, NULL, &density_g_l, NULL, e) != PT_OK || !(density_g_l > 0.0) ||
        !(distance_m > 0.0))
        return fuel_g == 0.0 && distance_m > 0.0 ? 0.0 : (double)NAN;
    return fuel_g / density_g_l / (distance_m / 1e5);
}

/* ---- progress ---------------------------------------------------------------- */

static double now_s(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

bool cli_progress_wanted(bool json) { return !json && isatty(fileno(stderr)); }

void cli_progress_begin(cli_progress *p, const char *what)
{
    p->what = what;
    p->start_s = now_s();
    p->last_pct = -1;
}

void cli_progress_update(cli_progress *p, double done, double total)
{
    double frac = total > 0 ? done / total : 1.0;
    frac = frac < 0 ? 0 : frac > 1 ? 1 : frac;
    int pct = (int)(100.0 * frac);
    if (pct == p->last_pct) return;
    p->last_pct = pct;
    char bar[21];
    for (int k = 0; k < 20; ++k) bar[k] = k < (int)(20 * frac) ? '#' : ' ';
    bar[20] = '\0';
    double elapsed = now_s() - p->start_s;
    if (frac > 0.02 && frac < 1.0)
        fprintf(stderr, "\r%s [%s] %3d %% %5.1f s left ", p->what, bar, pct, elapsed * (1.0 - frac) / frac);
    else
        fprintf(stderr, "\r%s [%s] %3d %% %5.1f s      ", p->what, bar, pct, elapsed);
    if (frac >= 1.0) fputc('\n', stderr);
    fflush(stderr);
}
