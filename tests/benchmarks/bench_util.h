/* Helpers shared by the benchmarks of a spec sheet (bench_spec, bench_ftp75):
 * thread CPU time, a comparison for qsort, and a small file read whole. */
#ifndef PT_BENCH_UTIL_H
#define PT_BENCH_UTIL_H

#include <stdio.h>
#include <time.h>

static inline double bench_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static inline int bench_cmp(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* The file into buf (NUL-terminated, at most cap - 1 bytes); its length, 0 if unreadable. */
static inline size_t bench_read(const char *path, char *buf, size_t cap)
{
    FILE *f = fopen(path, "r");
    size_t len = f ? fread(buf, 1, cap - 1, f) : 0;
    if (f) fclose(f);
    buf[len] = '\0';
    return len;
}

#endif
