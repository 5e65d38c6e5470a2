/* The bad-input catalogue (tests/bad_inputs/manifest.tsv): every malformed
 * document is refused with its exact status and message, and nothing is
 * left allocated (the sanitizer run checks leaks). */
#include <stdlib.h>

#include "pt_test.h"

static void expand(char *out, size_t cap, const char *tmpl, const char *file)
{
    size_t n = 0;
    for (const char *p = tmpl; *p && n + 1 < cap;) {
        if (strncmp(p, "{file}", 6) == 0) {
            n += (size_t)snprintf(out + n, cap - n, "%s", file);
            p += 6;
        } else if (strncmp(p, "{types}", 7) == 0) {
            n += (size_t)snprintf(out + n, cap - n, "%s", pt_check_types());
            p += 7;
        } else {
            out[n++] = *p++;
        }
    }
    out[n < cap ? n : cap - 1] = '\0';
}

int main(int argc, char **argv)
{
    if (argc != 2) {
        fprintf(stderr, "usage: test_bad_inputs DIR\n");
        return 2;
    }
    char manifest[4096];
    snprintf(manifest, sizeof manifest, "%s/manifest.tsv", argv[1]);
    FILE *f = fopen(manifest, "r");
    if (!f) {
        fprintf(stderr, "cannot open %s\n", manifest);
        return 2;
    }
    char line[8192];
    int entries = 0;
    while (fgets(line, sizeof line, f)) {
        if (line[0] == '#' || line[0] == '\n') continue;
        line[strcspn(line, "\r\n")] = '\0';
        char *name = strtok(line, "\t"), *status = strtok(NULL, "\t"), *msg = strtok(NULL, "");
        if (!name || !status || !msg) {
            fprintf(stderr, "malformed manifest line: %s\n", line);
            ++pt_test_failed;
            continue;
        }
        char path[4096], expected[4096], desc[512];
        snprintf(path, sizeof path, "%s/%s", argv[1], name);
        expand(expected, sizeof expected, msg, path);
        size_t needed, len = strlen(name);
        pt_status s;
        if (len > 4 && strcmp(name + len - 4, ".csv") == 0) { /* cycles: CSV is not JSON */
            pt_cycle *cycle = (pt_cycle *)&needed;
            s = pt_cycle_new_from_csv_file(&cycle, path, 0);
            if (cycle) ++pt_test_failed, fprintf(stderr, "%s: handle not NULL on failure\n", name);
            pt_cycle_free(s == PT_OK ? cycle : NULL);
        } else {
            s = pt_check_file(desc, sizeof desc, &needed, path);
        }
        ++entries;
        ++pt_test_checks;
        if (strcmp(pt_status_name(s), status) != 0 || strcmp(pt_last_error(), expected) != 0) {
            ++pt_test_failed;
            fprintf(stderr, "%s\n  expected %s \"%s\"\n  got      %s \"%s\"\n", name, status, expected,
                    pt_status_name(s), pt_last_error());
        }
    }
    fclose(f);
    printf("bad-input catalogue: %d entries\n", entries);
    return pt_test_done("test_bad_inputs");
}
