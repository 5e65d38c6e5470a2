/**
 * @file powertrain/backward.h
 * @brief Backward (quasi-static) drive-cycle simulation of any powertrain:
 *        wheel demand of each step, gear choice, rule-based energy
 *        management, operating point, battery SOC; time series, fuel and
 *        electric energy, and an energy audit that closes.
 *
 * Each step k of a cycle is evaluated at its mean speed, acceleration and
 * grade (see powertrain/cycle.h). The gear is the cycle's gear column when it
 * has one, else that of the shift policy the forward simulation uses too:
 * the gearbox shift map when the gearbox has one, else a rule on the engine
 * (or motor) speed and load with a least time in gear (docs/models.md "Gear
 * choice"); a forced shift to the nearest gear that can meet the step when
 * the policy's cannot. With the control's "gear_strategy": "least_fuel" it is
 * instead the feasible gear of least cost at every step, with shifts that
 * cost nothing: an ideal bound, not a driver (fuel power + equivalence factor
 * x battery chemical power; the chemical power alone for a BEV, the fuel
 * power for a conventional car), over every gear or by descent from the
 * current gear (the control's "gear_search"). pt_backward_gear_strategy()
 * names the one that ran. The control value of
 * pt_powertrain_operating_point() comes from the rule-based strategy of the
 * powertrain's "control" object (docs/json.md "control"). A step the
 * powertrain cannot meet in any gear and control is a miss: it is counted,
 * its force shortfall and the speed the full-load force would reach are
 * recorded, and the simulation goes on along the trace.
 *
 * The engine is fully warm by default (hot, at its thermostat temperature);
 * with PT_BWP_ENGINE_THERMAL (pt_backward_set_param) a run starts cold and
 * the engine's lumped temperature warms with the fuel's heat, its friction
 * and fuel raised while cold (docs/models.md "Engine thermal state";
 * parameters: the control's "engine_thermal"). pt_backward_ftp75() runs
 * EPA's FTP-75 with its cold start and weighting.
 *
 * Use: pt_backward_new(), then pt_backward_run() (or pt_backward_range())
 * for each cycle, then read channels and figures. A
 * pt_backward keeps the results of its last run; it is used by one thread at
 * a time and borrows the powertrain, which must outlive it.
 */
#ifndef POWERTRAIN_BACKWARD_H
#define POWERTRAIN_BACKWARD_H

#include <stddef.h>
#include <stdint.h>
#include <powertrain/cycle.h>
#include <powertrain/export.h>
#include <powertrain/param.h>
#include <powertrain/powertrain.h>
#include <powertrain/status.h>

PT_BEGIN_DECLS

/** Opaque simulator with the results of its last run. @since 0.1 */
typedef struct pt_backward pt_backward;

/** Flags of pt_backward_run(). @since 0.1 */
typedef enum pt_backward_flag {
    PT_BW_FLAG_DEFAULT = 0,
    /** iterate the initial SOC until the run ends where it started
     *  (|dSOC * E_battery| < 0.5 % of the fuel energy); hybrids only */
    PT_BW_FLAG_CHARGE_SUSTAINING = 1
} pt_backward_flag;

/**
 * Time series, one value per cycle step (pt_cycle_sample_count() - 1
 * values), SI units. Engine and motor values are 0 when they are off.
 * X(ENUM, value, "name", "unit", "doc"), see powertrain/param.h.
 * @since 0.1
 */
#define PT_BACKWARD_CHANNEL_LIST(X)                                                                 \
    X(PT_BW_CH_TIME, 0, "time_s", "s", "s, start of the step")                                      \
    X(PT_BW_CH_SPEED, 1, "speed_m_s", "m/s", "m/s, mean speed of the step (the trace)")             \
    X(PT_BW_CH_ACCEL, 2, "accel_m_s2", "m/s2", "m/s^2")                                             \
    X(PT_BW_CH_DEMAND_FORCE, 3, "demand_force_n", "N", "N, tractive force demand at the wheels")    \
    X(PT_BW_CH_DEMAND_POWER, 4, "demand_power_w", "W", "W, demand force x speed")                   \
    X(PT_BW_CH_GEAR, 5, "gear", "", "1-based gear")                                                 \
    X(PT_BW_CH_CONTROL, 6, "control", "", "the control value u of the operating point")             \
    X(PT_BW_CH_ENGINE_SPEED, 7, "engine_speed_rad_s", "rad/s", "rad/s")                             \
    X(PT_BW_CH_ENGINE_TORQUE, 8, "engine_torque_nm", "N.m", "N m")                                  \
    X(PT_BW_CH_FUEL_RATE, 9, "fuel_rate_g_s", "g/s", "g/s (engine starts not included)")            \
    X(PT_BW_CH_ENGINE_ON, 10, "engine_on", "", "0 or 1")                                            \
    X(PT_BW_CH_MOTOR_SPEED, 11, "motor_speed_rad_s", "rad/s", "rad/s")                              \
    X(PT_BW_CH_MOTOR_TORQUE, 12, "motor_torque_nm", "N.m", "N m")                                   \
    X(PT_BW_CH_MOTOR_EFFICIENCY, 13, "motor_efficiency", "",                                        \
      "mechanical/electrical (motoring) or electrical/mechanical (generating); 0 idle")             \
    X(PT_BW_CH_MOTOR_POWER, 14, "motor_power_w", "W", "W electrical, + consumed")                   \
    X(PT_BW_CH_GENERATOR_POWER, 15, "generator_power_w", "W", "W electrical, - delivered (series)") \
    X(PT_BW_CH_BATTERY_CURRENT, 16, "battery_current_a", "A", "A, + discharge")                     \
    X(PT_BW_CH_BATTERY_POWER, 17, "battery_power_w", "W", "W at the terminals, + discharge")        \
    X(PT_BW_CH_SOC, 18, "soc", "", "SOC at the start of the step")                                  \
    X(PT_BW_CH_MODE, 19, "mode", "", "a ::pt_op_mode (paper 002's five and standstill, braking)")   \
    X(PT_BW_CH_BRAKE_FORCE, 20, "brake_force_n", "N", "N, friction braking at the wheels (>= 0)")   \
    X(PT_BW_CH_CLUTCH_LOSS, 21, "clutch_loss_w", "W", "W, slipping clutch")                         \
    X(PT_BW_CH_SHORTFALL_FORCE, 22, "shortfall_force_n", "N",                                       \
      "N, demand minus full-load force on a missed step (0 when met)")                              \
    X(PT_BW_CH_ACHIEVED_SPEED, 23, "achieved_speed_m_s", "m/s",                                     \
      "m/s at the end of the step: the trace, or on a miss what the full-load force reaches")       \
    X(PT_BW_CH_INFEASIBLE, 24, "infeasible", "", "a ::pt_op_reason, 0 when the step was met")       \
    X(PT_BW_CH_DISTANCE, 25, "distance_m", "m", "m, at the end of the step")                        \
    X(PT_BW_CH_ENGINE_TEMP, 26, "engine_temp_c", "degC",                                            \
      "C, the engine's lumped temperature at the start of the step "                                \
      "(its thermostat temperature when the run is hot, PT_BW_P_ENGINE_THERMAL = 0; 0 without an engine)")

/** The enum of PT_BACKWARD_CHANNEL_LIST. @since 0.1 */
typedef enum pt_backward_channel_id {
#define PT_BACKWARD_CHANNEL_LIST_ENUM_(e, v, name, unit, doc) e = v,
    PT_BACKWARD_CHANNEL_LIST(PT_BACKWARD_CHANNEL_LIST_ENUM_)
#undef PT_BACKWARD_CHANNEL_LIST_ENUM_
    PT_BW_CH_COUNT = 27
} pt_backward_channel_id;

/**
 * Figures of the last run (pt_backward_figure()). Energies in J over the
 * run. The audit (docs/models.md): fuel energy + battery chemical energy
 * released = wheel energy (traction + braking, braking negative) + the losses
 * + accessories + driveline inertia energy; the residual and its relative
 * size are PT_BW_FIG_AUDIT_RESIDUAL_J and PT_BW_FIG_AUDIT_REL_ERROR.
 * X(ENUM, value, "name", "unit", "doc"), see powertrain/param.h.
 * @since 0.1
 */
#define PT_BACKWARD_FIGURE_LIST(X)                                                                                 \
    X(PT_BW_FIG_DISTANCE_M, 0, "distance_m", "m", "distance driven")                                               \
    X(PT_BW_FIG_DURATION_S, 1, "duration_s", "s", "cycle duration")                                                \
    X(PT_BW_FIG_FUEL_G, 2, "fuel_g", "g", "including engine starts")                                               \
    X(PT_BW_FIG_FUEL_KG, 3, "fuel_kg", "kg", "fuel, engine starts included")                                       \
    X(PT_BW_FIG_FUEL_L_PER_100KM, 4, "fuel_l_per_100km", "l/100km", "by the engine's fuel density")                \
    X(PT_BW_FIG_CO2_G_PER_KM, 5, "co2_g_per_km", "g/km", "fuel x CO2 factor (0 without an engine)")                \
    X(PT_BW_FIG_CO2_FACTOR, 6, "co2_g_per_g_fuel", "",                                                             \
      "g CO2 per g fuel used (0 if the fuel is unknown and not given)")                                            \
    X(PT_BW_FIG_ELECTRIC_KWH_PER_100KM, 7, "electric_kwh_per_100km", "kW.h/100km",                                 \
      "net battery terminal energy per distance (negative: net charged)")                                          \
    X(PT_BW_FIG_SOC_INITIAL, 8, "soc_initial", "", "SOC at the start")                                             \
    X(PT_BW_FIG_SOC_FINAL, 9, "soc_final", "", "SOC at the end")                                                   \
    X(PT_BW_FIG_FUEL_CORRECTED_G, 10, "fuel_corrected_g", "g", "SOC-corrected fuel (docs/models.md)")              \
    X(PT_BW_FIG_FUEL_CORRECTED_L_PER_100KM, 11, "fuel_corrected_l_per_100km", "l/100km",                           \
      "fuel_corrected_l_per_100km")                                                                                \
    X(PT_BW_FIG_ENGINE_STARTS, 12, "engine_starts", "", "engine_starts")                                           \
    X(PT_BW_FIG_MISSES, 13, "misses", "", "steps not met")                                                         \
    X(PT_BW_FIG_MAX_SHORTFALL_N, 14, "max_shortfall_n", "N", "max_shortfall_n")                                    \
    X(PT_BW_FIG_CS_ITERATIONS, 15, "cs_iterations", "",                                                            \
      "runs made by PT_BW_FLAG_CHARGE_SUSTAINING (1 otherwise)")                                                   \
    X(PT_BW_FIG_ELECTRIC_RANGE_M, 16, "electric_range_m", "m",                                                     \
      "distance before the first engine start (the whole run if none)")                                            \
    X(PT_BW_FIG_CD_DISTANCE_M, 17, "cd_distance_m", "m",                                                           \
      "distance in charge-depleting mode (\"cd_cs\" strategy; 0 otherwise)")                                       \
    X(PT_BW_FIG_SHARE_STANDSTILL, 18, "share_standstill", "",                                                      \
      "time shares of the modes, PT_BW_FIG_SHARE_STANDSTILL + ::pt_op_mode")                                       \
    X(PT_BW_FIG_SHARE_ENGINE_ONLY, 19, "share_engine_only", "", "share_engine_only")                               \
    X(PT_BW_FIG_SHARE_MOTOR_ONLY, 20, "share_motor_only", "", "share_motor_only")                                  \
    X(PT_BW_FIG_SHARE_HYBRID, 21, "share_hybrid", "", "share_hybrid")                                              \
    X(PT_BW_FIG_SHARE_CHARGING, 22, "share_charging", "", "share_charging")                                        \
    X(PT_BW_FIG_SHARE_REGEN, 23, "share_regen", "", "share_regen")                                                 \
    X(PT_BW_FIG_SHARE_BRAKING, 24, "share_braking", "", "share_braking")                                           \
    X(PT_BW_FIG_WHEEL_TRACTION_J, 25, "wheel_traction_j", "J", "sum of positive wheel energy")                     \
    X(PT_BW_FIG_WHEEL_BRAKING_J, 26, "wheel_braking_j", "J", "sum of negative wheel energy (<= 0)")                \
    X(PT_BW_FIG_LOSS_GEARBOX_J, 27, "loss_gearbox_j", "J", "loss_gearbox_j")                                       \
    X(PT_BW_FIG_LOSS_COUPLER_J, 28, "loss_coupler_j", "J", "loss_coupler_j")                                       \
    X(PT_BW_FIG_LOSS_MOTOR_J, 29, "loss_motor_j", "J", "loss_motor_j")                                             \
    X(PT_BW_FIG_LOSS_GENERATOR_J, 30, "loss_generator_j", "J", "loss_generator_j")                                 \
    X(PT_BW_FIG_LOSS_BATTERY_J, 31, "loss_battery_j", "J", "Rint losses R I^2")                                    \
    X(PT_BW_FIG_LOSS_CLUTCH_J, 32, "loss_clutch_j", "J", "slip and clutch efficiency")                             \
    X(PT_BW_FIG_LOSS_BRAKES_J, 33, "loss_brakes_j", "J", "friction brakes")                                        \
    X(PT_BW_FIG_LOSS_ENGINE_J, 34, "loss_engine_j", "J",                                                           \
      "fuel energy minus engine shaft work (starts included)")                                                     \
    X(PT_BW_FIG_ACCESSORIES_J, 35, "accessories_j", "J", "mechanical and electrical accessory energy")             \
    X(PT_BW_FIG_INERTIA_J, 36, "inertia_j", "J", "kinetic energy taken up by component inertias")                  \
    X(PT_BW_FIG_FUEL_ENERGY_J, 37, "fuel_energy_j", "J", "fuel x lower heating value, starts included")            \
    X(PT_BW_FIG_ENGINE_START_J, 38, "engine_start_j", "J", "of which engine starts")                               \
    X(PT_BW_FIG_BATTERY_CHEMICAL_J, 39, "battery_chemical_j", "J",                                                 \
      "sum of Voc I dt: chemical energy released (+)")                                                             \
    X(PT_BW_FIG_BATTERY_STORED_CHANGE_J, 40, "battery_stored_change_j", "J",                                       \
      "-sum Voc eta I dt: change of stored energy")                                                                \
    X(PT_BW_FIG_LOSS_COULOMBIC_J, 41, "loss_coulombic_j", "J",                                                     \
      "charge not stored (1 - eta_c), informative: chemical = -(stored + coulombic)")                              \
    X(PT_BW_FIG_AUDIT_RESIDUAL_J, 42, "audit_residual_j", "J", "sources minus sinks")                              \
    X(PT_BW_FIG_AUDIT_REL_ERROR, 43, "audit_rel_error", "",                                                        \
      "|residual| / (fuel energy + traction energy + sum |Voc I dt|)")                                             \
    X(PT_BW_FIG_BATTERY_LIMITED, 44, "battery_limited_steps", "",                                                  \
      "missed steps where the battery (its SOC window or power) was the limit")                                    \
    X(PT_BW_FIG_ENERGY_LIMITED, 45, "energy_limited_steps", "",                                                    \
      "of those, the steps where its SOC window was: the pack is empty")                                           \
    X(PT_BW_FIG_ENGINE_TEMP_INITIAL_C, 46, "engine_temp_initial_c", "degC",                                        \
      "the engine's temperature at the start (0 without an engine)")                                               \
    X(PT_BW_FIG_ENGINE_TEMP_FINAL_C, 47, "engine_temp_final_c", "degC", "and at the end")                          \
    X(PT_BW_FIG_ENGINE_WARMUP_S, 48, "engine_warmup_s", "s",                                                       \
      "time until the thermostat opens (0 for a hot run, < 0: not within the run)")                                \
    X(PT_BW_FIG_ENGINE_COLD_FUEL_G, 49, "engine_cold_fuel_g", "g",                                                 \
      "fuel the cold engine used beyond the warm engine at the same points")                                       \
    X(PT_BW_FIG_ENGINE_HEAT_IN_J, 50, "engine_heat_in_j", "J",                                                     \
      "heat into the engine: coolant share of the fuel energy + motoring work")                                    \
    X(PT_BW_FIG_ENGINE_HEAT_STORED_J, 51, "engine_heat_stored_j", "J", "of which stored: C (T_final - T_initial)") \
    X(PT_BW_FIG_ENGINE_HEAT_AMBIENT_J, 52, "engine_heat_ambient_j", "J", "lost to the ambient (UA)")               \
    X(PT_BW_FIG_ENGINE_HEAT_RADIATOR_J, 53, "engine_heat_radiator_j", "J",                                         \
      "rejected by the radiator once the thermostat is open")

/** The enum of PT_BACKWARD_FIGURE_LIST. @since 0.1 */
typedef enum pt_backward_figure_id {
#define PT_BACKWARD_FIGURE_LIST_ENUM_(e, v, name, unit, doc) e = v,
    PT_BACKWARD_FIGURE_LIST(PT_BACKWARD_FIGURE_LIST_ENUM_)
#undef PT_BACKWARD_FIGURE_LIST_ENUM_
    PT_BW_FIG_COUNT = 54
} pt_backward_figure_id;

/*
 * Deprecated since 0.1: the names before the prefixes were made consistent
 * (PT_BW_CH_ channels, PT_BW_FIG_ figures, PT_BW_FLAG_ flags); they stay so
 * existing code compiles.
 */
#define PT_BW_TIME PT_BW_CH_TIME
#define PT_BW_SPEED PT_BW_CH_SPEED
#define PT_BW_ACCEL PT_BW_CH_ACCEL
#define PT_BW_DEMAND_FORCE PT_BW_CH_DEMAND_FORCE
#define PT_BW_DEMAND_POWER PT_BW_CH_DEMAND_POWER
#define PT_BW_GEAR PT_BW_CH_GEAR
#define PT_BW_CONTROL PT_BW_CH_CONTROL
#define PT_BW_ENGINE_SPEED PT_BW_CH_ENGINE_SPEED
#define PT_BW_ENGINE_TORQUE PT_BW_CH_ENGINE_TORQUE
#define PT_BW_FUEL_RATE PT_BW_CH_FUEL_RATE
#define PT_BW_ENGINE_ON PT_BW_CH_ENGINE_ON
#define PT_BW_MOTOR_SPEED PT_BW_CH_MOTOR_SPEED
#define PT_BW_MOTOR_TORQUE PT_BW_CH_MOTOR_TORQUE
#define PT_BW_MOTOR_EFFICIENCY PT_BW_CH_MOTOR_EFFICIENCY
#define PT_BW_MOTOR_POWER PT_BW_CH_MOTOR_POWER
#define PT_BW_GENERATOR_POWER PT_BW_CH_GENERATOR_POWER
#define PT_BW_BATTERY_CURRENT PT_BW_CH_BATTERY_CURRENT
#define PT_BW_BATTERY_POWER PT_BW_CH_BATTERY_POWER
#define PT_BW_SOC PT_BW_CH_SOC
#define PT_BW_MODE PT_BW_CH_MODE
#define PT_BW_BRAKE_FORCE PT_BW_CH_BRAKE_FORCE
#define PT_BW_CLUTCH_LOSS PT_BW_CH_CLUTCH_LOSS
#define PT_BW_SHORTFALL_FORCE PT_BW_CH_SHORTFALL_FORCE
#define PT_BW_ACHIEVED_SPEED PT_BW_CH_ACHIEVED_SPEED
#define PT_BW_INFEASIBLE PT_BW_CH_INFEASIBLE
#define PT_BW_DISTANCE PT_BW_CH_DISTANCE
#define PT_BW_ENGINE_TEMP PT_BW_CH_ENGINE_TEMP
#define PT_BW_CHANNEL_COUNT PT_BW_CH_COUNT
#define PT_BWF_DISTANCE_M PT_BW_FIG_DISTANCE_M
#define PT_BWF_DURATION_S PT_BW_FIG_DURATION_S
#define PT_BWF_FUEL_G PT_BW_FIG_FUEL_G
#define PT_BWF_FUEL_KG PT_BW_FIG_FUEL_KG
#define PT_BWF_FUEL_L_PER_100KM PT_BW_FIG_FUEL_L_PER_100KM
#define PT_BWF_CO2_G_PER_KM PT_BW_FIG_CO2_G_PER_KM
#define PT_BWF_CO2_FACTOR PT_BW_FIG_CO2_FACTOR
#define PT_BWF_ELECTRIC_KWH_PER_100KM PT_BW_FIG_ELECTRIC_KWH_PER_100KM
#define PT_BWF_SOC_INITIAL PT_BW_FIG_SOC_INITIAL
#define PT_BWF_SOC_FINAL PT_BW_FIG_SOC_FINAL
#define PT_BWF_FUEL_CORRECTED_G PT_BW_FIG_FUEL_CORRECTED_G
#define PT_BWF_FUEL_CORRECTED_L_PER_100KM PT_BW_FIG_FUEL_CORRECTED_L_PER_100KM
#define PT_BWF_ENGINE_STARTS PT_BW_FIG_ENGINE_STARTS
#define PT_BWF_MISSES PT_BW_FIG_MISSES
#define PT_BWF_MAX_SHORTFALL_N PT_BW_FIG_MAX_SHORTFALL_N
#define PT_BWF_CS_ITERATIONS PT_BW_FIG_CS_ITERATIONS
#define PT_BWF_ELECTRIC_RANGE_M PT_BW_FIG_ELECTRIC_RANGE_M
#define PT_BWF_CD_DISTANCE_M PT_BW_FIG_CD_DISTANCE_M
#define PT_BWF_SHARE_STANDSTILL PT_BW_FIG_SHARE_STANDSTILL
#define PT_BWF_SHARE_ENGINE_ONLY PT_BW_FIG_SHARE_ENGINE_ONLY
#define PT_BWF_SHARE_MOTOR_ONLY PT_BW_FIG_SHARE_MOTOR_ONLY
#define PT_BWF_SHARE_HYBRID PT_BW_FIG_SHARE_HYBRID
#define PT_BWF_SHARE_CHARGING PT_BW_FIG_SHARE_CHARGING
#define PT_BWF_SHARE_REGEN PT_BW_FIG_SHARE_REGEN
#define PT_BWF_SHARE_BRAKING PT_BW_FIG_SHARE_BRAKING
#define PT_BWF_WHEEL_TRACTION_J PT_BW_FIG_WHEEL_TRACTION_J
#define PT_BWF_WHEEL_BRAKING_J PT_BW_FIG_WHEEL_BRAKING_J
#define PT_BWF_LOSS_GEARBOX_J PT_BW_FIG_LOSS_GEARBOX_J
#define PT_BWF_LOSS_COUPLER_J PT_BW_FIG_LOSS_COUPLER_J
#define PT_BWF_LOSS_MOTOR_J PT_BW_FIG_LOSS_MOTOR_J
#define PT_BWF_LOSS_GENERATOR_J PT_BW_FIG_LOSS_GENERATOR_J
#define PT_BWF_LOSS_BATTERY_J PT_BW_FIG_LOSS_BATTERY_J
#define PT_BWF_LOSS_CLUTCH_J PT_BW_FIG_LOSS_CLUTCH_J
#define PT_BWF_LOSS_BRAKES_J PT_BW_FIG_LOSS_BRAKES_J
#define PT_BWF_LOSS_ENGINE_J PT_BW_FIG_LOSS_ENGINE_J
#define PT_BWF_ACCESSORIES_J PT_BW_FIG_ACCESSORIES_J
#define PT_BWF_INERTIA_J PT_BW_FIG_INERTIA_J
#define PT_BWF_FUEL_ENERGY_J PT_BW_FIG_FUEL_ENERGY_J
#define PT_BWF_ENGINE_START_J PT_BW_FIG_ENGINE_START_J
#define PT_BWF_BATTERY_CHEMICAL_J PT_BW_FIG_BATTERY_CHEMICAL_J
#define PT_BWF_BATTERY_STORED_CHANGE_J PT_BW_FIG_BATTERY_STORED_CHANGE_J
#define PT_BWF_LOSS_COULOMBIC_J PT_BW_FIG_LOSS_COULOMBIC_J
#define PT_BWF_AUDIT_RESIDUAL_J PT_BW_FIG_AUDIT_RESIDUAL_J
#define PT_BWF_AUDIT_REL_ERROR PT_BW_FIG_AUDIT_REL_ERROR
#define PT_BWF_BATTERY_LIMITED PT_BW_FIG_BATTERY_LIMITED
#define PT_BWF_ENERGY_LIMITED PT_BW_FIG_ENERGY_LIMITED
#define PT_BWF_ENGINE_TEMP_INITIAL_C PT_BW_FIG_ENGINE_TEMP_INITIAL_C
#define PT_BWF_ENGINE_TEMP_FINAL_C PT_BW_FIG_ENGINE_TEMP_FINAL_C
#define PT_BWF_ENGINE_WARMUP_S PT_BW_FIG_ENGINE_WARMUP_S
#define PT_BWF_ENGINE_COLD_FUEL_G PT_BW_FIG_ENGINE_COLD_FUEL_G
#define PT_BWF_ENGINE_HEAT_IN_J PT_BW_FIG_ENGINE_HEAT_IN_J
#define PT_BWF_ENGINE_HEAT_STORED_J PT_BW_FIG_ENGINE_HEAT_STORED_J
#define PT_BWF_ENGINE_HEAT_AMBIENT_J PT_BW_FIG_ENGINE_HEAT_AMBIENT_J
#define PT_BWF_ENGINE_HEAT_RADIATOR_J PT_BW_FIG_ENGINE_HEAT_RADIATOR_J
#define PT_BWF_FIGURE_COUNT PT_BW_FIG_COUNT
#define PT_BACKWARD_DEFAULT PT_BW_FLAG_DEFAULT
#define PT_BACKWARD_CHARGE_SUSTAINING PT_BW_FLAG_CHARGE_SUSTAINING


/**
 * A simulator for a powertrain, running its control strategy (read and
 * checked with the powertrain: a bad "control" key is refused by
 * pt_powertrain_new_from_json, with its JSON pointer).
 * @param[out] out  the simulator, NULL on failure
 * @return PT_OK; PT_E_INVALID_ARG for NULL; PT_E_UNSUPPORTED for the
 *         planetary architecture (its energy management is the DP); PT_E_NOMEM.
 * @since 0.1
 */
PT_API pt_status pt_backward_new(pt_backward **out, const pt_powertrain *powertrain);

/** Free; NULL is accepted. @since 0.1 */
PT_API void pt_backward_free(pt_backward *sim);

/**
 * Simulate a cycle.
 * @param soc0   initial SOC in [0, 1]; a negative value takes the control's
 *               "soc_initial" (default: soc_max of the battery for "cd_cs", else
 *               the strategy's target); ignored without a battery
 * @param flags  ::pt_backward_flag bits
 * @return PT_OK (misses are results, see PT_BW_FIG_MISSES); PT_E_INVALID_ARG for
 *         NULL or unknown flags; PT_E_RANGE for soc0 > 1 or not finite;
 *         PT_E_UNSUPPORTED for PT_BW_FLAG_CHARGE_SUSTAINING without both an
 *         engine and a battery; PT_E_INFEASIBLE when the charge-sustaining
 *         iteration does not converge in 60 runs (the results are those of the
 *         last run); PT_E_NOMEM. On failure other than PT_E_INFEASIBLE the
 *         simulator holds no results.
 * @since 0.1
 */
PT_API pt_status pt_backward_run(pt_backward *sim, const pt_cycle *cycle, double soc0, int32_t flags);

/**
 * One channel of the last run into buf (cap values).
 * @return PT_OK; PT_E_BUFFER_TOO_SMALL with *needed = steps when cap is too
 *         small (buf may be NULL with cap 0); PT_E_STATE before a run;
 *         PT_E_NOT_FOUND for an unknown channel; PT_E_INVALID_ARG.
 * @since 0.1
 */
PT_API pt_status pt_backward_channel(double *buf, size_t cap, size_t *needed, const pt_backward *sim,
                                     pt_backward_channel_id channel);

/** Name of a channel ("speed_m_s", ...), NULL for an unknown id. @since 0.1 */
PT_API const char *pt_backward_channel_name(pt_backward_channel_id channel);

/**
 * A figure of the last run.
 * @return PT_OK; PT_E_STATE before a run; PT_E_NOT_FOUND for an unknown id;
 *         PT_E_INVALID_ARG.
 * @since 0.1
 */
PT_API pt_status pt_backward_figure(double *out_value, const pt_backward *sim, pt_backward_figure_id figure);

/** Name of a figure ("fuel_kg", ...), NULL for an unknown id. @since 0.1 */
PT_API const char *pt_backward_figure_name(pt_backward_figure_id figure);

/** Most repetitions of a cycle pt_backward_range() runs. @since 0.1 */
#define PT_BACKWARD_RANGE_MAX_CYCLES 2000

/**
 * Range of a battery electric vehicle on a repeated cycle, as EPA's
 * multi-cycle range test drives it: the cycle is run again and again from
 * SOC soc0 (< 0: the strategy's default, the battery's soc_max or the
 * control's soc_initial), each repetition from the SOC the last one ended
 * at, until the first step the battery cannot supply because its SOC window
 * is reached (an energy-limited miss, PT_BW_FIG_ENERGY_LIMITED: the pack is
 * empty; steps limited by its power alone, as a small pack on US06's peaks,
 * are misses that the range does not end at); *out_range_m is the distance
 * driven up to that step. The results (channels, figures) are
 * those of the repetition in which it happened; *out_cycles (may be NULL)
 * counts the repetitions run.
 * @return PT_OK; PT_E_UNSUPPORTED for a powertrain with an engine or without
 *         a battery; PT_E_INFEASIBLE if one repetition does not lower the
 *         SOC; PT_E_LIMIT beyond PT_BACKWARD_RANGE_MAX_CYCLES repetitions;
 *         PT_E_RANGE for soc0 above 1, not finite or outside the battery's
 *         window; PT_E_INVALID_ARG.
 * @since 0.1
 */
PT_API pt_status pt_backward_range(double *out_range_m, int32_t *out_cycles, pt_backward *sim, const pt_cycle *cycle,
                                   double soc0);

/**
 * The gear choice of the last run (before any, of the next): "cycle" (the
 * cycle's gear column), "shift_map", "engine_speed_rule", "motor_speed_rule",
 * "single_gear", or "least_fuel" (the ideal bound). "" for NULL; never NULL.
 * The summary's "gear_strategy". @since 0.1
 */
PT_API const char *pt_backward_gear_strategy(const pt_backward *s);

/**
 * The summary of the last run as one JSON object: every figure by name
 * (the shares, audit terms and misses grouped below) and
 * "energy_audit_rel_error", "gear_strategy", "mode_shares", "energy_audit" (every term,
 * "residual_j", "rel_error"), "misses" (count, the first 100 missed steps,
 * largest shortfall), "control" (the strategy and its parameters as used).
 * @return PT_OK; PT_E_BUFFER_TOO_SMALL with *needed; PT_E_STATE before a
 *         run; PT_E_NOMEM; PT_E_INVALID_ARG.
 * @since 0.1
 */
PT_API pt_status pt_backward_summary_json(char *buf, size_t cap, size_t *needed, const pt_backward *sim);

/**
 * The time series of the last run as CSV text: a header of channel names and
 * one row per step.
 * @return as pt_backward_summary_json().
 * @since 0.1
 */
PT_API pt_status pt_backward_to_csv(char *buf, size_t cap, size_t *needed, const pt_backward *sim);

/**
 * Parameters of the runs (pt_backward_set_param()): the engine's thermal
 * state (docs/models.md "Engine thermal state"; its physical parameters are
 * the control's "engine_thermal", docs/json.md) and the FTP-75's soak.
 * X(ENUM, value, "name", "unit", lo, hi, flags, default, "doc"), see
 * powertrain/param.h.
 * @since 0.1
 */
#define PT_BACKWARD_PARAM_LIST(X)                                                                                    \
    X(PT_BW_P_ENGINE_THERMAL, 0, "engine_thermal", "", 0, 1, PT_PARAM_INTEGER, 0,                                    \
      "0: the engine is fully warm throughout (hot, its thermostat temperature: the idealisation of every run "      \
      "before the thermal state); 1: the run starts from PT_BW_P_ENGINE_TEMP_INITIAL_C and the engine warms up, "    \
      "its friction and fuel raised while cold")                                                                     \
    X(PT_BW_P_ENGINE_TEMP_INITIAL_C, 1, "engine_temp_initial_c", "degC", -50, 150, 0, 25,                            \
      "the soak (initial) temperature of a cold start (EPA's FTP: 68-86 F)")                                         \
    X(PT_BW_P_AMBIENT_C, 2, "ambient_c", "degC", -50, 60, 0, 25, "the ambient temperature the engine loses heat to") \
    X(PT_BW_P_FTP_SOAK_S, 3, "ftp_soak_s", "s", 0, 1e6, 0, 600,                                                      \
      "the FTP-75's hot soak between bags 2 and 3, engine off (40 CFR 86.137: 10 min)")

/** The enum of PT_BACKWARD_PARAM_LIST. @since 0.1 */
typedef enum pt_backward_param {
#define PT_BACKWARD_PARAM_LIST_ENUM_(e, v, name, unit, lo, hi, flags, def, doc) e = v,
    PT_BACKWARD_PARAM_LIST(PT_BACKWARD_PARAM_LIST_ENUM_)
#undef PT_BACKWARD_PARAM_LIST_ENUM_
    PT_BW_P_COUNT = 4
} pt_backward_param;

/* Deprecated since 0.1: PT_BWP_ became PT_BW_P_ (the object's one prefix). */
#define PT_BWP_ENGINE_THERMAL PT_BW_P_ENGINE_THERMAL
#define PT_BWP_ENGINE_TEMP_INITIAL_C PT_BW_P_ENGINE_TEMP_INITIAL_C
#define PT_BWP_AMBIENT_C PT_BW_P_AMBIENT_C
#define PT_BWP_FTP_SOAK_S PT_BW_P_FTP_SOAK_S
#define PT_BWP_COUNT PT_BW_P_COUNT

/**
 * Set a parameter of the next runs.
 * @return PT_OK; PT_E_NOT_FOUND for an unknown id; PT_E_RANGE for a value
 *         outside its range or not finite (PT_BWP_ENGINE_THERMAL: 0 or 1);
 *         PT_E_INVALID_ARG for NULL.
 * @since 0.1
 */
PT_API pt_status pt_backward_set_param(pt_backward *sim, pt_backward_param param, double value);

/**
 * A parameter's value.
 * @return PT_OK; PT_E_NOT_FOUND for an unknown id; PT_E_INVALID_ARG.
 * @since 0.1
 */
PT_API pt_status pt_backward_get_param(double *out_value, const pt_backward *sim, pt_backward_param param);

/** Name of a parameter ("engine_thermal", ...), NULL for an unknown id. @since 0.1 */
PT_API const char *pt_backward_param_name(pt_backward_param param);

/**
 * Figures of pt_backward_ftp75(). Bags: 1 = the first 505 s of the UDDS
 * from the cold start, 2 = the rest of the UDDS (864 s) straight after, 3 =
 * the first 505 s again after the soak (hot start). Composite per distance
 * by EPA's weights (40 CFR 600.113): 0.43 (bag 1 + bag 2) / (their
 * distance) + 0.57 (bag 3 + bag 2) / (their distance). "hot" is the same
 * weighting with bag 1 run fully warm (= bag 3 of a hot engine).
 * X(ENUM, value, "name", "unit", "doc"), see powertrain/param.h.
 * @since 0.1
 */
#define PT_BACKWARD_FTP_LIST(X)                                                                        \
    X(PT_FTP_BAG1_FUEL_G, 0, "bag1_fuel_g", "g", "starts included")                                    \
    X(PT_FTP_BAG2_FUEL_G, 1, "bag2_fuel_g", "g", "bag2_fuel_g")                                        \
    X(PT_FTP_BAG3_FUEL_G, 2, "bag3_fuel_g", "g", "bag3_fuel_g")                                        \
    X(PT_FTP_BAG1_DISTANCE_M, 3, "bag1_distance_m", "m", "bag1_distance_m")                            \
    X(PT_FTP_BAG2_DISTANCE_M, 4, "bag2_distance_m", "m", "bag2_distance_m")                            \
    X(PT_FTP_BAG3_DISTANCE_M, 5, "bag3_distance_m", "m", "bag3_distance_m")                            \
    X(PT_FTP_COMPOSITE_FUEL_G_PER_KM, 6, "composite_fuel_g_per_km", "g/km", "composite_fuel_g_per_km") \
    X(PT_FTP_COMPOSITE_FUEL_L_PER_100KM, 7, "composite_fuel_l_per_100km", "l/100km",                   \
      "composite_fuel_l_per_100km")                                                                    \
    X(PT_FTP_COMPOSITE_CO2_G_PER_KM, 8, "composite_co2_g_per_km", "g/km",                              \
      "PT_E_UNSUPPORTED from pt_backward_ftp_figure() when the fuel is unknown")                       \
    X(PT_FTP_HOT_COMPOSITE_FUEL_G_PER_KM, 9, "hot_composite_fuel_g_per_km", "g/km",                    \
      "the composite of a fully warm engine")                                                          \
    X(PT_FTP_COLD_START_SHARE, 10, "cold_start_share", "", "composite / hot composite - 1")            \
    X(PT_FTP_BAG1_HOT_FUEL_G, 11, "bag1_hot_fuel_g", "g", "bag 1 driven fully warm")                   \
    X(PT_FTP_TEMP_BAG1_START_C, 12, "temp_bag1_start_c", "degC", "the soak temperature")               \
    X(PT_FTP_TEMP_BAG2_END_C, 13, "temp_bag2_end_c", "degC", "temp_bag2_end_c")                        \
    X(PT_FTP_TEMP_BAG3_START_C, 14, "temp_bag3_start_c", "degC", "after the soak")                     \
    X(PT_FTP_WARMUP_S, 15, "warmup_s", "s",                                                            \
      "time from the cold start until the thermostat opens (< 0: not in bags 1-2)")                    \
    X(PT_FTP_MISSES, 16, "misses", "", "steps not met over the three bags")

/** The enum of PT_BACKWARD_FTP_LIST. @since 0.1 */
typedef enum pt_backward_ftp_id {
#define PT_BACKWARD_FTP_LIST_ENUM_(e, v, name, unit, doc) e = v,
    PT_BACKWARD_FTP_LIST(PT_BACKWARD_FTP_LIST_ENUM_)
#undef PT_BACKWARD_FTP_LIST_ENUM_
    PT_FTP_FIGURE_COUNT = 17
} pt_backward_ftp_id;

/**
 * The FTP-75 as EPA runs it, on the built-in UDDS: bags 1 and 2 from a cold
 * start at PT_BWP_ENGINE_TEMP_INITIAL_C, the soak of PT_BWP_FTP_SOAK_S
 * with the engine off (it cools by the thermal model), bag 3 from the
 * temperature and SOC the soak leaves. The hot composite's bags 1-2 are
 * those of the cold run less the cold engine's extra fuel (the cold engine
 * runs the warm engine's operating points). Fuel is not SOC-corrected. The
 * simulator builds the built-in UDDS at its first call and keeps it. Afterwards the channels and
 * figures are those of the cold bags 1 + 2 run, the summary has an
 * "ftp75" object, and pt_backward_ftp_figure() reads the bags; a later
 * pt_backward_run() clears them. PT_BWP_ENGINE_THERMAL is not changed.
 * @param soc0 as pt_backward_run()
 * @return PT_OK; PT_E_UNSUPPORTED without an engine; as pt_backward_run().
 * @since 0.1
 */
PT_API pt_status pt_backward_ftp75(pt_backward *sim, double soc0);

/**
 * A figure of the last pt_backward_ftp75().
 * @return PT_OK; PT_E_STATE without one; PT_E_NOT_FOUND for an unknown id;
 *         PT_E_UNSUPPORTED for the CO2 composite of an unknown fuel;
 *         PT_E_INVALID_ARG.
 * @since 0.1
 */
PT_API pt_status pt_backward_ftp_figure(double *out_value, const pt_backward *sim, pt_backward_ftp_id figure);

/** Name of an FTP figure ("composite_co2_g_per_km", ...), NULL for an unknown id. @since 0.1 */
PT_API const char *pt_backward_ftp_figure_name(pt_backward_ftp_id figure);

PT_END_DECLS

#endif /* POWERTRAIN_BACKWARD_H */
