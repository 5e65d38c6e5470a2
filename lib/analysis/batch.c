/* Batch runs (include/powertrain/batch.h): powertrains x cycles by the
 * backward simulation on worker threads, one row per run. Built on the
 * public backward API only; each row depends on its run's inputs alone, so
 * the table is the same for every thread count. */
#include <pthread.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <powertrain/backward.h>
#include <powertrain/batch.h>

#include "core/error.h"
#include "core/json.h"

typedef struct batch_row {
    double v[PT_BATCH_COLUMN_COUNT];
    int32_t status;
    char msg[PT_BATCH_MESSAGE_MAX];
} batch_row;

struct pt_batch {
    const void **veh, **cyc; /* pt_powertrain, pt_cycle (borrowed) */
    char **vname, **cname;
    size_t nveh, ncyc, capveh, capcyc;
    batch_row *rows;
    size_t nrows; /* 0 before a run */
};

/* the keys of PT_BATCH_COLUMN_LIST, by id */
#define NAME_BY_ID_(e, v, name, unit, doc) [v] = name,
static const char *const column_names[PT_BATCH_COLUMN_COUNT] = {PT_BATCH_COLUMN_LIST(NAME_BY_ID_)};
#undef NAME_BY_ID_

const char *pt_batch_column_name(int32_t column)
{
    return column >= 0 && column < PT_BATCH_COLUMN_COUNT ? column_names[column] : NULL;
}

pt_status pt_batch_new(pt_batch **out)
{
    if (!out) return pt__error(PT_E_INVALID_ARG, "pt_batch_new: out is NULL");
    *out = calloc(1, sizeof **out);
    return *out ? PT_OK : pt__error(PT_E_NOMEM, "pt_batch_new: out of memory");
}

void pt_batch_free(pt_batch *b)
{
    if (!b) return;
    for (size_t i = 0; i < b->nveh; ++i) free(b->vname[i]);
    for (size_t i = 0; i < b->ncyc; ++i) free(b->cname[i]);
    free(b->veh);
    free(b->cyc);
    free(b->vname);
    free(b->cname);
    free(b->rows);
    free(b);
}

/* Append item and a copy of its name (or "<what> N") to a list. */
static pt_status add(const void ***items, char ***names, size_t *n, size_t *cap, const void *item, const char *name,
                     const char *what)
{
    if (*n == *cap) {
        size_t c = *cap ? 2 * *cap : 8;
        const void **ni = realloc(*items, c * sizeof *ni);
        if (ni) *items = ni;
        char **nn = ni ? realloc(*names, c * sizeof *nn) : NULL;
        if (nn) *names = nn;
        if (!ni || !nn) return pt__error(PT_E_NOMEM, "pt_batch_add_%s: out of memory", what);
        *cap = c;
    }
    char dflt[48];
    if (!name || !*name) {
        snprintf(dflt, sizeof dflt, "%s %zu", strcmp(what, "powertrain") == 0 ? "vehicle" : "cycle", *n);
        name = dflt;
    }
    char *copy = malloc(strlen(name) + 1);
    if (!copy) return pt__error(PT_E_NOMEM, "pt_batch_add_%s: out of memory", what);
    strcpy(copy, name);
    (*items)[*n] = item;
    (*names)[*n] = copy;
    ++*n;
    return PT_OK;
}

/* The table of the last run, laid out by its vehicle and cycle counts: an
 * addition clears it. */
static void clear_table(pt_batch *b)
{
    free(b->rows);
    b->rows = NULL;
    b->nrows = 0;
}

pt_status pt_batch_add_powertrain(size_t *out_index, pt_batch *b, const pt_powertrain *p, const char *name)
{
    if (!b || !p) return pt__error(PT_E_INVALID_ARG, "pt_batch_add_powertrain: %s is NULL", b ? "powertrain" : "batch");
    if (out_index) *out_index = b->nveh;
    clear_table(b);
    return add(&b->veh, &b->vname, &b->nveh, &b->capveh, p, name, "powertrain");
}

pt_status pt_batch_add_cycle(size_t *out_index, pt_batch *b, const pt_cycle *c, const char *name)
{
    if (!b || !c) return pt__error(PT_E_INVALID_ARG, "pt_batch_add_cycle: %s is NULL", b ? "cycle" : "batch");
    if (out_index) *out_index = b->ncyc;
    clear_table(b);
    return add(&b->cyc, &b->cname, &b->ncyc, &b->capcyc, c, name, "cycle");
}

/* ---- running ------------------------------------------------------------ */

typedef struct batch_shared {
    pt_batch *b;
    size_t total, chunk;
    atomic_size_t next;   /* first run not yet taken */
    atomic_int cancel;
    pthread_mutex_t mu;   /* guards done, and signals cv on each run */
    pthread_cond_t cv;
    size_t done;
    int threaded;
} batch_shared;

static void fail_row(batch_row *row, pt_status st, const char *vname, const char *cname)
{
    memset(row->v, 0, sizeof row->v);
    row->status = st;
    snprintf(row->msg, sizeof row->msg, "%s on %s: %s", vname, cname, pt_last_error());
}

/* A worker's simulator: that of vehicle v (rebuilt when the vehicle
 * changes), or the status and message of its failed construction. */
typedef struct batch_sim {
    pt_backward *sim;
    size_t v;
    pt_status st;
    char msg[PT_BATCH_MESSAGE_MAX];
} batch_sim;

static void run_one(pt_batch *b, size_t r, batch_sim *w)
{
    size_t v = r / b->ncyc, c = r % b->ncyc;
    batch_row *row = &b->rows[r];
    if (w->v != v) {
        pt_backward_free(w->sim);
        w->sim = NULL;
        w->v = v;
        w->st = pt_backward_new(&w->sim, (const pt_powertrain *)b->veh[v]);
        if (w->st != PT_OK) snprintf(w->msg, sizeof w->msg, "%s", pt_last_error());
    }
    if (w->st != PT_OK) {
        memset(row->v, 0, sizeof row->v);
        row->status = w->st;
        snprintf(row->msg, sizeof row->msg, "%s on %s: %s", b->vname[v], b->cname[c], w->msg);
        return;
    }
    pt_status st = pt_backward_run(w->sim, (const pt_cycle *)b->cyc[c], -1.0, 0);
    if (st != PT_OK) {
        fail_row(row, st, b->vname[v], b->cname[c]);
        return;
    }
    double F[6];
    static const pt_backward_figure_id ids[6] = {PT_BWF_FUEL_G, PT_BWF_ELECTRIC_KWH_PER_100KM, PT_BWF_SOC_FINAL,
                                                 PT_BWF_MISSES, PT_BWF_DISTANCE_M, PT_BWF_FUEL_CORRECTED_G};
    for (int k = 0; k < 6; ++k) {
        st = pt_backward_figure(&F[k], w->sim, ids[k]);
        if (st != PT_OK) {
            fail_row(row, st, b->vname[v], b->cname[c]);
            return;
        }
    }
    row->v[PT_BATCH_FUEL_G] = F[0];
    row->v[PT_BATCH_ELECTRIC_KWH] = F[1] * F[4] / 1e5; /* kWh/100 km x km / 100 */
    row->v[PT_BATCH_SOC_FINAL] = F[2];
    row->v[PT_BATCH_MISSES] = F[3];
    row->v[PT_BATCH_DISTANCE_M] = F[4];
    row->v[PT_BATCH_FUEL_CORRECTED_G] = F[5];
    row->status = PT_OK;
    row->msg[0] = 0;
}

static void *worker(void *arg)
{
    batch_shared *sh = arg;
    batch_sim w = {.v = SIZE_MAX};
    for (;;) {
        if (atomic_load(&sh->cancel)) break;
        size_t r0 = atomic_fetch_add(&sh->next, sh->chunk);
        if (r0 >= sh->total) break;
        size_t r1 = r0 + sh->chunk < sh->total ? r0 + sh->chunk : sh->total;
        for (size_t r = r0; r < r1; ++r) run_one(sh->b, r, &w);
        if (sh->threaded) {
            pthread_mutex_lock(&sh->mu);
            sh->done += r1 - r0;
            pthread_cond_signal(&sh->cv);
            pthread_mutex_unlock(&sh->mu);
        } else {
            sh->done += r1 - r0;
        }
    }
    pt_backward_free(w.sim);
    return NULL;
}

pt_status pt_batch_run(pt_batch *b, int32_t threads, pt_progress_fn progress, void *user_data)
{
    if (!b) return pt__error(PT_E_INVALID_ARG, "pt_batch_run: batch is NULL");
    if (threads < 0 || threads > PT_BATCH_MAX_THREADS)
        return pt__error(PT_E_RANGE, "pt_batch_run: threads %d: expected an integer in [0, %d]", (int)threads,
                        PT_BATCH_MAX_THREADS);
    if (!b->nveh || !b->ncyc)
        return pt__error(PT_E_STATE, "pt_batch_run: no %s added", b->nveh ? "cycle" : "powertrain");
    if (b->nveh > (size_t)INT32_MAX / b->ncyc)
        return pt__error(PT_E_RANGE, "pt_batch_run: %zu x %zu runs: expected at most %d", b->nveh, b->ncyc,
                        (int)INT32_MAX);
    size_t total = b->nveh * b->ncyc;
    batch_row *rows = malloc(total * sizeof *rows);
    if (!rows) return pt__error(PT_E_NOMEM, "pt_batch_run: out of memory for %zu rows", total);
    free(b->rows);
    b->rows = rows;
    b->nrows = total;
    for (size_t r = 0; r < total; ++r) {
        rows[r].status = PT_E_CANCELLED;
        memset(rows[r].v, 0, sizeof rows[r].v);
        snprintf(rows[r].msg, sizeof rows[r].msg, "%s on %s: not run (cancelled)", b->vname[r / b->ncyc],
                 b->cname[r % b->ncyc]);
    }
    size_t t = threads;
    if (t == 0) {
        long n = sysconf(_SC_NPROCESSORS_ONLN);
        t = n < 1 ? 1 : (n > PT_BATCH_MAX_THREADS ? PT_BATCH_MAX_THREADS : (size_t)n);
    }
    if (t > total) t = total;
    batch_shared sh = {.b = b, .total = total, .threaded = t > 1};
    /* a vehicle's cycles together (its simulator reused) when there are
     * enough vehicles to share among the threads, else run by run */
    sh.chunk = b->nveh >= 4 * t ? b->ncyc : 1;
    atomic_init(&sh.next, 0);
    atomic_init(&sh.cancel, 0);
    pt_status ret = PT_OK;
    if (t <= 1) {
        /* on this thread: one chunk at a time, progress after each */
        batch_sim w = {.v = SIZE_MAX};
        for (size_t r0 = 0; r0 < total; r0 += sh.chunk) {
            size_t r1 = r0 + sh.chunk < total ? r0 + sh.chunk : total;
            for (size_t r = r0; r < r1; ++r) run_one(b, r, &w);
            if (progress && progress((int32_t)r1, (int32_t)total, user_data) != 0) {
                ret = PT_E_CANCELLED;
                break;
            }
        }
        pt_backward_free(w.sim);
    } else {
        pthread_mutex_init(&sh.mu, NULL);
        pthread_cond_init(&sh.cv, NULL);
        pthread_t th[PT_BATCH_MAX_THREADS];
        size_t started = 0;
        for (; started < t; ++started)
            if (pthread_create(&th[started], NULL, worker, &sh) != 0) break;
        if (started == 0) {
            worker(&sh); /* no thread could start: all here */
        } else {
            /* report progress here while the workers run */
            size_t seen = 0;
            pthread_mutex_lock(&sh.mu);
            while (sh.done < total) {
                if (sh.done == seen) {
                    pthread_cond_wait(&sh.cv, &sh.mu);
                    continue;
                }
                seen = sh.done;
                if (progress) {
                    pthread_mutex_unlock(&sh.mu);
                    int stop = progress((int32_t)seen, (int32_t)total, user_data) != 0;
                    pthread_mutex_lock(&sh.mu);
                    if (stop) {
                        atomic_store(&sh.cancel, 1);
                        ret = PT_E_CANCELLED;
                        break;
                    }
                }
            }
            if (ret == PT_OK && progress && seen < total) {
                seen = sh.done;
                pthread_mutex_unlock(&sh.mu);
                if (progress((int32_t)seen, (int32_t)total, user_data) != 0) ret = PT_E_CANCELLED;
                pthread_mutex_lock(&sh.mu);
            }
            pthread_mutex_unlock(&sh.mu);
            for (size_t w = 0; w < started; ++w) pthread_join(th[w], NULL);
        }
        pthread_cond_destroy(&sh.cv);
        pthread_mutex_destroy(&sh.mu);
    }
    if (ret == PT_E_CANCELLED) return pt__error(PT_E_CANCELLED, "pt_batch_run: cancelled by the progress callback");
    return PT_OK;
}

/* ---- the table ---------------------------------------------------------- */

static pt_status check_row(const pt_batch *b, size_t run, const char *fn)
{
    if (!b) return pt__error(PT_E_INVALID_ARG, "%s: batch is NULL", fn);
    if (!b->nrows) return pt__error(PT_E_STATE, "%s: no results (run the batch first)", fn);
    if (run >= b->nrows) return pt__error(PT_E_RANGE, "%s: run %zu: expected < %zu", fn, run, b->nrows);
    return PT_OK;
}

pt_status pt_batch_run_count(size_t *out_runs, const pt_batch *b)
{
    if (!out_runs || !b) return pt__error(PT_E_INVALID_ARG, "pt_batch_run_count: NULL argument");
    *out_runs = b->nrows;
    return PT_OK;
}

pt_status pt_batch_result(double *out_values, size_t cap, size_t *out_vehicle, size_t *out_cycle,
                          int32_t *out_status, const pt_batch *b, size_t run)
{
    pt_status s = check_row(b, run, "pt_batch_result");
    if (s != PT_OK) return s;
    const batch_row *row = &b->rows[run];
    for (size_t k = 0; out_values && k < cap && k < PT_BATCH_COLUMN_COUNT; ++k) out_values[k] = row->v[k];
    if (out_vehicle) *out_vehicle = run / b->ncyc;
    if (out_cycle) *out_cycle = run % b->ncyc;
    if (out_status) *out_status = row->status;
    return PT_OK;
}

pt_status pt_batch_message(char *buf, size_t cap, size_t *needed, const pt_batch *b, size_t run)
{
    if (needed) *needed = 0;
    pt_status s = check_row(b, run, "pt_batch_message");
    return s != PT_OK ? s : pt__copy_out(b->rows[run].msg, buf, cap, needed);
}

/* Append s (CSV-quoted when q) to buf at *pos (counting only past cap). */
static void put(char *buf, size_t cap, size_t *pos, const char *s, int q)
{
    if (q && *pos < cap) buf[*pos] = '"';
    if (q) ++*pos;
    for (; *s; ++s) {
        int twice = q && *s == '"';
        for (int k = 0; k <= twice; ++k, ++*pos)
            if (*pos < cap) buf[*pos] = *s;
    }
    if (q && *pos < cap) buf[*pos] = '"';
    if (q) ++*pos;
}

pt_status pt_batch_to_csv(char *buf, size_t cap, size_t *needed, const pt_batch *b)
{
    if (needed) *needed = 0;
    if (!b) return pt__error(PT_E_INVALID_ARG, "pt_batch_to_csv: batch is NULL");
    if (!b->nrows) return pt__error(PT_E_STATE, "pt_batch_to_csv: no results (run the batch first)");
    size_t pos = 0, c = buf ? cap : 0;
    char num[32];
    put(buf, c, &pos, "vehicle,cycle", 0);
    for (int k = 0; k < PT_BATCH_COLUMN_COUNT; ++k) {
        put(buf, c, &pos, ",", 0);
        put(buf, c, &pos, column_names[k], 0);
    }
    put(buf, c, &pos, ",status,message\n", 0);
    for (size_t r = 0; r < b->nrows; ++r) {
        const batch_row *row = &b->rows[r];
        put(buf, c, &pos, b->vname[r / b->ncyc], 1);
        put(buf, c, &pos, ",", 0);
        put(buf, c, &pos, b->cname[r % b->ncyc], 1);
        for (int k = 0; k < PT_BATCH_COLUMN_COUNT; ++k) {
            put(buf, c, &pos, ",", 0);
            if (row->status == PT_OK) put(buf, c, &pos, pt__fmt_double(num, row->v[k]), 0);
        }
        put(buf, c, &pos, ",", 0);
        put(buf, c, &pos, pt_status_name(row->status), 0);
        put(buf, c, &pos, ",", 0);
        put(buf, c, &pos, row->msg, 1);
        put(buf, c, &pos, "\n", 0);
    }
    if (needed) *needed = pos + 1;
    if (!buf || cap < pos + 1)
        return pt__error(PT_E_BUFFER_TOO_SMALL, "pt_batch_to_csv: %zu bytes needed, buffer holds %zu", pos + 1, cap);
    buf[pos] = 0;
    return PT_OK;
}

pt_status pt_batch_to_json(char *buf, size_t cap, size_t *needed, const pt_batch *b)
{
    if (needed) *needed = 0;
    if (!b) return pt__error(PT_E_INVALID_ARG, "pt_batch_to_json: batch is NULL");
    if (!b->nrows) return pt__error(PT_E_STATE, "pt_batch_to_json: no results (run the batch first)");
    cJSON *root = cJSON_CreateObject(), *arr = root ? cJSON_AddArrayToObject(root, "runs") : NULL;
    bool ok = arr != NULL;
    for (size_t r = 0; ok && r < b->nrows; ++r) {
        const batch_row *row = &b->rows[r];
        cJSON *o = cJSON_CreateObject();
        ok = o && cJSON_AddItemToArray(arr, o);
        if (o && !ok) cJSON_Delete(o);
        ok = ok && pt__jw_str(o, "vehicle", b->vname[r / b->ncyc]) && pt__jw_str(o, "cycle", b->cname[r % b->ncyc]);
        for (int k = 0; ok && k < PT_BATCH_COLUMN_COUNT; ++k)
            ok = row->status == PT_OK ? pt__jw_num(o, column_names[k], row->v[k])
                                      : cJSON_AddNullToObject(o, column_names[k]) != NULL;
        ok = ok && pt__jw_str(o, "status", pt_status_name(row->status)) && pt__jw_str(o, "message", row->msg);
    }
    return pt__json_emit(root, ok, buf, cap, needed);
}
