/* Status names, version, and the thread-local error state from two threads. */
#include <pthread.h>
#include <stdlib.h>

#include "pt_test.h"

static void test_names(void)
{
    CHECK(strcmp(pt_status_name(PT_OK), "PT_OK") == 0);
    CHECK(strcmp(pt_status_name(PT_E_RANGE), "PT_E_RANGE") == 0);
    CHECK(strcmp(pt_status_name((pt_status)-1234), "PT_E_UNKNOWN") == 0);
    CHECK(strcmp(pt_status_description(PT_E_BUFFER_TOO_SMALL), "caller buffer too small; *needed holds the size") == 0);
    CHECK(PT_E_INVALID_ARG == -1 && PT_E_INTERNAL == -99); /* numbers are ABI */
    CHECK(strcmp(pt_version_string(), PT_VERSION_STRING) == 0);
    CHECK(pt_version_number() == PT_VERSION_NUMBER);
    CHECK(pt_last_error() != NULL);
}

/* Each thread makes its own failure and must read back its own message. */
static void *worker(void *arg)
{
    int id = *(int *)arg;
    int *mismatches = calloc(1, sizeof *mismatches);
    double x[2] = {0.0, 1.0}, y[2] = {0.0, 1.0};
    char expect[64];
    snprintf(expect, sizeof expect, "table: expected an axis of at least 2 points, got %d", id);
    for (int k = 0; k < 20000; ++k) {
        pt_table1d *t;
        if (pt_table1d_new(&t, x, y, (size_t)id, PT_EXTRAP_CLAMP) != PT_E_RANGE) ++*mismatches;
        if (strcmp(pt_last_error(), expect) != 0 || pt_last_status() != PT_E_RANGE) ++*mismatches;
    }
    return mismatches;
}

static void test_thread_local_error(void)
{
    pt_clear_error();
    CHECK(strcmp(pt_last_error(), "") == 0 && pt_last_status() == PT_OK);
    pthread_t a, b;
    int ida = 0, idb = 1;
    pthread_create(&a, NULL, worker, &ida);
    pthread_create(&b, NULL, worker, &idb);
    void *ra, *rb;
    pthread_join(a, &ra);
    pthread_join(b, &rb);
    CHECK(*(int *)ra == 0);
    CHECK(*(int *)rb == 0);
    free(ra);
    free(rb);
    /* the main thread's message is untouched by the workers */
    CHECK(strcmp(pt_last_error(), "") == 0);
}

int main(void)
{
    test_names();
    test_thread_local_error();
    return pt_test_done("test_status");
}
