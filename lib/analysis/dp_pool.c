/* A fixed pool of threads woken per task through a generation counter under
 * one mutex (see dp_pool.h). */
#include "analysis/dp_pool.h"

#include <pthread.h>
#include <stdbool.h>
#include <stdlib.h>

#include "core/error.h"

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
    unsigned long generation;
    int pending;
    pt_pool_task task;
    void *ctx;
    bool quit;
};

static void *worker_main(void *arg)
{
    worker_arg *a = arg;
    struct pt_pool *p = a->pool;
    unsigned long seen = 0;
    pthread_mutex_lock(&p->lock);
    for (;;) {
        while (p->generation == seen && !p->quit) pthread_cond_wait(&p->go, &p->lock);
        if (p->quit) break;
        seen = p->generation;
        pt_pool_task task = p->task;
        void *ctx = p->ctx;
        pthread_mutex_unlock(&p->lock);
        task(ctx, a->index, p->workers);
        pthread_mutex_lock(&p->lock);
        if (--p->pending == 0) pthread_cond_signal(&p->done);
    }
    pthread_mutex_unlock(&p->lock);
    return NULL;
}

static void stop_threads(struct pt_pool *p, int started)
{
    pthread_mutex_lock(&p->lock);
    p->quit = true;
    pthread_cond_broadcast(&p->go);
    pthread_mutex_unlock(&p->lock);
    for (int w = 1; w < started; ++w) pthread_join(p->threads[w], NULL);
}

pt_status pt_pool_new(pt_pool **out, int workers)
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
        return pt_error(PT_E_NOMEM, "thread pool: out of memory");
    }
    p->workers = workers;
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
        pt_pool_free(p);
        return pt_error(PT_E_NOMEM, "thread pool: could only start %d of %d threads", started, workers);
    }
    *out = p;
    return PT_OK;
}

void pt_pool_run(pt_pool *p, pt_pool_task task, void *ctx)
{
    if (p->workers > 1) {
        pthread_mutex_lock(&p->lock);
        p->task = task;
        p->ctx = ctx;
        p->pending = p->workers - 1;
        ++p->generation;
        pthread_cond_broadcast(&p->go);
        pthread_mutex_unlock(&p->lock);
    }
    task(ctx, 0, p->workers);
    if (p->workers > 1) {
        pthread_mutex_lock(&p->lock);
        while (p->pending > 0) pthread_cond_wait(&p->done, &p->lock);
        pthread_mutex_unlock(&p->lock);
    }
}

void pt_pool_free(pt_pool *p)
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
