/**
 * @file powertrain.h
 * @brief libpowertrain: vehicle powertrain simulation and hybrid energy
 *        management, behind a stable C ABI. Include this one header.
 *
 * Conventions that hold for every function unless its comment says otherwise:
 *
 * - **Status.** Fallible functions return ::pt_status; PT_OK is 0, errors are
 *   negative. On failure every `out` handle is set to NULL (never a
 *   half-built object) and pt_last_error() says what went wrong.
 * - **Outputs first.** Output parameters come first and are named `out...`.
 * - **Ownership.** Inputs (arrays, strings, JSON text) are copied during the
 *   call; the caller keeps ownership of what it passed. A handle returned
 *   through `**out` is owned by the caller and released with its
 *   `pt_<object>_free()`, which accepts NULL. Strings and arrays come out
 *   into caller buffers with a capacity and a `needed` size; when the buffer
 *   is too small the call returns PT_E_BUFFER_TOO_SMALL with `*needed` set.
 *   The caller never free()s library memory.
 * - **Units.** SI inside (m, s, kg, N, N·m, rad/s, W, J, A, V, Ω); JSON keys
 *   and parameter names carry their unit (`mass_kg`, `speed_rad_s`); km/h and
 *   rpm only where named so.
 * - **Threads.** There is no mutable global state except the thread-local
 *   error message. Components are immutable after construction and may be
 *   shared read-only by any number of threads. Other handles (simulations,
 *   solvers) are used by one thread at a time; distinct handles run
 *   concurrently. The floating-point environment and the locale are left as
 *   found; JSON numbers parse and print the same under any locale.
 * - **Versions.** 0.x releases may change the ABI at a minor release (the
 *   soname is libpowertrain.so.0); from 1.0 the soname is the major version.
 *   Every symbol documents the release that added it with `@since`.
 */
#ifndef POWERTRAIN_H
#define POWERTRAIN_H

#include <powertrain/export.h>
#include <powertrain/status.h>
#include <powertrain/param.h>
#include <powertrain/version.h>
#include <powertrain/table.h>
#include <powertrain/builtin.h>
#include <powertrain/check.h>
#include <powertrain/dp.h>
#include <powertrain/vehicle.h>
#include <powertrain/gearbox.h>
#include <powertrain/clutch.h>
#include <powertrain/coupler.h>
#include <powertrain/planetary.h>
#include <powertrain/cycle.h>
#include <powertrain/motor.h>
#include <powertrain/battery.h>
#include <powertrain/engine.h>

#include <powertrain/powertrain.h>
#include <powertrain/perf.h>
#include <powertrain/sim.h>
#include <powertrain/backward.h>
#include <powertrain/dpmodel.h>
#include <powertrain/sizing.h>
#include <powertrain/spec.h>
#include <powertrain/batch.h>
#include <powertrain/fmu.h>

#endif /* POWERTRAIN_H */
