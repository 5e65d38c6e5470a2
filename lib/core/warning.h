/* Internal: the thread-local plausibility warnings (see pt_warning_count in
 * powertrain/status.h). Not API.
 *
 * A warning never refuses input: it names the JSON pointer of a value that
 * is valid but physically unlikely, and the likely cause, e.g.
 *   /speed_rad_s: up to 6000 rad/s (57296 rpm): rpm given as rad/s?
 * The list is started anew by the public entry points that build components
 * (pt__component_from_json/_file/_builtin, pt_check_json/_file,
 * pt_sizing_new_from_json/_file) and appended to by the plausibility checks
 * that run after each component is built. */
#ifndef PT_CORE_WARNING_H
#define PT_CORE_WARNING_H

#include <stddef.h>

#include "core/error.h"

#define PT_WARNING_MAX 16    /* warnings kept per call; further ones are dropped */
#define PT_WARNING_TEXT 320  /* bytes of one warning, pointer included */

/* Bracket a public call that builds components: the outermost enter on the
 * thread starts a new list, so the warnings of components built by nested
 * public calls (a study building its powertrains) belong to the outer call.
 * leave returns status, for `return pt__warning_leave(s);` on every path. */
void pt__warning_enter(void);
pt_status pt__warning_leave(pt_status status);

/* Append "pointer: message" (pointer "" reads "(root)"); a warning already
 * in the list (a component built twice in one call) is not repeated.
 * Formatted in the C locale. */
void pt__warn(const char *pointer, const char *fmt, ...) PT_PRINTF(2, 3);

#endif
