/* What the model harnesses (fuzz_model, fuzz_struct) run on every accepted
 * powertrain, and the properties they check (issue 20, item 15). */
#ifndef PT_FUZZ_RUN_H
#define PT_FUZZ_RUN_H

#include <powertrain.h>

/* A failed property: the file, the line and the library's last message on
 * stderr, then abort() (libFuzzer keeps the input). */
#define need(ok) ((ok) ? (void)0 : pt_fuzz_fail(__FILE__, __LINE__))
void pt_fuzz_fail(const char *file, int line);

/* A refusal carries a message. */
void pt_fuzz_refused_with_message(pt_status s);

/* Top speed in every mode, a backward simulation (every figure finite, the
 * energy audit closed, the distance that of the cycle, fuel >= 0, SOC in
 * [0, 1]), a forward simulation with the built-in driver at dt 0.1 s (the
 * summary finite, fuel >= 0, SOC in [0, 1], the steps those of the cycle)
 * and, with a battery, a DP of 11 SOC points x 5 splits (fuel and SOC_N
 * finite, the trajectory's fuel summing to its total). Keep the cycle short:
 * the cost of an execution is that of these runs. */
void pt_fuzz_run(const pt_powertrain *p, const pt_cycle *c);

/* The 20 s trapezoid (0 to peak in 5 s, 10 s at peak, back to 0 in 5 s)
 * the harnesses drive. */
pt_cycle *pt_fuzz_trapezoid(double peak_m_s);

#endif
