/* The example documents the tests share: vehicles from examples/vehicles,
 * paper 002's constructed cycle, and its DP set-up. */
#ifndef PT_TEST_EXAMPLE_DOCS_H
#define PT_TEST_EXAMPLE_DOCS_H

#include <stdio.h>

#include "pt_test.h"

/* examples/vehicles/<name> */
static inline pt_powertrain *example_powertrain(const char *name)
{
    char path[1024];
    snprintf(path, sizeof path, "%s/examples/vehicles/%s", PT_SOURCE_ROOT, name);
    pt_powertrain *p = NULL;
    CHECK_OK(pt_powertrain_new_from_file(&p, path));
    return p;
}

/* examples/cycles/paper002_hetv.csv: 7.2 km hard, then 2.5 km soft terrain */
static inline pt_cycle *hetv_cycle(void)
{
    pt_cycle *c = NULL;
    CHECK_OK(pt_cycle_new_from_csv_file(&c, PT_SOURCE_ROOT "/examples/cycles/paper002_hetv.csv", 1.0));
    return c;
}

/* Paper 002's DP on the tracked hybrid: 61 SOC points in [0.5, 0.8] from
 * 0.65, 21 motor-speed fractions. */
static inline pt_dpmodel *hetv_dpmodel(const pt_powertrain *p, const pt_cycle *c)
{
    pt_dpmodel *m = NULL;
    CHECK_OK(pt_dpmodel_new(&m, p, c));
    CHECK_OK(pt_dpmodel_set_param(m, PT_DPM_SOC_POINTS, 61));
    CHECK_OK(pt_dpmodel_set_param(m, PT_DPM_SPLIT_POINTS, 21));
    CHECK_OK(pt_dpmodel_set_param(m, PT_DPM_SOC_MIN, 0.5));
    CHECK_OK(pt_dpmodel_set_param(m, PT_DPM_SOC_MAX, 0.8));
    CHECK_OK(pt_dpmodel_set_param(m, PT_DPM_SOC_INITIAL, 0.65));
    return m;
}

#endif
