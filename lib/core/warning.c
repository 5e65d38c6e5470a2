/* The thread-local plausibility warnings. */
#include "core/warning.h"

#include <powertrain/status.h>

#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "core/json.h"

typedef struct pt_warning {
    char pointer[PT_JSON_PATH_MAX]; /* "" for the root */
    char text[PT_WARNING_TEXT];     /* "pointer: message" */
} pt_warning;

static _Thread_local pt_warning tl_warnings[PT_WARNING_MAX];
static _Thread_local size_t tl_count;
static _Thread_local int tl_depth; /* public calls in progress on this thread */

void pt__warning_enter(void)
{
    if (tl_depth++ == 0) tl_count = 0;
}

pt_status pt__warning_leave(pt_status status)
{
    if (tl_depth > 0) --tl_depth;
    return status;
}

void pt__warn(const char *pointer, const char *fmt, ...)
{
    if (tl_count == PT_WARNING_MAX) return;
    const char *where = pointer && pointer[0] ? pointer : "(root)";
    char message[PT_WARNING_TEXT];
    va_list ap;
    va_start(ap, fmt);
    pt__vformat(message, sizeof message, fmt, ap);
    va_end(ap);
    pt_warning *w = &tl_warnings[tl_count];
    int n = snprintf(w->text, sizeof w->text, "%s: %s", where, message);
    if (n < 0) return;
    for (size_t i = 0; i < tl_count; ++i)
        if (strcmp(tl_warnings[i].text, w->text) == 0) return;
    snprintf(w->pointer, sizeof w->pointer, "%s", pointer ? pointer : "");
    ++tl_count;
}

size_t pt_warning_count(void) { return tl_count; }

const char *pt_warning_text(size_t index) { return index < tl_count ? tl_warnings[index].text : ""; }

const char *pt_warning_pointer(size_t index) { return index < tl_count ? tl_warnings[index].pointer : ""; }
