/* Internal: the exporter's pieces (model description, archive, licences). */
#ifndef PT_FMU_MODEL_DESCRIPTION_H
#define PT_FMU_MODEL_DESCRIPTION_H

#include <stdint.h>

#include <powertrain/powertrain.h>
#include <powertrain/status.h>

#include "fmu/buf.h"

/* modelDescription.xml of FMI `fmi` (2 or 3) for a powertrain, the
 * communication step step_s (checked by pt__fmu_check_args) appended to b. */
pt_status pt__fmu_write_model_description(pt_buf *b, const pt_powertrain *p, int fmi, double step_s);
/* fmi 2 or 3, a step in [1e-4, 60] s; the message is prefixed by fn. */
pt_status pt__fmu_check_args(int32_t fmi, double step_s, const char *fn);

/* A zip archive (PKWARE APPNOTE 6.3: stored entries, CRC-32), built in
 * memory: pt__zip_add for each file, then pt__zip_finish appends the central
 * directory; the archive is then zip.out. */
typedef struct pt_zip {
    pt_buf out, dir;
    unsigned entries;
} pt_zip;
void pt__zip_add(pt_zip *z, const char *name, const void *data, size_t n, bool executable);
void pt__zip_finish(pt_zip *z);
void pt__zip_free(pt_zip *z);
/* CRC-32 of ISO 3309 (reflected polynomial 0xEDB88320), as zip uses it */
uint32_t pt__crc32(const void *data, size_t n);

/* The MIT licence text with a copyright line. */
void pt__fmu_mit_licence(pt_buf *b, const char *copyright);

#endif
