/* powertrain batch VEHICLE... --cycle NAME|FILE [--cycle ...] [--threads N]
 * [--json | --csv FILE]: every vehicle on every cycle by the backward
 * simulation on worker threads (pt_batch), one row per run; a run that fails
 * is a row with its status and message, the others go on. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <powertrain.h>

#include "commands.h"
#include "load.h"
#include "out.h"
#include "usage.h"

#define MAX_ITEMS 200

static void batch_usage(void) { cli_usage(stderr, "batch"); }

/* progress on a terminal's stderr, every 1 % */
static int32_t on_progress(int32_t done, int32_t total, void *user)
{
    int32_t *last = user;
    if (done == total || (int64_t)(done - *last) * 100 >= total) {
        fprintf(stderr, "\rpowertrain batch: %d/%d runs", (int)done, (int)total);
        if (done == total) fputc('\n', stderr);
        *last = done;
    }
    return 0;
}

static int write_text(const char *path, const char *text)
{
    if (strcmp(path, "-") == 0) return fputs(text, stdout) < 0;
    FILE *f = fopen(path, "w");
    if (!f) return 1;
    int bad = fputs(text, f) < 0;
    return fclose(f) != 0 || bad;
}

static int run(const cli_opts *o, pt_batch *b, int threads, const char *csv, const char *const *veh, size_t nveh,
               const char *const *cyc, size_t ncyc)
{
    int32_t last = 0;
    pt_status st = pt_batch_run(b, threads, isatty(2) && !o->json ? on_progress : NULL, &last);
    if (st != PT_OK) return cli_fail(o, st, "batch");
    size_t need = 0;
    char *text = NULL;
    if (o->json || csv) {
        pt_status (*emit)(char *, size_t, size_t *, const pt_batch *) = o->json ? pt_batch_to_json : pt_batch_to_csv;
        emit(NULL, 0, &need, b);
        text = malloc(need ? need : 1);
        if (!text || (st = emit(text, need, &need, b)) != PT_OK) {
            free(text);
            return cli_fail(o, text ? st : PT_E_NOMEM, "batch");
        }
    }
    if (o->json) { /* the envelope (docs/cli.md): the inputs, then the table's "runs" */
        cli_json j;
        cli_envelope_begin(&j, o->command);
        cli_json_open(&j, "vehicles", '[');
        for (size_t i = 0; i < nveh; ++i) cli_json_str_value(&j, veh[i]);
        cli_json_close(&j, ']');
        cli_json_open(&j, "cycles", '[');
        for (size_t k = 0; k < ncyc; ++k) cli_json_str_value(&j, cyc[k]);
        cli_json_close(&j, ']');
        cli_json_int(&j, "threads", threads);
        cli_envelope_result(&j);
        cli_json_members(&j, text);
        cli_envelope_end(&j);
        free(text);
        return 0;
    }
    if (csv) {
        int bad = write_text(csv, text);
        free(text);
        if (bad) {
            fprintf(stderr, "powertrain batch: cannot write '%s'\n", csv);
            return 1;
        }
        if (strcmp(csv, "-") == 0) return 0;
    }
    size_t runs = 0, failed = 0;
    pt_batch_run_count(&runs, b);
    printf("%zu vehicles x %zu cycles = %zu runs\n", nveh, ncyc, runs);
    for (size_t i = 0; i < nveh; ++i) printf("  vehicle %zu: %s\n", i, veh[i]);
    for (size_t j = 0; j < ncyc; ++j) printf("  cycle %zu: %s\n", j, cyc[j]);
    printf("%-5s %-5s %10s %10s %9s %7s  %s\n", "veh", "cycle", "fuel g", "elec kWh", "SOC end", "misses", "status");
    for (size_t r = 0; r < runs; ++r) {
        double v[PT_BATCH_COLUMN_COUNT];
        size_t vi, ci;
        int32_t s;
        char msg[PT_BATCH_MESSAGE_MAX];
        pt_batch_result(v, PT_BATCH_COLUMN_COUNT, &vi, &ci, &s, b, r);
        if (s != PT_OK) {
            pt_batch_message(msg, sizeof msg, NULL, b, r);
            printf("%-5zu %-5zu %10s %10s %9s %7s  %s\n", vi, ci, "-", "-", "-", "-", msg);
            ++failed;
            continue;
        }
        printf("%-5zu %-5zu %10.2f %10.4f %9.4f %7.0f  ok\n", vi, ci, v[PT_BATCH_FUEL_G], v[PT_BATCH_ELECTRIC_KWH],
               v[PT_BATCH_SOC_FINAL], v[PT_BATCH_MISSES]);
    }
    if (failed) printf("%zu of %zu runs failed\n", failed, runs);
    return 0;
}

int cmd_batch(const cli_opts *o, int argc, char **argv)
{
    const char *veh[MAX_ITEMS], *cyc[MAX_ITEMS], *csv = NULL;
    size_t nveh = 0, ncyc = 0;
    int threads = 0;
    for (int i = 0; i < argc; ++i) {
        if (strcmp(argv[i], "--cycle") == 0 && i + 1 < argc) {
            if (ncyc == MAX_ITEMS) {
                fprintf(stderr, "powertrain batch: at most %d cycles\n", MAX_ITEMS);
                return 2;
            }
            cyc[ncyc++] = argv[++i];
        } else if (strcmp(argv[i], "--csv") == 0 && i + 1 < argc) {
            csv = argv[++i];
        } else if (strcmp(argv[i], "--threads") == 0) {
            char *end = NULL;
            long t = i + 1 < argc ? strtol(argv[i + 1], &end, 10) : -1;
            if (i + 1 >= argc || end == argv[i + 1] || *end != '\0' || t < 0 || t > PT_BATCH_MAX_THREADS) {
                fprintf(stderr, "powertrain batch: --threads: expected an integer in [0, %d] (0: every core), got '%s'\n",
                        PT_BATCH_MAX_THREADS, i + 1 < argc ? argv[i + 1] : "");
                batch_usage();
                return 2;
            }
            threads = (int)t;
            ++i;
        } else if (argv[i][0] == '-' && argv[i][1] == '-') {
            fprintf(stderr, "powertrain batch: unknown option '%s'\n", argv[i]);
            batch_usage();
            return 2;
        } else if (nveh < MAX_ITEMS) {
            veh[nveh++] = argv[i];
        } else {
            fprintf(stderr, "powertrain batch: at most %d vehicles\n", MAX_ITEMS);
            return 2;
        }
    }
    if (!nveh || !ncyc) {
        batch_usage();
        return 2;
    }
    pt_powertrain *p[MAX_ITEMS] = {0};
    pt_cycle *c[MAX_ITEMS] = {0};
    pt_batch *b = NULL;
    int rc = 0;
    pt_status st = pt_batch_new(&b);
    if (st != PT_OK) return cli_fail(o, st, "batch");
    for (size_t i = 0; i < nveh && !rc; ++i) {
        if ((st = cli_load_powertrain(&p[i], veh[i])) != PT_OK || (st = pt_batch_add_powertrain(NULL, b, p[i], veh[i])) != PT_OK)
            rc = cli_fail(o, st, veh[i]);
    }
    for (size_t j = 0; j < ncyc && !rc; ++j) {
        if ((st = cli_load_cycle(&c[j], cyc[j])) != PT_OK || (st = pt_batch_add_cycle(NULL, b, c[j], cyc[j])) != PT_OK)
            rc = cli_fail(o, st, cyc[j]);
    }
    if (!rc) rc = run(o, b, threads, csv, veh, nveh, cyc, ncyc);
    pt_batch_free(b);
    for (size_t i = 0; i < nveh; ++i) pt_powertrain_free(p[i]);
    for (size_t j = 0; j < ncyc; ++j) pt_cycle_free(c[j]);
    return rc;
}
