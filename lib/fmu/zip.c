/* A zip writer for FMU archives: stored entries only (FMI allows either
 * stored or deflated), CRC-32, fixed timestamps (1980-01-01 00:00) so an
 * export is reproducible. Layout from PKWARE's APPNOTE.TXT 6.3, sections
 * 4.3.7 (local file header), 4.3.12 (central directory header) and 4.3.16
 * (end of central directory record). */
#include <stdbool.h>
#include <string.h>

#include "fmu/model_description.h"

uint32_t pt__crc32(const void *data, size_t n)
{
    uint32_t table[256];
    for (uint32_t k = 0; k < 256; ++k) {
        uint32_t c = k;
        for (int j = 0; j < 8; ++j) c = c & 1u ? 0xEDB88320u ^ (c >> 1) : c >> 1;
        table[k] = c;
    }
    const unsigned char *b = data;
    uint32_t c = 0xFFFFFFFFu;
    for (size_t k = 0; k < n; ++k) c = table[(c ^ b[k]) & 0xFFu] ^ (c >> 8);
    return c ^ 0xFFFFFFFFu;
}

static void u16(pt_buf *b, unsigned v)
{
    unsigned char x[2] = {(unsigned char)(v & 0xFF), (unsigned char)((v >> 8) & 0xFF)};
    pt__buf_add(b, x, 2);
}

static void u32(pt_buf *b, uint32_t v)
{
    u16(b, v & 0xFFFFu);
    u16(b, v >> 16);
}

#define DOS_DATE_1980 ((0u << 9) | (1u << 5) | 1u) /* 1980-01-01 */

void pt__zip_add(pt_zip *z, const char *name, const void *data, size_t n, bool executable)
{
    uint32_t crc = pt__crc32(data, n), offset = (uint32_t)z->out.n;
    unsigned name_len = (unsigned)strlen(name);
    /* local file header */
    u32(&z->out, 0x04034b50u);
    u16(&z->out, 20); /* version needed: 2.0 */
    u16(&z->out, 0);  /* flags */
    u16(&z->out, 0);  /* method: stored */
    u16(&z->out, 0);  /* time 00:00 */
    u16(&z->out, DOS_DATE_1980);
    u32(&z->out, crc);
    u32(&z->out, (uint32_t)n);
    u32(&z->out, (uint32_t)n);
    u16(&z->out, name_len);
    u16(&z->out, 0); /* extra field length */
    pt__buf_add(&z->out, name, name_len);
    pt__buf_add(&z->out, data, n);
    /* its central directory header */
    u32(&z->dir, 0x02014b50u);
    u16(&z->dir, (3u << 8) | 20u); /* made by: Unix, 2.0 (the mode below is Unix's) */
    u16(&z->dir, 20);
    u16(&z->dir, 0);
    u16(&z->dir, 0);
    u16(&z->dir, 0);
    u16(&z->dir, DOS_DATE_1980);
    u32(&z->dir, crc);
    u32(&z->dir, (uint32_t)n);
    u32(&z->dir, (uint32_t)n);
    u16(&z->dir, name_len);
    u16(&z->dir, 0); /* extra */
    u16(&z->dir, 0); /* comment */
    u16(&z->dir, 0); /* disk */
    u16(&z->dir, 0); /* internal attributes */
    u32(&z->dir, (uint32_t)(executable ? 0100755u : 0100644u) << 16); /* regular file, rwxr-xr-x or rw-r--r-- */
    u32(&z->dir, offset);
    pt__buf_add(&z->dir, name, name_len);
    ++z->entries;
}

void pt__zip_finish(pt_zip *z)
{
    uint32_t dir_offset = (uint32_t)z->out.n, dir_size = (uint32_t)z->dir.n;
    pt__buf_add(&z->out, z->dir.p, z->dir.n);
    u32(&z->out, 0x06054b50u);
    u16(&z->out, 0);
    u16(&z->out, 0);
    u16(&z->out, z->entries);
    u16(&z->out, z->entries);
    u32(&z->out, dir_size);
    u32(&z->out, dir_offset);
    u16(&z->out, 0); /* comment length */
    if (z->dir.failed) z->out.failed = true;
}

void pt__zip_free(pt_zip *z)
{
    pt__buf_free(&z->out);
    pt__buf_free(&z->dir);
}
