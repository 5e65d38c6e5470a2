/**
 * @file powertrain/perf.h
 * @brief Dynamic performance of a powertrain in each drive mode (paper 000):
 *        top speed, gradeability, acceleration time, the performance curves
 *        (tractive force and road load, dynamic factor, acceleration,
 *        gradeability), the equivalent mass, component matching (P1, P2,
 *        P3, speed and torque needs, bounds on the gear ratios) and a check
 *        of a design against the targets of its JSON file.
 *
 * Every function takes a ::pt_drive_mode the powertrain has
 * (pt_powertrain_has_mode()); a mode it lacks is PT_E_UNSUPPORTED. Speeds
 * are m/s, forces N, grades tan(alpha) (a fraction: 100 x for percent)
 * unless named otherwise. All outputs are finite. See docs/models.md
 * "Performance" for the equations.
 */
#ifndef POWERTRAIN_PERF_H
#define POWERTRAIN_PERF_H

#include <stddef.h>
#include <stdint.h>
#include <powertrain/export.h>
#include <powertrain/param.h>
#include <powertrain/powertrain.h>
#include <powertrain/status.h>

PT_BEGIN_DECLS

/** What bounds a performance figure. @since 0.1 */
typedef enum pt_perf_limit {
    PT_PERF_LIMIT_NONE = 0,         /**< nothing: the force climbs any grade and no adhesion limit applies */
    PT_PERF_LIMIT_POWER = 1,        /**< the full-load force (torque or power) of the power sources */
    PT_PERF_LIMIT_MOTOR_SPEED = 2,  /**< the motor's maximum speed */
    PT_PERF_LIMIT_ENGINE_SPEED = 3, /**< the engine's maximum speed */
    PT_PERF_LIMIT_ADHESION = 4      /**< wheel slip: the vehicle's adhesion limit */
} pt_perf_limit;

/** Flags of the analyses (bitwise or). @since 0.1 */
typedef enum pt_perf_flag {
    PT_PERF_IGNORE_ADHESION = 1 /**< do not bound the usable force by the adhesion limit */
} pt_perf_flag;

/** Curves of pt_perf_curve(). X(ENUM, value, "name", "unit", "doc"). @since 0.1 */
#define PT_PERF_CURVE_LIST(X)                                                                       \
    X(PT_PERF_CURVE_TRACTIVE_FORCE, 0, "tractive_force", "N",                                       \
      "N, full-load force at the wheels (not bounded by adhesion)")                                 \
    X(PT_PERF_CURVE_ROAD_LOAD, 1, "road_load", "N",                                                 \
      "N, rolling + aerodynamic resistance on a level road (gear ignored)")                         \
    X(PT_PERF_CURVE_DYNAMIC_FACTOR, 2, "dynamic_factor", "", "D = (F_t - F_w)/(m g), paper 000")    \
    X(PT_PERF_CURVE_ACCELERATION, 3, "acceleration", "m/s2", "m/s^2 on a level road at full load")  \
    X(PT_PERF_CURVE_GRADE_ANGLE, 4, "grade_angle", "deg",                                           \
      "degrees of the steepest steady grade (90 where nothing bounds it)")

/** The enum of PT_PERF_CURVE_LIST. @since 0.1 */
typedef enum pt_perf_curve_kind {
#define PT_PERF_CURVE_LIST_ENUM_(e, v, name, unit, doc) e = v,
    PT_PERF_CURVE_LIST(PT_PERF_CURVE_LIST_ENUM_)
#undef PT_PERF_CURVE_LIST_ENUM_
} pt_perf_curve_kind;

/** Items of pt_perf_match() (paper 000's component matching). X(ENUM, value, "name", "unit", "doc"). @since 0.1 */
#define PT_PERF_MATCH_LIST(X)                                                                           \
    X(PT_MATCH_P1_W, 0, "p1_w", "W", "power at the top speed on a level road (at the source)")          \
    X(PT_MATCH_P2_W, 1, "p2_w", "W", "power on the target grade at the grade speed")                    \
    X(PT_MATCH_P3_W, 2, "p3_w", "W", "power for the mean target acceleration at its end speed")         \
    X(PT_MATCH_RATED_POWER_W, 3, "rated_power_w", "W", "the source's rated power (motor, else engine)") \
    X(PT_MATCH_PEAK_POWER_W, 4, "peak_power_w", "W", "the source's peak power")                         \
    X(PT_MATCH_MAX_SPEED_NEED_RAD_S, 5, "max_speed_need_rad_s", "rad/s",                                \
      "source speed at the top speed in the top gear")                                                  \
    X(PT_MATCH_MAX_SPEED_RAD_S, 6, "max_speed_rad_s", "rad/s", "the source's maximum speed")            \
    X(PT_MATCH_BASE_SPEED_RAD_S, 7, "base_speed_rad_s", "rad/s",                                        \
      "the source's base (motor) or rated (engine) speed")                                              \
    X(PT_MATCH_RATED_TORQUE_NM, 8, "rated_torque_nm", "N.m", "T_e = P_e / n_e (paper 000's 9550 P/n)")  \
    X(PT_MATCH_MAX_TORQUE_NEED_NM, 9, "max_torque_need_nm", "N.m",                                      \
      "torque for the target grade in 1st gear (paper 000)")                                            \
    X(PT_MATCH_MAX_TORQUE_NM, 10, "max_torque_nm", "N.m", "the source's peak torque")                   \
    X(PT_MATCH_I1_MIN, 11, "i1_min", "", "1st gear ratio: least for the target grade")                  \
    X(PT_MATCH_I1_MAX, 12, "i1_max", "", "1st gear ratio: most without wheel slip at peak torque")      \
    X(PT_MATCH_I1, 13, "i1", "", "the design's 1st gear ratio")                                         \
    X(PT_MATCH_I2_MIN, 14, "i2_min", "",                                                                \
      "top gear ratio: least for the road load at the top speed with the torque at maximum "            \
      "speed")                                                                                          \
    X(PT_MATCH_I2_MAX, 15, "i2_max", "",                                                                \
      "top gear ratio: most for the top speed within the maximum speed")                                \
    X(PT_MATCH_I2, 16, "i2", "", "the design's top gear ratio")                                         \
    X(PT_MATCH_SPEED_RATIO, 17, "speed_ratio", "", "n_emax / n_e")

/** The enum of PT_PERF_MATCH_LIST. @since 0.1 */
typedef enum pt_perf_match_item {
#define PT_PERF_MATCH_LIST_ENUM_(e, v, name, unit, doc) e = v,
    PT_PERF_MATCH_LIST(PT_PERF_MATCH_LIST_ENUM_)
#undef PT_PERF_MATCH_LIST_ENUM_
    PT_MATCH_COUNT = 18
} pt_perf_match_item;

/**
 * Top speed: the highest steady speed on a level road in any gear, the
 * largest root of F_max(v) = F_road(v) in each gear (scan and bisection)
 * bounded by the maximum speeds of the engine and motor.
 * @param[out] out_speed_m_s  top speed (0 if no gear holds any speed)
 * @param[out] out_gear       the gear (1-based); may be NULL
 * @param[out] out_limit      a ::pt_perf_limit: POWER (force balance), MOTOR_SPEED or ENGINE_SPEED; may be NULL
 * @return PT_OK; PT_E_INVALID_ARG for NULL or an unknown mode; PT_E_UNSUPPORTED for a mode the powertrain lacks.
 * @since 0.1
 */
PT_API pt_status pt_perf_top_speed(double *out_speed_m_s, int32_t *out_gear, int32_t *out_limit,
                                   const pt_powertrain *powertrain, pt_drive_mode mode);

/**
 * The steepest grade held at a steady speed, solved exactly from
 * D = f cos(a) + sin(a) (a = asin(D / sqrt(1 + f^2)) - atan(f)), bounded by
 * the adhesion limit at that grade (solved consistently by bisection).
 * Negative where the vehicle cannot hold the speed on a level road.
 * @param[out] out_grade      tan(alpha); 0 with limit NONE when nothing bounds it
 * @param[out] out_angle_rad  alpha (pi/2 when nothing bounds it); may be NULL
 * @param[out] out_gear       the gear used (1-based); may be NULL
 * @param[out] out_limit      POWER, ADHESION or NONE; may be NULL
 * @param[in]  speed_m_s      >= 0, finite
 * @param[in]  gear           1..gears, or 0 for the best gear
 * @param[in]  flags          ::pt_perf_flag bits
 * @return PT_OK; PT_E_INVALID_ARG; PT_E_UNSUPPORTED; PT_E_RANGE for a bad speed or gear.
 * @since 0.1
 */
PT_API pt_status pt_perf_grade_at(double *out_grade, double *out_angle_rad, int32_t *out_gear, int32_t *out_limit,
                                  const pt_powertrain *powertrain, pt_drive_mode mode, double speed_m_s,
                                  int32_t gear, int32_t flags);

/**
 * Maximum gradeability over all speeds and gears (scan, then golden-section
 * refinement), as pt_perf_grade_at().
 * @param[out] out_speed_m_s  speed at which it is reached; may be NULL
 * @return PT_OK; PT_E_INVALID_ARG; PT_E_UNSUPPORTED.
 * @since 0.1
 */
PT_API pt_status pt_perf_max_grade(double *out_grade, double *out_angle_rad, double *out_speed_m_s,
                                   int32_t *out_gear, int32_t *out_limit, const pt_powertrain *powertrain,
                                   pt_drive_mode mode, int32_t flags);

/**
 * Full-load acceleration time on a level road from one speed to another,
 * integrating dt = m_eq dv / (F - F_road) with the force bounded by
 * adhesion (unless PT_PERF_IGNORE_ADHESION), upshifting to the gear of the
 * largest acceleration; during a shift (shift_time_s > 0) there is no
 * tractive force and the vehicle coasts.
 * @param[out] out_time_s        time
 * @param[out] out_distance_m    distance; may be NULL
 * @param[out] out_shift_speeds  speeds at which each upshift starts (m/s); may be NULL
 * @param[in]  cap               capacity of out_shift_speeds
 * @param[out] needed            number of shifts; may be NULL
 * @param[in]  from_m_s, to_m_s  0 <= from < to
 * @param[in]  shift_time_s      >= 0 (<= 10)
 * @return PT_OK; PT_E_BUFFER_TOO_SMALL (time and distance are set) when
 *         out_shift_speeds is given and cap < the number of shifts;
 *         PT_E_INFEASIBLE when the vehicle cannot reach to_m_s (the
 *         message names the speed where the acceleration ends);
 *         PT_E_RANGE for bad speeds; PT_E_INVALID_ARG; PT_E_UNSUPPORTED.
 * @since 0.1
 */
PT_API pt_status pt_perf_accel_time(double *out_time_s, double *out_distance_m, double *out_shift_speeds,
                                    size_t cap, size_t *needed, const pt_powertrain *powertrain,
                                    pt_drive_mode mode, double from_m_s, double to_m_s, double shift_time_s,
                                    int32_t flags);

/**
 * Equivalent mass in a gear: the vehicle's m_eq plus the inertias of the
 * gearbox, motor and engine (those that turn in the mode) reflected to the
 * wheels, J i^2 / r^2; with a rotating-mass factor, delta m alone.
 * @return PT_OK; PT_E_INVALID_ARG; PT_E_UNSUPPORTED; PT_E_RANGE for a bad gear.
 * @since 0.1
 */
PT_API pt_status pt_perf_equivalent_mass(double *out_kg, const pt_powertrain *powertrain, pt_drive_mode mode,
                                         int32_t gear);

/**
 * A performance curve at `points` uniform speeds from 0 to the gear's speed
 * limit (gear 0: the best gear at each speed, up to the largest limit of
 * all gears).
 * @param[out] out_speed_m_s  the speeds (cap entries)
 * @param[out] out_value      the values (cap entries)
 * @param[out] needed         = points; may be NULL
 * @param[in]  points         2..100000
 * @return PT_OK; PT_E_BUFFER_TOO_SMALL when cap < points; PT_E_RANGE for a
 *         bad gear, kind or points; PT_E_INVALID_ARG; PT_E_UNSUPPORTED.
 * @since 0.1
 */
PT_API pt_status pt_perf_curve(double *out_speed_m_s, double *out_value, size_t cap, size_t *needed,
                               const pt_powertrain *powertrain, pt_drive_mode mode, pt_perf_curve_kind kind,
                               int32_t gear, int32_t points, int32_t flags);

/**
 * Component matching of paper 000 against the targets of the powertrain's
 * JSON file ("targets": top_speed_kmh, max_grade_pct, grade_speed_kmh,
 * accel_0_100_s required here), for its motor (else its engine).
 * Fills out_values[i] for every ::pt_perf_match_item i < cap.
 * @return PT_OK; PT_E_SCHEMA or PT_E_RANGE for missing or bad targets (the
 *         message names the JSON pointer); PT_E_INVALID_ARG;
 *         PT_E_UNSUPPORTED for the planetary architecture (the method sizes
 *         one source driving through the gearbox).
 * @since 0.1
 */
PT_API pt_status pt_perf_match(double *out_values, size_t cap, const pt_powertrain *powertrain);

/**
 * Everything as one JSON object: per mode (all the powertrain has, or the
 * one given) top speed, gradeability, acceleration time with their gears
 * and limits; the matching (not for the planetary architecture, see
 * pt_perf_match()) and the checks against the targets when the
 * file has them (which condition fails and by how much). See docs/json.md
 * "Performance report".
 * @param[in] mode     a ::pt_drive_mode, or -1 for every mode the powertrain has
 * @param[out] out_failures  number of failed checks; may be NULL
 * @return PT_OK; PT_E_BUFFER_TOO_SMALL with *needed; PT_E_SCHEMA or
 *         PT_E_RANGE for bad targets; PT_E_INVALID_ARG; PT_E_UNSUPPORTED; PT_E_NOMEM.
 * @since 0.1
 */
PT_API pt_status pt_perf_report_json(char *buf, size_t cap, size_t *needed, int32_t *out_failures,
                                     const pt_powertrain *powertrain, int32_t mode, int32_t flags);

/**
 * The checks of pt_perf_report_json() as text, one line per condition:
 * "ok" or "FAIL", the condition, value, relation, bound and the margin
 * (negative: fails by that much), e.g.
 * "FAIL hybrid: top speed: 130.8363 >= 180 km/h, margin -49.1637 km/h (-27.3 %)".
 * Empty when the file has no targets.
 * @param[out] needed        bytes needed including the NUL; may be NULL
 * @param[out] out_failures  number of failed checks; may be NULL
 * @return PT_OK; PT_E_BUFFER_TOO_SMALL with *needed; PT_E_SCHEMA or
 *         PT_E_RANGE for bad targets; PT_E_INVALID_ARG; PT_E_NOMEM.
 * @since 0.1
 */
PT_API pt_status pt_perf_check_text(char *buf, size_t cap, size_t *needed, int32_t *out_failures,
                                    const pt_powertrain *powertrain, int32_t flags);

/** Name of a ::pt_perf_limit ("power", "motor_speed", ...); "unknown" otherwise. Never NULL. @since 0.1 */
PT_API const char *pt_perf_limit_name(int32_t limit);

PT_END_DECLS

#endif /* POWERTRAIN_PERF_H */
