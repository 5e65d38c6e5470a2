/* Internal: tables from parsed JSON documents. */
#ifndef PT_CORE_TABLE_JSON_H
#define PT_CORE_TABLE_JSON_H

#include "core/json.h"
#include "core/table.h"

pt_status pt__tab1_from_doc(pt_tab1 *t, const cJSON *doc);
pt_status pt__tab2_from_doc(pt_tab2 *t, const cJSON *doc);
/* describe function for pt_check_json ("table1d" and "table2d") */
pt_status pt__table_describe(char *line, size_t cap, const cJSON *doc);

#endif
