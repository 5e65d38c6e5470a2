/* Internal: the family tables (params.c), for the objects' setters,
 * getters and name look-ups. */
#ifndef PT_ANALYSIS_PARAMS_H
#define PT_ANALYSIS_PARAMS_H

#include "core/param.h"

/* The tables by family (params.c). */
extern const pt_param_table pt__param_tables[PT_FAMILY_COUNT];

/* The table of a family, or NULL for a value that is not one. */
static inline const pt_param_table *pt__param_table_of(pt_param_family family)
{
    return (unsigned)family < PT_FAMILY_COUNT ? &pt__param_tables[family] : NULL;
}

/* The key of `id` in a family ("fuel_g"), or NULL. */
const char *pt__param_key(pt_param_family family, int32_t id);

#endif
