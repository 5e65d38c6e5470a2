/* The exporter's growable buffer (buf.h). */
#include "fmu/buf.h"

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static bool reserve(pt_buf *b, size_t more)
{
    if (b->failed) return false;
    if (b->n + more + 1 <= b->cap) return true;
    size_t cap = b->cap ? b->cap : 4096;
    while (b->n + more + 1 > cap) cap *= 2;
    char *p = realloc(b->p, cap);
    if (!p) {
        b->failed = true;
        return false;
    }
    b->p = p;
    b->cap = cap;
    return true;
}

void pt__buf_add(pt_buf *b, const void *data, size_t n)
{
    if (!reserve(b, n)) return;
    if (n) memcpy(b->p + b->n, data, n);
    b->n += n;
    b->p[b->n] = 0;
}

void pt__buf_printf(pt_buf *b, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    char small[256];
    int k = vsnprintf(small, sizeof small, fmt, ap);
    va_end(ap);
    if (k < 0) {
        b->failed = true;
        return;
    }
    if ((size_t)k < sizeof small) {
        pt__buf_add(b, small, (size_t)k);
        return;
    }
    if (!reserve(b, (size_t)k)) return;
    va_start(ap, fmt);
    vsnprintf(b->p + b->n, (size_t)k + 1, fmt, ap);
    va_end(ap);
    b->n += (size_t)k;
}

void pt__buf_xml(pt_buf *b, const char *t)
{
    for (; *t; ++t) {
        switch (*t) {
        case '&': pt__buf_add(b, "&amp;", 5); break;
        case '<': pt__buf_add(b, "&lt;", 4); break;
        case '>': pt__buf_add(b, "&gt;", 4); break;
        case '"': pt__buf_add(b, "&quot;", 6); break;
        case '\'': pt__buf_add(b, "&apos;", 6); break;
        default:
            /* control characters are not allowed in XML 1.0 attributes */
            if ((unsigned char)*t < 0x20) pt__buf_add(b, " ", 1);
            else pt__buf_add(b, t, 1);
        }
    }
}

void pt__buf_free(pt_buf *b)
{
    free(b->p);
    *b = (pt_buf){0};
}
