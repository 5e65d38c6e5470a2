/* Drive cycles: construction from built-in data, CSV, JSON and arrays;
 * uniform resampling; concatenation; key figures; CSV and JSON output.
 *
 * Discretisation (docs/models.md, "Drive cycles"): samples t_k = t0 + k*dt,
 * speed linear between samples, so step k has the mean speed
 * (v_k + v_k+1)/2 and the constant acceleration (v_k+1 - v_k)/dt, and the
 * distance is the trapezoidal rule, exact for the piecewise-linear trace. */
#include "components/cycle.h"

#include <locale.h>
#include <float.h>
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "components/builtin.h"
#include "components/component.h"
#include "core/error.h"
#include "core/json.h"

#define DEFAULT_DT_S 1.0
#define MAX_DT_S 3600.0
#define MAX_REPEAT 1000
/* Times within this fraction of dt of a grid point count as on the grid. */
#define GRID_TOL 1e-9

/* km/h and mph to m/s (mph exact by definition of the international mile). */
#define KMH_TO_M_S (1.0 / 3.6)
#define MPH_TO_M_S 0.44704

/* ---- raw input (before resampling) -------------------------------------- */

typedef struct raw_cycle {
    size_t n, cap;
    double *t, *v, *g, *turn; /* v in m/s, g as a fraction */
    int32_t *gear, *terrain;
    bool has_g, has_gear, has_turn, has_terrain;
    bool owned; /* arrays malloc'd here (else borrowed) */
} raw_cycle;

static void raw_free(raw_cycle *r)
{
    if (r->owned) {
        free(r->t);
        free(r->v);
        free(r->g);
        free(r->turn);
        free(r->gear);
        free(r->terrain);
    }
    memset(r, 0, sizeof *r);
}

/* ---- allocation --------------------------------------------------------- */

void pt_cycle_free(pt_cycle *c)
{
    if (!c) return;
    free(c->time_s);
    free(c->speed_m_s);
    free(c->grade);
    free(c->v_mean_m_s);
    free(c->accel_m_s2);
    free(c->grade_mean);
    free(c->gear);
    free(c->turn_radius_m);
    free(c->terrain);
    free(c);
}

static pt_status cycle_alloc(pt_cycle **out, size_t n, bool gear, bool turn, bool terrain)
{
    *out = NULL;
    pt_cycle *c = calloc(1, sizeof *c);
    if (!c) return pt__error(PT_E_NOMEM, "cycle: out of memory");
    c->n = n;
    c->time_s = calloc(n, sizeof(double));
    c->speed_m_s = calloc(n, sizeof(double));
    c->grade = calloc(n, sizeof(double));
    c->v_mean_m_s = calloc(n - 1, sizeof(double));
    c->accel_m_s2 = calloc(n - 1, sizeof(double));
    c->grade_mean = calloc(n - 1, sizeof(double));
    if (gear) c->gear = calloc(n, sizeof(int32_t));
    if (turn) c->turn_radius_m = calloc(n, sizeof(double));
    if (terrain) c->terrain = calloc(n, sizeof(int32_t));
    if (!c->time_s || !c->speed_m_s || !c->grade || !c->v_mean_m_s || !c->accel_m_s2 || !c->grade_mean ||
        (gear && !c->gear) || (turn && !c->turn_radius_m) || (terrain && !c->terrain)) {
        pt_cycle_free(c);
        return pt__error(PT_E_NOMEM, "cycle: out of memory for %zu samples", n);
    }
    *out = c;
    return PT_OK;
}

/* Times on the grid and the per-step arrays (see cycle.h). */
static void cycle_finish(pt_cycle *c)
{
    for (size_t k = 0; k < c->n; ++k) c->time_s[k] = c->t0_s + (double)k * c->dt_s;
    for (size_t k = 0; k + 1 < c->n; ++k) {
        c->v_mean_m_s[k] = 0.5 * (c->speed_m_s[k] + c->speed_m_s[k + 1]);
        c->accel_m_s2[k] = (c->speed_m_s[k + 1] - c->speed_m_s[k]) / c->dt_s;
        c->grade_mean[k] = 0.5 * (c->grade[k] + c->grade[k + 1]);
    }
}

/* Names are one line (control characters become '_'), so that the CSV
 * header comment that carries them stays one line. */
static void set_name(pt_cycle *c, const char *name)
{
    snprintf(c->name, sizeof c->name, "%s", name ? name : "");
    for (char *p = c->name; *p; ++p)
        if ((unsigned char)*p < 0x20 || *p == 0x7f) *p = '_';
}

/* Number of grid points t0 + k*dt in [t0, t0 + span]; `mag` is the largest
 * |time|, whose rounding the tolerance covers (so that a written cycle
 * reads back with its own sample count). */
static pt_status grid_count(size_t *out, double span, double dt, double mag, const char *where)
{
    char a[32], b[32];
    double steps = span / dt;
    double whole = floor(steps + GRID_TOL + 8.0 * DBL_EPSILON * mag / dt);
    if (!(whole >= 1.0))
        return pt__error(PT_E_RANGE, "%s: dt_s = %s is longer than the cycle (%s s)", where, pt__fmt_double(a, dt),
                        pt__fmt_double(b, span));
    if (whole + 1.0 > (double)PT_CYCLE_MAX_SAMPLES)
        return pt__error(PT_E_LIMIT, "%s: %s s at dt_s = %s would exceed %zu samples", where, pt__fmt_double(a, span),
                        pt__fmt_double(b, dt), PT_CYCLE_MAX_SAMPLES);
    *out = (size_t)whole + 1;
    return PT_OK;
}

static pt_status check_dt(double *dt, const char *where)
{
    char a[32];
    if (*dt == 0.0) *dt = DEFAULT_DT_S;
    if (!(*dt > 0.0 && *dt <= MAX_DT_S))
        return pt__error(PT_E_RANGE, "%s: dt_s: expected a number in (0, 3600] (0 for the default 1 s), got %s", where,
                        pt__fmt_double(a, *dt));
    return PT_OK;
}

/* Resample a validated raw trace (n >= 2, times strictly increasing) onto
 * the uniform grid t0 + k*dt: speed and grade by linear interpolation, gear,
 * turning radius and terrain by holding the value of the last row at or
 * before each grid time. A remainder shorter than dt at the end is dropped. */
static pt_status build(pt_cycle **out, const raw_cycle *r, double dt, const char *name, const char *where)
{
    *out = NULL;
    pt_status s = check_dt(&dt, where);
    if (s != PT_OK) return s;
    const double t0 = r->t[0];
    size_t m;
    s = grid_count(&m, r->t[r->n - 1] - t0, dt, fmax(fabs(t0), fabs(r->t[r->n - 1])), where);
    if (s != PT_OK) return s;
    const size_t most = r->n > PT_CYCLE_RESAMPLE_FLOOR / PT_CYCLE_RESAMPLE_FACTOR ? PT_CYCLE_RESAMPLE_FACTOR * r->n
                                                                                 : PT_CYCLE_RESAMPLE_FLOOR;
    if (m > most) {
        char a[32];
        return pt__error(PT_E_LIMIT,
                        "%s: %zu samples at dt_s = %s from %zu rows: resampling gives at most %zu samples (%d a row, "
                        "or %d)",
                        where, m, pt__fmt_double(a, dt), r->n, most, PT_CYCLE_RESAMPLE_FACTOR, PT_CYCLE_RESAMPLE_FLOOR);
    }
    pt_cycle *c;
    s = cycle_alloc(&c, m, r->has_gear, r->has_turn, r->has_terrain);
    if (s != PT_OK) return s;
    c->t0_s = t0;
    c->dt_s = dt;
    c->has_grade = r->has_g;
    set_name(c, name);
    bool uniform = r->n == m;
    for (size_t k = 0; uniform && k < m; ++k)
        if (fabs(r->t[k] - (t0 + (double)k * dt)) > GRID_TOL * dt) uniform = false;
    size_t i = 0; /* segment [r->t[i], r->t[i+1]] holding the grid time */
    for (size_t k = 0; k < m; ++k) {
        size_t j; /* row held for the integer columns */
        double f;
        if (uniform) {
            i = j = k;
            f = 0.0;
            if (i == r->n - 1) i = r->n - 2, f = 1.0;
        } else {
            double t = t0 + (double)k * dt;
            while (i + 2 < r->n && r->t[i + 1] <= t) ++i;
            f = (t - r->t[i]) / (r->t[i + 1] - r->t[i]);
            if (f < 0.0) f = 0.0;
            if (f > 1.0 || fabs(t - r->t[i + 1]) <= GRID_TOL * dt) f = 1.0;
            if (fabs(t - r->t[i]) <= GRID_TOL * dt) f = 0.0;
            j = f >= 1.0 ? i + 1 : i;
        }
        /* linear interpolation; the end nodes are reproduced exactly */
        if (f == 0.0) {
            c->speed_m_s[k] = r->v[i];
            if (r->has_g) c->grade[k] = r->g[i];
        } else if (f == 1.0) {
            c->speed_m_s[k] = r->v[i + 1];
            if (r->has_g) c->grade[k] = r->g[i + 1];
        } else {
            c->speed_m_s[k] = r->v[i] + f * (r->v[i + 1] - r->v[i]);
            if (r->has_g) c->grade[k] = r->g[i] + f * (r->g[i + 1] - r->g[i]);
        }
        if (r->has_gear) c->gear[k] = r->gear[j];
        if (r->has_turn) c->turn_radius_m[k] = r->turn[j];
        if (r->has_terrain) c->terrain[k] = r->terrain[j];
    }
    cycle_finish(c);
    *out = c;
    return PT_OK;
}

/* A raw view of a built cycle (borrowed arrays), for resampling it. */
static raw_cycle raw_view(const pt_cycle *c)
{
    raw_cycle r;
    memset(&r, 0, sizeof r);
    r.n = c->n;
    r.t = c->time_s;
    r.v = c->speed_m_s;
    r.g = c->grade;
    r.turn = c->turn_radius_m;
    r.gear = c->gear;
    r.terrain = c->terrain;
    r.has_g = c->has_grade;
    r.has_gear = c->gear != NULL;
    r.has_turn = c->turn_radius_m != NULL;
    r.has_terrain = c->terrain != NULL;
    return r;
}

/* ---- number parsing in the C locale ------------------------------------- */

static locale_t c_numeric;
static pthread_once_t c_numeric_once = PTHREAD_ONCE_INIT;
static void make_c_numeric(void) { c_numeric = newlocale(LC_NUMERIC_MASK, "C", (locale_t)0); }

static locale_t enter_c(void)
{
    pthread_once(&c_numeric_once, make_c_numeric);
    return c_numeric ? uselocale(c_numeric) : (locale_t)0;
}

static void leave_c(locale_t previous)
{
    if (previous) uselocale(previous);
}

enum { NUM_OK, NUM_SYNTAX, NUM_NONFINITE };

static bool word_is(const char *s, size_t len, const char *w)
{
    if (len != strlen(w)) return false;
    for (size_t i = 0; i < len; ++i) {
        char ch = s[i];
        if (ch >= 'A' && ch <= 'Z') ch = (char)(ch - 'A' + 'a');
        if (ch != w[i]) return false;
    }
    return true;
}

/* A decimal number [+-]digits[.digits][(e|E)[+-]digits] (at least one
 * digit in the mantissa); strtod converts it, in the C locale set by the
 * caller. "nan", "inf", "infinity" and overflow are NUM_NONFINITE. */
static int parse_number(const char *s, size_t len, double *out)
{
    size_t i = 0, digits = 0;
    if (i < len && (s[i] == '+' || s[i] == '-')) ++i;
    const char *word = s + i;
    size_t wlen = len - i;
    if (word_is(word, wlen, "nan") || word_is(word, wlen, "inf") || word_is(word, wlen, "infinity"))
        return NUM_NONFINITE;
    while (i < len && s[i] >= '0' && s[i] <= '9') ++i, ++digits;
    if (i < len && s[i] == '.') {
        ++i;
        while (i < len && s[i] >= '0' && s[i] <= '9') ++i, ++digits;
    }
    if (digits == 0) return NUM_SYNTAX;
    if (i < len && (s[i] == 'e' || s[i] == 'E')) {
        ++i;
        if (i < len && (s[i] == '+' || s[i] == '-')) ++i;
        size_t ed = 0;
        while (i < len && s[i] >= '0' && s[i] <= '9') ++i, ++ed;
        if (ed == 0) return NUM_SYNTAX;
    }
    if (i != len || len >= 128) return NUM_SYNTAX;
    char buf[128];
    memcpy(buf, s, len);
    buf[len] = '\0';
    double x = strtod(buf, NULL);
    if (!isfinite(x)) return NUM_NONFINITE;
    *out = x;
    return NUM_OK;
}

/* ---- CSV ---------------------------------------------------------------- */

enum { COL_TIME, COL_KMH, COL_MS, COL_MPH, COL_GRADE_PCT, COL_GRADE, COL_GEAR, COL_TURN, COL_TERRAIN, NCOLKINDS };
static const char *const col_names[NCOLKINDS] = {"time_s",    "speed_kmh", "speed_m_s",     "speed_mph", "grade_pct",
                                                 "grade",     "gear",      "turn_radius_m", "terrain"};
#define COL_LIST "time_s, speed_kmh, speed_m_s, speed_mph, grade_pct, grade, gear, turn_radius_m, terrain"

typedef struct csv_state {
    const char *src;  /* name in messages */
    size_t line;      /* current physical line, 1-based */
    int cols[NCOLKINDS]; /* kind per header position */
    int ncols;
    int pos[NCOLKINDS];  /* header position per kind, -1 if absent */
    raw_cycle raw;
} csv_state;

static void trim(const char **b, const char **e)
{
    while (*b < *e && (**b == ' ' || **b == '\t')) ++*b;
    while (*e > *b && (*(*e - 1) == ' ' || *(*e - 1) == '\t' || *(*e - 1) == '\r')) --*e;
}

static pt_status csv_header(csv_state *st, const char *b, const char *e)
{
    for (int k = 0; k < NCOLKINDS; ++k) st->pos[k] = -1;
    st->ncols = 0;
    const char *p = b;
    for (;;) {
        const char *ce = memchr(p, ',', (size_t)(e - p));
        if (!ce) ce = e;
        const char *nb = p, *ne = ce;
        trim(&nb, &ne);
        if (ne - nb >= 2 && *nb == '"' && *(ne - 1) == '"') ++nb, --ne;
        int kind = -1;
        for (int k = 0; k < NCOLKINDS; ++k)
            if ((size_t)(ne - nb) == strlen(col_names[k]) && memcmp(nb, col_names[k], (size_t)(ne - nb)) == 0) kind = k;
        if (kind < 0)
            return pt__error(PT_E_SCHEMA, "%s:%zu: unknown column \"%.*s\" (expected one of: " COL_LIST ")", st->src,
                            st->line, (int)((ne - nb) > 40 ? 40 : (ne - nb)), nb);
        if (st->pos[kind] >= 0)
            return pt__error(PT_E_SCHEMA, "%s:%zu: duplicate column \"%s\"", st->src, st->line, col_names[kind]);
        if (st->ncols >= NCOLKINDS) /* unreachable: more would be a duplicate */
            return pt__error(PT_E_INTERNAL, "%s:%zu: too many columns", st->src, st->line);
        st->pos[kind] = st->ncols;
        st->cols[st->ncols++] = kind;
        if (ce == e) break;
        p = ce + 1;
    }
    int speeds = (st->pos[COL_KMH] >= 0) + (st->pos[COL_MS] >= 0) + (st->pos[COL_MPH] >= 0);
    if (st->pos[COL_TIME] < 0)
        return pt__error(PT_E_SCHEMA, "%s:%zu: missing column \"time_s\"", st->src, st->line);
    if (speeds == 0)
        return pt__error(PT_E_SCHEMA, "%s:%zu: missing speed column (expected one of speed_kmh, speed_m_s, speed_mph)",
                        st->src, st->line);
    if (speeds > 1)
        return pt__error(PT_E_SCHEMA, "%s:%zu: more than one speed column (expected one of speed_kmh, speed_m_s, speed_mph)",
                        st->src, st->line);
    if (st->pos[COL_GRADE] >= 0 && st->pos[COL_GRADE_PCT] >= 0)
        return pt__error(PT_E_SCHEMA, "%s:%zu: both grade and grade_pct given (expected one of them)", st->src,
                        st->line);
    st->raw.has_g = st->pos[COL_GRADE] >= 0 || st->pos[COL_GRADE_PCT] >= 0;
    st->raw.has_gear = st->pos[COL_GEAR] >= 0;
    st->raw.has_turn = st->pos[COL_TURN] >= 0;
    st->raw.has_terrain = st->pos[COL_TERRAIN] >= 0;
    return PT_OK;
}

static pt_status raw_grow(raw_cycle *r, const char *where)
{
    if (r->n < r->cap) return PT_OK;
    size_t cap = r->cap ? 2 * r->cap : 2048;
    double *t = realloc(r->t, cap * sizeof *t);
    if (t) r->t = t;
    double *v = t ? realloc(r->v, cap * sizeof *v) : NULL;
    if (v) r->v = v;
    double *g = v ? realloc(r->g, cap * sizeof *g) : NULL;
    if (g) r->g = g;
    double *tu = g ? realloc(r->turn, cap * sizeof *tu) : NULL;
    if (tu) r->turn = tu;
    int32_t *ge = tu ? realloc(r->gear, cap * sizeof *ge) : NULL;
    if (ge) r->gear = ge;
    int32_t *te = ge ? realloc(r->terrain, cap * sizeof *te) : NULL;
    if (te) r->terrain = te;
    if (!te) return pt__error(PT_E_NOMEM, "%s: out of memory", where);
    r->cap = cap;
    return PT_OK;
}

static const char *cell_text(char buf[40], const char *b, const char *e)
{
    size_t n = (size_t)(e - b);
    if (n > 32) n = 32;
    for (size_t i = 0; i < n; ++i) buf[i] = (b[i] >= 0x20 && b[i] < 0x7f) ? b[i] : '?';
    strcpy(buf + n, (size_t)(e - b) > 32 ? "..." : "");
    return buf;
}

static pt_status csv_row(csv_state *st, const char *b, const char *e)
{
    raw_cycle *r = &st->raw;
    if (r->n >= PT_CYCLE_MAX_SAMPLES)
        return pt__error(PT_E_LIMIT, "%s:%zu: more than %zu rows", st->src, st->line, PT_CYCLE_MAX_SAMPLES);
    int cells = 1;
    for (const char *p = b; p < e; ++p) cells += *p == ',';
    if (cells != st->ncols) {
        char list[200] = "";
        size_t used = 0;
        for (int k = 0; k < st->ncols; ++k)
            used += (size_t)snprintf(list + used, sizeof list - used, "%s%s", k ? ", " : "", col_names[st->cols[k]]);
        return pt__error(PT_E_PARSE, "%s:%zu: expected %d cell%s (%s), got %d", st->src, st->line, st->ncols,
                        st->ncols == 1 ? "" : "s", list, cells);
    }
    pt_status s = raw_grow(r, st->src);
    if (s != PT_OK) return s;
    size_t i = r->n;
    r->g[i] = 0.0;
    r->turn[i] = 0.0;
    r->gear[i] = 0;
    r->terrain[i] = 0;
    const char *p = b;
    for (int k = 0; k < st->ncols; ++k) {
        const char *ce = memchr(p, ',', (size_t)(e - p));
        if (!ce) ce = e;
        const char *vb = p, *ve = ce;
        trim(&vb, &ve);
        p = ce + 1;
        int kind = st->cols[k];
        const char *col = col_names[kind];
        char got[40], want_buf[64];
        if (vb == ve) return pt__error(PT_E_SCHEMA, "%s:%zu: %s: missing value", st->src, st->line, col);
        double x = 0.0;
        int rc = parse_number(vb, (size_t)(ve - vb), &x);
        if (rc == NUM_SYNTAX)
            return pt__error(PT_E_PARSE, "%s:%zu: %s: expected a number, got \"%s\"", st->src, st->line, col,
                            cell_text(got, vb, ve));
        const char *want = NULL;
        bool ok = rc == NUM_OK;
        switch (kind) {
        case COL_TIME:
            if (ok && i > 0 && !(x > r->t[i - 1])) {
                char prev[32];
                return pt__error(PT_E_RANGE, "%s:%zu: time_s: expected a number > %s (time must increase), got %s",
                                st->src, st->line, pt__fmt_double(prev, r->t[i - 1]), cell_text(got, vb, ve));
            }
            ok = ok && fabs(x) <= PT_CYCLE_TIME_MAX_S;
            want = "a number in [-1e9, 1e9]";
            r->t[i] = x;
            break;
        case COL_KMH:
        case COL_MS:
        case COL_MPH: {
            const double f = kind == COL_KMH ? KMH_TO_M_S : kind == COL_MPH ? MPH_TO_M_S : 1.0;
            ok = ok && x >= 0.0 && x * f <= PT_CYCLE_SPEED_MAX_M_S;
            want = pt__range_text(want_buf, PT_IN(0, PT_CYCLE_SPEED_MAX_M_S / f));
            r->v[i] = x * f;
            break;
        }
        case COL_GRADE_PCT:
            ok = ok && x >= -100.0 && x <= 100.0;
            want = "a number in [-100, 100]";
            r->g[i] = x / 100.0;
            break;
        case COL_GRADE:
            ok = ok && x >= -1.0 && x <= 1.0;
            want = "a number in [-1, 1]";
            r->g[i] = x;
            break;
        case COL_GEAR:
            ok = ok && x >= 0.0 && x <= PT_CYCLE_GEAR_MAX && x == floor(x);
            want = "an integer in [0, 30]";
            r->gear[i] = ok ? (int32_t)x : 0;
            break;
        case COL_TURN:
            ok = ok && x >= 0.0;
            want = "a finite number >= 0 (0 = straight ahead)";
            r->turn[i] = x;
            break;
        default: /* COL_TERRAIN */
            ok = ok && x >= 0.0 && x <= PT_CYCLE_TERRAIN_MAX && x == floor(x);
            want = "an integer in [0, 255]";
            r->terrain[i] = ok ? (int32_t)x : 0;
            break;
        }
        if (!ok)
            return pt__error(PT_E_RANGE, "%s:%zu: %s: expected %s, got %s", st->src, st->line, col, want,
                            cell_text(got, vb, ve));
    }
    r->n = i + 1;
    return PT_OK;
}

/* Parse the CSV text into st->raw (owned arrays). */
static pt_status csv_parse(csv_state *st, const char *text, size_t len)
{
    if (len >= 3 && (unsigned char)text[0] == 0xEF && (unsigned char)text[1] == 0xBB &&
        (unsigned char)text[2] == 0xBF) {
        text += 3;
        len -= 3;
    }
    const char *end = text + len;
    bool header = false;
    pt_status s = PT_OK;
    st->line = 0;
    for (const char *p = text; p < end && s == PT_OK;) {
        const char *eol = memchr(p, '\n', (size_t)(end - p));
        if (!eol) eol = end;
        ++st->line;
        const char *b = p, *e = eol;
        p = eol < end ? eol + 1 : end;
        trim(&b, &e);
        if (b == e || *b == '#') continue;
        if (!header) {
            s = csv_header(st, b, e);
            header = true;
        } else {
            s = csv_row(st, b, e);
        }
    }
    if (s != PT_OK) return s;
    if (!header)
        return pt__error(PT_E_PARSE, "%s: no header row (expected a line naming the columns, e.g. time_s,speed_kmh)",
                        st->src);
    if (st->raw.n < 2)
        return pt__error(PT_E_RANGE, "%s: expected at least 2 data rows, got %zu", st->src, st->raw.n);
    return PT_OK;
}

/* File stem of a path: "data/UDDS.csv" -> "UDDS". */
static void stem_of(char *out, size_t cap, const char *path)
{
    const char *base = strrchr(path, '/');
    base = base ? base + 1 : path;
    const char *dot = strrchr(base, '.');
    size_t n = dot && dot > base ? (size_t)(dot - base) : strlen(base);
    if (n >= cap) n = cap - 1;
    memcpy(out, base, n);
    out[n] = '\0';
}

static pt_status from_csv(pt_cycle **out, const char *text, size_t len, const char *src, const char *name, double dt)
{
    *out = NULL;
    if (len > PT_CYCLE_CSV_MAX)
        return pt__error(PT_E_LIMIT, "%s: CSV text of %zu bytes exceeds the limit of %zu bytes", src, len,
                        PT_CYCLE_CSV_MAX);
    const char *nul = memchr(text, '\0', len);
    if (nul) return pt__error(PT_E_PARSE, "%s: NUL byte at offset %zu", src, (size_t)(nul - text));
    csv_state st;
    memset(&st, 0, sizeof st);
    st.src = src;
    st.raw.owned = true;
    pt_status s = check_dt(&dt, src);
    if (s == PT_OK) {
        locale_t previous = enter_c();
        s = csv_parse(&st, text, len);
        leave_c(previous);
    }
    if (s == PT_OK) s = build(out, &st.raw, dt, name, src);
    raw_free(&st.raw);
    return s;
}

pt_status pt_cycle_new_from_csv(pt_cycle **out, const char *text, size_t len, const char *source, double dt_s)
{
    if (!out) return pt__error(PT_E_INVALID_ARG, "cycle: out is NULL");
    *out = NULL;
    if (!text) return pt__error(PT_E_INVALID_ARG, "cycle: text is NULL");
    const char *src = source ? source : "csv";
    char name[PT_CYCLE_NAME_MAX];
    stem_of(name, sizeof name, src);
    return from_csv(out, text, len, src, name, dt_s);
}

pt_status pt_cycle_new_from_csv_file(pt_cycle **out, const char *path, double dt_s)
{
    if (!out) return pt__error(PT_E_INVALID_ARG, "cycle: out is NULL");
    *out = NULL;
    if (!path) return pt__error(PT_E_INVALID_ARG, "cycle: path is NULL");
    char *text;
    size_t len;
    pt_status s = pt__file_read(&text, &len, path, PT_CYCLE_CSV_MAX);
    if (s != PT_OK) return s;
    s = pt_cycle_new_from_csv(out, text, len, path, dt_s);
    free(text);
    return s;
}

/* ---- built-in cycles ---------------------------------------------------- */

static pt_status builtin(pt_cycle **out, const char *name, const char *path)
{
    *out = NULL;
    const pt_builtin_entry *e = pt__builtin_find("cycle", name);
    if (!e) {
        char list[600] = "";
        size_t used = 0;
        for (size_t i = 0; i < pt__builtin_entry_count && used < sizeof list - 80; ++i)
            if (strcmp(pt__builtin_entries[i].kind, "cycle") == 0)
                used += (size_t)snprintf(list + used, sizeof list - used, "%s\"%s\"", used ? ", " : "",
                                         pt__builtin_entries[i].name);
        return pt__error(PT_E_NOT_FOUND, "%s: no built-in cycle named \"%.60s\" (available: %s)",
                        path[0] ? path : "(root)", name, used ? list : "none");
    }
    pt_status s = from_csv(out, e->text, e->len, e->name, e->name, DEFAULT_DT_S);
    return s == PT_OK || s == PT_E_NOMEM ? s : pt__error_prefix(PT_E_INTERNAL, "built-in cycle");
}

pt_status pt_cycle_new_builtin(pt_cycle **out, const char *name)
{
    if (!out) return pt__error(PT_E_INVALID_ARG, "cycle: out is NULL");
    *out = NULL;
    if (!name) return pt__error(PT_E_INVALID_ARG, "cycle: name is NULL");
    return builtin(out, name, "");
}

/* ---- arrays, constant speed, concatenation ------------------------------ */

pt_status pt_cycle_new_from_arrays(pt_cycle **out, const double *time_s, const double *speed_m_s, const double *grade,
                                   size_t n, double dt_s)
{
    char a[32], b[32];
    if (!out) return pt__error(PT_E_INVALID_ARG, "cycle: out is NULL");
    *out = NULL;
    if (!time_s || !speed_m_s) return pt__error(PT_E_INVALID_ARG, "cycle: time_s or speed_m_s is NULL");
    if (n < 2) return pt__error(PT_E_RANGE, "cycle: expected at least 2 samples, got %zu", n);
    if (n > PT_CYCLE_MAX_SAMPLES)
        return pt__error(PT_E_LIMIT, "cycle: %zu samples exceed the limit of %zu", n, PT_CYCLE_MAX_SAMPLES);
    for (size_t i = 0; i < n; ++i) {
        if (!(fabs(time_s[i]) <= PT_CYCLE_TIME_MAX_S))
            return pt__error(PT_E_RANGE, "time_s[%zu]: expected a number in [-1e9, 1e9], got %s", i,
                            pt__fmt_double(a, time_s[i]));
        if (i > 0 && !(time_s[i] > time_s[i - 1]))
            return pt__error(PT_E_RANGE, "time_s[%zu]: expected a number > %s (time must increase), got %s", i,
                            pt__fmt_double(a, time_s[i - 1]), pt__fmt_double(b, time_s[i]));
        if (!(speed_m_s[i] >= 0.0 && speed_m_s[i] <= PT_CYCLE_SPEED_MAX_M_S))
            return pt__error(PT_E_RANGE, "speed_m_s[%zu]: expected a number in [0, 200], got %s", i,
                            pt__fmt_double(a, speed_m_s[i]));
        if (grade && !(grade[i] >= -1.0 && grade[i] <= 1.0))
            return pt__error(PT_E_RANGE, "grade[%zu]: expected a number in [-1, 1], got %s", i, pt__fmt_double(a, grade[i]));
    }
    raw_cycle r;
    memset(&r, 0, sizeof r);
    r.n = n;
    /* borrowed: build() only reads */
    r.t = (double *)(uintptr_t)time_s;
    r.v = (double *)(uintptr_t)speed_m_s;
    r.g = (double *)(uintptr_t)grade;
    r.has_g = grade != NULL;
    return build(out, &r, dt_s, "", "cycle");
}

/* Constant speed v over [0, d]; `where` prefixes the messages. */
static pt_status constant(pt_cycle **out, double v, double d, double dt, const char *where)
{
    char a[32], b[32];
    *out = NULL;
    if (!(v >= 0.0 && v <= PT_CYCLE_SPEED_MAX_M_S))
        return pt__error(PT_E_RANGE, "%s: speed_m_s: expected a number in [0, 200], got %s", where, pt__fmt_double(a, v));
    if (!(d > 0.0 && d <= PT_CYCLE_TIME_MAX_S))
        return pt__error(PT_E_RANGE, "%s: duration_s: expected a number in (0, 1e9], got %s", where, pt__fmt_double(a, d));
    pt_status s = check_dt(&dt, where);
    if (s != PT_OK) return s;
    size_t m;
    s = grid_count(&m, d, dt, d, where);
    if (s != PT_OK) return s;
    if (fabs((double)(m - 1) * dt - d) > GRID_TOL * dt)
        return pt__error(PT_E_RANGE, "%s: duration_s = %s is not a whole multiple of dt_s = %s", where,
                        pt__fmt_double(a, d), pt__fmt_double(b, dt));
    pt_cycle *c;
    s = cycle_alloc(&c, m, false, false, false);
    if (s != PT_OK) return s;
    c->dt_s = dt;
    for (size_t k = 0; k < m; ++k) c->speed_m_s[k] = v;
    cycle_finish(c);
    *out = c;
    return PT_OK;
}

pt_status pt_cycle_new_constant(pt_cycle **out, double speed_m_s, double duration_s, double dt_s)
{
    if (!out) return pt__error(PT_E_INVALID_ARG, "cycle: out is NULL");
    return constant(out, speed_m_s, duration_s, dt_s, "cycle");
}

static const char *part_label(char *buf, size_t cap, const char *where, size_t i)
{
    snprintf(buf, cap, where[0] == '/' ? "%s/%zu" : "%s[%zu]", where, i);
    return buf;
}

/* Concatenation (see pt_cycle_new_concat in the public header); `where`
 * names the parts in messages ("parts" or a JSON pointer). */
static pt_status concat(pt_cycle **out, const pt_cycle *const *parts, size_t np, const int32_t *terrain,
                        const char *where)
{
    char a[32], b[32], label[PT_JSON_PATH_MAX];
    *out = NULL;
    bool any_gear = false, all_gear = true, any_turn = false, any_terrain = false, any_grade = false;
    size_t n = 0;
    for (size_t p = 0; p < np; ++p) {
        const pt_cycle *c = parts[p];
        if (!c) return pt__error(PT_E_INVALID_ARG, "%s is NULL", part_label(label, sizeof label, where, p));
        if (fabs(c->dt_s - parts[0]->dt_s) > 1e-12 * parts[0]->dt_s)
            return pt__error(PT_E_RANGE, "%s: time step %s s differs from the first part's %s s",
                            part_label(label, sizeof label, where, p), pt__fmt_double(a, c->dt_s),
                            pt__fmt_double(b, parts[0]->dt_s));
        if (terrain && !(terrain[p] >= -1 && terrain[p] <= PT_CYCLE_TERRAIN_MAX))
            return pt__error(PT_E_RANGE, "terrain[%zu]: expected -1 (keep) or an integer in [0, 255], got %d", p,
                            (int)terrain[p]);
        any_gear |= c->gear != NULL;
        all_gear &= c->gear != NULL;
        any_turn |= c->turn_radius_m != NULL;
        any_terrain |= c->terrain != NULL || (terrain && terrain[p] >= 0);
        any_grade |= c->has_grade;
        if (n + c->n > PT_CYCLE_MAX_SAMPLES)
            return pt__error(PT_E_LIMIT, "%s: the concatenation would exceed %zu samples",
                            part_label(label, sizeof label, where, p), PT_CYCLE_MAX_SAMPLES);
        n += c->n;
    }
    if (any_gear && !all_gear) {
        size_t p = 0;
        while (parts[p]->gear) ++p;
        return pt__error(PT_E_SCHEMA, "%s: has no gear column while another part has one",
                        part_label(label, sizeof label, where, p));
    }
    pt_cycle *c;
    pt_status s = cycle_alloc(&c, n, any_gear, any_turn, any_terrain);
    if (s != PT_OK) return s;
    c->t0_s = parts[0]->t0_s;
    c->dt_s = parts[0]->dt_s;
    c->has_grade = any_grade;
    size_t k = 0;
    for (size_t p = 0; p < np; ++p) {
        const pt_cycle *q = parts[p];
        /* merge the joining samples when the speed is continuous */
        if (k > 0 && q->speed_m_s[0] == c->speed_m_s[k - 1]) --k;
        for (size_t i = 0; i < q->n; ++i, ++k) {
            c->speed_m_s[k] = q->speed_m_s[i];
            c->grade[k] = q->grade[i];
            if (any_gear) c->gear[k] = q->gear[i];
            if (any_turn) c->turn_radius_m[k] = q->turn_radius_m ? q->turn_radius_m[i] : 0.0;
            if (any_terrain)
                c->terrain[k] = (terrain && terrain[p] >= 0) ? terrain[p] : q->terrain ? q->terrain[i] : 0;
        }
    }
    c->n = k; /* the arrays keep their larger allocation */
    cycle_finish(c);
    *out = c;
    return PT_OK;
}

pt_status pt_cycle_new_concat(pt_cycle **out, const pt_cycle *const *parts, size_t nparts, const int32_t *terrain)
{
    if (!out) return pt__error(PT_E_INVALID_ARG, "cycle: out is NULL");
    *out = NULL;
    if (!parts || nparts == 0) return pt__error(PT_E_INVALID_ARG, "cycle: no parts to concatenate");
    return concat(out, parts, nparts, terrain, "parts");
}

pt_status pt_cycle_new_repeat(pt_cycle **out, const pt_cycle *cycle, int32_t count)
{
    if (!out) return pt__error(PT_E_INVALID_ARG, "cycle: out is NULL");
    *out = NULL;
    if (!cycle) return pt__error(PT_E_INVALID_ARG, "cycle: cycle is NULL");
    if (count < 1 || count > MAX_REPEAT)
        return pt__error(PT_E_RANGE, "cycle: count: expected a whole number in [1, 1000], got %d", (int)count);
    const pt_cycle **parts = malloc((size_t)count * sizeof *parts);
    if (!parts) return pt__error(PT_E_NOMEM, "cycle: out of memory");
    for (int32_t i = 0; i < count; ++i) parts[i] = cycle;
    pt_status s = concat(out, parts, (size_t)count, NULL, "parts");
    if (s == PT_OK) set_name(*out, cycle->name);
    free(parts);
    return s;
}

/* ---- JSON --------------------------------------------------------------- */

static pt_status whole_numbers(const double *v, size_t n, const char *path, const char *want, int32_t **out)
{
    char ipath[PT_JSON_PATH_MAX], a[32];
    *out = malloc(n * sizeof **out);
    if (!*out) return pt__error(PT_E_NOMEM, "%s: out of memory", path);
    for (size_t i = 0; i < n; ++i) {
        if (v[i] != floor(v[i])) {
            free(*out);
            *out = NULL;
            return pt__error(PT_E_RANGE, "%s: expected %s, got %s", pt__json_path_index(ipath, path, i), want,
                            pt__fmt_double(a, v[i]));
        }
        (*out)[i] = (int32_t)v[i];
    }
    return PT_OK;
}

/* Optional per-sample array o[key] of n numbers in r; *present says if given. */
static pt_status opt_vec(pt_jobj *o, const char *key, size_t n, pt_range r, double **out, bool *present)
{
    *out = NULL;
    *present = pt__jobj_peek(o, key) != NULL;
    if (!*present) return PT_OK;
    return pt__jvec(o, key, n, "time_s", r, out);
}

static const char *const speed_keys[] = {"speed_m_s", "speed_kmh", "speed_mph"};
static const double speed_factor[] = {1.0, KMH_TO_M_S, MPH_TO_M_S};

static pt_status from_arrays_obj(pt_cycle **out, pt_jobj *o, double dt, const char *name)
{
    char path[PT_JSON_PATH_MAX], ipath[PT_JSON_PATH_MAX], a[32], b[32];
    raw_cycle r;
    memset(&r, 0, sizeof r);
    r.owned = true;
    double *gear = NULL, *terr = NULL, *gpct = NULL;
    pt_status s = pt__jarr(o, "time_s", PT_IN(-PT_CYCLE_TIME_MAX_S, PT_CYCLE_TIME_MAX_S), 2, PT_CYCLE_MAX_SAMPLES, &r.t,
                          &r.n);
    for (size_t i = 1; s == PT_OK && i < r.n; ++i)
        if (!(r.t[i] > r.t[i - 1]))
            s = pt__error(PT_E_RANGE, "%s: expected a number > %s (time must increase), got %s",
                         pt__json_path_index(ipath, pt__json_path(path, o->path, "time_s"), i),
                         pt__fmt_double(a, r.t[i - 1]), pt__fmt_double(b, r.t[i]));
    int nspeed = 0, which = 0;
    for (int k = 0; k < 3; ++k)
        if (pt__jobj_peek(o, speed_keys[k])) ++nspeed, which = k;
    if (s == PT_OK && nspeed != 1)
        s = pt__error(PT_E_SCHEMA, "%s: expected exactly one of \"speed_m_s\", \"speed_kmh\", \"speed_mph\"%s",
                     o->path[0] ? o->path : "(root)", nspeed ? ", got several" : " (required with \"time_s\")");
    if (s == PT_OK)
        s = pt__jvec(o, speed_keys[which], r.n, "time_s", PT_IN(0, PT_CYCLE_SPEED_MAX_M_S / speed_factor[which]), &r.v);
    for (size_t i = 0; s == PT_OK && i < r.n; ++i) r.v[i] *= speed_factor[which];
    bool has_g = false, has_gpct = false;
    if (s == PT_OK && pt__jobj_peek(o, "grade") && pt__jobj_peek(o, "grade_pct"))
        s = pt__error(PT_E_SCHEMA, "%s: both \"grade\" and \"grade_pct\" given (expected one of them)",
                     pt__json_path(path, o->path, "grade_pct"));
    if (s == PT_OK) s = opt_vec(o, "grade", r.n, PT_IN(-1, 1), &r.g, &has_g);
    if (s == PT_OK) s = opt_vec(o, "grade_pct", r.n, PT_IN(-100, 100), &gpct, &has_gpct);
    if (s == PT_OK && has_gpct) {
        r.g = gpct;
        gpct = NULL;
        for (size_t i = 0; i < r.n; ++i) r.g[i] /= 100.0;
    }
    r.has_g = has_g || has_gpct;
    if (s == PT_OK) s = opt_vec(o, "gear", r.n, PT_IN(0, PT_CYCLE_GEAR_MAX), &gear, &r.has_gear);
    if (s == PT_OK && r.has_gear) s = whole_numbers(gear, r.n, pt__json_path(path, o->path, "gear"), "an integer in [0, 30]", &r.gear);
    if (s == PT_OK) s = opt_vec(o, "turn_radius_m", r.n, PT_GE(0), &r.turn, &r.has_turn);
    const cJSON *t = pt__jobj_peek(o, "terrain");
    if (s == PT_OK && cJSON_IsArray(t)) {
        s = opt_vec(o, "terrain", r.n, PT_IN(0, PT_CYCLE_TERRAIN_MAX), &terr, &r.has_terrain);
        if (s == PT_OK) s = whole_numbers(terr, r.n, pt__json_path(path, o->path, "terrain"), "an integer in [0, 255]",
                                       &r.terrain);
    }
    if (s == PT_OK) s = build(out, &r, dt, name, o->path[0] ? o->path : "(root)");
    free(gear);
    free(terr);
    free(gpct);
    raw_free(&r);
    return s;
}

static pt_status resample(pt_cycle **c, double dt, const char *where)
{
    if (dt == 0.0 || dt == (*c)->dt_s) return PT_OK;
    raw_cycle r = raw_view(*c);
    pt_cycle *nc;
    pt_status s = build(&nc, &r, dt, (*c)->name, where);
    if (s != PT_OK) return s;
    pt_cycle_free(*c);
    *c = nc;
    return PT_OK;
}

static pt_status set_terrain(pt_cycle *c, int32_t id)
{
    if (!c->terrain) {
        c->terrain = calloc(c->n, sizeof *c->terrain);
        if (!c->terrain) return pt__error(PT_E_NOMEM, "cycle: out of memory");
    }
    for (size_t k = 0; k < c->n; ++k) c->terrain[k] = id;
    return PT_OK;
}

static pt_status from_object(pt_cycle **out, const cJSON *node, const char *path)
{
    char kpath[PT_JSON_PATH_MAX];
    *out = NULL;
    pt_jobj o;
    pt_status s = pt__jobj_open(&o, node, path);
    if (s != PT_OK) return s;
    const char *where = path[0] ? path : "(root)";
    const char *name = "";
    double dt = 0.0;
    int32_t repeat = 1, terrain_id = -1;
    pt_cycle *c = NULL;
    s = pt__jtype(&o, "cycle");
    if (s == PT_OK) s = pt__jstr_opt(&o, "name", "", &name);
    if (s == PT_OK && strlen(name) >= PT_CYCLE_NAME_MAX)
        s = pt__error(PT_E_RANGE, "%s: expected a string of at most %d bytes, got %zu", pt__json_path(kpath, path, "name"),
                     PT_CYCLE_NAME_MAX - 1, strlen(name));
    if (s == PT_OK) s = pt__jnum_opt(&o, "dt_s", PT_IN_OC(0, MAX_DT_S), 0.0, &dt);
    if (s == PT_OK) s = pt__jint_opt(&o, "repeat", 1, MAX_REPEAT, 1, &repeat);
    const cJSON *t = pt__jobj_peek(&o, "terrain");
    if (s == PT_OK && t && !cJSON_IsArray(t)) s = pt__jint(&o, "terrain", 0, PT_CYCLE_TERRAIN_MAX, &terrain_id);
    static const char *const forms[] = {"time_s", "builtin", "segments", "constant_speed_m_s"};
    int nforms = 0, form = 0;
    for (int k = 0; k < 4; ++k)
        if (pt__jobj_peek(&o, forms[k])) ++nforms, form = k;
    if (s == PT_OK && nforms != 1)
        s = pt__error(PT_E_SCHEMA,
                     "%s: expected exactly one of \"time_s\" (with a speed array), \"builtin\", \"segments\", "
                     "\"constant_speed_m_s\"%s",
                     where, nforms ? ", got several" : "");
    if (s == PT_OK && form != 0 && t && cJSON_IsArray(t))
        s = pt__error(PT_E_SCHEMA, "%s: expected a terrain id (a per-sample array needs \"time_s\"), got an array",
                     pt__json_path(kpath, path, "terrain"));
    if (s == PT_OK) {
        switch (form) {
        case 0:
            s = from_arrays_obj(&c, &o, dt, name);
            break;
        case 1: {
            const char *bname;
            s = pt__jstr(&o, "builtin", &bname);
            if (s == PT_OK) s = builtin(&c, bname, pt__json_path(kpath, path, "builtin"));
            break;
        }
        case 2: {
            const cJSON *segs = pt__jobj_take(&o, "segments");
            pt__json_path(kpath, path, "segments");
            int nseg = cJSON_IsArray(segs) ? cJSON_GetArraySize(segs) : 0;
            if (!cJSON_IsArray(segs) || nseg < 1 || nseg > MAX_REPEAT) {
                s = pt__error(cJSON_IsArray(segs) ? PT_E_RANGE : PT_E_SCHEMA,
                             "%s: expected an array of 1 to 1000 cycles, got %s", kpath,
                             cJSON_IsArray(segs) ? (nseg ? "more" : "an empty array") : pt__json_kind(segs));
                break;
            }
            pt_cycle **parts = calloc((size_t)nseg, sizeof *parts);
            if (!parts) {
                s = pt__error(PT_E_NOMEM, "%s: out of memory", kpath);
                break;
            }
            int i = 0;
            for (const cJSON *it = segs->child; it && s == PT_OK; it = it->next, ++i) {
                char ipath[PT_JSON_PATH_MAX];
                s = pt__cycle_from_item(&parts[i], it, pt__json_path_index(ipath, kpath, (size_t)i));
            }
            if (s == PT_OK) s = concat(&c, (const pt_cycle *const *)parts, (size_t)nseg, NULL, kpath);
            for (int k = 0; k < nseg; ++k) pt_cycle_free(parts[k]);
            free(parts);
            break;
        }
        default: {
            double v = 0.0, d = 0.0;
            s = pt__jnum(&o, "constant_speed_m_s", PT_IN(0, PT_CYCLE_SPEED_MAX_M_S), &v);
            if (s == PT_OK) s = pt__jnum(&o, "duration_s", PT_IN_OC(0, PT_CYCLE_TIME_MAX_S), &d);
            if (s == PT_OK) s = constant(&c, v, d, dt, where);
            break;
        }
        }
    }
    if (s == PT_OK && form != 0) s = resample(&c, dt, where);
    if (s == PT_OK && terrain_id >= 0) s = set_terrain(c, terrain_id);
    if (s == PT_OK && repeat > 1) {
        pt_cycle *r;
        s = pt_cycle_new_repeat(&r, c, repeat);
        pt_cycle_free(c);
        c = s == PT_OK ? r : NULL;
    }
    if (s == PT_OK && name[0]) set_name(c, name);
    if (s == PT_OK) s = pt__jobj_finish(&o);
    if (s != PT_OK) {
        pt_cycle_free(c);
        return s;
    }
    *out = c;
    return PT_OK;
}

pt_status pt__cycle_from_item(pt_cycle **out, const cJSON *item, const char *path)
{
    *out = NULL;
    if (cJSON_IsString(item)) return builtin(out, item->valuestring, path);
    if (cJSON_IsObject(item)) return from_object(out, item, path);
    return pt__error(PT_E_SCHEMA, "%s: expected a cycle object or the name of a built-in cycle, got %s",
                    path[0] ? path : "(root)", pt__json_kind(item));
}

pt_status pt__cycle_from_key(pt_cycle **out, pt_jobj *o, const char *key)
{
    char path[PT_JSON_PATH_MAX];
    *out = NULL;
    const cJSON *item = pt__jobj_take(o, key);
    pt__json_path(path, o->path, key);
    if (!item)
        return pt__error(PT_E_SCHEMA, "%s: required key is missing (expected a cycle object or the name of a built-in cycle)",
                        path);
    return pt__cycle_from_item(out, item, path);
}

pt_status pt_cycle_new_from_json(pt_cycle **out, const char *json, size_t len)
{
    if (!out) return pt__error(PT_E_INVALID_ARG, "cycle: out is NULL");
    *out = NULL;
    cJSON *doc;
    pt_status s = pt__json_parse(&doc, json, len);
    if (s != PT_OK) return s;
    s = pt__cycle_from_item(out, doc, "");
    cJSON_Delete(doc);
    return s;
}

static bool ends_with_csv(const char *path)
{
    size_t n = strlen(path);
    if (n < 4) return false;
    const char *e = path + n - 4;
    return e[0] == '.' && (e[1] == 'c' || e[1] == 'C') && (e[2] == 's' || e[2] == 'S') && (e[3] == 'v' || e[3] == 'V');
}

pt_status pt_cycle_new_from_file(pt_cycle **out, const char *path)
{
    if (!out) return pt__error(PT_E_INVALID_ARG, "cycle: out is NULL");
    *out = NULL;
    if (!path) return pt__error(PT_E_INVALID_ARG, "cycle: path is NULL");
    if (ends_with_csv(path)) return pt_cycle_new_from_csv_file(out, path, 0.0);
    char *text;
    size_t len;
    pt_status s = pt__file_read(&text, &len, path, PT_JSON_FILE_MAX);
    if (s != PT_OK) return s;
    s = pt_cycle_new_from_json(out, text, len);
    free(text);
    return s == PT_OK ? s : pt__error_prefix(s, path);
}

/* ---- output ------------------------------------------------------------- */

static cJSON *int_array(const int32_t *v, size_t n)
{
    cJSON *a = cJSON_CreateArray();
    for (size_t i = 0; a && i < n; ++i) {
        char buf[16];
        snprintf(buf, sizeof buf, "%d", (int)v[i]);
        cJSON *x = cJSON_CreateRaw(buf);
        if (!x || !cJSON_AddItemToArray(a, x)) {
            cJSON_Delete(x);
            cJSON_Delete(a);
            return NULL;
        }
    }
    return a;
}

static bool add_ints(cJSON *obj, const char *key, const int32_t *v, size_t n)
{
    cJSON *a = int_array(v, n);
    if (!a) return false;
    if (!cJSON_AddItemToObject(obj, key, a)) {
        cJSON_Delete(a);
        return false;
    }
    return true;
}

pt_status pt_cycle_to_json(char *buf, size_t cap, size_t *needed, const pt_cycle *c)
{
    if (needed) *needed = 0;
    if (!c) return pt__error(PT_E_INVALID_ARG, "cycle: cycle is NULL");
    /* what the library writes it reads back: no more values than the reader takes */
    const size_t cols = 2u + c->has_grade + !!c->gear + !!c->turn_radius_m + !!c->terrain;
    if (c->n > (PT_JSON_VALUES_MAX - 8) / cols)
        return pt__error(PT_E_LIMIT,
                        "pt_cycle_to_json: %zu samples of %zu columns exceed the %zu values a JSON document may hold "
                        "(write CSV)",
                        c->n, cols, PT_JSON_VALUES_MAX);
    cJSON *root = cJSON_CreateObject();
    bool ok = root != NULL;
    ok = ok && pt__jw_str(root, "type", "cycle");
    if (c->name[0]) ok = ok && pt__jw_str(root, "name", c->name);
    ok = ok && pt__jw_num(root, "dt_s", c->dt_s);
    ok = ok && pt__jw_arr(root, "time_s", c->time_s, c->n);
    ok = ok && pt__jw_arr(root, "speed_m_s", c->speed_m_s, c->n);
    if (c->has_grade) ok = ok && pt__jw_arr(root, "grade", c->grade, c->n);
    if (c->gear) ok = ok && add_ints(root, "gear", c->gear, c->n);
    if (c->turn_radius_m) ok = ok && pt__jw_arr(root, "turn_radius_m", c->turn_radius_m, c->n);
    if (c->terrain) ok = ok && add_ints(root, "terrain", c->terrain, c->n);
    return pt__json_emit(root, ok, buf, cap, needed);
}

typedef struct sbuf {
    char *p;
    size_t n, cap;
    bool failed;
} sbuf;

static void sb_add(sbuf *b, const char *s)
{
    size_t k = strlen(s);
    if (b->failed) return;
    if (b->n + k + 1 > b->cap) {
        size_t cap = b->cap ? b->cap : 4096;
        while (b->n + k + 1 > cap) cap *= 2;
        char *p = realloc(b->p, cap);
        if (!p) {
            b->failed = true;
            return;
        }
        b->p = p;
        b->cap = cap;
    }
    memcpy(b->p + b->n, s, k + 1);
    b->n += k;
}

pt_status pt_cycle_to_csv(char *buf, size_t cap, size_t *needed, const pt_cycle *c)
{
    if (needed) *needed = 0;
    if (!c) return pt__error(PT_E_INVALID_ARG, "cycle: cycle is NULL");
    sbuf b = {NULL, 0, 0, false};
    char num[32], line[64];
    sb_add(&b, "# cycle \"");
    sb_add(&b, c->name);
    sb_add(&b, "\", dt_s = ");
    sb_add(&b, pt__fmt_double(num, c->dt_s));
    sb_add(&b, ", written by libpowertrain\ntime_s,speed_m_s");
    if (c->has_grade) sb_add(&b, ",grade");
    if (c->gear) sb_add(&b, ",gear");
    if (c->turn_radius_m) sb_add(&b, ",turn_radius_m");
    if (c->terrain) sb_add(&b, ",terrain");
    sb_add(&b, "\n");
    for (size_t k = 0; k < c->n; ++k) {
        sb_add(&b, pt__fmt_double(num, c->time_s[k]));
        sb_add(&b, ",");
        sb_add(&b, pt__fmt_double(num, c->speed_m_s[k]));
        if (c->has_grade) {
            sb_add(&b, ",");
            sb_add(&b, pt__fmt_double(num, c->grade[k]));
        }
        if (c->gear) {
            snprintf(line, sizeof line, ",%d", (int)c->gear[k]);
            sb_add(&b, line);
        }
        if (c->turn_radius_m) {
            sb_add(&b, ",");
            sb_add(&b, pt__fmt_double(num, c->turn_radius_m[k]));
        }
        if (c->terrain) {
            snprintf(line, sizeof line, ",%d", (int)c->terrain[k]);
            sb_add(&b, line);
        }
        sb_add(&b, "\n");
    }
    pt_status s = b.failed                   ? pt__error(PT_E_NOMEM, "out of memory while writing CSV")
                  : b.n > PT_CYCLE_CSV_MAX ? pt__error(PT_E_LIMIT,
                                                      "pt_cycle_to_csv: %zu bytes exceed the %zu the CSV reader takes",
                                                      b.n, PT_CYCLE_CSV_MAX)
                                           : pt__copy_out(b.p, buf, cap, needed);
    free(b.p);
    return s;
}

/* ---- queries ------------------------------------------------------------ */

const char *pt_cycle_name(const pt_cycle *c) { return c ? c->name : ""; }
size_t pt_cycle_sample_count(const pt_cycle *c) { return c ? c->n : 0; }

double pt__cycle_distance_to(const pt_cycle *c, size_t k)
{
    double d = 0.0;
    for (size_t i = 0; i < k && i + 1 < c->n; ++i) d += c->v_mean_m_s[i] * c->dt_s;
    return d;
}

pt_status pt_cycle_figure(double *out, const pt_cycle *c, pt_cycle_figure_id which)
{
    if (!out || !c) return pt__error(PT_E_INVALID_ARG, "cycle: out or cycle is NULL");
    const size_t n = c->n, steps = n - 1;
    const double duration = (double)steps * c->dt_s;
    /* distance: trapezoidal rule over the piecewise-linear trace */
    double dist = pt__cycle_distance_to(c, steps);
    double x = 0.0;
    switch (which) {
    case PT_CYCLE_DURATION_S: x = duration; break;
    case PT_CYCLE_DISTANCE_M: x = dist; break;
    case PT_CYCLE_MAX_SPEED_M_S:
        for (size_t k = 0; k < n; ++k) x = c->speed_m_s[k] > x ? c->speed_m_s[k] : x;
        break;
    case PT_CYCLE_MEAN_SPEED_M_S: x = dist / duration; break;
    case PT_CYCLE_MEAN_MOVING_SPEED_M_S:
    case PT_CYCLE_IDLE_TIME_S: {
        size_t rest = 0; /* steps with both samples at 0: the vehicle stands still throughout */
        for (size_t k = 0; k < steps; ++k) rest += c->speed_m_s[k] == 0.0 && c->speed_m_s[k + 1] == 0.0;
        double idle = (double)rest * c->dt_s;
        x = which == PT_CYCLE_IDLE_TIME_S ? idle : rest == steps ? 0.0 : dist / (duration - idle);
        break;
    }
    case PT_CYCLE_IDLE_SHARE: {
        size_t zero = 0;
        for (size_t k = 0; k < n; ++k) zero += c->speed_m_s[k] == 0.0;
        x = (double)zero / (double)n;
        break;
    }
    case PT_CYCLE_STOPS: {
        size_t stops = 0;
        for (size_t k = 1; k < n; ++k) stops += c->speed_m_s[k] == 0.0 && c->speed_m_s[k - 1] > 0.0;
        x = (double)stops;
        break;
    }
    case PT_CYCLE_MAX_ACCEL_M_S2:
        for (size_t k = 0; k < steps; ++k) x = c->accel_m_s2[k] > x ? c->accel_m_s2[k] : x;
        break;
    case PT_CYCLE_MAX_DECEL_M_S2:
        for (size_t k = 0; k < steps; ++k) x = -c->accel_m_s2[k] > x ? -c->accel_m_s2[k] : x;
        break;
    case PT_CYCLE_PKE_M_S2: {
        /* positive kinetic energy per unit mass and distance */
        double pke = 0.0;
        for (size_t k = 0; k < steps; ++k) {
            double d = c->speed_m_s[k + 1] * c->speed_m_s[k + 1] - c->speed_m_s[k] * c->speed_m_s[k];
            if (d > 0.0) pke += d;
        }
        x = dist > 0.0 ? pke / dist : 0.0;
        break;
    }
    case PT_CYCLE_STEP_S: x = c->dt_s; break;
    case PT_CYCLE_START_S: x = c->t0_s; break;
    default:
        return pt__error(PT_E_INVALID_ARG, "cycle: unknown figure id %d", (int)which);
    }
    *out = x;
    return PT_OK;
}

pt_status pt_cycle_column(double *buf, size_t cap, size_t *needed, const pt_cycle *c, pt_cycle_column_id which)
{
    if (needed) *needed = 0;
    if (!c) return pt__error(PT_E_INVALID_ARG, "cycle: cycle is NULL");
    const double *src = NULL;
    const int32_t *isrc = NULL;
    size_t n = c->n;
    const char *missing = NULL;
    switch (which) {
    case PT_CYCLE_COL_TIME_S: src = c->time_s; break;
    case PT_CYCLE_COL_SPEED_M_S: src = c->speed_m_s; break;
    case PT_CYCLE_COL_GRADE: src = c->grade; break;
    case PT_CYCLE_COL_GEAR: isrc = c->gear; missing = "gear"; break;
    case PT_CYCLE_COL_TURN_RADIUS_M: src = c->turn_radius_m; missing = "turn_radius_m"; break;
    case PT_CYCLE_COL_TERRAIN: isrc = c->terrain; missing = "terrain"; break;
    case PT_CYCLE_COL_MEAN_SPEED_M_S: src = c->v_mean_m_s, n = c->n - 1; break;
    case PT_CYCLE_COL_ACCEL_M_S2: src = c->accel_m_s2, n = c->n - 1; break;
    case PT_CYCLE_COL_MEAN_GRADE: src = c->grade_mean, n = c->n - 1; break;
    default: return pt__error(PT_E_INVALID_ARG, "cycle: unknown column id %d", (int)which);
    }
    if (!src && !isrc) return pt__error(PT_E_NOT_FOUND, "cycle \"%s\" has no %s column", c->name, missing);
    if (needed) *needed = n;
    if (!buf || cap < n)
        return pt__error(PT_E_BUFFER_TOO_SMALL, "buffer of %zu values is too small: %zu needed", cap, n);
    if (src) memcpy(buf, src, n * sizeof *buf);
    else
        for (size_t k = 0; k < n; ++k) buf[k] = (double)isrc[k];
    return PT_OK;
}

pt_status pt_cycle_sample(double *out_time_s, double *out_speed_m_s, double *out_grade, const pt_cycle *c, size_t k)
{
    if (!c) return pt__error(PT_E_INVALID_ARG, "cycle: cycle is NULL");
    if (k >= c->n) return pt__error(PT_E_RANGE, "cycle: sample %zu out of range (there are %zu)", k, c->n);
    if (out_time_s) *out_time_s = c->time_s[k];
    if (out_speed_m_s) *out_speed_m_s = c->speed_m_s[k];
    if (out_grade) *out_grade = c->grade[k];
    return PT_OK;
}

pt_status pt_cycle_step(double *out_mean_speed_m_s, double *out_accel_m_s2, double *out_grade, const pt_cycle *c,
                        size_t k)
{
    if (!c) return pt__error(PT_E_INVALID_ARG, "cycle: cycle is NULL");
    if (k + 1 >= c->n) return pt__error(PT_E_RANGE, "cycle: step %zu out of range (there are %zu)", k, c->n - 1);
    double v, a, g;
    pt__cycle_step_values(c, k, &v, &a, &g);
    if (out_mean_speed_m_s) *out_mean_speed_m_s = v;
    if (out_accel_m_s2) *out_accel_m_s2 = a;
    if (out_grade) *out_grade = g;
    return PT_OK;
}

pt_status pt_cycle_speed_at(double *out, const pt_cycle *c, double t)
{
    char a[32];
    if (!out || !c) return pt__error(PT_E_INVALID_ARG, "cycle: out or cycle is NULL");
    if (!isfinite(t)) {
        *out = 0.0;
        return pt__error(PT_E_RANGE, "cycle: time %s is not finite", pt__fmt_double(a, t));
    }
    const double tend = c->time_s[c->n - 1];
    if (t < c->t0_s || t > tend) {
        *out = t < c->t0_s ? c->speed_m_s[0] : c->speed_m_s[c->n - 1];
        return pt__error(PT_E_RANGE, "cycle: time %s s is outside the cycle [%s, %s]", pt__fmt_double(a, t),
                        pt__fmt_double((char[32]){0}, c->t0_s), pt__fmt_double((char[32]){0}, tend));
    }
    double p = (t - c->t0_s) / c->dt_s;
    size_t k = (size_t)p;
    if (k >= c->n - 1) k = c->n - 2;
    double f = p - (double)k;
    if (f > 1.0) f = 1.0;
    *out = c->speed_m_s[k] + f * (c->speed_m_s[k + 1] - c->speed_m_s[k]);
    return PT_OK;
}

/* ---- description (pt_check_json, powertrain check) ----------------------- */

/* x rounded to `decimals` places, shortest text */
static const char *rounded(char buf[32], double x, int decimals)
{
    double m = pow(10.0, decimals);
    return pt__fmt_double(buf, round(x * m) / m);
}

static pt_status describe_cycle(char *line, size_t cap, const pt_cycle *c)
{
    double dur, dist, vmax, vmean, idle;
    pt_cycle_figure(&dur, c, PT_CYCLE_DURATION_S);
    pt_cycle_figure(&dist, c, PT_CYCLE_DISTANCE_M);
    pt_cycle_figure(&vmax, c, PT_CYCLE_MAX_SPEED_M_S);
    pt_cycle_figure(&vmean, c, PT_CYCLE_MEAN_SPEED_M_S);
    pt_cycle_figure(&idle, c, PT_CYCLE_IDLE_SHARE);
    char a[32], b[32], d[32], e[32], f[32], g[32];
    char name[PT_CYCLE_NAME_MAX + 3] = "";
    if (c->name[0]) snprintf(name, sizeof name, " \"%s\"", c->name);
    snprintf(line, cap, "cycle%s: %zu samples at %s s, %s s, %s km, max %s km/h, mean %s km/h, idle %s %%%s%s%s%s",
             name, c->n, pt__fmt_double(a, c->dt_s), rounded(b, dur, 3), rounded(d, dist / 1000.0, 4),
             rounded(e, vmax * 3.6, 2), rounded(f, vmean * 3.6, 2), rounded(g, idle * 100.0, 1),
             c->has_grade ? ", grade" : "", c->gear ? ", gear" : "", c->turn_radius_m ? ", turn radius" : "",
             c->terrain ? ", terrain" : "");
    return PT_OK;
}

pt_status pt__cycle_check_describe(char *line, size_t cap, const cJSON *doc)
{
    pt_cycle *c;
    pt_status s = pt__cycle_from_item(&c, doc, "");
    if (s != PT_OK) return s;
    describe_cycle(line, cap, c);
    pt_cycle_free(c);
    return PT_OK;
}

pt_status pt_cycle_describe(char *buf, size_t cap, size_t *needed, const pt_cycle *c)
{
    if (needed) *needed = 0;
    if (!c) return pt__error(PT_E_INVALID_ARG, "cycle: cycle is NULL");
    char line[512];
    describe_cycle(line, sizeof line, c);
    return pt__copy_out(line, buf, cap, needed);
}

void pt__cycle_view_(const pt_cycle *c, pt_cycle_view *out)
{
    out->n = c->n;
    out->t0_s = c->t0_s;
    out->dt_s = c->dt_s;
    out->speed_m_s = c->speed_m_s;
    out->grade = c->grade;
    out->accel_m_s2 = c->accel_m_s2;
}
