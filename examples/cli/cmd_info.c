/* powertrain --version, list, check, and the default study. */
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <powertrain.h>

#include "commands.h"
#include "usage.h"
#include "out.h"

int cmd_version(const cli_opts *o)
{
    if (o->json) {
        cli_json j;
        cli_envelope_begin(&j, o->command);
        cli_envelope_result(&j);
        cli_json_str(&j, "version", pt_version_string());
        cli_json_int(&j, "version_number", pt_version_number());
        cli_envelope_end(&j);
    } else {
        printf("powertrain %s\n", pt_version_string());
    }
    return 0;
}

/* kind names a kind of built-in entry */
static bool known_kind(const char *kind)
{
    for (size_t i = 0; i < pt_builtin_count(); ++i) {
        const char *k;
        if (pt_builtin_info(&k, NULL, NULL, i) == PT_OK && strcmp(k, kind) == 0) return true;
    }
    return false;
}

int cmd_list(const cli_opts *o, int argc, char **argv)
{
    if (argc > 1) {
        cli_usage(stderr, "list");
        return 2;
    }
    const char *only = argc == 1 ? argv[0] : NULL;
    if (only && !known_kind(only)) {
        fprintf(stderr, "powertrain list: no built-in entries of kind '%s' (kinds: battery, cycle, engine, gearbox, "
                        "motor, powertrain, ...: powertrain list shows them all)\n", only);
        return 2;
    }
    size_t n = pt_builtin_count(), shown = 0;
    cli_json j;
    if (o->json) {
        cli_envelope_begin(&j, o->command);
        if (only) cli_json_str(&j, "kind", only);
        cli_envelope_result(&j);
        cli_json_open(&j, "builtins", '[');
    } else {
        printf("%-10s %-34s %s\n", "kind", "name", "summary");
    }
    for (size_t i = 0; i < n; ++i) {
        const char *kind, *name, *summary;
        if (pt_builtin_info(&kind, &name, &summary, i) != PT_OK || (only && strcmp(kind, only) != 0)) continue;
        ++shown;
        if (o->json) {
            cli_json_open(&j, NULL, '{');
            cli_json_str(&j, "kind", kind);
            cli_json_str(&j, "name", name);
            cli_json_str(&j, "summary", summary);
            cli_json_close(&j, '}');
        } else {
            printf("%-10s %-34s %s\n", kind, name, summary);
        }
    }
    if (o->json) {
        cli_json_close(&j, ']');
        cli_json_str(&j, "document_types", pt_check_types());
        cli_envelope_end(&j);
    } else {
        printf("\n%zu built-in entries%s%s. Document types: %s\n", shown, only ? " of kind " : "", only ? only : "",
               pt_check_types());
    }
    return 0;
}

/* The document of a built-in entry (malloc'd; NULL if there is none of
 * that name: no file either, so the caller reports the file's error). */
static char *builtin_text(const char *name, const char **kind_out)
{
    for (size_t i = 0; i < pt_builtin_count(); ++i) {
        const char *kind, *nm;
        if (pt_builtin_info(&kind, &nm, NULL, i) != PT_OK || strcmp(nm, name) != 0) continue;
        size_t needed = 0;
        pt_builtin_text(NULL, 0, &needed, kind, name);
        char *t = needed ? malloc(needed) : NULL;
        if (t && pt_builtin_text(t, needed, &needed, kind, name) != PT_OK) {
            free(t);
            return NULL;
        }
        if (kind_out) *kind_out = kind;
        return t;
    }
    return NULL;
}

int cmd_show(const cli_opts *o, int argc, char **argv)
{
    if (argc != 1) {
        cli_usage(stderr, "show");
        return 2;
    }
    const char *kind = NULL;
    char *t = builtin_text(argv[0], &kind);
    if (!t) {
        fprintf(stderr, "powertrain show: no built-in entry named \"%s\" (powertrain list shows them)\n", argv[0]);
        return 1;
    }
    if (o->json) {
        /* a cycle's text is CSV: a string; the others are JSON documents */
        cli_json j;
        cli_envelope_begin(&j, o->command);
        cli_json_str(&j, "name", argv[0]);
        cli_envelope_result(&j);
        cli_json_str(&j, "kind", kind);
        if (strcmp(kind, "cycle") == 0) cli_json_str(&j, "csv", t);
        else cli_json_raw(&j, "document", t);
        cli_envelope_end(&j);
        free(t);
        return 0;
    }
    fputs(t, stdout);
    size_t n = strlen(t);
    if (n && t[n - 1] != '\n') fputc('\n', stdout);
    free(t);
    return 0;
}

/* Check one file or built-in name: its description in line, the count of
 * its warnings (pt_warning_text) in *warnings. */
static pt_status check_one(char *line, size_t cap, size_t *warnings, const char *arg)
{
    size_t needed, len = strlen(arg);
    pt_status s;
    *warnings = 0;
    if (len > 4 && strcmp(arg + len - 4, ".csv") == 0) {
        /* a CSV file is a drive cycle (JSON documents say their type) */
        pt_cycle *cycle;
        s = pt_cycle_new_from_csv_file(&cycle, arg, 0);
        if (s == PT_OK) s = pt_cycle_describe(line, cap, &needed, cycle);
        pt_cycle_free(cycle);
        return s;
    }
    const char *kind = NULL;
    if (arg[strspn(arg, " \t\n\r")] == '{') /* an inline document */
        return pt_check_json_v2(line, cap, &needed, warnings, arg, len);
    char *t = access(arg, F_OK) == 0 ? NULL : builtin_text(arg, &kind); /* a built-in's name */
    if (t && strcmp(kind, "cycle") == 0) {
        pt_cycle *cycle;
        s = pt_cycle_new_builtin(&cycle, arg);
        if (s == PT_OK) s = pt_cycle_describe(line, cap, &needed, cycle);
        pt_cycle_free(cycle);
    } else if (t) {
        s = pt_check_json_v2(line, cap, &needed, warnings, t, strlen(t));
    } else {
        s = pt_check_file_v2(line, cap, &needed, warnings, arg);
    }
    free(t);
    return s;
}

int cmd_check(const cli_opts *o, int argc, char **argv)
{
    if (argc < 1) {
        cli_usage(stderr, "check");
        return 2;
    }
    char line[4096]; /* a powertrain: one line per component */
    size_t warnings = 0, total_warnings = 0;
    int rc = 0;
    cli_json j;
    if (o->json) {
        /* "ok" comes first: the files are checked once for it (cheap) */
        bool all_ok = true;
        for (int i = 0; i < argc; ++i) all_ok = check_one(line, sizeof line, &warnings, argv[i]) == PT_OK && all_ok;
        cli_envelope_begin_ok(&j, o->command, all_ok);
        cli_json_open(&j, "files", '[');
        for (int i = 0; i < argc; ++i) cli_json_str_value(&j, argv[i]);
        cli_json_close(&j, ']');
        cli_envelope_result(&j);
        cli_json_open(&j, "files", '[');
    }
    for (int i = 0; i < argc; ++i) {
        pt_status s = check_one(line, sizeof line, &warnings, argv[i]);
        total_warnings += warnings;
        if (o->json) {
            cli_json_open(&j, NULL, '{');
            cli_json_str(&j, "file", argv[i]);
            cli_json_bool(&j, "ok", s == PT_OK);
            if (s == PT_OK) cli_json_str(&j, "description", line);
            else {
                cli_json_str(&j, "status", pt_status_name(s));
                cli_json_str(&j, "error", pt_last_error());
            }
            cli_json_int(&j, "warning_count", (long long)warnings);
            cli_json_open(&j, "warnings", '[');
            for (size_t k = 0; k < warnings; ++k) cli_json_str(&j, NULL, pt_warning_text(k));
            cli_json_close(&j, ']');
            cli_json_close(&j, '}');
            cli_warnings_collect(argv[i]);
        } else {
            if (s == PT_OK) printf("%s: ok: %s\n", argv[i], line);
            /* after the description; a warning never changes the exit code */
            for (size_t k = 0; k < warnings; ++k) printf("warning: %s\n", pt_warning_text(k));
        }
        if (s != PT_OK) {
            if (!o->json) fprintf(stderr, "powertrain: %s\n", pt_last_error());
            rc = 1;
        }
    }
    if (o->json) {
        cli_json_close(&j, ']');
        cli_json_int(&j, "warning_count", (long long)total_warnings);
        cli_envelope_end(&j);
    }
    return rc;
}
