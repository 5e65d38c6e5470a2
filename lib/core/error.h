/* Internal: setting the thread-local error. Not API. */
#ifndef PT_CORE_ERROR_H
#define PT_CORE_ERROR_H

#include <stdarg.h>
#include <stddef.h>

#include <powertrain/status.h>

#if defined(__GNUC__)
#define PT_PRINTF(a, b) __attribute__((format(printf, a, b)))
#else
#define PT_PRINTF(a, b)
#endif

/* Record status and a printf-style message (formatted in the C locale) for
 * pt_last_error(); returns status so callers can write
 * `return pt__error(PT_E_RANGE, "...", ...);`. */
pt_status pt__error(pt_status status, const char *fmt, ...) PT_PRINTF(2, 3);

/* vsnprintf in the C locale (the numbers of messages and warnings read the
 * same under any process locale). */
void pt__vformat(char *buf, size_t cap, const char *fmt, va_list ap) PT_PRINTF(3, 0);

/* Prefix the current message with "prefix: " (used to add context). */
pt_status pt__error_prefix(pt_status status, const char *prefix);

/* Shortest text that reads back as exactly x ("1.5", "0.1", "inf", "nan"),
 * independent of the process locale. buf must hold 32 bytes. */
const char *pt__fmt_double(char buf[32], double x);

#endif
