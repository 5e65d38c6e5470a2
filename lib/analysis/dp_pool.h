/* Internal: a fixed pool of worker threads that run one task together and
 * return, for the per-stage loops of the DP. The caller is worker 0. */
#ifndef PT_ANALYSIS_DP_POOL_H
#define PT_ANALYSIS_DP_POOL_H

#include <powertrain/status.h>

typedef void (*pt_pool_task)(void *ctx, int part, int parts);
typedef struct pt_pool pt_pool;

/* workers >= 1; workers - 1 threads are started. */
pt_status pt__pool_new(pt_pool **out, int workers);
/* Run task(ctx, part, parts) once for every part in [0, parts) and return
 * when all are done. The parts are claimed one by one by whichever thread
 * is free (the caller too), so a thread that the system holds back costs
 * at most the part it has begun; a task must not depend on which thread
 * runs a part. */
void pt__pool_run_parts(pt_pool *pool, pt_pool_task task, void *ctx, int parts);
/* pt__pool_run_parts with one part per worker. */
void pt__pool_run(pt_pool *pool, pt_pool_task task, void *ctx);
int pt__pool_workers(const pt_pool *pool);
void pt__pool_free(pt_pool *pool);

/* Contiguous share [*begin, *end) of n items for part w of `parts`. */
static inline void pt__pool_share(int w, int parts, int n, int *begin, int *end)
{
    *begin = (int)((long long)n * w / parts);
    *end = (int)((long long)n * (w + 1) / parts);
}

#endif
