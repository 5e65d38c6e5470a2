/**
 * @file powertrain/powertrain.h
 * @brief A whole powertrain: the vehicle, its components and how they
 *        connect, built from one JSON vehicle file; and its quasi-static
 *        operating point, the model shared by the performance analyses, the
 *        cycle simulation and the DP.
 *
 * Architectures (the JSON key "architecture"):
 * - "bev": motor -> gearbox -> wheels; battery.
 * - "conventional": engine -> (clutch) -> gearbox -> wheels.
 * - "torque_coupled": engine and motor into a torque coupler
 *   (T3 = S1 T1 + S2 T2, paper 000) -> gearbox -> wheels; battery.
 * - "p2": engine -> engine clutch -> motor on the gearbox input shaft ->
 *   gearbox -> wheels (the TMED of paper 001); battery.
 * - "series": engine -> generator -> battery bus -> motor -> gearbox -> wheels.
 * - "planetary": speed coupling (paper 002): engine -> gearbox -> the carrier
 *   of a planetary set per side, a motor on each sun, the rings drive the
 *   sprockets (or wheels); "sides" sets 1 or 2 identical sets.
 * Each needs the components it names; a missing one is refused with a
 * message naming it ("/engine: required for architecture \"p2\"").
 */
#ifndef POWERTRAIN_POWERTRAIN_H
#define POWERTRAIN_POWERTRAIN_H

#include <stddef.h>
#include <stdint.h>
#include <powertrain/export.h>
#include <powertrain/param.h>
#include <powertrain/status.h>
#include <powertrain/battery.h>
#include <powertrain/engine.h>
#include <powertrain/gearbox.h>
#include <powertrain/motor.h>
#include <powertrain/vehicle.h>

PT_BEGIN_DECLS

/** Opaque powertrain; immutable after construction. @since 0.1 */
typedef struct pt_powertrain pt_powertrain;

/** Architectures (the JSON "architecture" keys): X(ENUM, value, "name", "unit", "doc"). @since 0.1 */
#define PT_ARCHITECTURE_LIST(X)                                                                          \
    X(PT_ARCH_BEV, 0, "bev", "", "battery electric: motor only")                                         \
    X(PT_ARCH_CONVENTIONAL, 1, "conventional", "", "engine only")                                        \
    X(PT_ARCH_TORQUE_COUPLED, 2, "torque_coupled", "", "parallel: engine and motor on a torque coupler") \
    X(PT_ARCH_P2, 3, "p2", "", "parallel: the motor between clutch and gearbox")                         \
    X(PT_ARCH_SERIES, 4, "series", "", "series: engine-generator set, the motor drives")                 \
    X(PT_ARCH_PLANETARY, 5, "planetary", "", "power split through a planetary gear set")

/** The enum of PT_ARCHITECTURE_LIST. @since 0.1 */
typedef enum pt_architecture {
#define PT_ARCHITECTURE_LIST_ENUM_(e, v, name, unit, doc) e = v,
    PT_ARCHITECTURE_LIST(PT_ARCHITECTURE_LIST_ENUM_)
#undef PT_ARCHITECTURE_LIST_ENUM_
} pt_architecture;

/** Operating modes of a powertrain for the performance analyses. X(ENUM, value, "name", "unit", "doc"). @since 0.1 */
#define PT_DRIVE_MODE_LIST(X)                                                                       \
    X(PT_DRIVE_ELECTRIC, 0, "electric", "", "motor only")                                           \
    X(PT_DRIVE_ENGINE, 1, "engine", "", "engine only")                                              \
    X(PT_DRIVE_HYBRID, 2, "hybrid", "", "both at full load")

/** The enum of PT_DRIVE_MODE_LIST. @since 0.1 */
typedef enum pt_drive_mode {
#define PT_DRIVE_MODE_LIST_ENUM_(e, v, name, unit, doc) e = v,
    PT_DRIVE_MODE_LIST(PT_DRIVE_MODE_LIST_ENUM_)
#undef PT_DRIVE_MODE_LIST_ENUM_
} pt_drive_mode;

/**
 * Channels of an operating point (pt_powertrain_operating_point()); the
 * values are SI. Mode is one of ::pt_op_mode, infeasible one of
 * ::pt_op_reason (0 feasible).
 * X(ENUM, value, "name", "unit", "doc"), see powertrain/param.h.
 * @since 0.1
 */
#define PT_OP_CHANNEL_LIST(X)                                                                           \
    X(PT_OP_WHEEL_SPEED, 0, "wheel_speed_rad_s", "rad/s", "rad/s")                                      \
    X(PT_OP_WHEEL_TORQUE, 1, "wheel_torque_nm", "N.m", "N m, demand at the wheels")                     \
    X(PT_OP_ENGINE_SPEED, 2, "engine_speed_rad_s", "rad/s", "rad/s (0 when off)")                       \
    X(PT_OP_ENGINE_TORQUE, 3, "engine_torque_nm", "N.m", "N m")                                         \
    X(PT_OP_FUEL_RATE, 4, "fuel_rate_g_s", "g/s", "g/s")                                                \
    X(PT_OP_MOTOR_SPEED, 5, "motor_speed_rad_s", "rad/s", "rad/s")                                      \
    X(PT_OP_MOTOR_TORQUE, 6, "motor_torque_nm", "N.m", "N m")                                           \
    X(PT_OP_MOTOR_POWER, 7, "motor_power_w", "W", "W electrical, + consumed")                           \
    X(PT_OP_GENERATOR_POWER, 8, "generator_power_w", "W", "W electrical, - delivered (series)")         \
    X(PT_OP_BATTERY_POWER, 9, "battery_power_w", "W",                                                   \
      "W at the terminals, + discharge, accessories included")                                          \
    X(PT_OP_BRAKE_TORQUE, 10, "brake_torque_nm", "N.m", "N m of friction braking at the wheels (>= 0)") \
    X(PT_OP_CLUTCH_LOSS, 11, "clutch_loss_w", "W", "W dissipated by a slipping clutch")                 \
    X(PT_OP_ENGINE_ON, 12, "engine_on", "", "0 or 1")                                                   \
    X(PT_OP_MODE, 13, "mode", "", "a ::pt_op_mode")                                                     \
    X(PT_OP_INFEASIBLE, 14, "infeasible", "", "a ::pt_op_reason")

/** The enum of PT_OP_CHANNEL_LIST. @since 0.1 */
typedef enum pt_op_channel {
#define PT_OP_CHANNEL_LIST_ENUM_(e, v, name, unit, doc) e = v,
    PT_OP_CHANNEL_LIST(PT_OP_CHANNEL_LIST_ENUM_)
#undef PT_OP_CHANNEL_LIST_ENUM_
    PT_OP_CHANNEL_COUNT = 15
} pt_op_channel;

/**
 * Paper 002's five operating modes, and standstill, braking:
 * X(ENUM, value, "name", "unit", "doc").
 * @since 0.1
 */
#define PT_OP_MODE_LIST(X)                                                                          \
    X(PT_MODE_STANDSTILL, 0, "standstill", "", "standstill")                                        \
    X(PT_MODE_ENGINE_ONLY, 1, "engine_only", "", "engine only")                                     \
    X(PT_MODE_MOTOR_ONLY, 2, "motor_only", "", "motor only")                                        \
    X(PT_MODE_HYBRID, 3, "hybrid", "", "hybrid: engine and motor drive")                            \
    X(PT_MODE_CHARGING, 4, "charging", "", "the engine drives and charges the battery")             \
    X(PT_MODE_REGEN, 5, "regen", "", "regenerative braking")                                        \
    X(PT_MODE_BRAKING, 6, "braking", "", "friction brakes only")

/** The enum of PT_OP_MODE_LIST. @since 0.1 */
typedef enum pt_op_mode {
#define PT_OP_MODE_LIST_ENUM_(e, v, name, unit, doc) e = v,
    PT_OP_MODE_LIST(PT_OP_MODE_LIST_ENUM_)
#undef PT_OP_MODE_LIST_ENUM_
} pt_op_mode;

/**
 * Why an operating point is infeasible: X(ENUM, value, "name", "unit",
 * "doc"); the doc is the text messages use.
 * @since 0.1
 */
#define PT_OP_REASON_LIST(X)                                                                        \
    X(PT_OP_FEASIBLE, 0, "feasible", "", "feasible")                                                \
    X(PT_OP_ENGINE_TORQUE_LIMIT, 1, "engine_torque_limit", "", "engine torque limit")               \
    X(PT_OP_ENGINE_SPEED_LIMIT, 2, "engine_speed_limit", "", "engine speed limit")                  \
    X(PT_OP_MOTOR_TORQUE_LIMIT, 3, "motor_torque_limit", "", "motor torque limit")                  \
    X(PT_OP_MOTOR_SPEED_LIMIT, 4, "motor_speed_limit", "", "motor speed limit")                     \
    X(PT_OP_GENERATOR_LIMIT, 5, "generator_limit", "", "generator limit")                           \
    X(PT_OP_CONTROL_RANGE, 6, "control_range", "", "control out of range")                          \
    X(PT_OP_BATTERY_LIMIT, 7, "battery_limit", "", "battery limit")                                 \
    X(PT_OP_TURN_NOT_DRIVABLE, 8, "turn_not_drivable", "", "turn not drivable (skid or rollover)")

/**
 * The enum of PT_OP_REASON_LIST. PT_OP_CONTROL_RANGE: the control value
 * means nothing here; PT_OP_BATTERY_LIMIT is set by the layers that know
 * the SOC; PT_OP_TURN_NOT_DRIVABLE by the DP of a tracked vehicle's turns.
 * @since 0.1
 */
typedef enum pt_op_reason {
#define PT_OP_REASON_LIST_ENUM_(e, v, name, unit, doc) e = v,
    PT_OP_REASON_LIST(PT_OP_REASON_LIST_ENUM_)
#undef PT_OP_REASON_LIST_ENUM_
} pt_op_reason;

/**
 * Build a powertrain from a JSON vehicle file (see docs/json.md
 * "powertrain"): the vehicle, its components by value or by built-in name,
 * and the architecture.
 * @return PT_OK; PT_E_PARSE, PT_E_SCHEMA, PT_E_RANGE, PT_E_NOT_FOUND with
 *         the JSON pointer of the bad value; PT_E_UNSUPPORTED for a
 *         combination the architecture cannot use; PT_E_INVALID_ARG; PT_E_NOMEM.
 * @since 0.1
 */
PT_API pt_status pt_powertrain_new_from_json(pt_powertrain **out, const char *json, size_t len);

/** As pt_powertrain_new_from_json() from a file; PT_E_IO if unreadable. @since 0.1 */
PT_API pt_status pt_powertrain_new_from_file(pt_powertrain **out, const char *path);

/**
 * A built-in example vehicle by name (`powertrain list`: kind "powertrain"),
 * e.g. "paper001_tmed_phev".
 * @return PT_OK; PT_E_NOT_FOUND (the message lists the names); PT_E_INVALID_ARG.
 * @since 0.1
 */
PT_API pt_status pt_powertrain_new_builtin(pt_powertrain **out, const char *name);

/**
 * The one opener of a powertrain by what a user names (the CLI, the Python
 * bindings and sizing studies use it): `what` is an inline JSON document
 * when it starts with '{'; else a file if one exists at that path (relative
 * paths under `base_dir` when it is not NULL or ""); else a built-in name.
 * A document of "type": "spec_sheet" builds the powertrain of that spec sheet
 * (pt_powertrain_new_from_spec_json()).
 * @return as pt_powertrain_new_from_json(), messages prefixed with the file;
 *         PT_E_IO when `what` looks like a path (a '/', or ends in ".json")
 *         and cannot be read; PT_E_NOT_FOUND (listing the built-ins) when it
 *         is neither a file nor a built-in name; PT_E_INVALID_ARG for NULL.
 * @since 0.1
 */
PT_API pt_status pt_powertrain_open(pt_powertrain **out, const char *what, const char *base_dir);

/** Free; NULL is accepted. @since 0.1 */
PT_API void pt_powertrain_free(pt_powertrain *powertrain);

/**
 * The powertrain as JSON (every component written out in full): building
 * from it gives the same model.
 * @return PT_OK; PT_E_BUFFER_TOO_SMALL with *needed set; PT_E_NOMEM.
 * @since 0.1
 */
PT_API pt_status pt_powertrain_to_json(char *buf, size_t cap, size_t *needed, const pt_powertrain *powertrain);

/**
 * The components of a powertrain, borrowed: valid while the powertrain
 * lives, never freed by the caller, immutable (safe to query from any
 * thread). NULL outputs are skipped; a component the architecture lacks
 * comes back NULL.
 * @return PT_OK; PT_E_INVALID_ARG for a NULL powertrain.
 * @since 0.1
 */
PT_API pt_status pt_powertrain_components(const pt_vehicle **out_vehicle, const pt_engine **out_engine,
                                          const pt_motor **out_motor, const pt_battery **out_battery,
                                          const pt_gearbox **out_gearbox, const pt_powertrain *powertrain);

/** Architecture and number of gears. Either output may be NULL. @since 0.1 */
PT_API pt_status pt_powertrain_info(pt_architecture *out_architecture, int32_t *out_gears,
                                    const pt_powertrain *powertrain);

/**
 * Whether the powertrain can run in a drive mode (electric needs a motor,
 * engine an engine, hybrid both driving the wheels in parallel). The
 * planetary has electric (engine off, carrier locked) and hybrid (engine
 * driving, the motor holding the reaction torque and setting the speeds),
 * no engine mode: without the motor's reaction torque the ring carries none
 * (paper 002 eq. 19).
 * @return PT_OK with *out_available 0 or 1.
 * @since 0.1
 */
PT_API pt_status pt_powertrain_has_mode(int32_t *out_available, const pt_powertrain *powertrain, pt_drive_mode mode);

/**
 * The quasi-static operating point at a vehicle speed, acceleration and
 * grade in a gear (1-based) with a control value:
 * - torque_coupled and p2: the share of the gearbox input torque taken by
 *   the motor (1 electric, 0 engine only, < 0 the engine also charges);
 *   when braking, the share of the braking torque regenerated (the rest
 *   is friction braking);
 * - series: the engine power as a fraction of its rated power (on its
 *   optimal operating line; 0 engine off); when braking, the regenerated share;
 * - planetary: the motor speed as a fraction of its maximum speed, in
 *   [-1, 1] (paper 002's control; the engine speed follows from eq. 18);
 *   a value <= -2 stops the engine and locks the carrier (motor only);
 * - bev and conventional: the regenerated share when braking (bev), unused otherwise.
 * Fills out_values[c] for every ::pt_op_channel c < cap.
 * @return PT_OK (an infeasible point is a result: see PT_OP_INFEASIBLE);
 *         PT_E_RANGE for a gear out of range, a speed outside [0, 200] m/s,
 *         an acceleration outside [-100, 100] m/s^2, a grade outside [-1, 1]
 *         or a non-finite control; PT_E_INTERNAL should a channel come out
 *         non-finite (never seen: every channel is checked);
 *         PT_E_INVALID_ARG for NULL.
 * @since 0.1
 */
PT_API pt_status pt_powertrain_operating_point(double *out_values, size_t cap, const pt_powertrain *powertrain,
                                               double speed_m_s, double accel_m_s2, double grade, int32_t gear,
                                               double control);

/**
 * Largest tractive force at the wheels in a drive mode and gear at a speed
 * (full load of the power sources that mode uses, through the gearbox and
 * coupler efficiencies); 0 beyond a speed limit. Planetary: the sprocket
 * force at the best motor speed (hybrid: the largest, over the motor speeds
 * that keep the engine within its speed range, of the ring torque both the
 * engine's full load and the motor's peak reaction torque allow; see
 * docs/models.md), 0 where the gear cannot keep the engine in that range.
 * @param[out] out_force_n  the force
 * @param[out] out_limit    a ::pt_op_reason naming what bounds it (0: torque
 *                          at full load; a speed limit beyond the top speed)
 * @return PT_OK; PT_E_UNSUPPORTED for a mode the powertrain lacks;
 *         PT_E_RANGE for a bad gear or speed.
 * @since 0.1
 */
PT_API pt_status pt_powertrain_max_tractive_force(double *out_force_n, int32_t *out_limit,
                                                  const pt_powertrain *powertrain, pt_drive_mode mode, int32_t gear,
                                                  double speed_m_s);

PT_END_DECLS

#endif /* POWERTRAIN_POWERTRAIN_H */
