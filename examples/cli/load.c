/* Opening documents by file or built-in name: the library's one opener
 * (pt_powertrain_open, pt_cycle_open), and whole files for `spec`. */
#include "load.h"
#include "out.h"

#include <stdio.h>
#include <stdlib.h>

int cli_read_file(char **out, size_t *len, const char *path)
{
    *out = NULL;
    *len = 0;
    FILE *f = fopen(path, "rb");
    if (!f) return -1;
    size_t cap = 1 << 16, n = 0;
    char *buf = malloc(cap + 1);
    while (buf) {
        n += fread(buf + n, 1, cap - n, f);
        if (n < cap) break;
        char *b = realloc(buf, 2 * cap + 1);
        if (!b) free(buf);
        buf = b;
        cap *= 2;
    }
    int bad = ferror(f);
    fclose(f);
    if (!buf || bad) {
        free(buf);
        return -1;
    }
    buf[n] = '\0';
    *out = buf;
    *len = n;
    return 0;
}

pt_status cli_load_powertrain(pt_powertrain **out, const char *file_or_name)
{
    pt_status s = pt_powertrain_open(out, file_or_name, NULL);
    if (s == PT_OK) cli_warnings_collect(file_or_name);
    return s;
}

pt_status cli_load_cycle(pt_cycle **out, const char *file_or_name)
{
    pt_status s = pt_cycle_open(out, file_or_name, NULL);
    if (s == PT_OK) cli_warnings_collect(file_or_name);
    return s;
}
