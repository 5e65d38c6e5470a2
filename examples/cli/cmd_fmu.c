/* powertrain fmu VEHICLE.json|BUILTIN -o FILE.fmu [--fmi 3|2] [--step S]
 * [--model-description]: export the vehicle as an FMI co-simulation FMU
 * (docs/fmu.md), or print the modelDescription.xml it would hold. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>

#include <powertrain.h>

#include "commands.h"
#include "load.h"
#include "out.h"
#include "usage.h"

static int usage_fmu(void)
{
    cli_usage(stderr, "fmu");
    return 2;
}

static double seconds_now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

int cmd_fmu(const cli_opts *o, int argc, char **argv)
{
    const char *vehicle = NULL, *out = NULL;
    long fmi = 3;
    double step = 0.01;
    int print_md = 0;
    for (int i = 0; i < argc; ++i) {
        char *end;
        if ((strcmp(argv[i], "-o") == 0 || strcmp(argv[i], "--output") == 0) && i + 1 < argc) {
            out = argv[++i];
        } else if (strcmp(argv[i], "--fmi") == 0 && i + 1 < argc) {
            fmi = strtol(argv[++i], &end, 10);
            if (*end || (fmi != 2 && fmi != 3)) {
                fprintf(stderr, "powertrain fmu: --fmi %s: expected 3 or 2\n", argv[i]);
                return 2;
            }
        } else if (strcmp(argv[i], "--step") == 0 && i + 1 < argc) {
            step = strtod(argv[++i], &end);
            if (*end || end == argv[i]) {
                fprintf(stderr, "powertrain fmu: --step: expected a number of seconds, got '%s'\n", argv[i]);
                return 2;
            }
        } else if (strcmp(argv[i], "--model-description") == 0) {
            print_md = 1;
        } else if (!vehicle && argv[i][0] != '-') {
            vehicle = argv[i];
        } else {
            fprintf(stderr, "powertrain fmu: %s '%s'\n", argv[i][0] == '-' ? "unknown option" : "unexpected argument",
                    argv[i]);
            return usage_fmu();
        }
    }
    if (!vehicle || (!out && !print_md)) return usage_fmu();
    pt_powertrain *p = NULL;
    pt_status st = cli_load_powertrain(&p, vehicle);
    if (st != PT_OK) return cli_fail(o, st, vehicle);
    int rc = 0;
    if (print_md) {
        size_t need = 0;
        st = pt_fmu_model_description(NULL, 0, &need, p, (int32_t)fmi, step);
        char *text = st == PT_E_BUFFER_TOO_SMALL ? malloc(need) : NULL;
        if (text) st = pt_fmu_model_description(text, need, &need, p, (int32_t)fmi, step);
        if (st == PT_OK) fputs(text, stdout);
        else rc = cli_fail(o, st, vehicle);
        free(text);
    }
    if (out && rc == 0) {
        double t0 = seconds_now();
        st = pt_fmu_export(out, p, (int32_t)fmi, step);
        double took = seconds_now() - t0;
        struct stat sb;
        if (st != PT_OK) {
            rc = cli_fail(o, st, vehicle);
        } else if (o->json) {
            cli_json j;
            cli_envelope_begin(&j, o->command);
            cli_json_str(&j, "vehicle", vehicle);
            cli_json_str(&j, "output", out);
            cli_json_int(&j, "fmi_version", fmi);
            cli_json_num(&j, "step_s", step);
            cli_envelope_result(&j);
            cli_json_str(&j, "fmu", out);
            cli_json_int(&j, "size_bytes", stat(out, &sb) == 0 ? (long long)sb.st_size : -1);
            cli_json_num(&j, "export_s", took);
            cli_envelope_end(&j);
        } else {
            printf("%s: FMI %ld.0 co-simulation FMU of %s, communication step %g s, %lld bytes, written in %.3f s\n",
                   out, fmi, vehicle, step, stat(out, &sb) == 0 ? (long long)sb.st_size : -1LL, took);
        }
    }
    pt_powertrain_free(p);
    return rc;
}
