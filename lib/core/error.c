/* The thread-local error message and locale-independent number formatting. */
#include "error.h"

#include <locale.h>
#include <math.h>
#include <pthread.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define PT_ERROR_CAP 1024

static _Thread_local char tl_message[PT_ERROR_CAP];
static _Thread_local pt_status tl_status = PT_OK;

/* One "C" numeric locale, created once and then only read. */
static locale_t c_locale;
static pthread_once_t c_locale_once = PTHREAD_ONCE_INIT;
static void make_c_locale(void) { c_locale = newlocale(LC_NUMERIC_MASK, "C", (locale_t)0); }

static locale_t enter_c_locale(void)
{
    pthread_once(&c_locale_once, make_c_locale);
    return c_locale ? uselocale(c_locale) : (locale_t)0;
}

static void leave_c_locale(locale_t previous)
{
    if (previous) uselocale(previous);
}

const char *pt_last_error(void) { return tl_message; }
pt_status pt_last_status(void) { return tl_status; }

void pt_clear_error(void)
{
    tl_message[0] = '\0';
    tl_status = PT_OK;
}

void pt__vformat(char *buf, size_t cap, const char *fmt, va_list ap)
{
    locale_t previous = enter_c_locale();
    vsnprintf(buf, cap, fmt, ap);
    leave_c_locale(previous);
}

/* Copy src into the message with control characters (C0, DEL and the C1
 * range U+0080..U+009F) escaped as \xNN / \u00NN, so that names and keys
 * from a file cannot drive a terminal (issue 20). */
static void set_message(const char *src)
{
    char out[PT_ERROR_CAP];
    size_t n = 0;
    for (const unsigned char *p = (const unsigned char *)src; *p && n + 7 < sizeof out; ++p) {
        if (*p < 0x20 || *p == 0x7f) {
            n += (size_t)snprintf(out + n, sizeof out - n, "\\x%02x", *p);
        } else if (*p == 0xc2 && p[1] >= 0x80 && p[1] <= 0x9f) {
            n += (size_t)snprintf(out + n, sizeof out - n, "\\u%04x", p[1]);
            ++p;
        } else {
            out[n++] = (char)*p;
        }
    }
    out[n] = '\0';
    memcpy(tl_message, out, n + 1);
}

pt_status pt__error(pt_status status, const char *fmt, ...)
{
    char tmp[PT_ERROR_CAP];
    va_list ap;
    va_start(ap, fmt);
    pt__vformat(tmp, sizeof tmp, fmt, ap);
    va_end(ap);
    set_message(tmp);
    tl_status = status;
    return status;
}

pt_status pt__error_prefix(pt_status status, const char *prefix)
{
    char tmp[PT_ERROR_CAP];
    snprintf(tmp, sizeof tmp, "%s: %s", prefix, tl_message);
    set_message(tmp);
    tl_status = status;
    return status;
}

const char *pt__fmt_double(char buf[32], double x)
{
    if (isnan(x)) return strcpy(buf, "nan");
    if (isinf(x)) return strcpy(buf, x > 0 ? "inf" : "-inf");
    locale_t previous = enter_c_locale();
    for (int precision = 15; precision <= 17; ++precision) {
        snprintf(buf, 32, "%.*g", precision, x);
        if (strtod(buf, NULL) == x) break;
    }
    leave_c_locale(previous);
    return buf;
}
