/* The document types pt_check_json() knows. Add one line per model. */
#include "check_registry.h"

#include "components/engine.h"
#include "core/table_json.h"

const pt_check_entry pt_check_entries[] = {
    {"table1d", pt_table_describe},
    {"table2d", pt_table_describe},
    {"engine", pt_engine_describe},
};
const size_t pt_check_entry_count = sizeof pt_check_entries / sizeof pt_check_entries[0];
