/* Internal: the spec-sheet builder's shared state and helpers, between
 * spec_sheet.c (the document, vehicle, engine and gearbox) and
 * spec_electric.c (a hybrid's or a BEV's motor, battery and reduction).
 * Not API. */
#ifndef PT_POWERTRAIN_SPEC_SHEET_H
#define PT_POWERTRAIN_SPEC_SHEET_H

#include <stdbool.h>

#include "core/error.h"
#include "core/json.h"

enum { PT_CONV, PT_HYBRID, PT_BEV, PT_KIND_N }; /* "powertrain": conventional, hybrid, bev */

/* 12 V loads of about 350 W through a DC/DC converter of about 90 % (see spec_build) */
#define PT_SPEC_ELECTRIC_ACCESSORY_W 400.0

typedef struct spec {
    cJSON *doc;          /* the powertrain document */
    cJSON *notes;        /* "defaults_notes": array of strings */
    bool notes_attached; /* the notes belong to the document */
    int kind;            /* PT_CONV, PT_HYBRID, PT_BEV */
    double motor_peak_w, battery_kwh; /* as requested (hybrid, bev) */
} spec;

/* Append a note to "defaults_notes", printf-style; false when out of memory. */
bool pt__spec_note(spec *s, const char *fmt, ...) PT_PRINTF(2, 3);
/* A plain cJSON number member; false when out of memory. */
bool pt__spec_add_num(cJSON *obj, const char *key, double x);
/* Exactly one of the keys in names[0..n) present (or none when !required);
 * *which its index or -1. */
pt_status pt__spec_one_of(pt_jobj *o, const char *const *names, int n, bool required, int *which);

/* Keys the kind cannot use, refused with their pointer. */
pt_status pt__spec_refuse_keys(pt_jobj *o, int kind);
/* The motor object (*w_max its maximum speed), the battery object, a BEV's
 * gearbox: see spec_electric.c. */
pt_status pt__spec_read_motor(spec *s, pt_jobj *o, cJSON *mot, int kind, double w_engine_max, double test_mass,
                             double *w_max);
pt_status pt__spec_read_battery(spec *s, pt_jobj *o, cJSON *bat, int kind, double test_mass);
pt_status pt__spec_read_reduction(spec *s, pt_jobj *o, cJSON *gb, double radius, double w_max);

#endif
