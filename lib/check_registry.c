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
#include "analysis/ems.h"

const pt_check_entry pt_check_entries[] = {
    {"table1d", pt_table_describe},
    {"table2d", pt_table_describe},
    {"vehicle", pt_vehicle_describe},
    {"gearbox", pt_gearbox_describe},
    {"clutch", pt_clutch_describe},
    {"torque_coupler", pt_coupler_describe},
    {"planetary", pt_planetary_describe},
    {"cycle", pt_cycle_check_describe},
    {"motor", pt_motor_describe},
    {"battery", pt_battery_describe},
    {"engine", pt_engine_describe},
    {"powertrain", pt_backward_describe}, /* the powertrain with its control object (lib/analysis) */
};
const size_t pt_check_entry_count = sizeof pt_check_entries / sizeof pt_check_entries[0];
