/**
 * @file powertrain/spec.h
 * @brief A vehicle from its spec sheet (conventional, hybrid or BEV): test weight or curb
 *        mass, coast-down A/B/C (or Cd, A and tyre), rated power,
 *        displacement, engine technology, transmission type and gears, axle
 *        and N/V ratios, drive.
 *
 * A document `{"type": "spec_sheet", ...}` (docs/json.md "spec_sheet")
 * becomes a complete "powertrain" document with a generic engine by
 * technology ("model": "generic"), a gearbox from the gear count, the top
 * gear and a typical spread for its type, and documented generic defaults
 * for the rest; the defaults taken are listed in the document's
 * "defaults_notes" (a documentation key, ignored when it is read back).
 * `"powertrain": "hybrid"` adds a motor (the built-in map motor scaled to
 * the peak power) and a battery (built-in Li-ion modules for the usable
 * kWh) in the p2 architecture with rule-based charge sustaining; `"bev"`
 * builds motor, battery and a single-speed reduction without an engine.
 * Nothing is fitted per car. Bad input is refused with the JSON pointer of
 * the spec's key, as every constructor of the library does.
 */
#ifndef POWERTRAIN_SPEC_H
#define POWERTRAIN_SPEC_H

#include <stddef.h>
#include <stdint.h>
#include <powertrain/export.h>
#include <powertrain/powertrain.h>
#include <powertrain/status.h>

PT_BEGIN_DECLS

/**
 * The powertrain document a spec sheet builds (pretty-printed JSON, with
 * "defaults_notes").
 * @param[out] buf caller buffer for the text (may be NULL when cap is 0)
 * @param[in] cap capacity of buf in bytes
 * @param[out] needed bytes needed including the NUL (may be NULL)
 * @param[in] json the spec sheet document (UTF-8, not necessarily NUL-terminated)
 * @param[in] len its length in bytes
 * @return PT_OK; PT_E_BUFFER_TOO_SMALL (*needed set); PT_E_PARSE, PT_E_SCHEMA,
 *         PT_E_RANGE for a bad document (the message names the JSON pointer);
 *         PT_E_INVALID_ARG for a NULL json; PT_E_NOMEM.
 * @since 0.1
 */
PT_API pt_status pt_spec_to_powertrain_json(char *buf, size_t cap, size_t *needed, const char *json, size_t len);

/**
 * Build a powertrain from a spec sheet document (as
 * pt_powertrain_new_from_json() of pt_spec_to_powertrain_json()'s text).
 * @param[out] out the new powertrain (NULL on failure); free with pt_powertrain_free()
 * @param[in] json the spec sheet document
 * @param[in] len its length in bytes
 * @return PT_OK; the statuses of pt_spec_to_powertrain_json() and of
 *         pt_powertrain_new_from_json().
 * @since 0.1
 */
PT_API pt_status pt_powertrain_new_from_spec_json(pt_powertrain **out, const char *json, size_t len);

PT_END_DECLS

#endif
