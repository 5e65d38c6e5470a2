/**
 * @file powertrain/fmu.h
 * @brief Export a powertrain as an FMI 3.0 or FMI 2.0 co-simulation FMU
 *        (Functional Mock-up Unit) for test benches and simulators.
 *
 * The FMU (docs/fmu.md) is a zip archive: modelDescription.xml (the
 * variables of the stepping API, include/powertrain/sim.h, with SI units),
 * one binary that serves any vehicle (binaries/x86_64-linux/powertrain.so
 * for FMI 3, binaries/linux64/powertrain.so for FMI 2, with libcjson.so.1
 * beside it), resources/ with the vehicle's JSON, and documentation/ with
 * the licences. The FMU steps the same pt_sim as the C API, so its outputs
 * equal pt_sim's bit for bit.
 *
 * The binaries are found in $PT_FMU_DIR when set (only there), else in
 * powertrain/fmu/ beside the shared library (an installed libdir), else in
 * the build tree the library was built in.
 */
#ifndef POWERTRAIN_FMU_H
#define POWERTRAIN_FMU_H

#include <stddef.h>
#include <stdint.h>
#include <powertrain/export.h>
#include <powertrain/powertrain.h>
#include <powertrain/status.h>

PT_BEGIN_DECLS

/**
 * Write an FMU of a powertrain.
 * @param[in] path         the .fmu file to write (replaced if it exists)
 * @param[in] powertrain   the vehicle (copied into the archive as JSON)
 * @param[in] fmi_version  3 or 2
 * @param[in] step_s       the communication step, s, in [0.0001, 60]
 *                         (DefaultExperiment stepSize); the internal step is
 *                         the largest step <= 10 ms dividing it
 * @return PT_OK; PT_E_INVALID_ARG for NULL; PT_E_RANGE for a bad version or
 *         step; PT_E_NOT_FOUND when the FMU binaries are not found (the
 *         message names the places tried); PT_E_IO when a file cannot be
 *         read or written (nothing is left at path); PT_E_NOMEM.
 * @since 0.1
 */
PT_API pt_status pt_fmu_export(const char *path, const pt_powertrain *powertrain, int32_t fmi_version, double step_s);

/**
 * The modelDescription.xml an export would write, into a caller buffer.
 * @param[out] buf     cap bytes (NUL-terminated), or NULL with cap 0 to query
 * @param[out] needed  the size with the NUL (may be NULL)
 * @return PT_OK; PT_E_BUFFER_TOO_SMALL with *needed set; PT_E_RANGE and
 *         PT_E_INVALID_ARG as pt_fmu_export(); PT_E_NOMEM.
 * @since 0.1
 */
PT_API pt_status pt_fmu_model_description(char *buf, size_t cap, size_t *needed, const pt_powertrain *powertrain,
                                          int32_t fmi_version, double step_s);

PT_END_DECLS

#endif /* POWERTRAIN_FMU_H */
