/* Internal: the forward simulation's state (a plain record, copied whole by
 * snapshots) and the handle. Not API; see include/powertrain/sim.h. */
#ifndef PT_ANALYSIS_SIM_H
#define PT_ANALYSIS_SIM_H

#include <stdint.h>

#include <powertrain/sim.h>

#include "components/gearbox_query.h"
#include "powertrain/control.h"

/* Everything that determines the future of a run: the snapshot record. */
typedef struct pt_sim_state {
    int32_t phase;       /* pt_sim_phase */
    int32_t gear;        /* 0-based */
    int32_t clutch;      /* pt_clutch_state */
    int32_t engine_on;   /* 0/1 */
    int32_t hev;         /* control: 1 the strategy asks for the engine (HEV mode), 0 EV */
    int32_t genset_on;   /* control: the series thermostat's latch (pt_ems_state) */
    int32_t fuel_empty;  /* the tank ran dry */
    int32_t stalled;     /* the engine stalled at least once */
    int32_t mode;        /* pt_op_mode of the last step */
    int32_t cs_phase;    /* control: cd_cs has reached charge sustaining (pt_ems_state) */
    double param[PT_SIM_P_COUNT];
    double input[PT_SIM_IN_COUNT];
    double t, v, x, a; /* time, speed, distance, acceleration of the last step */
    double w_e;        /* engine speed (its own state while the clutch is not locked) */
    double t_e, t_m;   /* lagged engine (brake, accessories included) and motor torques */
    double soc, fuel_g;
    double drv_int;    /* driver's integral of the speed error, m */
    double shift_timer;/* time since the last gear change, s */
    double engine_timer;/* time since the engine last started or stopped, s (the control's hold) */
    double steps;      /* steps done (exact as a double up to 2^53) */
    double out[PT_SIM_OUT_COUNT];
} pt_sim_state;

/* What the step needs of the components that does not change with the
 * state, read once at pt_sim_new through the components' query functions
 * (the powertrain is immutable; the step opens no component struct). */
typedef struct pt_sim_fixed {
    double s1, s2, eta1, eta2;   /* coupler paths (pt__coupler_paths; 1 without a coupler) */
    double e_stall_w, e_idle_w, e_max_w, e_rated_w; /* engine speeds (rad/s), rated power (W); 0 without */
    double e_inertia;            /* engine inertia as given, kg m^2 (0: not given) */
    double j_e;                  /* inertia of the engine's own speed state: max(e_inertia, J_E_MIN) */
    double m_max_w;              /* traction motor's maximum speed, rad/s (0 without) */
    /* the powertrain's clutch, or a virtual one (no clutch given: twice the
     * engine's peak torque, lossless, no lock slip) */
    double cl_capacity, cl_eta, cl_lock_slip;
    double mass, m_eq;           /* vehicle mass and the mass in its inertia force, kg */
    int32_t gears;
    double total[PT_GEARBOX_MAX_GEARS];   /* gear x final drive */
    double eta_fwd[PT_GEARBOX_MAX_GEARS]; /* input driving, final drive included */
    double eta_rev[PT_GEARBOX_MAX_GEARS]; /* output driving */
} pt_sim_fixed;

#define PT_SIM_J_E_MIN 0.02 /* kg m^2: engine inertia used for its own speed state when none is given */

struct pt_sim {
    const pt_powertrain *p; /* borrowed */
    pt_sim_fixed fx;        /* the components' state-independent values */
    double launch_w;        /* engine launch speed: max(minimum running, idle) */
    pt_ems ems;             /* the powertrain's strategy with the bench's overrides (at initialise) */
    uint64_t fp;
    pt_sim_state s;
};

#define PT_SIM_SNAPSHOT_MAGIC 0x4d495350u /* "PSIM" little-endian */
#define PT_SIM_SNAPSHOT_VERSION 3u /* 2: a checksum, every field checked; the control unit's latches; 3: gear command, dynamometer, three outputs */

/* What a parameter, input or output is: its unit (SI, FMI syntax: "m/s",
 * "N.m", "1/s2"; "" dimensionless), whether it is discrete, a description. */
typedef struct pt_sim_var_doc {
    const char *unit;
    int discrete;
    const char *description;
} pt_sim_var_doc;
extern const pt_sim_var_doc pt__sim_param_docs[PT_SIM_P_COUNT];
extern const pt_sim_var_doc pt__sim_input_docs[PT_SIM_IN_COUNT];
extern const pt_sim_var_doc pt__sim_output_docs[PT_SIM_OUT_COUNT];

/* One step (state INITIALISED or STEPPING checked by the caller). */
pt_status pt__sim_step_(pt_sim *sim);

#endif
