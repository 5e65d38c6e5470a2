/* Internal: the "in use" flag of a handle that calls back into user code.
 * A solve holds it; a call that would change the handle meanwhile (from the
 * solve's own callback, or from another thread) fails to take it and is
 * refused with PT_E_STATE, changing nothing. Not API. */
#ifndef PT_CORE_BUSY_H
#define PT_CORE_BUSY_H

#include <stdatomic.h>
#include <stdbool.h>

#include "core/error.h"

typedef atomic_int pt_busy; /* 0: free; zero-initialised by calloc */

static inline bool pt__busy_take(pt_busy *b)
{
    int expected = 0;
    return atomic_compare_exchange_strong(b, &expected, 1);
}
/* Release the flag and pass on the status of the call that held it. */
static inline pt_status pt__busy_give(pt_busy *b, pt_status s)
{
    atomic_store(b, 0);
    return s;
}
static inline bool pt__busy_held(const pt_busy *b) { return atomic_load(b) != 0; }

/* The refusal of call fn while the handle is in use. */
static inline pt_status pt__busy_error(const char *fn)
{
    return pt__error(PT_E_STATE,
                    "%s: the handle is being solved (a call from its own callback or another thread); a callback may "
                    "only read parameters and return non-zero to cancel",
                    fn);
}

#endif
