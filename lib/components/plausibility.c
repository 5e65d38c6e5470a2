/* The plausibility check of each component kind. Add one line per model. */
#include "components/plausibility.h"

#include <string.h>

static const struct {
    const char *kind;
    pt_plausibility_fn check;
} checks[] = {
    {"engine", pt__engine_plausibility},
    {"motor", pt__motor_plausibility},
    {"battery", pt__battery_plausibility},
    {"vehicle", pt__vehicle_plausibility},
    {"gearbox", pt__gearbox_plausibility},
};

void pt__plausibility_check(const char *kind, const void *obj, const cJSON *node, const char *path)
{
    for (size_t i = 0; i < sizeof checks / sizeof checks[0]; ++i)
        if (strcmp(checks[i].kind, kind) == 0) checks[i].check(obj, node, path);
}
