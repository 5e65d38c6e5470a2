/* Internal: a growable byte buffer for the exporter (the model description
 * and the archive are built in memory; export is never a hot path). A
 * failed allocation sets `failed` and later additions are dropped. */
#ifndef PT_FMU_BUF_H
#define PT_FMU_BUF_H

#include <stdbool.h>
#include <stddef.h>

#include "core/error.h"

typedef struct pt_buf {
    char *p;
    size_t n, cap;
    bool failed;
} pt_buf;

void pt__buf_add(pt_buf *b, const void *data, size_t n);
void pt__buf_printf(pt_buf *b, const char *fmt, ...) PT_PRINTF(2, 3);
/* text with & < > " ' as XML entities (for attribute values) */
void pt__buf_xml(pt_buf *b, const char *text);
void pt__buf_free(pt_buf *b);

#endif
