/* Lookup tables: exact interpolation against hand values, the three
 * extrapolation policies, uniform and non-uniform axes, validation messages. */
#include <stdlib.h>

#include "pt_test.h"

static void test_1d_interpolation(void)
{
    const double x[] = {0.0, 1.0, 3.0};
    const double y[] = {10.0, 20.0, 0.0};
    pt_table1d *t;
    CHECK_OK(pt_table1d_new(&t, x, y, 3, PT_EXTRAP_CLAMP));
    double v;
    CHECK_OK(pt_table1d_eval(&v, t, 0.5));
    CHECK_NEAR(v, 15.0, 1e-15);
    CHECK_OK(pt_table1d_eval(&v, t, 2.0)); /* halfway down the second segment */
    CHECK_NEAR(v, 10.0, 1e-15);
    CHECK_OK(pt_table1d_eval(&v, t, 1.0)); /* nodes are exact */
    CHECK(v == 20.0);
    CHECK_OK(pt_table1d_eval(&v, t, -5.0));
    CHECK(v == 10.0);
    CHECK_OK(pt_table1d_eval(&v, t, 7.0));
    CHECK(v == 0.0);
    CHECK_ERR(pt_table1d_eval(&v, t, NAN), PT_E_RANGE, "table: x = nan is not finite");
    CHECK(isfinite(v));
    pt_table1d_free(t);

    CHECK_OK(pt_table1d_new(&t, x, y, 3, PT_EXTRAP_LINEAR));
    CHECK_OK(pt_table1d_eval(&v, t, -1.0));
    CHECK_NEAR(v, 0.0, 1e-15); /* slope 10 extended left */
    CHECK_OK(pt_table1d_eval(&v, t, 5.0));
    CHECK_NEAR(v, -20.0, 1e-14); /* slope -10 extended right */
    pt_table1d_free(t);

    CHECK_OK(pt_table1d_new(&t, x, y, 3, PT_EXTRAP_REFUSE));
    CHECK_ERR(pt_table1d_eval(&v, t, 3.5), PT_E_RANGE, "table: x = 3.5 is outside the axis");
    CHECK(v == 0.0); /* clamped, never NaN */
    const double xs[] = {0.0, 4.0, -1.0};
    double ys[3];
    CHECK_ERR(pt_table1d_eval_array(ys, t, xs, 3), PT_E_RANGE, "table: x[1] = 4 is outside the axis");
    CHECK(ys[0] == 10.0 && ys[1] == 0.0 && ys[2] == 10.0);
    pt_table1d_free(t);
}

static void test_uniform_axis_matches_search(void)
{
    /* A uniform axis (fast path) and the same axis nudged to be non-uniform
     * must agree to rounding everywhere. */
    enum { N = 13 };
    double xu[N], xn[N], y[N];
    for (int i = 0; i < N; ++i) {
        xu[i] = 52.359878 * i;
        xn[i] = xu[i] + (i == 6 ? 1e-3 : 0.0);
        y[i] = sin(0.3 * i) * 100.0;
    }
    pt_table1d *tu, *tn;
    CHECK_OK(pt_table1d_new(&tu, xu, y, N, PT_EXTRAP_CLAMP));
    CHECK_OK(pt_table1d_new(&tn, xn, y, N, PT_EXTRAP_CLAMP));
    double worst = 0.0;
    for (int k = 0; k <= 10000; ++k) {
        double q = -10.0 + 650.0 * k / 10000.0, a, b;
        pt_table1d_eval(&a, tu, q);
        pt_table1d_eval(&b, tn, q);
        if (fabs(a - b) > worst) worst = fabs(a - b);
    }
    CHECK(worst < 0.2); /* the nudge moves the node by 1e-3 on a slope < 100/52 */
    for (int i = 0; i < N; ++i) {
        double a;
        pt_table1d_eval(&a, tu, xu[i]);
        CHECK(a == y[i]);
    }
    pt_table1d_free(tu);
    pt_table1d_free(tn);
}

static void test_2d_bilinear(void)
{
    /* z = 2x + 3y + xy is reproduced exactly by bilinear interpolation
     * (it is bilinear), inside each cell. */
    const double x[] = {0.0, 1.0, 2.0, 4.0};
    const double y[] = {0.0, 10.0, 30.0};
    double z[12];
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 3; ++j) z[i * 3 + j] = 2 * x[i] + 3 * y[j] + x[i] * y[j];
    pt_table2d *t;
    CHECK_OK(pt_table2d_new(&t, x, 4, y, 3, z, PT_EXTRAP_REFUSE));
    double v;
    CHECK_OK(pt_table2d_eval(&v, t, 2.5, 17.0));
    CHECK_NEAR(v, 2 * 2.5 + 3 * 17.0 + 2.5 * 17.0, 1e-12);
    const double qx[] = {0.0, 4.0, 1.5, 3.0};
    const double qy[] = {0.0, 30.0, 5.0, 25.0};
    double out[4];
    CHECK_OK(pt_table2d_eval_array(out, t, qx, qy, 4));
    for (int k = 0; k < 4; ++k) CHECK_NEAR(out[k], 2 * qx[k] + 3 * qy[k] + qx[k] * qy[k], 1e-12);
    CHECK_ERR(pt_table2d_eval(&v, t, 1.0, 31.0), PT_E_RANGE, "table: y = 31 is outside the axis");
    pt_table2d_free(t);
}

static void test_validation(void)
{
    pt_table1d *t = (pt_table1d *)1;
    const double bad[] = {0.0, 2.0, 2.0};
    const double y[] = {1.0, 2.0, 3.0};
    CHECK_ERR(pt_table1d_new(&t, bad, y, 3, PT_EXTRAP_CLAMP), PT_E_RANGE,
              "table/2: expected a number > 2 (axis must be strictly increasing), got 2");
    CHECK(t == NULL);
    CHECK_ERR(pt_table1d_new(&t, y, y, 1, PT_EXTRAP_CLAMP), PT_E_RANGE,
              "table: expected an axis of at least 2 points, got 1");
    const double ynan[] = {1.0, NAN, 3.0};
    CHECK_ERR(pt_table1d_new(&t, y, ynan, 3, PT_EXTRAP_CLAMP), PT_E_RANGE,
              "table/1: expected a finite number, got nan");
    CHECK_ERR(pt_table1d_new(&t, y, y, 3, (pt_extrapolation)7), PT_E_INVALID_ARG,
              "table: unknown extrapolation policy 7");
    CHECK_ERR(pt_table1d_new(NULL, y, y, 3, PT_EXTRAP_CLAMP), PT_E_INVALID_ARG, "pt_table1d_new: out is NULL");
    pt_table1d_free(NULL);
    pt_table2d_free(NULL);
}

static void test_from_json(void)
{
    pt_table1d *t;
    const char *ok = "{\"type\": \"table1d\", \"x\": [0, 1], \"y\": [5, 7], \"extrapolation\": \"linear\"}";
    CHECK_OK(pt_table1d_new_from_json(&t, ok, strlen(ok)));
    double v;
    pt_table1d_eval(&v, t, 2.0);
    CHECK_NEAR(v, 9.0, 1e-15);
    pt_table1d_free(t);
    const char *short_y = "{\"x\": [0, 1, 2], \"y\": [5, 7]}";
    CHECK_ERR(pt_table1d_new_from_json(&t, short_y, strlen(short_y)), PT_E_SCHEMA,
              "/y: expected 3 numbers (one per x point), got 2");
    const char *policy = "{\"x\": [0, 1], \"y\": [5, 7], \"extrapolation\": \"wrap\"}";
    CHECK_ERR(pt_table1d_new_from_json(&t, policy, strlen(policy)), PT_E_RANGE,
              "/extrapolation: expected one of \"clamp\", \"linear\", \"refuse\", got \"wrap\"");
    pt_table2d *t2;
    const char *rows = "{\"x\": [0, 1], \"y\": [0, 1, 2], \"z\": [[1, 2, 3], [4, 5]]}";
    CHECK_ERR(pt_table2d_new_from_json(&t2, rows, strlen(rows)), PT_E_SCHEMA,
              "/z/1: expected 3 numbers (one per y point), got 2");
    CHECK(t2 == NULL);
}

int main(void)
{
    test_1d_interpolation();
    test_uniform_axis_matches_search();
    test_2d_bilinear();
    test_validation();
    test_from_json();
    return pt_test_done("test_table");
}
