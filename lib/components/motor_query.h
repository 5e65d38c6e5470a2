/* Internal: what the analyses may ask of an electric machine without its
 * struct (motor.h: the struct and its inline evaluators, for the motor's
 * file and the powertrain layer): the inline evaluators out of line, at the
 * peak envelope. Not API. */
#ifndef PT_COMPONENTS_MOTOR_QUERY_H
#define PT_COMPONENTS_MOTOR_QUERY_H

#include <powertrain/motor.h>

/* The maximum speed (rad/s). */
double pt__motor_max_speed_(const pt_motor *m);
/* Peak motoring and generating torque magnitudes (N m) at wa in [0, max speed]. */
double pt__motor_peak_motoring_(const pt_motor *m, double wa);
double pt__motor_peak_generating_(const pt_motor *m, double wa);
/* Electrical power (W, > 0 drawn) at signed (w, T), no checks (paper 002 eq. 10). */
double pt__motor_electric_power_(const pt_motor *m, double w, double t);

#endif
