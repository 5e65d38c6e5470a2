/* Internal: a fixed pool of worker threads that run one task together and
 * return, for the per-stage loops of the DP. The caller is worker 0. */
#ifndef PT_ANALYSIS_DP_POOL_H
#define PT_ANALYSIS_DP_POOL_H

#include <powertrain/status.h>

typedef void (*pt_pool_task)(void *ctx, int worker, int workers);
typedef struct pt_pool pt_pool;

/* workers >= 1; workers - 1 threads are started. */
pt_status pt_pool_new(pt_pool **out, int workers);
/* Run task(ctx, w, workers) for every w on its own thread; returns when all are done. */
void pt_pool_run(pt_pool *pool, pt_pool_task task, void *ctx);
void pt_pool_free(pt_pool *pool);

/* Contiguous share [*begin, *end) of n items for worker w of `workers`. */
static inline void pt_pool_share(int w, int workers, int n, int *begin, int *end)
{
    *begin = (int)((long long)n * w / workers);
    *end = (int)((long long)n * (w + 1) / workers);
}

#endif
