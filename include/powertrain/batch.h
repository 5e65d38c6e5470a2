/**
 * @file powertrain/batch.h
 * @brief Batch runs: many powertrains x many cycles by the backward
 *        simulation on all cores, one table row per run.
 *
 * Add powertrains and cycles (borrowed: they must outlive the batch and not
 * change while it runs), then pt_batch_run(): every powertrain on every
 * cycle, run r = vehicle * cycles + cycle, each exactly as one
 * pt_backward_new() + pt_backward_run(sim, cycle, -1, 0) would (the
 * control's initial SOC), so the table is the same bits for every thread
 * count. A run that fails (a powertrain the backward model does not
 * support, a run refused) keeps its status and message in its row; the
 * others go on. Each worker thread keeps one simulator per powertrain it is
 * on and reuses it for that powertrain's cycles.
 *
 * The progress callback (::pt_progress_fn, dp.h) is called on the thread that
 * called pt_batch_run(), after runs complete, with the runs done and the
 * total; a non-zero return cancels: no further run starts, the rows not run
 * hold PT_E_CANCELLED, and pt_batch_run() returns PT_E_CANCELLED.
 * A batch is used by one thread at a time.
 */
#ifndef POWERTRAIN_BATCH_H
#define POWERTRAIN_BATCH_H

#include <stddef.h>
#include <stdint.h>
#include <powertrain/cycle.h>
#include <powertrain/dp.h>
#include <powertrain/export.h>
#include <powertrain/param.h>
#include <powertrain/powertrain.h>
#include <powertrain/status.h>

PT_BEGIN_DECLS

/** Opaque batch of runs and their table. @since 0.1 */
typedef struct pt_batch pt_batch;

/** Columns of a row (pt_batch_result()). X(ENUM, value, "name", "unit", "doc"). @since 0.1 */
#define PT_BATCH_COLUMN_LIST(X)                                                                     \
    X(PT_BATCH_FUEL_G, 0, "fuel_g", "g", "fuel, engine starts included (PT_BWF_FUEL_G)")            \
    X(PT_BATCH_ELECTRIC_KWH, 1, "electric_kwh", "kW.h",                                             \
      "net battery terminal energy, kWh (+ discharged): PT_BWF_ELECTRIC_KWH_PER_100KM x "           \
      "distance")                                                                                   \
    X(PT_BATCH_SOC_FINAL, 2, "soc_final", "", "PT_BWF_SOC_FINAL")                                   \
    X(PT_BATCH_MISSES, 3, "misses", "", "steps not met (PT_BWF_MISSES)")                            \
    X(PT_BATCH_DISTANCE_M, 4, "distance_m", "m", "PT_BWF_DISTANCE_M")                               \
    X(PT_BATCH_FUEL_CORRECTED_G, 5, "fuel_corrected_g", "g",                                        \
      "SOC-corrected fuel (PT_BWF_FUEL_CORRECTED_G)")

/** The enum of PT_BATCH_COLUMN_LIST. @since 0.1 */
typedef enum pt_batch_column {
#define PT_BATCH_COLUMN_LIST_ENUM_(e, v, name, unit, doc) e = v,
    PT_BATCH_COLUMN_LIST(PT_BATCH_COLUMN_LIST_ENUM_)
#undef PT_BATCH_COLUMN_LIST_ENUM_
    PT_BATCH_COLUMN_COUNT = 6
} pt_batch_column;

/** Longest message kept in a row, with its NUL. @since 0.1 */
#define PT_BATCH_MESSAGE_MAX 256
/** Most threads pt_batch_run() starts. @since 0.1 */
#define PT_BATCH_MAX_THREADS 64

/**
 * An empty batch.
 * @return PT_OK; PT_E_INVALID_ARG for NULL; PT_E_NOMEM.
 * @since 0.1
 */
PT_API pt_status pt_batch_new(pt_batch **out);

/** Free; NULL is accepted. @since 0.1 */
PT_API void pt_batch_free(pt_batch *batch);

/**
 * Add a powertrain (borrowed) under a name for the table (copied; NULL or ""
 * gives "vehicle N", N from 0). Adding a powertrain or a cycle clears the
 * table of the last run.
 * @param[out] out_index its vehicle index (may be NULL)
 * @return PT_OK; PT_E_INVALID_ARG for a NULL batch or powertrain; PT_E_NOMEM.
 * @since 0.1
 */
PT_API pt_status pt_batch_add_powertrain(size_t *out_index, pt_batch *batch, const pt_powertrain *powertrain,
                                         const char *name);

/**
 * Add a cycle (borrowed) under a name (copied; NULL or "" gives "cycle N").
 * @param[out] out_index its cycle index (may be NULL)
 * @return PT_OK; PT_E_INVALID_ARG for a NULL batch or cycle; PT_E_NOMEM.
 * @since 0.1
 */
PT_API pt_status pt_batch_add_cycle(size_t *out_index, pt_batch *batch, const pt_cycle *cycle, const char *name);

/**
 * Run every powertrain on every cycle (the previous table is replaced).
 * @param threads   worker threads in [0, PT_BATCH_MAX_THREADS]; 0: one per
 *                  online core; never more than the runs
 * @param progress  NULL, or called on this thread with (runs done, total)
 * @return PT_OK when every run was made (a failed run is a row's status, not
 *         the call's); PT_E_CANCELLED when progress returned non-zero;
 *         PT_E_RANGE for threads outside the range or more than INT32_MAX
 *         runs; PT_E_STATE without a powertrain or a cycle; PT_E_NOMEM;
 *         PT_E_INVALID_ARG for NULL.
 * @since 0.1
 */
PT_API pt_status pt_batch_run(pt_batch *batch, int32_t threads, pt_progress_fn progress, void *user_data);

/**
 * Runs in the table (0 before a run).
 * @return PT_OK; PT_E_INVALID_ARG for NULL.
 * @since 0.1
 */
PT_API pt_status pt_batch_run_count(size_t *out_runs, const pt_batch *batch);

/**
 * Row `run` of the table.
 * @param[out] out_values   cap doubles by ::pt_batch_column (may be NULL;
 *                          0 for a failed run)
 * @param[out] out_vehicle  its vehicle index (may be NULL)
 * @param[out] out_cycle    its cycle index (may be NULL)
 * @param[out] out_status   the run's status: PT_OK, or why it failed (may be NULL)
 * @return PT_OK; PT_E_STATE before a run; PT_E_RANGE for run past the table;
 *         PT_E_INVALID_ARG for NULL.
 * @since 0.1
 */
PT_API pt_status pt_batch_result(double *out_values, size_t cap, size_t *out_vehicle, size_t *out_cycle,
                                 int32_t *out_status, const pt_batch *batch, size_t run);

/**
 * The message of row `run` ("" when it ran): the error the run's failing
 * call set, prefixed with the vehicle and cycle names.
 * @return as pt_batch_result(); PT_E_BUFFER_TOO_SMALL with *needed.
 * @since 0.1
 */
PT_API pt_status pt_batch_message(char *buf, size_t cap, size_t *needed, const pt_batch *batch, size_t run);

/**
 * The table as CSV: a header line (vehicle,cycle,fuel_g,electric_kwh,
 * soc_final,misses,distance_m,fuel_corrected_g,status,message), then one line
 * per run (status by name, message quoted).
 * @return PT_OK; PT_E_BUFFER_TOO_SMALL with *needed; PT_E_STATE before a run;
 *         PT_E_INVALID_ARG.
 * @since 0.1
 */
PT_API pt_status pt_batch_to_csv(char *buf, size_t cap, size_t *needed, const pt_batch *batch);

/**
 * The table as JSON: {"runs": [{"vehicle", "cycle", the columns, "status",
 * "message"}, ...]}; a failed run's columns are null.
 * @return as pt_batch_to_csv(); PT_E_NOMEM.
 * @since 0.1
 */
PT_API pt_status pt_batch_to_json(char *buf, size_t cap, size_t *needed, const pt_batch *batch);

/** Name of a column as in the CSV and JSON ("fuel_g", ...); NULL out of range. @since 0.1 */
PT_API const char *pt_batch_column_name(int32_t column);

PT_END_DECLS

#endif
