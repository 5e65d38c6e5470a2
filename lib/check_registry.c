/* The document types pt_check_json() knows. Add one line per model. */
#include "check_registry.h"

#include "components/vehicle.h"
#include "components/clutch.h"
#include "components/coupler.h"
#include "components/gearbox.h"
#include "components/planetary.h"
#include "components/cycle.h"
#include "components/battery.h"
#include "components/motor.h"
#include "components/engine.h"
#include "core/table_json.h"
#include "powertrain/model.h"
#include "analysis/sizing_internal.h"

/* lib/powertrain/spec_sheet.c */
pt_status pt__spec_describe(char *line, size_t cap, const cJSON *doc);

/* A powertrain document: the powertrain (its "control" strategy and
 * "targets" read with it); then one line per component. */
static pt_status describe_powertrain(char *line, size_t cap, const cJSON *doc)
{
    pt_status s = pt__powertrain_describe(line, cap, doc);
    if (s != PT_OK) return s;
    return pt__powertrain_describe_components(line, cap, doc);
}

const pt_check_entry pt__check_entries[] = {
    {"table1d", pt__table_describe},
    {"table2d", pt__table_describe},
    {"vehicle", pt__vehicle_describe},
    {"gearbox", pt__gearbox_describe},
    {"clutch", pt__clutch_describe},
    {"torque_coupler", pt__coupler_describe},
    {"planetary", pt__planetary_describe},
    {"cycle", pt__cycle_check_describe},
    {"motor", pt__motor_describe},
    {"battery", pt__battery_describe},
    {"engine", pt__engine_describe},
    {"powertrain", describe_powertrain},
    {"study", pt__sizing_describe},
    {"spec_sheet", pt__spec_describe},
};
const size_t pt__check_entry_count = sizeof pt__check_entries / sizeof pt__check_entries[0];
