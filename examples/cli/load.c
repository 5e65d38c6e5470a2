/* Opening documents by file or built-in name (see load.h). */
#include "load.h"

#include <string.h>
#include <unistd.h>

pt_status cli_load_powertrain(pt_powertrain **out, const char *file_or_name)
{
    if (access(file_or_name, F_OK) == 0) return pt_powertrain_new_from_file(out, file_or_name);
    pt_status s = pt_powertrain_new_builtin(out, file_or_name);
    if (s == PT_E_NOT_FOUND) return pt_powertrain_new_from_file(out, file_or_name); /* "cannot open" names the file */
    return s;
}

pt_status cli_load_cycle(pt_cycle **out, const char *file_or_name)
{
    if (access(file_or_name, F_OK) == 0) return pt_cycle_new_from_file(out, file_or_name); /* CSV by its extension */
    pt_status s = pt_cycle_new_builtin(out, file_or_name);
    if (s == PT_E_NOT_FOUND && (strchr(file_or_name, '/') || strchr(file_or_name, '.')))
        return pt_cycle_new_from_file(out, file_or_name); /* a path: "cannot open" names it */
    return s;
}
