/* DP solver speed through the user-callback route, on a parallel-hybrid-like
 * model written as a DPM user would port it: 661 stages (a synthetic urban
 * trace of the length of the reference problem), state = SOC,
 * control = battery share of the demand. Prints ms per solve and ns per
 * (stage x state x control) evaluation, one and two threads. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include <powertrain.h>

enum { STAGES = 661 };
static double demand_w[STAGES];

/* Rint battery (paper 002 eq. 11-13), quadratic engine fuel map. */
static int32_t hev_model(double *xn, double *c, int32_t *inf, int32_t k, const double *x, const double *u, size_t n,
                         void *ud)
{
    (void)ud;
    const double q_as = 6.5 * 3600.0, r = 0.3, p_dem = demand_w[k];
    for (size_t i = 0; i < n; ++i) {
        double soc = x[i];
        double voc = 200.0 + 40.0 * soc;
        double p_b = u[i] * p_dem;                   /* battery terminal power */
        double p_e = p_dem - p_b;                    /* engine power */
        double disc = voc * voc - 4.0 * r * p_b;
        int32_t bad = disc < 0 ? 1 : 0;
        double cur = bad ? 0.0 : (voc - sqrt(disc)) / (2.0 * r);
        if (fabs(cur) > 200.0) bad = 2;
        if (p_e < 0 && p_dem > 0) bad = 3;           /* no charging beyond demand from the engine here */
        if (p_e > 60e3) bad = 4;
        double eta = cur < 0 ? 0.95 : 1.0;           /* coulombic efficiency on charge */
        xn[i] = soc - eta * cur / q_as;
        c[i] = p_e > 0 ? 0.1 + 6.5e-5 * p_e + 2e-10 * p_e * p_e : 0.0;
        inf[i] = bad;
    }
    return 0;
}

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static void run(int nx, int nu, int threads)
{
    double *ctl = malloc((size_t)nu * sizeof *ctl);
    for (int j = 0; j < nu; ++j) ctl[j] = -1.0 + 2.0 * j / (nu - 1);
    pt_dp *dp;
    pt_dp_new(&dp, STAGES, nu, 1);
    pt_dp_set_controls(dp, ctl, (size_t)nu);
    pt_dp_set_model(dp, hev_model, NULL);
    pt_dp_set_param(dp, PT_DP_STATE_POINTS, nx);
    pt_dp_set_param(dp, PT_DP_STATE_MIN, 0.4);
    pt_dp_set_param(dp, PT_DP_STATE_MAX, 0.8);
    pt_dp_set_param(dp, PT_DP_STATE_INITIAL, 0.6);
    pt_dp_set_param(dp, PT_DP_FINAL_MIN, 0.6);
    pt_dp_set_param(dp, PT_DP_FINAL_MAX, 0.6);
    pt_dp_set_param(dp, PT_DP_THREADS, threads);
    pt_dp_set_param(dp, PT_DP_MODEL_THREAD_SAFE, 1);
    int reps = nx > 500 ? 5 : 20;
    double best = HUGE_VAL, cost = 0;
    pt_status s = PT_OK;
    for (int r = 0; r < reps && s == PT_OK; ++r) {
        double t0 = now();
        s = pt_dp_solve(dp);
        double t = now() - t0;
        if (t < best) best = t;
    }
    if (s != PT_OK) {
        printf("solve failed: %s\n", pt_last_error());
    } else {
        pt_dp_optimal_cost(&cost, NULL, dp);
        size_t mem;
        pt_dp_memory_bytes(&mem, dp);
        double evals = (double)STAGES * nx * nu;
        printf("dp callback %4d states x %2d controls x %d stages, %d thread%s: %8.3f ms  %5.2f ns/eval  "
               "(fuel %.2f g, %.1f MB)\n",
               nx, nu, STAGES, threads, threads > 1 ? "s" : " ", best * 1e3, best * 1e9 / evals, cost, mem / 1e6);
    }
    pt_dp_free(dp);
    free(ctl);
}

int main(void)
{
    for (int k = 0; k < STAGES; ++k) {
        double v = 12.0 * fabs(sin(k * 0.021)) + 2.0 * sin(k * 0.13);
        double a = 12.0 * 0.021 * cos(k * 0.021) * (sin(k * 0.021) >= 0 ? 1 : -1);
        demand_w[k] = v * (1500.0 * a + 150.0 + 0.4 * v * v);
    }
    run(61, 21, 1);
    run(61, 21, 2);
    run(1201, 21, 1);
    run(1201, 21, 2);
    run(2401, 21, 2);
    return 0;
}
