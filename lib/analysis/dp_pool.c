/* A fixed pool of threads woken per task through a generation counter (see
 * dp_pool.h). The DP runs one short task per stage, thousands per solve, so
 * a worker first spins a little on the counter (and the caller on the
 * count of finished parts) before sleeping on the condition variable: a
 * futex wake-up costs tens of microseconds on a virtual machine, a stage
 * often less. The counter and the count are also written under the mutex,
 * so a sleeper is never missed.
 *
 * The parts of a task are claimed from a ticket that holds the generation
 * (high 32 bits) and the next part (low 32 bits), taken by compare-and-swap:
 * a worker that wakes late for an older generation finds the generation
 * changed and claims nothing, and a part is never run twice. With a static
 * share per worker, a worker the system does not schedule for a while (a
 * loaded machine: several processes per core) stalls every stage for a
 * time slice; with parts, the caller takes the parts that worker has not
 * begun. */
#include "analysis/dp_pool.h"

#include <pthread.h>
#include <sched.h>
#include <stdatomic.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdlib.h>

#include "core/error.h"

/* spin iterations before sleeping (each a pause, 10-150 cycles: tens of microseconds at most) */
#define POOL_SPIN 5000

typedef struct worker_arg {
    struct pt_pool *pool;
    int index;
} worker_arg;

struct pt_pool {
    int workers;
    pthread_t *threads;
    worker_arg *args;
    pthread_mutex_t lock;
    pthread_cond_t go, done;
    atomic_ulong generation;
    _Atomic uint64_t ticket; /* generation << 32 | next part */
    atomic_int finished;     /* parts done in the current generation */
    int parts;
    pt_pool_task task;
    void *ctx;
    atomic_bool quit;
};

/* One spin step s: a pause, and every POOL_YIELD-th step a yield, so that
 * a spinning thread gives its core to a runnable one (on a loaded machine
 * the thread it waits for may be that one: a pure spin then halves the
 * caller's share of a core). */
#define POOL_YIELD 64
static inline void spin_step(int s)
{
    if (s % POOL_YIELD == POOL_YIELD - 1) {
        sched_yield();
        return;
    }
#if defined(__x86_64__) || defined(__i386__)
    __builtin_ia32_pause();
#endif
}

/* Claim and run parts of generation gen until none is left. */
static void run_claimed(struct pt_pool *p, uint32_t gen, pt_pool_task task, void *ctx, int parts)
{
    for (;;) {
        uint64_t t = atomic_load_explicit(&p->ticket, memory_order_acquire);
        if ((uint32_t)(t >> 32) != gen || (int64_t)(t & 0xffffffffu) >= parts) return;
        if (!atomic_compare_exchange_weak_explicit(&p->ticket, &t, t + 1, memory_order_acq_rel, memory_order_acquire))
            continue;
        task(ctx, (int)(t & 0xffffffffu), parts);
        if (atomic_fetch_add_explicit(&p->finished, 1, memory_order_acq_rel) + 1 == parts) {
            pthread_mutex_lock(&p->lock);
            pthread_cond_signal(&p->done);
            pthread_mutex_unlock(&p->lock);
        }
    }
}

static void *worker_main(void *arg)
{
    worker_arg *a = arg;
    struct pt_pool *p = a->pool;
    unsigned long seen = 0;
    for (;;) {
        for (int s = 0; s < POOL_SPIN; ++s) {
            if (atomic_load_explicit(&p->generation, memory_order_acquire) != seen ||
                atomic_load_explicit(&p->quit, memory_order_acquire))
                break;
            spin_step(s);
        }
        pthread_mutex_lock(&p->lock);
        while (atomic_load(&p->generation) == seen && !atomic_load(&p->quit)) pthread_cond_wait(&p->go, &p->lock);
        if (atomic_load(&p->quit)) {
            pthread_mutex_unlock(&p->lock);
            break;
        }
        seen = atomic_load(&p->generation);
        pt_pool_task task = p->task;
        void *ctx = p->ctx;
        int parts = p->parts;
        pthread_mutex_unlock(&p->lock);
        run_claimed(p, (uint32_t)seen, task, ctx, parts);
    }
    return NULL;
}

static void stop_threads(struct pt_pool *p, int started)
{
    pthread_mutex_lock(&p->lock);
    atomic_store(&p->quit, true);
    pthread_cond_broadcast(&p->go);
    pthread_mutex_unlock(&p->lock);
    for (int w = 1; w < started; ++w) pthread_join(p->threads[w], NULL);
}

pt_status pt__pool_new(pt_pool **out, int workers)
{
    *out = NULL;
    struct pt_pool *p = calloc(1, sizeof *p);
    if (p) {
        p->threads = calloc((size_t)workers, sizeof *p->threads);
        p->args = calloc((size_t)workers, sizeof *p->args);
    }
    if (!p || !p->threads || !p->args) {
        if (p) {
            free(p->threads);
            free(p->args);
        }
        free(p);
        return pt__error(PT_E_NOMEM, "thread pool: out of memory");
    }
    p->workers = workers;
    atomic_init(&p->generation, 0);
    atomic_init(&p->ticket, 0);
    atomic_init(&p->finished, 0);
    atomic_init(&p->quit, false);
    pthread_mutex_init(&p->lock, NULL);
    pthread_cond_init(&p->go, NULL);
    pthread_cond_init(&p->done, NULL);
    int started = 1;
    for (int w = 1; w < workers; ++w, ++started) {
        p->args[w] = (worker_arg){p, w};
        if (pthread_create(&p->threads[w], NULL, worker_main, &p->args[w]) != 0) break;
    }
    if (started != workers) {
        stop_threads(p, started);
        p->workers = 1;
        pt__pool_free(p);
        return pt__error(PT_E_NOMEM, "thread pool: could only start %d of %d threads", started, workers);
    }
    *out = p;
    return PT_OK;
}

void pt__pool_run_parts(pt_pool *p, pt_pool_task task, void *ctx, int parts)
{
    if (p->workers == 1 || parts <= 1) {
        for (int w = 0; w < parts; ++w) task(ctx, w, parts);
        return;
    }
    pthread_mutex_lock(&p->lock);
    p->task = task;
    p->ctx = ctx;
    p->parts = parts;
    atomic_store(&p->finished, 0);
    const unsigned long gen = atomic_load(&p->generation) + 1;
    atomic_store(&p->ticket, (uint64_t)(uint32_t)gen << 32);
    atomic_store_explicit(&p->generation, gen, memory_order_release);
    pthread_cond_broadcast(&p->go);
    pthread_mutex_unlock(&p->lock);
    run_claimed(p, (uint32_t)gen, task, ctx, parts);
    for (int s = 0; s < POOL_SPIN && atomic_load_explicit(&p->finished, memory_order_acquire) < parts; ++s) spin_step(s);
    pthread_mutex_lock(&p->lock);
    while (atomic_load(&p->finished) < parts) pthread_cond_wait(&p->done, &p->lock);
    pthread_mutex_unlock(&p->lock);
}

void pt__pool_run(pt_pool *p, pt_pool_task task, void *ctx) { pt__pool_run_parts(p, task, ctx, p->workers); }

int pt__pool_workers(const pt_pool *p) { return p->workers; }

void pt__pool_free(pt_pool *p)
{
    if (!p) return;
    if (p->workers > 1) stop_threads(p, p->workers);
    pthread_mutex_destroy(&p->lock);
    pthread_cond_destroy(&p->go);
    pthread_cond_destroy(&p->done);
    free(p->threads);
    free(p->args);
    free(p);
}
