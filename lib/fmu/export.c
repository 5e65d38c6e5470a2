/* pt_fmu_export: the FMU archive of a powertrain (include/powertrain/fmu.h,
 * docs/fmu.md "The archive"). */
#define _GNU_SOURCE /* dladdr, dl_iterate_phdr */
#include <powertrain/fmu.h>

#include <dlfcn.h>
#include <errno.h>
#include <link.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "core/error.h"
#include "fmu/model_description.h"
#include "fmu/vars.h"
#include "powertrain/model.h"

#ifndef PT_FMU_BUILD_DIR
#define PT_FMU_BUILD_DIR ""
#endif

static pt_status read_file(pt_buf *b, const char *path)
{
    FILE *f = fopen(path, "rb");
    if (!f) return pt__error(PT_E_IO, "FMU: cannot read %s: %s", path, strerror(errno));
    char chunk[65536];
    size_t n;
    while ((n = fread(chunk, 1, sizeof chunk, f)) > 0) pt__buf_add(b, chunk, n);
    bool bad = ferror(f) != 0;
    fclose(f);
    if (bad) return pt__error(PT_E_IO, "FMU: error reading %s", path);
    if (b->failed) return pt__error(PT_E_NOMEM, "FMU: out of memory reading %s", path);
    return PT_OK;
}

static const char anchor = 0; /* an address inside this library, for dladdr */

/* The FMU binary of FMI `fmi`: in $PT_FMU_DIR when set (there only: an
 * override that is not obeyed would mislead), else powertrain/fmu/ beside
 * the library (its installed place), else the build tree's lib/fmu. */
static pt_status find_binary(char *out, size_t cap, int fmi)
{
    char tried[3][1024];
    int n = 0;
    const char *env = getenv("PT_FMU_DIR");
    Dl_info info;
    if (env && *env) {
        snprintf(tried[n++], sizeof tried[0], "%s/pt_fmi%d.so", env, fmi);
    } else if (dladdr(&anchor, &info) && info.dli_fname) {
        const char *slash = strrchr(info.dli_fname, '/');
        int dir_len = slash ? (int)(slash - info.dli_fname) : 1;
        snprintf(tried[n++], sizeof tried[0], "%.*s/powertrain/fmu/pt_fmi%d.so", dir_len, slash ? info.dli_fname : ".",
                 fmi);
    }
    static const char build_dir[] = PT_FMU_BUILD_DIR; /* "" in an installed build */
    if (!(env && *env) && build_dir[0] != '\0')
        snprintf(tried[n++], sizeof tried[0], "%s/pt_fmi%d.so", build_dir, fmi);
    for (int k = 0; k < n; ++k)
        if (access(tried[k], R_OK) == 0) {
            snprintf(out, cap, "%s", tried[k]);
            return PT_OK;
        }
    char list[3200] = "";
    for (int k = 0; k < n; ++k) {
        strcat(list, k ? ", " : "");
        strcat(list, tried[k]);
    }
    return pt__error(PT_E_NOT_FOUND, "FMU: the FMI %d binary is not found (tried %s; set PT_FMU_DIR to its directory)",
                    fmi, list);
}

/* The path of the cJSON shared library this process uses (the FMU binary
 * needs it beside itself). */
static int find_cjson_cb(struct dl_phdr_info *info, size_t size, void *data)
{
    (void)size;
    const char *name = info->dlpi_name, *base = name ? strrchr(name, '/') : NULL;
    base = base ? base + 1 : name;
    if (base && strncmp(base, "libcjson.so", 11) == 0) {
        snprintf(data, 1024, "%s", name);
        return 1;
    }
    return 0;
}

static const char *platform_dir(int fmi) { return fmi == 3 ? "binaries/x86_64-linux/" : "binaries/linux64/"; }

/* The archive in z: model description, binary, cJSON, resources, documentation. */
static pt_status build_archive(pt_zip *z, const pt_powertrain *p, int fmi, double step_s)
{
    char path[1024], cjson[1024] = "", entry[256];
    pt_status st = find_binary(path, sizeof path, fmi);
    if (st != PT_OK) return st;
    dl_iterate_phdr(find_cjson_cb, cjson);
    if (!cjson[0]) return pt__error(PT_E_NOT_FOUND, "FMU: libcjson.so.1 is not loaded in this process");
    pt_buf md = {0}, bin = {0}, cj = {0}, json = {0}, doc = {0};
    st = pt__fmu_write_model_description(&md, p, fmi, step_s);
    if (st == PT_OK) st = read_file(&bin, path);
    if (st == PT_OK) st = read_file(&cj, cjson);
    size_t need = 0;
    if (st == PT_OK) {
        st = pt_powertrain_to_json(NULL, 0, &need, p);
        if (st == PT_E_BUFFER_TOO_SMALL) st = PT_OK;
    }
    if (st == PT_OK) {
        char *text = malloc(need + 1);
        st = text ? pt_powertrain_to_json(text, need + 1, &need, p) : pt__error(PT_E_NOMEM, "FMU: out of memory");
        if (st == PT_OK) pt__buf_add(&json, text, strlen(text));
        free(text);
    }
    if (st == PT_OK) {
        pt__zip_add(z, "modelDescription.xml", md.p, md.n, false);
        snprintf(entry, sizeof entry, "%s%s.so", platform_dir(fmi), PT_FMU_MODEL_IDENTIFIER);
        pt__zip_add(z, entry, bin.p, bin.n, true);
        snprintf(entry, sizeof entry, "%slibcjson.so.1", platform_dir(fmi));
        pt__zip_add(z, entry, cj.p, cj.n, true);
        pt__zip_add(z, "resources/" PT_FMU_VEHICLE_RESOURCE, json.p, json.n, false);
        char settings[96], num[32];
        int k = snprintf(settings, sizeof settings, "internal_step_s %s\n",
                         pt__fmt_double(num, pt__fmu_internal_step(step_s)));
        pt__zip_add(z, "resources/" PT_FMU_SETTINGS_RESOURCE, settings, (size_t)k, false);
        pt__buf_printf(&doc, "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>powertrain FMU</title></head>\n"
                            "<body><h1>");
        pt__buf_xml(&doc, p->name[0] ? p->name : "powertrain");
        pt__buf_printf(&doc, "</h1>\n<p>A co-simulation FMU (FMI %d.0) of the libpowertrain forward simulation. "
                            "The variables, their units and the bench modes are described in modelDescription.xml "
                            "and in libpowertrain's docs/fmu.md. The vehicle is resources/vehicle.json.</p>\n"
                            "<p>Licences: libpowertrain (MIT) in licenses/libpowertrain.txt; cJSON (MIT), carried "
                            "beside the binary as libcjson.so.1, in licenses/cJSON.txt.</p></body></html>\n",
                      fmi);
        pt__zip_add(z, "documentation/index.html", doc.p, doc.n, false);
        doc.n = 0;
        pt__fmu_mit_licence(&doc, "Copyright (c) 2026 The libpowertrain authors");
        pt__zip_add(z, "documentation/licenses/libpowertrain.txt", doc.p, doc.n, false);
        doc.n = 0;
        pt__fmu_mit_licence(&doc, "Copyright (c) 2009-2017 Dave Gamble and cJSON contributors");
        pt__zip_add(z, "documentation/licenses/cJSON.txt", doc.p, doc.n, false);
        pt__zip_finish(z);
        if (z->out.failed || doc.failed || json.failed) st = pt__error(PT_E_NOMEM, "FMU: out of memory building the archive");
    }
    pt__buf_free(&md);
    pt__buf_free(&bin);
    pt__buf_free(&cj);
    pt__buf_free(&json);
    pt__buf_free(&doc);
    return st;
}

pt_status pt_fmu_export(const char *path, const pt_powertrain *p, int32_t fmi, double step_s)
{
    if (!path || !p) return pt__error(PT_E_INVALID_ARG, "pt_fmu_export: NULL argument");
    pt_status st = pt__fmu_check_args(fmi, step_s, "pt_fmu_export");
    if (st != PT_OK) return st;
    pt_zip z = {0};
    st = build_archive(&z, p, (int)fmi, step_s);
    if (st == PT_OK) {
        FILE *f = fopen(path, "wb");
        if (!f) {
            st = pt__error(PT_E_IO, "pt_fmu_export: cannot write %s: %s", path, strerror(errno));
        } else {
            bool ok = fwrite(z.out.p, 1, z.out.n, f) == z.out.n;
            ok = (fclose(f) == 0) && ok;
            if (!ok) {
                remove(path);
                st = pt__error(PT_E_IO, "pt_fmu_export: error writing %s", path);
            }
        }
    }
    pt__zip_free(&z);
    return st;
}

pt_status pt_fmu_model_description(char *buf, size_t cap, size_t *needed, const pt_powertrain *p, int32_t fmi,
                                   double step_s)
{
    if (needed) *needed = 0;
    if (!p) return pt__error(PT_E_INVALID_ARG, "pt_fmu_model_description: NULL powertrain");
    pt_status st = pt__fmu_check_args(fmi, step_s, "pt_fmu_model_description");
    if (st != PT_OK) return st;
    pt_buf md = {0};
    st = pt__fmu_write_model_description(&md, p, (int)fmi, step_s);
    if (st == PT_OK) {
        if (needed) *needed = md.n + 1;
        if (!buf || cap < md.n + 1)
            st = pt__error(PT_E_BUFFER_TOO_SMALL, "pt_fmu_model_description: needs %zu bytes, got %zu", md.n + 1, cap);
        else memcpy(buf, md.p, md.n + 1);
    }
    pt__buf_free(&md);
    return st;
}

void pt__fmu_mit_licence(pt_buf *b, const char *copyright)
{
    pt__buf_printf(b, "MIT License\n\n%s\n\n", copyright);
    pt__buf_printf(b, "%s",
                  "Permission is hereby granted, free of charge, to any person obtaining a copy\n"
                  "of this software and associated documentation files (the \"Software\"), to deal\n"
                  "in the Software without restriction, including without limitation the rights\n"
                  "to use, copy, modify, merge, publish, distribute, sublicense, and/or sell\n"
                  "copies of the Software, and to permit persons to whom the Software is\n"
                  "furnished to do so, subject to the following conditions:\n\n"
                  "The above copyright notice and this permission notice shall be included in all\n"
                  "copies or substantial portions of the Software.\n\n"
                  "THE SOFTWARE IS PROVIDED \"AS IS\", WITHOUT WARRANTY OF ANY KIND, EXPRESS OR\n"
                  "IMPLIED, INCLUDING BUT NOT LIMITED TO THE WARRANTIES OF MERCHANTABILITY,\n"
                  "FITNESS FOR A PARTICULAR PURPOSE AND NONINFRINGEMENT. IN NO EVENT SHALL THE\n"
                  "AUTHORS OR COPYRIGHT HOLDERS BE LIABLE FOR ANY CLAIM, DAMAGES OR OTHER\n"
                  "LIABILITY, WHETHER IN AN ACTION OF CONTRACT, TORT OR OTHERWISE, ARISING FROM,\n"
                  "OUT OF OR IN CONNECTION WITH THE SOFTWARE OR THE USE OR OTHER DEALINGS IN THE\n"
                  "SOFTWARE.\n");
}
