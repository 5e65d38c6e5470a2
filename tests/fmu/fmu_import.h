/* An FMU importer's plumbing, written for the tests from the FMI standard
 * and PKWARE's APPNOTE (not from the exporter's code): unpack an archive
 * of stored entries, find a variable's value reference and the token in
 * modelDescription.xml, and the reference run on pt_sim the FMU's outputs
 * are compared with. */
#ifndef PT_TEST_FMU_IMPORT_H
#define PT_TEST_FMU_IMPORT_H

#include <errno.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include <powertrain.h>

#include "pt_test.h"

static char *fi_read(const char *path, size_t *len)
{
    FILE *f = fopen(path, "rb");
    if (!f) return NULL;
    fseek(f, 0, SEEK_END);
    long n = ftell(f);
    fseek(f, 0, SEEK_SET);
    char *b = malloc((size_t)n + 1);
    size_t got = fread(b, 1, (size_t)n, f);
    fclose(f);
    b[got] = 0;
    if (len) *len = got;
    return b;
}

static unsigned fi_u16(const unsigned char *p) { return (unsigned)p[0] | (unsigned)p[1] << 8; }
static uint32_t fi_u32(const unsigned char *p) { return fi_u16(p) | (uint32_t)fi_u16(p + 2) << 16; }

static void fi_mkdirs(const char *path) /* every directory of path's prefix */
{
    char b[1024];
    snprintf(b, sizeof b, "%s", path);
    for (char *s = b + 1; *s; ++s)
        if (*s == '/') {
            *s = 0;
            mkdir(b, 0755);
            *s = '/';
        }
}

/* Unpack the archive into dir (the end record, then each central
 * directory entry and its local header: APPNOTE 4.3.16, 4.3.12, 4.3.7).
 * Only stored entries (method 0); returns the number unpacked, -1 on a
 * malformed archive. */
static int fi_unzip(const char *fmu, const char *dir)
{
    size_t n;
    unsigned char *z = (unsigned char *)fi_read(fmu, &n);
    if (!z || n < 22) {
        free(z);
        return -1;
    }
    const unsigned char *end = z + n - 22;
    if (fi_u32(end) != 0x06054b50u) {
        free(z);
        return -1;
    }
    unsigned count = fi_u16(end + 10);
    const unsigned char *e = z + fi_u32(end + 16);
    int done = 0;
    for (unsigned k = 0; k < count; ++k) {
        if (fi_u32(e) != 0x02014b50u || fi_u16(e + 10) != 0) break;
        uint32_t size = fi_u32(e + 20);
        unsigned name_len = fi_u16(e + 28), extra = fi_u16(e + 30), comment = fi_u16(e + 32);
        const unsigned char *local = z + fi_u32(e + 42);
        if (fi_u32(local) != 0x04034b50u) break;
        const unsigned char *data = local + 30 + fi_u16(local + 26) + fi_u16(local + 28);
        char path[1024];
        snprintf(path, sizeof path, "%s/%.*s", dir, (int)name_len, (const char *)(e + 46));
        fi_mkdirs(path);
        FILE *f = fopen(path, "wb");
        if (!f || fwrite(data, 1, size, f) != size) break;
        fclose(f);
        chmod(path, (fi_u32(e + 38) >> 16) & 0777);
        ++done;
        e += 46 + name_len + extra + comment;
    }
    free(z);
    return done == (int)count ? done : -1;
}

/* The value of attribute attr of the element whose name="..." is name, or
 * of the root element when name is NULL; "" when absent. */
static void fi_attr(char *out, size_t cap, const char *xml, const char *name, const char *attr)
{
    out[0] = 0;
    const char *at = xml;
    if (name) {
        char key[160];
        snprintf(key, sizeof key, " name=\"%s\"", name);
        at = strstr(xml, key);
        if (!at) return;
    } else {
        at = strstr(xml, "<fmiModelDescription");
        if (!at) return;
    }
    const char *stop = strchr(at, '>');
    char key[64];
    snprintf(key, sizeof key, "%s=\"", attr);
    const char *v = strstr(at, key);
    if (!v || (stop && v > stop)) return;
    v += strlen(key);
    size_t k = 0;
    while (v[k] && v[k] != '"' && k + 1 < cap) ++k;
    memcpy(out, v, k);
    out[k] = 0;
}

/* The reference of a variable; its name must be unique. */
static uint32_t fi_vr(const char *xml, const char *name)
{
    char v[32], key[160];
    snprintf(key, sizeof key, " name=\"%s\"", name);
    const char *first = strstr(xml, key);
    CHECK(first && !strstr(first + 1, key));
    fi_attr(v, sizeof v, xml, name, "valueReference");
    CHECK(v[0] != 0);
    return (uint32_t)strtoul(v, NULL, 10);
}

/* The references of every output, input and parameter by the stepping
 * API's names (each must be in the model description; docs/fmu.md: an
 * output named as an input has the suffix _out). */
typedef struct fi_refs {
    uint32_t out[PT_SIM_OUT_COUNT], in[PT_SIM_IN_COUNT], par[PT_SIM_P_COUNT];
} fi_refs;

static void fi_refs_of(fi_refs *r, const char *xml)
{
    for (int k = 0; k < PT_SIM_OUT_COUNT; ++k) {
        char name[80];
        int32_t id;
        const char *n = pt_sim_output_name(k);
        snprintf(name, sizeof name, "%s%s", n, pt_sim_input_id(&id, n) == PT_OK ? "_out" : "");
        r->out[k] = fi_vr(xml, name);
    }
    for (int k = 0; k < PT_SIM_IN_COUNT; ++k) r->in[k] = fi_vr(xml, pt_sim_input_name(k));
    for (int k = 1; k < PT_SIM_P_COUNT; ++k) r->par[k] = fi_vr(xml, pt_sim_param_name(k));
}

/* A temporary directory for unpacked FMUs (removed by fi_cleanup). */
static char fi_tmp[256];
static void fi_tmpdir(void)
{
    snprintf(fi_tmp, sizeof fi_tmp, "/tmp/pt_fmu_test.XXXXXX");
    CHECK(mkdtemp(fi_tmp) != NULL);
}
static void fi_cleanup(void)
{
    char cmd[300];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", fi_tmp);
    if (system(cmd) != 0) fprintf(stderr, "could not remove %s\n", fi_tmp);
}

/* The reference: pt_sim of the same vehicle, step dt, initialised. */
static pt_sim *fi_reference(const pt_powertrain *p, double dt)
{
    pt_sim *s = NULL;
    CHECK_OK(pt_sim_new(&s, p));
    CHECK_OK(pt_sim_setup(s));
    CHECK_OK(pt_sim_set_param(s, PT_SIM_P_DT, dt));
    CHECK_OK(pt_sim_initialise(s));
    return s;
}

/* The driver's inputs at step k of a cycle: target speed at the step's end,
 * its acceleration over the step (the same for the FMU and the reference). */
static void fi_cycle_inputs(const pt_cycle *c, size_t k, double dt, double *v, double *a)
{
    double v0, v1;
    pt_cycle_speed_at(&v0, c, (double)k * dt);
    pt_cycle_speed_at(&v1, c, (double)(k + 1) * dt);
    *v = v1;
    *a = (v1 - v0) / dt;
}

/* The captured log: the last error message an FMU logged. */
static char fi_last_log[2048] __attribute__((unused));
static int fi_log_count __attribute__((unused));

#endif
