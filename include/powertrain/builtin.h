/**
 * @file powertrain/builtin.h
 * @brief The built-in component data and drive cycles, available by name.
 *
 * Built-in entries (ADVISOR-derived maps, standard cycles) need no file: a
 * JSON value `"engine": "engine_si41_geo_1l"` (or `{"builtin": "...", ...}`
 * where a component accepts scaling keys) names one wherever a component is
 * accepted. Their provenance and licences are in docs/data.md.
 */
#ifndef POWERTRAIN_BUILTIN_H
#define POWERTRAIN_BUILTIN_H

#include <stddef.h>
#include <powertrain/export.h>
#include <powertrain/status.h>

PT_BEGIN_DECLS

/** Number of built-in entries. @since 0.1 */
PT_API size_t pt_builtin_count(void);

/**
 * Describe entry `index` (0 <= index < pt_builtin_count()).
 * @param[out] out_kind    "engine", "motor", "battery", "cycle", ... (static string)
 * @param[out] out_name    its name, e.g. "engine_si41_geo_1l" (static string)
 * @param[out] out_summary one line (static string)
 * Any out pointer may be NULL.
 * @return PT_OK; PT_E_NOT_FOUND for an index out of range.
 * @since 0.1
 */
PT_API pt_status pt_builtin_info(const char **out_kind, const char **out_name, const char **out_summary,
                                 size_t index);

/**
 * Copy the text (JSON, or CSV for cycles) of a built-in entry into buf.
 * @param[in] kind  the kind, or NULL for any
 * @return PT_OK; PT_E_NOT_FOUND for an unknown name (the message lists the
 *         names of that kind); PT_E_BUFFER_TOO_SMALL with *needed set.
 * @since 0.1
 */
PT_API pt_status pt_builtin_text(char *buf, size_t cap, size_t *needed, const char *kind, const char *name);

PT_END_DECLS

#endif /* POWERTRAIN_BUILTIN_H */
