/* Requirement: "DP fuel at most that of every rule-based strategy on the
 * same vehicle, cycle and final SOC".
 *
 * For each hybrid test vehicle (tests/data/powertrains p2, torque_coupled,
 * series; paper 001's PHEV from examples/vehicles), each built-in cycle
 * (UDDS, HWFET, NEDC, US06, WLTC_3b, whole) and each rule strategy of the
 * backward simulation the architecture takes (parallel: rule_based, cd_cs;
 * series: thermostat, load_following; with default parameters, plus the
 * vehicle's own "control" object when it has one): the rule's run gives the
 * fuel (g, engine starts included), SOC_0 and SOC_N; the built-in DP
 * (pt_dpmodel, 201 SOC points, 21 splits, every gear) from the same SOC_0
 * into the window [SOC_N - 0.002, SOC_N + 0.002] must use at most that fuel
 * (no tolerance: DP <= rule). Starts are priced alike on both sides: the
 * powertrain's engine_start_fuel_g (0 g for the test vehicles, 0.3 g for
 * the PHEV) is in the rule's fuel and is the DP's start price, with the
 * engine off before the first step on both sides. A rule run that misses
 * the trace is skipped (and printed); a DP that is infeasible where the
 * rule met the trace fails the test. A rule run without fuel (a plug-in
 * depleting on a short cycle) only checks that the DP needs none either; at
 * least MIN_COMPARISONS comparisons with fuel must run. */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include <cjson/cJSON.h>

#include "pt_test.h"

#include "components/battery.h"
#include "core/json.h"
#include "components/engine.h"
#include "powertrain/model.h"

enum { SOC_POINTS = 201, SPLIT_POINTS = 21, MIN_COMPARISONS = 30 };
static const double WINDOW = 0.002; /* half-width of the final SOC window */

/* The powertrain of `doc` with its "control" object replaced by `control`
 * (JSON text; NULL keeps the document's own). */
static pt_powertrain *with_control(const cJSON *doc, const char *control)
{
    cJSON *d = cJSON_Duplicate(doc, 1);
    if (control) {
        cJSON *c = cJSON_Parse(control);
        CHECK(c != NULL);
        if (cJSON_HasObjectItem(d, "control")) cJSON_ReplaceItemInObject(d, "control", c);
        else cJSON_AddItemToObject(d, "control", c);
    }
    char *text = cJSON_PrintUnformatted(d);
    pt_powertrain *p = NULL;
    CHECK_OK(pt_powertrain_new_from_json(&p, text, strlen(text)));
    cJSON_free(text);
    cJSON_Delete(d);
    return p;
}

static double bwf(const pt_backward *b, pt_backward_figure_id id)
{
    double v = NAN;
    CHECK_OK(pt_backward_figure(&v, b, id));
    return v;
}

static double fig(const pt_dpmodel *m, pt_dpmodel_figure_id id)
{
    double v = NAN;
    CHECK_OK(pt_dpmodel_figure(&v, m, id));
    return v;
}

typedef struct strategy {
    const char *label;
    const char *control; /* NULL: the vehicle's own control object */
} strategy;

typedef struct vehicle {
    const char *file;
    int parallel;
} vehicle;

static const vehicle vehicles[] = {
    {"tests/data/powertrains/p2_simple.json", 1},
    {"tests/data/powertrains/coupled_simple.json", 1},
    {"tests/data/powertrains/series_simple.json", 0},
    {"examples/vehicles/paper001_tmed_phev.json", 1},
};
static const strategy parallel_rules[] = {
    {"rule_based", "{\"strategy\": \"rule_based\"}"},
    {"cd_cs", "{\"strategy\": \"cd_cs\"}"},
};
static const strategy series_rules[] = {
    {"thermostat", "{\"strategy\": \"thermostat\"}"},
    {"load_following", "{\"strategy\": \"load_following\"}"},
};
static const char *const cycles[] = {"UDDS", "HWFET", "NEDC", "US06", "WLTC_3b"};

enum { MAX_RULES = 3 };

static int comparisons = 0, electric = 0, skips = 0, infeasible = 0;
static double worst_gap = HUGE_VAL; /* least (rule - DP) / DP */

static void one_vehicle(const vehicle *v)
{
    char path[512];
    snprintf(path, sizeof path, "%s/%s", PT_SOURCE_ROOT, v->file);
    cJSON *doc = NULL;
    CHECK_OK(pt__json_parse_file(&doc, path));
    if (!doc) return;
    const char *name = strrchr(v->file, '/') + 1;
    /* the rules: the architecture's strategies, and the vehicle's own control */
    strategy rules[MAX_RULES];
    int n_rules = 0;
    if (cJSON_HasObjectItem(doc, "control")) rules[n_rules++] = (strategy){"own", NULL};
    const strategy *set = v->parallel ? parallel_rules : series_rules;
    for (int i = 0; i < 2; ++i) rules[n_rules++] = set[i];
    pt_powertrain *rule_p[MAX_RULES];
    pt_backward *bw[MAX_RULES];
    for (int r = 0; r < n_rules; ++r) {
        rule_p[r] = with_control(doc, rules[r].control);
        bw[r] = NULL;
        CHECK_OK(pt_backward_new(&bw[r], rule_p[r]));
    }
    /* the DP's powertrain: the document as it is (the control object does
     * not enter the DP model) */
    pt_powertrain *p = with_control(doc, NULL);
    const pt_battery *bat = p->battery;
    const double lhv = p->engine->lhv_j_g;
    for (size_t ci = 0; ci < sizeof cycles / sizeof *cycles; ++ci) {
        pt_cycle *c = NULL;
        CHECK_OK(pt_cycle_new_builtin(&c, cycles[ci]));
        pt_dpmodel *m = NULL;
        CHECK_OK(pt_dpmodel_new(&m, p, c));
        CHECK_OK(pt_dpmodel_set_param(m, PT_DPM_SOC_POINTS, SOC_POINTS));
        CHECK_OK(pt_dpmodel_set_param(m, PT_DPM_SPLIT_POINTS, SPLIT_POINTS));
        CHECK_OK(pt_dpmodel_set_param(m, PT_DPM_THREADS, 2));
        double lo = NAN, hi = NAN;
        CHECK_OK(pt_dpmodel_get_param(&lo, m, PT_DPM_SOC_MIN));
        CHECK_OK(pt_dpmodel_get_param(&hi, m, PT_DPM_SOC_MAX));
        CHECK(lo == bat->spec.soc_min && hi == bat->spec.soc_max);
        for (int r = 0; r < n_rules; ++r) {
            const char *label = rules[r].label;
            char own[64];
            if (!rules[r].control) {
                const cJSON *s = cJSON_GetObjectItem(cJSON_GetObjectItem(doc, "control"), "strategy");
                snprintf(own, sizeof own, "%s (own)", cJSON_IsString(s) ? s->valuestring : "?");
                label = own;
            }
            CHECK_OK(pt_backward_run(bw[r], c, -1.0, PT_BACKWARD_DEFAULT)); /* the strategy's own SOC_0 */
            const double rule = bwf(bw[r], PT_BWF_FUEL_G), x0 = bwf(bw[r], PT_BWF_SOC_INITIAL);
            const double xf = bwf(bw[r], PT_BWF_SOC_FINAL), misses = bwf(bw[r], PT_BWF_MISSES);
            const double starts = bwf(bw[r], PT_BWF_ENGINE_STARTS);
            if (misses > 0) {
                printf("%-24s %-7s %-18s skipped: the rule misses %.0f steps\n", name, cycles[ci], label, misses);
                ++skips;
                continue;
            }
            /* the rule's starts are priced at the powertrain's start fuel */
            CHECK_NEAR(bwf(bw[r], PT_BWF_ENGINE_START_J), starts * p->start_fuel_g * lhv, 1e-9 * (1 + rule * lhv));
            CHECK_OK(pt_dpmodel_set_param(m, PT_DPM_SOC_INITIAL, x0));
            CHECK_OK(pt_dpmodel_set_param(m, PT_DPM_FINAL_MIN, fmax(xf - WINDOW, lo)));
            CHECK_OK(pt_dpmodel_set_param(m, PT_DPM_FINAL_MAX, fmin(xf + WINDOW, hi)));
            pt_status s = pt_dpmodel_solve(m);
            if (s != PT_OK) {
                printf("%-24s %-7s %-18s rule %9.2f g, SOC %.4f -> %.4f: DP %s: %s\n", name, cycles[ci], label, rule,
                       x0, xf, pt_status_name(s), pt_last_error());
                ++infeasible;
                CHECK_OK(s);
                continue;
            }
            const double dp = fig(m, PT_DPM_FUEL_G), dxf = fig(m, PT_DPM_SOC_FINAL);
            CHECK(fig(m, PT_DPM_START_FUEL_USED_G) == p->start_fuel_g); /* the same start price */
            CHECK(fig(m, PT_DPM_SOC_INITIAL_USED) == x0);
            CHECK(dxf >= xf - WINDOW - 1e-12 && dxf <= xf + WINDOW + 1e-12);
            CHECK(dp <= rule);
            char gap_s[16] = "      -";
            if (rule > 0) {
                const double gap = (rule - dp) / dp;
                if (gap < worst_gap) worst_gap = gap;
                snprintf(gap_s, sizeof gap_s, "%7.2f", 100 * gap);
                ++comparisons;
            } else {
                ++electric;
            }
            printf("%-24s %-7s %-18s %9.2f %9.2f %s   %.3f -> %.4f / %.4f   %4.0f / %4.0f\n", name, cycles[ci],
                   label, rule, dp, gap_s, x0, xf, dxf, starts, fig(m, PT_DPM_ENGINE_STARTS));
        }
        pt_dpmodel_free(m);
        pt_cycle_free(c);
    }
    for (int r = 0; r < n_rules; ++r) {
        pt_backward_free(bw[r]);
        pt_powertrain_free(rule_p[r]);
    }
    pt_powertrain_free(p);
    cJSON_Delete(doc);
}

int main(void)
{
    printf("%-24s %-7s %-18s %9s %9s %7s   %s   %s\n", "vehicle", "cycle", "strategy", "rule g", "DP g", "gap %",
           "SOC_0 -> rule / DP SOC_N", "starts rule / DP");
    for (size_t i = 0; i < sizeof vehicles / sizeof *vehicles; ++i) one_vehicle(&vehicles[i]);
    printf("%d comparisons with fuel (DP <= rule in each), least gap %.2f %%; %d without fuel (DP none either); "
           "%d skipped (the rule missed the trace); %d DP infeasible\n", comparisons, 100 * worst_gap, electric, skips,
           infeasible);
    CHECK(comparisons >= MIN_COMPARISONS);
    CHECK(infeasible == 0);
    return pt_test_done("test_dp_rules");
}
