/* Status names and descriptions, generated from PT_STATUS_LIST. */
#include <powertrain/status.h>

const char *pt_status_name(pt_status status)
{
    switch (status) {
#define PT_STATUS_NAME_(name, value, text) \
    case name: return #name;
        PT_STATUS_LIST(PT_STATUS_NAME_)
#undef PT_STATUS_NAME_
    default: return "PT_E_UNKNOWN";
    }
}

const char *pt_status_description(pt_status status)
{
    switch (status) {
#define PT_STATUS_TEXT_(name, value, text) \
    case name: return text;
        PT_STATUS_LIST(PT_STATUS_TEXT_)
#undef PT_STATUS_TEXT_
    default: return "unknown status code";
    }
}
