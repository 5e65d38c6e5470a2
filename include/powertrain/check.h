/**
 * @file powertrain/check.h
 * @brief Validate any JSON document the library reads and say what it is.
 *
 * The document's "type" key selects the model ("vehicle", "engine", ...);
 * the document is built exactly as its constructor would build it and then
 * released, so a document that passes here is accepted by that constructor.
 */
#ifndef POWERTRAIN_CHECK_H
#define POWERTRAIN_CHECK_H

#include <stddef.h>
#include <powertrain/export.h>
#include <powertrain/status.h>

PT_BEGIN_DECLS

/**
 * Validate a JSON document and describe it by its key figures, e.g.
 * "engine (map) \"FC_SI41_emis\": 41.0 kW at 5700 rpm (596.9 rad/s), ...":
 * one line, and for a powertrain one more line per component ("\n  engine:
 * ..."), so that a glance catches a value in the wrong unit. Plausibility
 * warnings are recorded for pt_warning_count() / pt_warning_text().
 * @param[out] buf,cap,needed  caller buffer for the description
 * @param[in]  json,len        the document (UTF-8, need not be NUL-terminated)
 * A document without "type" that patches a built-in entry, {"builtin": NAME,
 * ...keys}, has that entry's type.
 * @return PT_OK; PT_E_PARSE, PT_E_SCHEMA, PT_E_RANGE, ... as the constructor
 *         of its type would; PT_E_SCHEMA for a missing or unknown "type";
 *         PT_E_BUFFER_TOO_SMALL with *needed set (the document was valid).
 * @since 0.1
 */
PT_API pt_status pt_check_json(char *buf, size_t cap, size_t *needed, const char *json, size_t len);

/** As pt_check_json() for a file (UTF-8, at most 64 MiB); PT_E_IO if unreadable. @since 0.1 */
PT_API pt_status pt_check_file(char *buf, size_t cap, size_t *needed, const char *path);

/**
 * As pt_check_json(), and the number of plausibility warnings the document
 * raised (values that are valid but physically unlikely, e.g. speeds in rpm
 * given as rad/s); read each with pt_warning_text(). A document with
 * warnings is still valid: the status is the one pt_check_json() returns.
 * pt_check_json() records the same warnings; this form only saves the call
 * to pt_warning_count() (SQLite's rule: a signature never changes, a
 * sibling is added).
 * @param[out] buf,cap,needed   caller buffer for the description
 * @param[out] out_warnings     the number of warnings (0 on failure before
 *                              any component was built); may be NULL
 * @param[in]  json,len         the document
 * @return as pt_check_json().
 * @since 0.1
 */
PT_API pt_status pt_check_json_v2(char *buf, size_t cap, size_t *needed, size_t *out_warnings, const char *json,
                                  size_t len);

/** As pt_check_json_v2() for a file; as pt_check_file() otherwise. @since 0.1 */
PT_API pt_status pt_check_file_v2(char *buf, size_t cap, size_t *needed, size_t *out_warnings, const char *path);

/**
 * The document types pt_check_json() knows, as a comma-separated list.
 * @return a static string. @since 0.1
 */
PT_API const char *pt_check_types(void);

PT_END_DECLS

#endif /* POWERTRAIN_CHECK_H */
