/* Internal: the Rint battery struct and its inline evaluators, private to
 * battery.c and the powertrain layer (lib/powertrain); the analyses use
 * battery_query.h, which this includes. Not API.
 *
 * `spec` is the document as read (module values, optional temperature
 * axis); the evaluation data are pack values on the SOC axis, after the
 * temperature has been selected: voc, rdis, rchg at each SOC node, the
 * cumulative open-circuit energy ecum (J) from SOC 0, capacity q_ah and the
 * charge efficiency eta_c. Unset limits are HUGE_VAL. */
#ifndef PT_COMPONENTS_BATTERY_H
#define PT_COMPONENTS_BATTERY_H

#include <math.h>
#include <stdbool.h>
#include <stdint.h>

#include <powertrain/battery.h>

#include "components/battery_query.h"
#include "components/component.h"
#include "components/locate.h"
#include "core/table.h"

typedef struct pt_battery_spec {
    double *soc;
    size_t n_soc;
    double *temp_axis; /* NULL: no temperature dependence */
    size_t n_temp;
    bool has_temperature;
    double temperature_c;
    double *voc, *r_dis, *r_chg; /* module values, [temp][soc] or [soc] */
    double *capacity, *eta_c;    /* 1 value, or one per temperature */
    size_t n_capacity, n_eta;
    int32_t cells_per_module; /* 0: not given */
    int32_t modules_in_series, strings_in_parallel;
    double min_v, max_v;
    double i_dis, i_chg, p_dis, p_chg; /* module limits; 0: not set */
    double soc_min, soc_max, module_mass_kg;
} pt_battery_spec;

struct pt_battery {
    pt_battery_spec spec;
    pt_axis soc;
    double *voc, *rdis, *rchg, *ecum; /* pack, per SOC node */
    double q_ah, eta_c;
    double vmin, vmax, idis, ichg, pdis, pchg; /* pack limits */
};

extern const pt_component_kind pt__battery_kind;

/* Pack Voc and resistances at an SOC (clamped to [0, 1]; not NaN). */
static inline void pt__battery_state(const pt_battery *b, double soc, double *voc, double *rdis, double *rchg)
{
    double f;
    size_t i = pt_locate_clamped(&b->soc, soc, &f); /* clamped to [0, 1] */
    *voc = b->voc[i] + f * (b->voc[i + 1] - b->voc[i]);
    *rdis = b->rdis[i] + f * (b->rdis[i + 1] - b->rdis[i]);
    *rchg = b->rchg[i] + f * (b->rchg[i + 1] - b->rchg[i]);
}


/* SOC change for current i over dt (paper 002 eq. 12-13). */
static inline double pt__battery_dsoc(const pt_battery *b, double i, double dt)
{
    double eta = i >= 0.0 ? 1.0 : b->eta_c;
    return -i * eta * dt / (3600.0 * b->q_ah);
}



/* The SOC after current i (A, > 0 discharging) for dt (paper 002 eq.
 * 12-13), held to the window (the window limits keep it inside but for
 * round-off). */
static inline double pt__battery_next_soc(const pt_battery *b, double soc, double i, double dt)
{
    soc += pt__battery_dsoc(b, i, dt);
    return soc < b->spec.soc_min ? b->spec.soc_min : (soc > b->spec.soc_max ? b->spec.soc_max : soc);
}

/* describe function for pt_check_json ("battery") */
pt_status pt__battery_describe(char *line, size_t cap, const cJSON *doc);


#endif
