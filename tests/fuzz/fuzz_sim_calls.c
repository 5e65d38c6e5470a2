/* libFuzzer harness: random legal and illegal call sequences on the
 * stepping API (issue 20). Each input byte pair is (call, argument): setup,
 * set_param, initialise, set_input, step, snapshot, restore, terminate,
 * reset, get_output, run_cycle, with arguments drawn from a table of
 * ordinary, edge and hostile values and ids in and out of range. After a
 * refused call the whole state is byte-identical and a message is set;
 * after an accepted one every output is finite. */
#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include <powertrain.h>

#include "analysis/sim.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static pt_powertrain *pts[2];
static pt_sim *sims[2]; /* made once (the fingerprint costs), reset per input */
static pt_cycle *cycle;

static const double values[] = {0.0, 0.01, 0.1, 0.5, 1.0, -1.0, 2.0, 100.0, 200.0, 1e-300, 1e300, -1e300,
                                (double)NAN, (double)INFINITY, -(double)INFINITY, 1e-9, 0.999, 5.0, 30.0, 1e6};
#define NV (sizeof values / sizeof *values)

static void setup(void)
{
    if (cycle) return;
    if (pt_powertrain_new_builtin(&pts[0], "paper000_hev") != PT_OK) abort();
    if (pt_powertrain_new_builtin(&pts[1], "paper001_tmed_phev") != PT_OK) abort();
    if (pt_sim_new(&sims[0], pts[0]) != PT_OK || pt_sim_new(&sims[1], pts[1]) != PT_OK) abort();
    /* 6 s up to 9 m/s and back (run_cycle: 600 steps at the default dt of
     * 0.01 s, was 2000 with a 20 s cycle, for the same phases: launch,
     * acceleration, braking to a stop) */
    double t[7], v[7];
    for (int k = 0; k <= 6; ++k) t[k] = k, v[k] = k < 3 ? 3.0 * k : 18.0 - 3.0 * k;
    if (pt_cycle_new_from_arrays(&cycle, t, v, NULL, 7, 1.0) != PT_OK) abort();
}

static void outputs_finite(const pt_sim *s)
{
    double out[PT_SIM_OUT_COUNT];
    if (pt_sim_get_outputs(out, PT_SIM_OUT_COUNT, s) != PT_OK) return; /* before INITIALISED */
    for (int i = 0; i < PT_SIM_OUT_COUNT; ++i)
        if (!isfinite(out[i])) abort();
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    setup();
    if (size < 1) return 0;
    pt_sim *s = sims[data[0] & 1];
    if (pt_sim_reset(s) != PT_OK) abort();
    char snap[4096];
    size_t nsnap = 0;
    for (size_t k = 1; k + 1 < size; k += 2) {
        const int call = data[k] % 11, arg = data[k + 1];
        const double x = values[arg % NV];
        const int id = (arg >> 4) - 2; /* -2 .. 13: ids in and out of range */
        pt_sim_state before = s->s;
        double sum[PT_SIM_SUM_COUNT], out;
        size_t need = 0;
        pt_status st = PT_OK;
        pt_clear_error();
        switch (call) {
        case 0: st = pt_sim_setup(s); break;
        case 1: st = pt_sim_set_param(s, (pt_sim_param)id, x); break;
        case 2: st = pt_sim_initialise(s); break;
        case 3: st = pt_sim_set_input(s, (pt_sim_input)(id % 8), x); break;
        case 4: st = pt_sim_step(s); break;
        case 5:
            st = pt_sim_snapshot(snap, sizeof snap, &need, s);
            if (st == PT_OK) nsnap = need;
            break;
        case 6: st = pt_sim_restore(s, snap, nsnap); break;
        case 7: st = pt_sim_terminate(s); break;
        case 8: st = pt_sim_reset(s); break;
        case 9: st = pt_sim_get_output(&out, s, (pt_sim_output)(id * 2)); break;
        default: st = pt_sim_run_cycle(sum, PT_SIM_SUM_COUNT, NULL, 0, NULL, s, cycle, 1 + arg % 3); break;
        }
        if (st != PT_OK) {
            if (pt_last_error()[0] == '\0') abort();
            if (memcmp(&before, &s->s, sizeof before) != 0) abort(); /* refused: nothing changed */
        } else {
            outputs_finite(s);
            if (call == 10)
                for (int i = 0; i < PT_SIM_SUM_COUNT; ++i)
                    if (!isfinite(sum[i])) abort();
        }
    }
    return 0;
}
