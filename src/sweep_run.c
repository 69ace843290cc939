/*
 * sweep_run.c - running a sweep: the per-thread worker that turns a case
 * index into its journal line, the journal that makes runs resumable, the
 * threaded runner built from the two (isolayout/sweep_run.h), and the
 * corners of a tolerance study.
 *
 * A case (iso_sweep_case() sets the worker's model and design) is run by
 * its action:
 *   modes     the modal solve of the case's layout; with a design in the
 *             base problem, its goals scored on that layout exactly as
 *             written (objective.h), so the outcome is 0 when every goal is
 *             met and 1 otherwise
 *   optimize  iso_optimize() from the case's layout with its design's
 *             settings and seed; the wall-clock limit (max_seconds) is
 *             dropped so a case gives the same answer on a busy machine,
 *             the evaluation budget still bounds it
 *   response  the modes, the goals, and iso_env_analyze() for every
 *             environment; an isolator over its sway space or rated load
 *             makes the outcome 1
 * A case whose inputs the sweep rejects, or whose solve fails, has outcome
 * 2 and its reason in the row.  Rows print numbers with %.17g (a missing
 * value is an empty CSV cell and a JSON null), so a row read back gives the
 * same doubles and rows are identical whatever the thread count.
 *
 * Goals are scored by an objective whose variables are every isolator
 * field, set to the case's values, so the scored layout is exactly the
 * case's; a worker keeps that objective (its mass matrix, its Cholesky
 * factor) while consecutive cases share the body, damping and isolator
 * limits, which a stiffness or position sweep always does.  Reused or new,
 * the arithmetic is the same, so is every bit of the row.
 *
 * Journal (sweep_int.h): a runner thread hands its finished lines over
 * THREAD_BATCH at a time, or THREAD_BATCH_SECONDS after its batch's first
 * case started (one mutex acquisition); the journal collects them and
 * writes a batch of whole lines (JOURNAL_BATCH bytes or JOURNAL_BATCH_SECONDS
 * old) with one write(2) outside the mutex, and fdatasync()s at most every
 * JOURNAL_SYNC_SECONDS.  The runner's otherwise idle main thread calls
 * iso__journal_tick() a few times a second, which writes lines that have
 * waited too long (no other line came) and syncs, so the lines of slow
 * cases reach the disk within about half a second.  A kill loses at most
 * the lines not yet written; a power loss may also cut the last line, which
 * its FNV-1a check catches: opening the journal truncates it at the first
 * line that is cut or fails its check, and those cases run again.  The
 * results are written in case order from the journal when the last case
 * is in, each file through a temporary name.
 */
#define _GNU_SOURCE /* sync_file_range(), MAP_POPULATE (Linux; guarded below) */
#include <errno.h>
#include <dirent.h>
#include <fcntl.h>
#include <math.h>
#include <pthread.h>
#include <stdarg.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/file.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "design_int.h"
#include "isolayout/environment.h"
#include "isolayout/objective.h"
#include "isolayout/optimize.h"
#include "isolayout/sweep_run.h"
#include "sweep_int.h"
#include "sweep_run_int.h"

#define JOURNAL_BATCH ((size_t)64 << 10) /* bytes of lines written at once */
#define JOURNAL_BATCH_SECONDS 0.25       /* oldest pending line */
#define JOURNAL_SYNC_SECONDS 0.5         /* between fdatasync() calls */
#define MAX_JOBS 1024

static double now_seconds(void)
{
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* ---- text buffers ---------------------------------------------------------- */

typedef struct sbuf {
  char *p;
  size_t len, cap;
  int oom; /* a growth failed: the text is incomplete */
} sbuf;

static int sb_grow(sbuf *b, size_t need)
{
  if (b->oom)
    return -1;
  size_t cap = b->cap ? b->cap : 1024;
  while (cap < need)
    cap *= 2;
  char *q = realloc(b->p, cap);
  if (!q) {
    b->oom = 1;
    return -1;
  }
  b->p = q;
  b->cap = cap;
  return 0;
}

static inline void sb_put(sbuf *b, const char *s, size_t n)
{
  if (b->len + n + 1 > b->cap && sb_grow(b, b->len + n + 1))
    return;
  memcpy(b->p + b->len, s, n);
  b->len += n;
  b->p[b->len] = '\0';
}

static inline void sb_puts(sbuf *b, const char *s) { sb_put(b, s, strlen(s)); }
static inline void sb_putc(sbuf *b, char c) { sb_put(b, &c, 1); }

static void sb_free(sbuf *b)
{
  free(b->p);
  *b = (sbuf){0};
}

/* Decimal digits of v into out (no terminator); returns the length. */
static size_t fmt_size(char *out, size_t v)
{
  char tmp[24];
  size_t n = 0;
  do {
    tmp[n++] = (char)('0' + v % 10);
    v /= 10;
  } while (v);
  for (size_t k = 0; k < n; k++)
    out[k] = tmp[n - 1 - k];
  return n;
}

/* The 17 significant digits of |v| = m 2^e (m < 2^53, e <= 0) correctly
 * rounded, exactly: D = round(m 10^k / 2^-e) in 128-bit integers, with k
 * chosen so that 10^16 <= D < 10^17, i.e. |v| ~ D 10^-k.  Ties go to even
 * (what printf does in the default rounding mode).  Covers 1e-6 <= |v| <
 * 2^53 (k <= 22 keeps m 10^k below 2^127); returns 0 outside, where the
 * caller uses snprintf.  OUT: digits[17], *x10 the decimal exponent X of
 * the first digit (|v| = d.ddd 10^X). */
static int digits17(double a, char digits[17], int *x10)
{
  static const uint64_t p10[23] = {1ULL, 10ULL, 100ULL, 1000ULL, 10000ULL, 100000ULL,
                                   1000000ULL, 10000000ULL, 100000000ULL, 1000000000ULL,
                                   10000000000ULL, 100000000000ULL, 1000000000000ULL,
                                   10000000000000ULL, 100000000000000ULL,
                                   1000000000000000ULL, 10000000000000000ULL,
                                   100000000000000000ULL, 1000000000000000000ULL,
                                   10000000000000000000ULL, 0, 0, 0};
  if (!(a >= 1e-6 && a < 9007199254740992.0))
    return 0;
  int ex;
  double fr = frexp(a, &ex);
  uint64_t m = (uint64_t)ldexp(fr, 53);
  int shift = 53 - ex; /* a = m / 2^shift */
  if (shift <= 0 || shift >= 127)
    return 0;
  int X = (int)floor(log10(a));
  const unsigned __int128 lo17 = (unsigned __int128)p10[16], hi17 = lo17 * 10;
  for (int tries = 0; tries < 3; tries++) {
    int k = 16 - X;
    if (k < 0 || k > 22)
      return 0;
    unsigned __int128 pk = k <= 19 ? (unsigned __int128)p10[k]
                                   : (unsigned __int128)p10[19] * p10[k - 19];
    unsigned __int128 N = (unsigned __int128)m * pk;
    unsigned __int128 D = N >> shift, R = N - (D << shift), half = (unsigned __int128)1
                                                                     << (shift - 1);
    if (D < lo17) {
      X--;
      continue;
    }
    if (D >= hi17) {
      X++;
      continue;
    }
    if (R > half || (R == half && (D & 1)))
      D++;
    if (D == hi17) {
      D = lo17;
      X++;
    }
    uint64_t d = (uint64_t)D;
    for (int i = 16; i >= 0; i--) {
      digits[i] = (char)('0' + d % 10);
      d /= 10;
    }
    *x10 = X;
    return 1;
  }
  return 0;
}

/* v as %.17g into out[32]; 0 (nothing) when v is not finite.  Byte for
 * byte what printf("%.17g") writes (the test suite compares the two on
 * many values), without its cost: exact integers below 2^53 print their
 * digits, most other values go through digits17(), the rest (tiny and huge
 * magnitudes) through snprintf. */
size_t iso__sweep_format_double(char *out, double v)
{
  if (!isfinite(v))
    return 0;
  double a = fabs(v);
  size_t n = 0;
  if (a < 9007199254740992.0 && a == floor(a) && (v != 0 || !signbit(v))) {
    if (v < 0)
      out[n++] = '-';
    return n + fmt_size(out + n, (size_t)a);
  }
  char dg[17];
  int X;
  if (!digits17(a, dg, &X)) {
    int w = snprintf(out, 32, "%.17g", v);
    return w > 0 && w < 32 ? (size_t)w : 0;
  }
  int last = 16; /* the last digit kept: trailing zeros go */
  while (last > 0 && dg[last] == '0')
    last--;
  if (v < 0)
    out[n++] = '-';
  if (X >= -4 && X < 17) {
    /* %f style with 16 - X decimals */
    if (X < 0) {
      out[n++] = '0';
      out[n++] = '.';
      for (int z = 0; z < -X - 1; z++)
        out[n++] = '0';
      for (int i = 0; i <= last; i++)
        out[n++] = dg[i];
    } else {
      for (int i = 0; i <= X; i++)
        out[n++] = dg[i];
      if (last > X) {
        out[n++] = '.';
        for (int i = X + 1; i <= last; i++)
          out[n++] = dg[i];
      }
    }
    return n;
  }
  /* %e style: d.ddde-XX (two exponent digits at least) */
  out[n++] = dg[0];
  if (last > 0) {
    out[n++] = '.';
    for (int i = 1; i <= last; i++)
      out[n++] = dg[i];
  }
  out[n++] = 'e';
  out[n++] = X < 0 ? '-' : '+';
  int ax = X < 0 ? -X : X;
  if (ax >= 100)
    out[n++] = (char)('0' + ax / 100);
  out[n++] = (char)('0' + ax / 10 % 10);
  out[n++] = (char)('0' + ax % 10);
  return n;
}

/* Text for a journal line: tabs, newlines and other control bytes become
 * spaces, so a field never breaks the line's structure. */
static void clean_text(char *s)
{
  for (unsigned char *p = (unsigned char *)s; *p; p++)
    if (*p < 0x20 || *p == 0x7f)
      *p = ' ';
}

/* A CSV cell: quoted (RFC 4180) when it holds a comma, quote or space at
 * either end. */
static void sb_csv_text(sbuf *b, const char *s)
{
  size_t n = strlen(s);
  int quote = strpbrk(s, ",\"") != NULL || (n && (s[0] == ' ' || s[n - 1] == ' '));
  if (!quote) {
    sb_put(b, s, n);
    return;
  }
  sb_putc(b, '"');
  for (const char *p = s; *p; p++) {
    if (*p == '"')
      sb_putc(b, '"');
    sb_putc(b, *p);
  }
  sb_putc(b, '"');
}

/* A JSON string literal (control bytes were cleaned already). */
static void sb_json_text(sbuf *b, const char *s)
{
  sb_putc(b, '"');
  for (const unsigned char *p = (const unsigned char *)s; *p; p++) {
    if (*p == '"' || *p == '\\')
      sb_putc(b, '\\');
    if (*p < 0x20)
      sb_putc(b, ' ');
    else
      sb_putc(b, (char)*p);
  }
  sb_putc(b, '"');
}

/* FNV-1a 64 of n bytes. */
static uint64_t fnv1a(const char *p, size_t n)
{
  uint64_t h = 0xcbf29ce484222325ULL;
  for (size_t i = 0; i < n; i++) {
    h ^= (unsigned char)p[i];
    h *= 0x100000001b3ULL;
  }
  return h;
}

static void hex16(char out[16], uint64_t h)
{
  static const char digits[] = "0123456789abcdef";
  for (int k = 15; k >= 0; k--) {
    out[k] = digits[h & 15];
    h >>= 4;
  }
}

/* ---- column names ------------------------------------------------------------ */

static const char *const outcome_names[3] = {"ok", "unmet", "failed"};
static const char *const cg_names[6] = {"cg_x", "cg_y", "cg_z", "cg_rx", "cg_ry", "cg_rz"};

/* The header row into b (see the column list at the top). */
static void build_header(const iso_sweep *s, sbuf *b)
{
  const iso_problem *p = iso_sweep_base(s);
  const iso_design *d = iso_problem_design(p);
  iso_sweep_action act = iso_sweep_get_action(s);
  char name[512];
  sb_puts(b, "case,outcome,reason");
  for (size_t c = 0; c < iso_sweep_column_count(s); c++) {
    snprintf(name, sizeof name, "%s", iso_sweep_column_name(s, c));
    clean_text(name);
    sb_putc(b, ',');
    sb_csv_text(b, name);
  }
  unsigned out = iso__sweep_outputs(s);
  if (out & ISO__SWEEP_OUT_FREQUENCIES)
    sb_puts(b, ",f1,f2,f3,f4,f5,f6");
  if (out & ISO__SWEEP_OUT_OBJECTIVE)
    sb_puts(b, ",objective");
  if (out & ISO__SWEEP_OUT_GOALS)
    sb_puts(b, ",goals_met,goals");
  if (act == ISO_SWEEP_OPTIMIZE && d && (out & ISO__SWEEP_OUT_VARIABLES)) {
    sb_puts(b, ",evaluations");
    for (size_t v = 0; v < iso_design_variable_count(d); v++) {
      snprintf(name, sizeof name, "best.%s", iso_design_variable(d, v)->name);
      clean_text(name);
      sb_putc(b, ',');
      sb_csv_text(b, name);
    }
  }
  if (act == ISO_SWEEP_RESPONSE)
    for (size_t e = 0; e < iso_problem_environment_count(p); e++) {
      const char *en = iso_problem_environment(p, e)->name;
      static const char *const what[2] = {"max_sway", "max_load"};
      for (int k = 0; k < 8; k++) {
        snprintf(name, sizeof name, "%s.%s", en, k < 2 ? what[k] : cg_names[k - 2]);
        clean_text(name);
        sb_putc(b, ',');
        sb_csv_text(b, name);
      }
    }
}

char *iso__sweep_csv_header(const iso_sweep *s)
{
  sbuf b = {0};
  build_header(s, &b);
  if (b.oom) {
    sb_free(&b);
    return NULL;
  }
  return b.p;
}

/* ---- worker ------------------------------------------------------------------ */

/* What one case produced, before it is written out. */
typedef struct case_result {
  int outcome;              /* 0 ok, 1 unmet, 2 failed */
  char reason[512];
  int have_modes;
  double freq[6];
  double objective;         /* NaN: no goals, or failed */
  size_t goals_met, n_goals;
  struct {
    double value, margin;
    int satisfied;
  } goal[ISO_MAX_GOALS];
  int have_x;               /* optimize */
  size_t evaluations;
  double *x;                /* [n_var] */
  int have_env;             /* response */
  double (*env)[8];         /* [n_env]: max sway, max load, cg[6] */
} case_result;

struct iso_sweep_worker {
  const iso_sweep *s;
  const iso_problem *p;
  iso_sweep_action action;
  unsigned outputs;    /* ISO__SWEEP_OUT_* */
  size_t n_col, n_var, n_env;
  double *values;      /* [n_col] the case's parameters */
  iso_model *m;        /* the case's layout */
  iso_design *d;       /* the case's design, NULL when the base has none */
  size_t n_goals;      /* the base design's goals */
  iso_design goals;    /* those goals and the scoring variables (below) */
  iso_var_int *svar;   /* [goals.n_var] */
  iso_variable *spub;  /* [goals.n_var] */
  iso_link *slink;     /* [goals.n_var] */
  size_t *srefresh;    /* [n_iso] */
  double *sx;          /* [goals.n_var] the case's layout as the variables' values */
  int reusable;        /* the variables are every isolator field */
  iso_objective *obj;  /* kept between cases while the body is the same */
  struct body_key {
    double mass, J[3][3], cg[3], zeta[6];
    int damped;
  } key;               /* the body, damping and limits obj was made with */
  double *limits;      /* [2 n_iso] */
  iso_modal_work *mw;
  iso_modes modes;
  char **json_col;     /* [n_col] ", \"name\": " */
  char **json_var;     /* [n_var] */
  char **json_env;     /* [n_env] */
  case_result r;
  sbuf line, json;
  char msg[512];
  /* Set by the threaded runner: a long optimize case stops with the run,
   * and is then not recorded (it runs again when the run continues). */
  const volatile sig_atomic_t *stop;
  int interrupted;     /* the last case was cut short by *stop */
};

/* ", \"name\": " (the first of a list is used from its third byte). */
static char *json_key(const char *name)
{
  sbuf b = {0};
  char *t = strdup(name ? name : "");
  if (!t)
    return NULL;
  clean_text(t);
  sb_puts(&b, ", ");
  sb_json_text(&b, t);
  sb_puts(&b, ": ");
  free(t);
  if (b.oom) {
    sb_free(&b);
    return NULL;
  }
  return b.p;
}

static void free_keys(char **k, size_t n)
{
  if (!k)
    return;
  for (size_t i = 0; i < n; i++)
    free(k[i]);
  free(k);
}

/* The goals the cases are scored on, with variables that reproduce the
 * case's layout exactly (the design's own variables would overwrite the
 * fields a sweep changes): one per isolator field, so that one objective
 * serves every case with the same body, damping and isolator limits (its
 * mass matrix and Cholesky factor stay; only K changes).  Past
 * SCORING_FIELDS_MAX isolators the objective's per-variable buffers would
 * be large: a single variable that drives nothing, and an objective per
 * case.  0 or -1 (out of memory). */
#define SCORING_FIELDS_MAX 64

static int scoring_design(iso_sweep_worker *w, const iso_design *d)
{
  size_t n_iso = iso_model_isolator_count(w->m);
  w->reusable = n_iso <= SCORING_FIELDS_MAX;
  size_t nv = w->reusable ? n_iso * ISO_FIELD_COUNT : 1;
  w->svar = calloc(nv, sizeof *w->svar);
  w->spub = calloc(nv, sizeof *w->spub);
  w->slink = calloc(nv, sizeof *w->slink);
  w->srefresh = calloc(n_iso ? n_iso : 1, sizeof *w->srefresh);
  w->sx = calloc(nv, sizeof *w->sx);
  w->limits = calloc(2 * n_iso + 1, sizeof *w->limits);
  if (!w->svar || !w->spub || !w->slink || !w->srefresh || !w->sx || !w->limits)
    return -1;
  for (size_t k = 0; k < nv; k++) {
    char *name = (char *)"(layout)";
    if (w->reusable) {
      w->slink[k] = (iso_link){k / ISO_FIELD_COUNT, (iso_field)(k % ISO_FIELD_COUNT), 1.0};
      w->svar[k].links = &w->slink[k];
      w->svar[k].n_links = w->svar[k].cap_links = 1;
    }
    w->svar[k].name = name;
    w->svar[k].lo = -HUGE_VAL;
    w->svar[k].hi = HUGE_VAL;
    w->spub[k] = (iso_variable){name, w->svar[k].n_links, w->svar[k].links, -HUGE_VAL,
                                HUGE_VAL, 0};
  }
  for (size_t i = 0; i < n_iso; i++)
    w->srefresh[i] = i;
  w->n_goals = iso_design_goal_count(d);
  w->goals.n_var = nv;
  w->goals.var = w->svar;
  w->goals.pub = w->spub;
  w->goals.n_refresh = w->reusable ? n_iso : 0;
  w->goals.refresh = w->srefresh;
  w->goals.n_goal = w->n_goals;
  for (size_t g = 0; g < w->n_goals; g++)
    w->goals.goal[g] = *iso_design_goal(d, g);
  w->goals.opt = *iso_design_settings(d);
  return 0;
}

/* The body, damping and isolator limits of w->m, as the objective sees
 * them; 1 when they equal the ones w->obj was made with. */
static int body_key(const iso_sweep_worker *w, struct body_key *k, double *limits)
{
  const iso_model *m = w->m;
  memset(k, 0, sizeof *k);
  k->mass = iso_model_mass(m);
  iso_model_get_inertia(m, k->J);
  iso_model_get_cg(m, k->cg);
  k->damped = iso_model_get_damping(m, k->zeta) == ISO_OK;
  int same = w->obj && memcmp(k, &w->key, sizeof *k) == 0;
  for (size_t i = 0; i < iso_model_isolator_count(m); i++) {
    double r, sw;
    iso_model_get_isolator_limits(m, i, &r, &sw);
    same = same && r == limits[2 * i] && sw == limits[2 * i + 1];
    limits[2 * i] = r;
    limits[2 * i + 1] = sw;
  }
  return same;
}

/* The objective for w->m: the kept one when the body is unchanged, else a
 * new one.  NULL when out of memory. */
static iso_objective *case_objective(iso_sweep_worker *w)
{
  struct body_key k;
  if (!w->reusable || !body_key(w, &k, w->limits)) {
    iso_objective_free(w->obj);
    w->obj = iso_objective_new(w->m, &w->goals, 0);
    if (w->reusable)
      memcpy(&w->key, &k, sizeof k); /* padding too: body_key() compares bytes */
  }
  if (w->reusable)
    for (size_t v = 0; v < w->goals.n_var; v++)
      w->sx[v] = iso_model_get_field(w->m, w->slink[v].isolator, w->slink[v].field);
  return w->obj;
}

void iso__sweep_worker_free(iso_sweep_worker *w)
{
  if (!w)
    return;
  iso_objective_free(w->obj);
  free(w->svar);
  free(w->spub);
  free(w->slink);
  free(w->srefresh);
  free(w->sx);
  free(w->limits);
  free(w->values);
  iso_model_free(w->m);
  iso_design_free(w->d);
  iso_modal_work_free(w->mw);
  free_keys(w->json_col, w->n_col);
  free_keys(w->json_var, w->n_var);
  free_keys(w->json_env, w->n_env);
  free(w->r.x);
  free(w->r.env);
  sb_free(&w->line);
  sb_free(&w->json);
  free(w);
}

iso_sweep_worker *iso__sweep_worker_new(const iso_sweep *s)
{
  if (!s)
    return NULL;
  iso_sweep_worker *w = calloc(1, sizeof *w);
  if (!w)
    return NULL;
  w->s = s;
  w->p = iso_sweep_base(s);
  w->action = iso_sweep_get_action(s);
  w->outputs = iso__sweep_outputs(s);
  const iso_design *d = iso_problem_design(w->p);
  w->n_col = iso_sweep_column_count(s);
  w->n_var = d ? iso_design_variable_count(d) : 0;
  w->n_env = iso_problem_environment_count(w->p);
  w->values = calloc(w->n_col ? w->n_col : 1, sizeof *w->values);
  w->m = iso_model_clone(iso_problem_model(w->p));
  w->d = d ? iso_design_clone(d) : NULL;
  w->mw = iso_modal_work_new();
  w->json_col = calloc(w->n_col ? w->n_col : 1, sizeof *w->json_col);
  w->json_var = calloc(w->n_var ? w->n_var : 1, sizeof *w->json_var);
  w->json_env = calloc(w->n_env ? w->n_env : 1, sizeof *w->json_env);
  w->r.x = calloc(w->n_var ? w->n_var : 1, sizeof *w->r.x);
  w->r.env = calloc(w->n_env ? w->n_env : 1, sizeof *w->r.env);
  if (!w->values || !w->m || (d && !w->d) || !w->mw || !w->json_col || !w->json_var ||
      !w->json_env || !w->r.x || !w->r.env)
    goto fail;
  for (size_t c = 0; c < w->n_col; c++)
    if (!(w->json_col[c] = json_key(iso_sweep_column_name(s, c))))
      goto fail;
  for (size_t v = 0; v < w->n_var; v++)
    if (!(w->json_var[v] = json_key(iso_design_variable(d, v)->name)))
      goto fail;
  for (size_t e = 0; e < w->n_env; e++)
    if (!(w->json_env[e] = json_key(iso_problem_environment(w->p, e)->name)))
      goto fail;
  if (d && iso_design_goal_count(d) > 0 && scoring_design(w, d) != 0)
    goto fail;
  if (sb_grow(&w->line, 4096) || sb_grow(&w->json, 4096))
    goto fail;
  return w;
fail:
  iso__sweep_worker_free(w);
  return NULL;
}

/* ---- actions --------------------------------------------------------------- */

static void reason_add(case_result *r, const char *fmt, ...) ISO_PRINTF(2, 3);
static void reason_add(case_result *r, const char *fmt, ...)
{
  size_t n = strlen(r->reason);
  if (n + 3 >= sizeof r->reason)
    return;
  if (n) {
    strcpy(r->reason + n, "; ");
    n += 2;
  }
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(r->reason + n, sizeof r->reason - n, fmt, ap);
  va_end(ap);
}

static void fail_case(case_result *r, const char *fmt, ...) ISO_PRINTF(2, 3);
static void fail_case(case_result *r, const char *fmt, ...)
{
  va_list ap;
  r->outcome = 2;
  r->have_modes = r->have_x = r->have_env = 0;
  r->objective = NAN;
  r->goals_met = r->n_goals = 0;
  va_start(ap, fmt);
  vsnprintf(r->reason, sizeof r->reason, fmt, ap);
  va_end(ap);
}

/* "goals not met: 2 band, 4 decoupling" (1-based goal numbers). */
static void reason_unmet(case_result *r, const iso_design *d)
{
  static const char head[] = "goals not met:";
  char buf[sizeof r->reason];
  size_t n = (size_t)snprintf(buf, sizeof buf, "%s", head);
  for (size_t g = 0; g < r->n_goals && n + 1 < sizeof buf; g++)
    if (!r->goal[g].satisfied)
      n += (size_t)snprintf(buf + n, sizeof buf - n, "%s %zu %s",
                            n > sizeof head - 1 ? "," : "", g + 1,
                            iso_goal_kind_name(iso_design_goal(d, g)->kind));
  reason_add(r, "%s", buf);
}

static void copy_goals(case_result *r, const iso_evaluation *ev)
{
  r->objective = ev->objective;
  r->n_goals = ev->n_goals;
  r->goals_met = ev->n_satisfied;
  for (size_t g = 0; g < ev->n_goals; g++) {
    r->goal[g].value = ev->goal[g].value;
    r->goal[g].margin = ev->goal[g].margin;
    r->goal[g].satisfied = ev->goal[g].satisfied;
  }
}

/* Solves w->m and scores the base design's goals on it.  Fills the modes
 * (w->modes), frequencies, objective and goals of w->r; returns the modes,
 * or NULL after marking the case failed. */
static const iso_modes *solve_and_score(iso_sweep_worker *w)
{
  case_result *r = &w->r;
  if (w->n_goals == 0) {
    iso_status st = iso_modal_solve(w->mw, w->m, &w->modes);
    if (st != ISO_OK) {
      fail_case(r, "modal solve: %s", iso_strerror(st));
      return NULL;
    }
  } else {
    iso_objective *o = case_objective(w);
    if (!o) {
      fail_case(r, "out of memory");
      return NULL;
    }
    iso_objective_eval(o, w->sx, NULL, NULL);
    const iso_evaluation *ev = iso_objective_last(o);
    if (ev->status != ISO_OK) {
      fail_case(r, "modal solve: %s", iso_strerror(ev->status));
      return NULL;
    }
    w->modes = ev->modes;
    copy_goals(r, ev);
  }
  r->have_modes = 1;
  memcpy(r->freq, w->modes.freq_hz, sizeof r->freq);
  if (r->n_goals && r->goals_met < r->n_goals) {
    r->outcome = 1;
    reason_unmet(r, &w->goals);
  }
  return &w->modes;
}

static void act_modes(iso_sweep_worker *w) { solve_and_score(w); }

static void act_response(iso_sweep_worker *w)
{
  case_result *r = &w->r;
  const iso_modes *md = solve_and_score(w);
  if (!md)
    return;
  double zeta[6] = {0, 0, 0, 0, 0, 0};
  int damped = iso_model_get_damping(w->m, zeta) == ISO_OK;
  for (size_t e = 0; e < w->n_env; e++) {
    const iso_environment *env = iso_problem_environment(w->p, e);
    if (env->kind != ISO_ENV_STATIC && !damped) {
      fail_case(r, "environment %s needs a damping section", env->name);
      return;
    }
    iso_env_result res;
    iso_status st = iso_env_analyze(w->m, md, zeta, env, NULL, 0, &res);
    if (st != ISO_OK) {
      fail_case(r, "environment %s: %s", env->name, iso_strerror(st));
      return;
    }
    r->env[e][0] = res.max_sway_fraction;
    r->env[e][1] = res.max_load_fraction;
    memcpy(&r->env[e][2], res.cg, sizeof res.cg);
    iso_env_result_free(&res);
    if (r->env[e][0] > 1 || r->env[e][1] > 1) {
      if (r->outcome == 0)
        r->outcome = 1;
      reason_add(r, "%s: %s over its limit", env->name,
                 r->env[e][0] > 1 ? "sway" : "isolator load");
    }
  }
  r->have_env = 1;
}

static void act_optimize(iso_sweep_worker *w)
{
  case_result *r = &w->r;
  if (!w->d) {
    fail_case(r, "optimize needs a design section in the base problem");
    return;
  }
  iso_optimize_options o = {*iso_design_settings(w->d), w->stop, NULL, NULL, 0, 0};
  o.settings.max_seconds = 0; /* reproducible: only the evaluation budget ends a case */
  iso_optimize_result res;
  iso_status st = iso_optimize(w->m, w->d, &o, &res);
  if (st != ISO_OK) {
    fail_case(r, "optimize: %s", iso_strerror(st));
    return;
  }
  if (res.interrupted) {
    w->interrupted = 1;
    fail_case(r, "interrupted");
    iso_optimize_result_free(&res);
    return;
  }
  if (res.outcome == ISO_OPT_FAILED || res.best.status != ISO_OK) {
    fail_case(r, "optimize: %s", res.message);
    iso_optimize_result_free(&res);
    return;
  }
  r->have_modes = 1;
  memcpy(r->freq, res.best.modes.freq_hz, sizeof r->freq);
  copy_goals(r, &res.best);
  r->objective = res.objective;
  r->have_x = 1;
  r->evaluations = res.evaluations;
  memcpy(r->x, res.x, w->n_var * sizeof *r->x);
  if (res.outcome == ISO_OPT_UNSATISFIED) {
    r->outcome = 1;
    reason_unmet(r, w->d);
  }
  iso_optimize_result_free(&res);
}

typedef void (*action_fn)(iso_sweep_worker *w);
static const action_fn actions[] = {
    [ISO_SWEEP_MODES] = act_modes,
    [ISO_SWEEP_OPTIMIZE] = act_optimize,
    [ISO_SWEEP_RESPONSE] = act_response,
};

/* ---- the journal line ---------------------------------------------------------- */

/* One number into the CSV row and the JSON object at once (formatted once). */
static void put_number(iso_sweep_worker *w, double v, const char *json_prefix)
{
  char t[32];
  size_t n = iso__sweep_format_double(t, v);
  sb_putc(&w->line, ',');
  sb_put(&w->line, t, n);
  if (json_prefix)
    sb_puts(&w->json, json_prefix);
  if (n)
    sb_put(&w->json, t, n);
  else
    sb_put(&w->json, "null", 4);
}

static void put_count(iso_sweep_worker *w, size_t v, const char *json_key_text)
{
  char t[24];
  size_t n = fmt_size(t, v);
  sb_putc(&w->line, ',');
  sb_put(&w->line, t, n);
  sb_puts(&w->json, json_key_text);
  sb_put(&w->json, t, n);
}

/* goals_met, goals (CSV) and each goal's kind, satisfied, value, margin
 * (JSON). */
static void format_goals(iso_sweep_worker *w)
{
  const case_result *r = &w->r;
  sbuf *L = &w->line, *J = &w->json;
  char t[32];
  put_count(w, r->goals_met, ", \"goals_met\": ");
  sb_putc(L, ',');
  sb_put(L, t, fmt_size(t, r->n_goals));
  sb_puts(J, ", \"goals\": [");
  for (size_t g = 0; g < r->n_goals; g++) {
    sb_puts(J, g ? ", {\"kind\": \"" : "{\"kind\": \"");
    sb_puts(J, iso_goal_kind_name(w->goals.goal[g].kind));
    sb_puts(J, r->goal[g].satisfied ? "\", \"satisfied\": true, \"value\": "
                                    : "\", \"satisfied\": false, \"value\": ");
    size_t n = iso__sweep_format_double(t, r->goal[g].value);
    sb_put(J, n ? t : "null", n ? n : 4);
    sb_puts(J, ", \"margin\": ");
    n = iso__sweep_format_double(t, r->goal[g].margin);
    sb_put(J, n ? t : "null", n ? n : 4);
    sb_putc(J, '}');
  }
  sb_putc(J, ']');
}

/* optimize: evaluations and the best point. */
static void format_variables(iso_sweep_worker *w)
{
  const case_result *r = &w->r;
  if (r->have_x)
    put_count(w, r->evaluations, ", \"evaluations\": ");
  else {
    sb_putc(&w->line, ',');
    sb_puts(&w->json, ", \"evaluations\": null");
  }
  sb_puts(&w->json, ", \"variables\": {");
  for (size_t v = 0; v < w->n_var; v++)
    put_number(w, r->have_x ? r->x[v] : NAN, w->json_var[v] + (v ? 0 : 2));
  sb_putc(&w->json, '}');
}

/* response: per environment the largest sway and load fractions and the
 * CG values. */
static void format_environments(iso_sweep_worker *w)
{
  const case_result *r = &w->r;
  sb_puts(&w->json, ", \"environments\": {");
  for (size_t e = 0; e < w->n_env; e++) {
    const double *v = r->env[e];
    int ok = r->have_env;
    sb_puts(&w->json, w->json_env[e] + (e ? 0 : 2));
    put_number(w, ok ? v[0] : NAN, "{\"max_sway\": ");
    put_number(w, ok ? v[1] : NAN, ", \"max_load\": ");
    for (int k = 0; k < 6; k++)
      put_number(w, ok ? v[2 + k] : NAN, k ? ", " : ", \"cg\": [");
    sb_puts(&w->json, "]}");
  }
  sb_putc(&w->json, '}');
}

/* "<i>\t<outcome>\t<csv>\t<json>\t<check>\n" into w->line. */
static void format_line(iso_sweep_worker *w, size_t i)
{
  const case_result *r = &w->r;
  sbuf *L = &w->line, *J = &w->json;
  L->len = J->len = 0;
  L->oom = J->oom = 0;
  char t[24];
  size_t ni = fmt_size(t, i);
  sb_put(L, t, ni);
  sb_putc(L, '\t');
  sb_putc(L, (char)('0' + r->outcome));
  sb_putc(L, '\t');
  /* case, outcome, reason */
  sb_put(L, t, ni);
  sb_putc(L, ',');
  sb_puts(L, outcome_names[r->outcome]);
  sb_putc(L, ',');
  sb_csv_text(L, r->reason);
  sb_puts(J, "{\"case\": ");
  sb_put(J, t, ni);
  sb_puts(J, ", \"outcome\": \"");
  sb_puts(J, outcome_names[r->outcome]);
  sb_puts(J, "\", \"reason\": ");
  sb_json_text(J, r->reason);
  /* parameters */
  sb_puts(J, ", \"parameters\": {");
  for (size_t c = 0; c < w->n_col; c++)
    put_number(w, w->values[c], w->json_col[c] + (c ? 0 : 2));
  sb_putc(J, '}');
  /* frequencies, objective, goals */
  if (w->outputs & ISO__SWEEP_OUT_FREQUENCIES) {
    sb_puts(J, ", \"frequencies_hz\": [");
    for (int j = 0; j < 6; j++)
      put_number(w, r->have_modes ? r->freq[j] : NAN, j ? ", " : NULL);
    sb_puts(J, "]");
  }
  if (w->outputs & ISO__SWEEP_OUT_OBJECTIVE)
    put_number(w, r->objective, ", \"objective\": ");
  if (w->outputs & ISO__SWEEP_OUT_GOALS)
    format_goals(w);
  if (w->action == ISO_SWEEP_OPTIMIZE && w->d && (w->outputs & ISO__SWEEP_OUT_VARIABLES))
    format_variables(w);
  if (w->action == ISO_SWEEP_RESPONSE)
    format_environments(w);
  sb_putc(J, '}');
  /* json, check */
  sb_putc(L, '\t');
  sb_put(L, J->p, J->len);
  char h[17];
  hex16(h, fnv1a(L->p, L->len));
  h[16] = '\n';
  sb_putc(L, '\t');
  sb_put(L, h, 17);
}

int iso__sweep_run_case(iso_sweep_worker *w, size_t i, const char **line, size_t *len)
{
  case_result *r = &w->r;
  r->outcome = 0;
  r->reason[0] = '\0';
  r->have_modes = r->have_x = r->have_env = 0;
  r->objective = NAN;
  r->goals_met = r->n_goals = 0;
  r->evaluations = 0;
  for (size_t c = 0; c < w->n_col; c++)
    w->values[c] = NAN;
  w->msg[0] = '\0';
  w->interrupted = 0;
  iso_status st = iso_sweep_case(w->s, i, w->values, w->m, w->d, w->msg, sizeof w->msg);
  if (st != ISO_OK)
    fail_case(r, "%s", w->msg[0] ? w->msg : iso_strerror(st));
  else if ((size_t)w->action < sizeof actions / sizeof actions[0] && actions[w->action])
    actions[w->action](w);
  else
    fail_case(r, "unknown action");
  clean_text(r->reason);
  format_line(w, i);
  if (w->line.oom || w->json.oom) {
    /* A row that does not fit in memory: record the failure, short. */
    fail_case(r, "out of memory formatting the row");
    w->line.oom = w->json.oom = 0;
    for (size_t c = 0; c < w->n_col; c++)
      w->values[c] = NAN;
    format_line(w, i);
  }
  *line = w->line.p;
  *len = w->line.len;
  return w->interrupted ? -1 : r->outcome;
}

void iso__sweep_worker_stop_on(iso_sweep_worker *w, const volatile sig_atomic_t *stop)
{
  w->stop = stop;
}

/* ---- tolerance corners ----------------------------------------------------------- */

iso_status iso_sweep_corners(const iso_sweep *s, double rel, iso_sweep_corner c[ISO_SWEEP_CORNERS])
{
  if (!s || !c || !(rel >= 0 && rel < 1))
    return ISO_EINVAL;
  iso_sweep_worker *w = iso__sweep_worker_new(s);
  if (!w)
    return ISO_ENOMEM;
  const iso_model *base = iso_problem_model(w->p);
  const iso_design *d = iso_problem_design(w->p);
  size_t n_iso = iso_model_isolator_count(base);
  static const char *const fam[4] = {"all", "kx", "ky", "kz"};
  iso_status st = ISO_OK;
  for (int k = 0; k < ISO_SWEEP_CORNERS; k++) {
    iso_sweep_corner *q = &c[k];
    int f = k / 2, up = k % 2;
    double s_ = up ? 1 + rel : 1 - rel;
    memset(q, 0, sizeof *q);
    snprintf(q->name, sizeof q->name, "%s %cr", fam[f], up ? '+' : '-');
    for (int a = 0; a < 3; a++)
      q->scale[a] = (f == 0 || f == a + 1) ? s_ : 1.0;
    for (size_t i = 0; i < n_iso && st == ISO_OK; i++)
      for (int a = 0; a < 3 && st == ISO_OK; a++) {
        iso_field fld = (iso_field)(ISO_FIELD_KX + a);
        st = iso_model_set_field(w->m, i, fld, q->scale[a] * iso_model_get_field(base, i, fld));
      }
    if (st != ISO_OK)
      break;
    case_result *r = &w->r;
    r->outcome = 0;
    r->reason[0] = '\0';
    r->objective = NAN;
    r->goals_met = r->n_goals = 0;
    r->have_modes = 0;
    solve_and_score(w);
    q->outcome = r->outcome;
    for (int j = 0; j < 6; j++)
      q->freq_hz[j] = r->have_modes ? r->freq[j] : NAN;
    q->objective = r->objective;
    q->goals_met = r->goals_met;
    q->goals = d ? iso_design_goal_count(d) : 0;
    snprintf(q->reason, sizeof q->reason, "%.*s", (int)sizeof q->reason - 1, r->reason);
  }
  iso__sweep_worker_free(w);
  return st == ISO_OK ? ISO_OK : ISO_ENOMEM;
}

/* ---- journal ------------------------------------------------------------------------ */

struct iso_journal {
  char dir[1024];
  char path[1100];     /* DIR/journal */
  int fd;
  int lock_fd;         /* DIR/.lock, flock()ed while the journal is open (where the
                        * filesystem has flock) */
  size_t n;            /* cases */
  unsigned char *state; /* [n]: 0 not finished, else 1 + outcome */
  atomic_size_t count, failures, unmet;
  pthread_mutex_t mu;
  int have_mu;
  char *pending;       /* whole lines not yet written */
  size_t pending_len, pending_cap;
  char *spare;         /* a written batch's buffer, to reuse (NULL: none) */
  size_t spare_cap;
  double pending_since; /* when the oldest pending line came */
  double last_sync;
  int dirty;           /* written since the last fdatasync */
  int sync_elsewhere;  /* the threaded runner's idle thread syncs (iso__journal_tick), not append */
  iso_status error;    /* first write error; the journal takes no more lines */
  int error_errno;     /* its errno */
};

static iso_status set_msg(char *msg, size_t n, iso_status st, const char *fmt, ...)
    ISO_PRINTF(4, 5);
static iso_status set_msg(char *msg, size_t n, iso_status st, const char *fmt, ...)
{
  if (msg && n) {
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, n, fmt, ap);
    va_end(ap);
  }
  return st;
}

/* mkdir -p. */
static int make_dirs(const char *dir)
{
  char buf[1024];
  if (snprintf(buf, sizeof buf, "%s", dir) >= (int)sizeof buf)
    return -1;
  for (char *p = buf + 1; *p; p++)
    if (*p == '/') {
      *p = '\0';
      if (mkdir(buf, 0777) != 0 && errno != EEXIST)
        return -1;
      *p = '/';
    }
  if (mkdir(buf, 0777) != 0 && errno != EEXIST)
    return -1;
  struct stat sb;
  return stat(buf, &sb) == 0 && S_ISDIR(sb.st_mode) ? 0 : -1;
}

static void sync_dir(const char *dir)
{
  int fd = open(dir, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd >= 0) {
    fsync(fd);
    close(fd);
  }
}

/* The whole file, mapped read-only (its pages are the page cache's: a
 * journal just written is not copied).  NULL (errno set) on failure; *len
 * its size.  An empty file gives a pointer to a static empty string. */
static char *map_all(int fd, size_t *len)
{
  static const char empty[1];
  struct stat sb;
  if (fstat(fd, &sb) != 0)
    return NULL;
  *len = (size_t)sb.st_size;
  if (*len == 0)
    return (char *)empty; /* never written: the mapping is read-only */
#ifndef MAP_POPULATE
#define MAP_POPULATE 0
#endif
  void *p = mmap(NULL, *len, PROT_READ, MAP_PRIVATE | MAP_POPULATE, fd, 0);
  return p == MAP_FAILED ? NULL : p;
}

static void unmap_all(char *p, size_t len)
{
  if (len)
    munmap(p, len);
}

static int write_all(int fd, const char *p, size_t n)
{
  while (n > 0) {
    ssize_t w = write(fd, p, n);
    if (w < 0 && errno == EINTR)
      continue;
    if (w <= 0) {
      if (w == 0)
        errno = EIO;
      return -1;
    }
    p += w;
    n -= (size_t)w;
  }
  return 0;
}

/* The pieces of one journal line p[0..len) (len includes the '\n').
 * Returns 0 when the line is whole, its case is in range and, with check,
 * its FNV check matches (checked when a journal is opened; at the finish
 * every line is one that was checked then or written by this process). */
typedef struct jline {
  size_t index;
  int outcome;
  const char *csv, *json;
  size_t csv_len, json_len;
} jline;

static int parse_line(const char *p, size_t len, size_t n_cases, int check, jline *out)
{
  /* ... "\t" 16 hex "\n" at the end */
  if (len < 4 + 1 + 18 || p[len - 1] != '\n' || p[len - 18] != '\t')
    return -1;
  uint64_t want = 0;
  for (size_t k = len - 17; k < len - 1; k++) {
    char c = p[k];
    int v = c >= '0' && c <= '9' ? c - '0' : c >= 'a' && c <= 'f' ? c - 'a' + 10 : -1;
    if (v < 0)
      return -1;
    want = want << 4 | (uint64_t)v;
  }
  size_t body = len - 18;
  if (check && fnv1a(p, body) != want)
    return -1;
  size_t k = 0, idx = 0;
  if (k >= body || p[k] < '0' || p[k] > '9')
    return -1;
  while (k < body && p[k] >= '0' && p[k] <= '9') {
    if (idx > (SIZE_MAX - 9) / 10)
      return -1;
    idx = idx * 10 + (size_t)(p[k++] - '0');
  }
  if (k + 2 >= body || p[k] != '\t' || p[k + 1] < '0' || p[k + 1] > '2' || p[k + 2] != '\t')
    return -1;
  out->index = idx;
  out->outcome = p[k + 1] - '0';
  const char *csv = p + k + 3, *end = p + body;
  const char *tab = memchr(csv, '\t', (size_t)(end - csv));
  if (!tab || idx >= n_cases)
    return -1;
  out->csv = csv;
  out->csv_len = (size_t)(tab - csv);
  out->json = tab + 1;
  out->json_len = (size_t)(end - tab - 1);
  return 0;
}

/* A file a run writes in DIR: the fixed names and, with pictures, the
 * pictures (frequencies.svg, scatter_<parameter>.svg: one per parameter of
 * the sweep that made them). */
static int is_run_output(const char *name, int pictures)
{
  static const char *const fixed[] = {"journal", "results.csv", "results.jsonl", "summary.md",
                                      "baseline_changes.csv"};
  for (size_t k = 0; k < sizeof fixed / sizeof fixed[0]; k++)
    if (strcmp(name, fixed[k]) == 0)
      return 1;
  size_t n = strlen(name);
  return pictures && (strcmp(name, "frequencies.svg") == 0 ||
                      (strncmp(name, "scatter_", 8) == 0 && n > 12 &&
                       strcmp(name + n - 4, ".svg") == 0));
}

/* Removes the run outputs from DIR, the pictures too when DIR was another
 * sweep's (a directory that never was a sweep's keeps its pictures: they
 * are the user's); 0, or -1 with errno and *what the file that could not
 * go. */
static int clear_outputs(const char *dir, int pictures, char *what, size_t what_size)
{
  DIR *d = opendir(dir);
  if (!d) {
    snprintf(what, what_size, "%s", dir);
    return -1;
  }
  int rc = 0;
  for (struct dirent *e; rc == 0 && (e = readdir(d)) != NULL;) {
    if (!is_run_output(e->d_name, pictures))
      continue;
    snprintf(what, what_size, "%s/%s", dir, e->d_name);
    if (unlink(what) != 0 && errno != ENOENT)
      rc = -1;
  }
  int saved = errno;
  closedir(d);
  errno = saved;
  return rc;
}

/* DIR/sweep.id: what sweep the directory belongs to. */
static int write_id(const char *dir, uint64_t fp, size_t n)
{
  char tmp[1100], dst[1100];
  snprintf(tmp, sizeof tmp, "%s/.sweep.id.tmp", dir);
  snprintf(dst, sizeof dst, "%s/sweep.id", dir);
  int fd = open(tmp, O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd < 0)
    return -1;
  char text[128];
  int len = snprintf(text, sizeof text, "isolayout sweep\nfingerprint %016llx\ncases %zu\n",
                     (unsigned long long)fp, n);
  int bad = write_all(fd, text, (size_t)len) || fsync(fd) != 0;
  if (close(fd) != 0 || bad || rename(tmp, dst) != 0) {
    unlink(tmp);
    return -1;
  }
  sync_dir(dir);
  return 0;
}

/* 1: the id names this sweep; 0: another; -1: no readable id. */
static int check_id(const char *dir, uint64_t fp, size_t n, unsigned long long *found)
{
  char path[1100];
  snprintf(path, sizeof path, "%s/sweep.id", dir);
  FILE *f = fopen(path, "r");
  if (!f)
    return -1;
  char text[256];
  size_t len = fread(text, 1, sizeof text - 1, f);
  fclose(f);
  text[len] = '\0';
  unsigned long long got = 0;
  size_t cases = 0;
  if (sscanf(text, "isolayout sweep\nfingerprint %llx\ncases %zu", &got, &cases) != 2)
    return 0;
  *found = got;
  return got == (unsigned long long)fp && cases == n;
}

iso_status iso__sweep_dir_lock(const char *dir, int *fd, char *message, size_t message_size)
{
  /* One run per directory: two at once would each run the cases the other
   * has not recorded yet, and a report would read files a --restart is
   * removing.  The lock file is never removed, so every run locks the same
   * file; the kernel releases the lock when the holder ends, however it
   * ends. */
  char path[1100];
  *fd = -1;
  snprintf(path, sizeof path, "%s/.lock", dir);
  int lock_fd = open(path, O_RDWR | O_CREAT | O_CLOEXEC, 0666);
  if (lock_fd < 0)
    return ISO_OK; /* no such or no writable directory: what follows says so */
  if (flock(lock_fd, LOCK_EX | LOCK_NB) != 0) {
    if (errno == EWOULDBLOCK) {
      close(lock_fd);
      return set_msg(message, message_size, ISO_EBUSY,
                     "%s is in use by another isolayout sweep (wait for it, or give another "
                     "--out)",
                     dir);
    }
    /* Any other failure: a filesystem without flock (ENOSYS, ENOLCK,
     * EOPNOTSUPP: Lustre without -o flock); go on unguarded. */
    close(lock_fd);
    return ISO_OK;
  }
  *fd = lock_fd;
  return ISO_OK;
}

void iso__sweep_dir_unlock(int fd)
{
  if (fd >= 0)
    close(fd);
}

void iso__journal_close(iso_journal *j);

iso_status iso__journal_open(const char *dir, const iso_sweep *s, int restart, iso_journal **out,
                             char *message, size_t message_size)
{
  if (message && message_size)
    message[0] = '\0';
  if (!dir || !*dir || !s || !out)
    return set_msg(message, message_size, ISO_EINVAL, "no output directory");
  *out = NULL;
  if (strlen(dir) >= 1000)
    return set_msg(message, message_size, ISO_EINVAL, "output directory name too long");
  if (make_dirs(dir) != 0)
    return set_msg(message, message_size, ISO_EIO, "cannot create %s: %s", dir, strerror(errno));
  size_t n = iso_sweep_case_count(s);
  uint64_t fp = iso_sweep_fingerprint(s);
  unsigned long long found = 0;
  char path[1100];
  int lock_fd = -1;
  iso_status locked = iso__sweep_dir_lock(dir, &lock_fd, message, message_size);
  if (locked != ISO_OK)
    return locked;
  snprintf(path, sizeof path, "%s/journal", dir);
  int id = check_id(dir, fp, n, &found);
  iso_status refused = ISO_OK;
  if (!restart && id == 0)
    refused = set_msg(message, message_size, ISO_EINVAL,
                      "%s holds the cases of a different sweep (fingerprint %016llx, this "
                      "sweep %016llx); run with --restart to discard them, or give another "
                      "--out",
                      dir, found, (unsigned long long)fp);
  else if (!restart && id < 0 && access(path, F_OK) == 0)
    refused = set_msg(message, message_size, ISO_EINVAL,
                      "%s holds a journal but no sweep.id: not this sweep's; run with "
                      "--restart to discard it, or give another --out",
                      dir);
  else if (restart || id != 1) {
    char f[1400];
    if (clear_outputs(dir, restart || id == 0, f, sizeof f) != 0)
      refused = set_msg(message, message_size, ISO_EIO, "cannot remove %s: %s", f,
                        strerror(errno));
    if (!refused && write_id(dir, fp, n) != 0)
      refused = set_msg(message, message_size, ISO_EIO, "cannot write %s/sweep.id: %s", dir,
                        strerror(errno));
  }
  if (refused) {
    iso__sweep_dir_unlock(lock_fd);
    return refused;
  }

  iso_journal *j = calloc(1, sizeof *j);
  if (!j) {
    iso__sweep_dir_unlock(lock_fd);
    return ISO_ENOMEM;
  }
  j->lock_fd = lock_fd;
  j->fd = -1;
  snprintf(j->dir, sizeof j->dir, "%s", dir);
  snprintf(j->path, sizeof j->path, "%s", path);
  j->n = n;
  j->state = calloc(n ? n : 1, 1);
  if (!j->state || pthread_mutex_init(&j->mu, NULL) != 0) {
    iso__journal_close(j);
    return ISO_ENOMEM;
  }
  j->have_mu = 1;
  j->fd = open(path, O_RDWR | O_CREAT | O_APPEND | O_CLOEXEC, 0666);
  if (j->fd < 0) {
    iso_status st = set_msg(message, message_size, ISO_EIO, "cannot open %s: %s", path,
                            strerror(errno));
    iso__journal_close(j);
    return st;
  }
  sync_dir(dir);

  /* The finished cases: every whole, checked line up to the first that is
   * not (cut short by a power loss), where the file is truncated. */
  size_t len = 0;
  char *buf = map_all(j->fd, &len);
  if (!buf) {
    iso_status st = set_msg(message, message_size, errno == ENOMEM ? ISO_ENOMEM : ISO_EIO,
                            "cannot read %s: %s", path, strerror(errno));
    iso__journal_close(j);
    return st;
  }
  size_t pos = 0;
  size_t count = 0, failures = 0, unmet = 0;
  while (pos < len) {
    const char *nl = memchr(buf + pos, '\n', len - pos);
    jline L;
    if (!nl || parse_line(buf + pos, (size_t)(nl - buf) + 1 - pos, n, 1, &L) != 0 ||
        j->state[L.index])
      break;
    j->state[L.index] = (unsigned char)(1 + L.outcome);
    count++;
    failures += L.outcome == 2;
    unmet += L.outcome == 1;
    pos = (size_t)(nl - buf) + 1;
  }
  unmap_all(buf, len);
  if (pos < len && (ftruncate(j->fd, (off_t)pos) != 0 || fsync(j->fd) != 0)) {
    iso_status st = set_msg(message, message_size, ISO_EIO, "cannot truncate %s: %s", path,
                            strerror(errno));
    iso__journal_close(j);
    return st;
  }
  atomic_store(&j->count, count);
  atomic_store(&j->failures, failures);
  atomic_store(&j->unmet, unmet);
  j->last_sync = now_seconds();
  *out = j;
  return ISO_OK;
}

int iso__journal_done(const iso_journal *j, size_t i) { return i < j->n && j->state[i] != 0; }
size_t iso__journal_count(const iso_journal *j)
{
  return atomic_load(&((iso_journal *)j)->count);
}
size_t iso__journal_failures(const iso_journal *j)
{
  return atomic_load(&((iso_journal *)j)->failures);
}
size_t iso__journal_unmet(const iso_journal *j)
{
  return atomic_load(&((iso_journal *)j)->unmet);
}

/* Records a failed write or sync (caller holds the mutex): the first one
 * is the journal's error. */
static void journal_failed(iso_journal *j, int err)
{
  if (j->error != ISO_OK)
    return;
  j->error = ISO_EIO;
  j->error_errno = err;
}

void iso__journal_error_message(iso_journal *j, char *msg, size_t n)
{
  pthread_mutex_lock(&j->mu);
  int err = j->error != ISO_OK ? j->error_errno : 0;
  pthread_mutex_unlock(&j->mu);
  set_msg(msg, n, ISO_EIO, "cannot write %s: %s", j->path,
          err ? strerror(err) : "input/output error");
}

/* Writes the pending lines (caller holds the mutex; no append in flight:
 * the journal is flushed once the appending threads are done). */
static iso_status write_pending(iso_journal *j)
{
  if (j->pending_len == 0 || j->error)
    return j->error;
  if (write_all(j->fd, j->pending, j->pending_len) != 0)
    journal_failed(j, errno);
  j->pending_len = 0;
  j->dirty = 1;
  return j->error;
}

/* The case index and outcome at the start of one of our lines (no check):
 * 0, or -1 when it is not a journal line of a case in range. */
static int line_head(const iso_journal *j, const char *line, size_t len, size_t *idx,
                     int *outcome)
{
  size_t k = 0, i = 0;
  while (k < len && k < 19 && line[k] >= '0' && line[k] <= '9') /* no overflow */
    i = i * 10 + (size_t)(line[k++] - '0');
  if (k == 0 || k + 2 >= len || line[k] != '\t' || line[k + 1] < '0' || line[k + 1] > '2' ||
      line[len - 1] != '\n' || i >= j->n)
    return -1;
  *idx = i;
  *outcome = line[k + 1] - '0';
  return 0;
}

/* A batch of whole lines taken out of the journal to be written with the
 * mutex released. */
typedef struct jbatch {
  char *p;
  size_t len, cap;
} jbatch;

/* Takes the pending lines out (caller holds the mutex) and carries on
 * with the spare buffer, so that other threads append while this one
 * writes. */
static jbatch take_pending(iso_journal *j)
{
  jbatch b = {j->pending, j->pending_len, j->pending_cap};
  j->pending = j->spare;
  j->pending_cap = j->spare_cap;
  j->pending_len = 0;
  j->spare = NULL;
  j->spare_cap = 0;
  return b;
}

/* fdatasync() outside the mutex; a failure is the journal's error (Linux
 * reports a lost writeback once only). */
static void journal_sync(iso_journal *j)
{
  if (fdatasync(j->fd) == 0)
    return;
  int err = errno;
  pthread_mutex_lock(&j->mu);
  journal_failed(j, err);
  pthread_mutex_unlock(&j->mu);
}

/* Writes a batch from take_pending() (mutex released), keeps its buffer as
 * the spare, and syncs when may_sync and the last sync is
 * JOURNAL_SYNC_SECONDS old.  Returns the journal's status. */
static iso_status write_batch(iso_journal *j, jbatch b, double now, int may_sync)
{
  int bad = write_all(j->fd, b.p, b.len) != 0;
  int err = errno;
  int sync = 0;
  pthread_mutex_lock(&j->mu);
  if (bad)
    journal_failed(j, err);
  iso_status st = j->error;
  if (!j->spare) {
    j->spare = b.p;
    j->spare_cap = b.cap;
  } else
    free(b.p);
  j->dirty = 1;
  if (st == ISO_OK && may_sync && now - j->last_sync >= JOURNAL_SYNC_SECONDS) {
    sync = 1;
    j->dirty = 0;
    j->last_sync = now;
  }
  pthread_mutex_unlock(&j->mu);
  if (sync)
    journal_sync(j);
  return st;
}

/* Appends n whole lines text[0..len) of cases idx[], outcomes out[] under
 * one acquisition of the mutex; the batch that fills up (JOURNAL_BATCH
 * bytes, or its oldest line JOURNAL_BATCH_SECONDS old) is written after the
 * mutex is released. */
static iso_status journal_add(iso_journal *j, const char *text, size_t len, const size_t *idx,
                              const int *out, size_t n)
{
  double now = now_seconds();
  jbatch batch = {NULL, 0, 0};
  pthread_mutex_lock(&j->mu);
  iso_status st = j->error;
  for (size_t k = 0; k < n && st == ISO_OK; k++)
    if (j->state[idx[k]])
      st = ISO_EINVAL; /* a case is never recorded twice */
  if (st == ISO_OK && j->pending_len + len > j->pending_cap) {
    size_t cap = j->pending_cap ? j->pending_cap : JOURNAL_BATCH + 4096;
    while (cap < j->pending_len + len)
      cap *= 2;
    char *q = realloc(j->pending, cap);
    if (!q)
      st = ISO_ENOMEM;
    else {
      j->pending = q;
      j->pending_cap = cap;
    }
  }
  if (st == ISO_OK) {
    if (j->pending_len == 0)
      j->pending_since = now;
    memcpy(j->pending + j->pending_len, text, len);
    j->pending_len += len;
    size_t failed = 0, unmet = 0;
    for (size_t k = 0; k < n; k++) {
      j->state[idx[k]] = (unsigned char)(1 + out[k]);
      failed += out[k] == 2;
      unmet += out[k] == 1;
    }
    atomic_fetch_add(&j->count, n);
    atomic_fetch_add(&j->failures, failed);
    atomic_fetch_add(&j->unmet, unmet);
    if (j->pending_len >= JOURNAL_BATCH || now - j->pending_since >= JOURNAL_BATCH_SECONDS)
      batch = take_pending(j);
  }
  int may_sync = !j->sync_elsewhere;
  pthread_mutex_unlock(&j->mu);
  return batch.p ? write_batch(j, batch, now, may_sync) : st;
}

iso_status iso__journal_append(iso_journal *j, const char *line, size_t len)
{
  size_t idx;
  int out;
  if (!j || !line || line_head(j, line, len, &idx, &out) != 0)
    return ISO_EINVAL;
  return journal_add(j, line, len, &idx, &out, 1);
}

void iso__journal_tick(iso_journal *j)
{
  double now = now_seconds();
  jbatch batch = {NULL, 0, 0};
  int sync = 0;
  pthread_mutex_lock(&j->mu);
  if (j->error == ISO_OK && j->pending_len > 0 &&
      now - j->pending_since >= JOURNAL_BATCH_SECONDS)
    batch = take_pending(j);
  else if (j->dirty && now - j->last_sync >= JOURNAL_SYNC_SECONDS) {
    sync = 1;
    j->dirty = 0;
    j->last_sync = now;
  }
  pthread_mutex_unlock(&j->mu);
  if (batch.p)
    write_batch(j, batch, now, 1);
  else if (sync)
    journal_sync(j);
}

/* Flushes and syncs; the status of every write so far. */
static iso_status journal_flush(iso_journal *j)
{
  pthread_mutex_lock(&j->mu);
  iso_status st = write_pending(j);
  if (st == ISO_OK && j->dirty && fdatasync(j->fd) != 0) {
    journal_failed(j, errno);
    st = j->error;
  }
  j->dirty = 0;
  pthread_mutex_unlock(&j->mu);
  return st;
}

/* One results file: n spans of the journal (one per case, in case order)
 * plus a newline each, written to DIR/name through a temporary file; head
 * (may be NULL) first. */
typedef struct results_file {
  const iso_journal *j;
  const char *name, *head, *base;
  const size_t *off, *len;
  iso_status status; /* OUT */
} results_file;

static iso_status write_results(const iso_journal *j, const char *name, const char *head,
                                const char *base, const size_t *off, const size_t *len)
{
  char tmp[1200], dst[1200];
  snprintf(tmp, sizeof tmp, "%s/.%s.tmp", j->dir, name);
  snprintf(dst, sizeof dst, "%s/%s", j->dir, name);
  FILE *f = fopen(tmp, "w");
  if (!f)
    return ISO_EIO;
  static const size_t bufsize = (size_t)1 << 20;
  char *iobuf = malloc(bufsize);
  if (iobuf)
    setvbuf(f, iobuf, _IOFBF, bufsize);
  if (head) {
    fputs(head, f);
    fputc('\n', f);
  }
  for (size_t i = 0; i < j->n; i++) {
    fwrite(base + off[i], 1, len[i], f);
    fputc('\n', f);
  }
  int bad = fflush(f) != 0 || ferror(f) || fsync(fileno(f)) != 0;
  if (fclose(f) != 0)
    bad = 1;
  free(iobuf);
  if (bad || rename(tmp, dst) != 0) {
    unlink(tmp);
    return ISO_EIO;
  }
  return ISO_OK;
}

static void *write_results_thread(void *arg)
{
  results_file *r = arg;
  r->status = write_results(r->j, r->name, r->head, r->base, r->off, r->len);
  return NULL;
}

iso_status iso__journal_finish(iso_journal *j, const iso_sweep *s)
{
  if (!j || !s)
    return ISO_EINVAL;
  iso_status st = journal_flush(j);
  if (st != ISO_OK)
    return st;
  if (iso__journal_count(j) != j->n)
    return ISO_EINVAL;
  struct stat sb;
  if (fstat(j->fd, &sb) != 0)
    return ISO_EIO;
  size_t size = (size_t)sb.st_size;
  size_t *off = calloc((j->n ? j->n : 1) * 4, sizeof *off);
  if (!off)
    return ISO_ENOMEM;
  size_t *csv_off = off, *csv_len = off + j->n, *json_off = off + 2 * j->n,
         *json_len = off + 3 * j->n;
  size_t mapped = 0;
  char *map = map_all(j->fd, &mapped);
  if (!map || mapped != size) {
    if (map)
      unmap_all(map, mapped);
    free(off);
    return ISO_EIO;
  }
  /* Each case's line, in case order (the journal holds them in the order
   * they finished). */
  unsigned char *seen = calloc(j->n ? j->n : 1, 1);
  size_t found = 0, pos = 0;
  st = seen ? ISO_OK : ISO_ENOMEM;
  while (st == ISO_OK && pos < size) {
    const char *nl = memchr(map + pos, '\n', size - pos);
    jline L;
    if (!nl || parse_line(map + pos, (size_t)(nl - map) + 1 - pos, j->n, 0, &L) != 0 ||
        seen[L.index]) {
      st = ISO_EIO; /* the file changed under us */
      break;
    }
    seen[L.index] = 1;
    found++;
    csv_off[L.index] = (size_t)(L.csv - map);
    csv_len[L.index] = L.csv_len;
    json_off[L.index] = (size_t)(L.json - map);
    json_len[L.index] = L.json_len;
    pos = (size_t)(nl - map) + 1;
  }
  if (st == ISO_OK && found != j->n)
    st = ISO_EIO;
  /* The two files at once: each is mostly copying and its fsync. */
  char *head = st == ISO_OK ? iso__sweep_csv_header(s) : NULL;
  if (st == ISO_OK && !head)
    st = ISO_ENOMEM;
  if (st == ISO_OK) {
    results_file jr = {j, "results.jsonl", NULL, map, json_off, json_len, ISO_OK};
    pthread_t t;
    int threaded = pthread_create(&t, NULL, write_results_thread, &jr) == 0;
    st = write_results(j, "results.csv", head, map, csv_off, csv_len);
    if (threaded)
      pthread_join(t, NULL);
    else
      write_results_thread(&jr);
    if (st == ISO_OK)
      st = jr.status;
  }
  if (st == ISO_OK)
    sync_dir(j->dir);
  unmap_all(map, size);
  free(head);
  free(seen);
  free(off);
  return st;
}

void iso__journal_close(iso_journal *j)
{
  if (!j)
    return;
  if (j->have_mu && j->fd >= 0)
    journal_flush(j);
  if (j->fd >= 0)
    close(j->fd);
  iso__sweep_dir_unlock(j->lock_fd); /* releases the directory */
  if (j->have_mu)
    pthread_mutex_destroy(&j->mu);
  free(j->pending);
  free(j->spare);
  free(j->state);
  free(j);
}

/* ---- the threaded runner --------------------------------------------------------------- */

/* A thread's finished lines: cases first .. first + n - 1, consecutive,
 * handed to the journal (and to the ordered writer) at most THREAD_BATCH
 * at a time or when the oldest is THREAD_BATCH_SECONDS old: one mutex
 * acquisition per batch. */
#define THREAD_BATCH 32
#define THREAD_BATCH_SECONDS 0.1
/* The ordered writer gives up (the results are then written from the
 * journal at the end) when this much waits behind one slow case. */
#define ORDERED_MAX_BYTES ((size_t)256 << 20)

typedef struct out_batch {
  struct out_batch *next;
  size_t first, n;
  size_t idx[THREAD_BATCH];
  int out[THREAD_BATCH];
  sbuf text;
  double since;        /* when its first case started */
} out_batch;

/* results.csv and results.jsonl written in case order while a fresh run
 * goes: batches wait in a list until the one starting at the frontier
 * arrives, so rows are copied once, while still in cache, and the end of
 * the run has only the files to close. */
typedef struct ordered_out {
  atomic_int on;       /* streaming; 0 when never started or abandoned */
  int started;         /* mu is initialized */
  pthread_mutex_t mu;
  size_t frontier;     /* the next case to write */
  out_batch *waiting;  /* batches past the frontier */
  size_t waiting_bytes;
  int writing;         /* a thread is writing ready batches (mutex released) */
  out_batch *spare;    /* empty batches to reuse */
  FILE *f[2];          /* csv, jsonl (temporary names) */
  int fd[2];           /* their descriptors, for the main thread's writeback */
  char *iobuf[2];
  char tmp[2][1200], dst[2][1200];
} ordered_out;

typedef struct run_ctx {
  const iso_sweep *s;
  iso_journal *j;
  size_t n;
  size_t chunk;         /* consecutive cases handed out at once */
  int one_at_a_time;    /* not modes: each case goes to the journal as it ends */
  atomic_size_t next;   /* the next case to hand out */
  atomic_size_t ran;    /* finished by this run */
  atomic_int error;     /* first failure of a thread (iso_status) */
  const volatile sig_atomic_t *stop;
  pthread_mutex_t mu;   /* guards running, with cv */
  pthread_cond_t cv;
  size_t running;
  ordered_out ord;
} run_ctx;

static void fail_run(run_ctx *c, iso_status st)
{
  int zero = 0;
  atomic_compare_exchange_strong(&c->error, &zero, (int)st);
}

static void batch_free(out_batch *b)
{
  while (b) {
    out_batch *next = b->next;
    sb_free(&b->text);
    free(b);
    b = next;
  }
}

/* Opens the temporary results files and writes the header. */
static void ordered_start(run_ctx *c, const char *dir)
{
  ordered_out *o = &c->ord;
  static const char *const names[2] = {"results.csv", "results.jsonl"};
  char *head = iso__sweep_csv_header(c->s);
  if (!head || pthread_mutex_init(&o->mu, NULL) != 0) {
    free(head);
    return;
  }
  o->started = 1;
  atomic_store(&o->on, 1);
  for (int k = 0; k < 2; k++) {
    snprintf(o->tmp[k], sizeof o->tmp[k], "%s/.%s.tmp", dir, names[k]);
    snprintf(o->dst[k], sizeof o->dst[k], "%s/%s", dir, names[k]);
    o->f[k] = fopen(o->tmp[k], "w");
    o->fd[k] = o->f[k] ? fileno(o->f[k]) : -1;
    o->iobuf[k] = malloc((size_t)1 << 20);
    if (!o->f[k])
      atomic_store(&o->on, 0);
    else if (o->iobuf[k])
      setvbuf(o->f[k], o->iobuf[k], _IOFBF, (size_t)1 << 20);
  }
  if (atomic_load(&o->on) && (fputs(head, o->f[0]) < 0 || fputc('\n', o->f[0]) < 0))
    atomic_store(&o->on, 0);
  free(head);
}

/* Starts the writeback of what the results files hold so far (Linux;
 * elsewhere the fsync at the end does it all). */
static void ordered_writeback(run_ctx *c)
{
#ifdef SYNC_FILE_RANGE_WRITE
  ordered_out *o = &c->ord;
  if (!atomic_load(&o->on))
    return;
  for (int k = 0; k < 2; k++)
    if (o->fd[k] >= 0) /* not fileno(): a worker may be writing the stream */
      sync_file_range(o->fd[k], 0, 0, SYNC_FILE_RANGE_WRITE);
#else
  (void)c;
#endif
}

/* Closes the temporary files: renamed into place when keep, else removed.
 * Returns 0 when the results are in place. */
static int ordered_end(run_ctx *c, int keep)
{
  ordered_out *o = &c->ord;
  int ok = keep && atomic_load(&o->on) && o->frontier == c->n;
  for (int k = 0; k < 2; k++) {
    if (!o->f[k])
      continue;
    if (ok && (fflush(o->f[k]) != 0 || ferror(o->f[k]) || fsync(fileno(o->f[k])) != 0))
      ok = 0;
    if (fclose(o->f[k]) != 0)
      ok = 0;
    o->f[k] = NULL;
    o->fd[k] = -1;
  }
  for (int k = 0; k < 2; k++) {
    if (ok && rename(o->tmp[k], o->dst[k]) != 0)
      ok = 0;
    if (!ok)
      unlink(o->tmp[k]);
    free(o->iobuf[k]);
    o->iobuf[k] = NULL;
  }
  batch_free(o->waiting);
  batch_free(o->spare);
  o->waiting = o->spare = NULL;
  if (o->started)
    pthread_mutex_destroy(&o->mu);
  o->started = 0;
  atomic_store(&o->on, 0);
  return ok ? 0 : -1;
}

/* Writes the batch's rows: the CSV and the JSON field of each line. */
static int ordered_write(ordered_out *o, const out_batch *b)
{
  const char *p = b->text.p, *end = p + b->text.len;
  for (size_t k = 0; k < b->n; k++) {
    const char *nl = memchr(p, '\n', (size_t)(end - p));
    const char *t1 = nl ? memchr(p, '\t', (size_t)(nl - p)) : NULL;
    const char *t2 = t1 ? memchr(t1 + 1, '\t', (size_t)(nl - t1 - 1)) : NULL;
    const char *t3 = t2 ? memchr(t2 + 1, '\t', (size_t)(nl - t2 - 1)) : NULL;
    if (!t3 || nl - t3 < 18)
      return -1;
    const char *json_end = nl - 17; /* the tab before the check */
    if (fwrite(t2 + 1, 1, (size_t)(t3 - t2 - 1), o->f[0]) != (size_t)(t3 - t2 - 1) ||
        fputc('\n', o->f[0]) < 0 ||
        fwrite(t3 + 1, 1, (size_t)(json_end - t3 - 1), o->f[1]) != (size_t)(json_end - t3 - 1) ||
        fputc('\n', o->f[1]) < 0)
      return -1;
    p = nl + 1;
  }
  return 0;
}

/* Takes the batches now at the frontier off the waiting list, in order
 * (caller holds the mutex).  Returns their chain. */
static out_batch *ordered_ready(ordered_out *o)
{
  out_batch *head = NULL, **tail = &head;
  for (;;) {
    out_batch **q = &o->waiting;
    while (*q && (*q)->first != o->frontier)
      q = &(*q)->next;
    if (!*q)
      break;
    out_batch *r = *q;
    *q = r->next;
    o->frontier += r->n;
    o->waiting_bytes -= r->text.len;
    r->next = NULL;
    *tail = r;
    tail = &r->next;
  }
  return head;
}

/* Gives the batch to the ordered writer (which keeps it until its turn)
 * and returns an empty one for the thread to fill next, or NULL when out
 * of memory.  One thread at a time writes the batches that are ready, with
 * the mutex released, so the others only wait for the list. */
static out_batch *ordered_put(run_ctx *c, out_batch *b)
{
  ordered_out *o = &c->ord;
  pthread_mutex_lock(&o->mu);
  if (atomic_load(&o->on)) {
    b->next = o->waiting;
    o->waiting = b;
    o->waiting_bytes += b->text.len;
    b = NULL;
    while (!o->writing && atomic_load(&o->on)) {
      out_batch *ready = ordered_ready(o);
      if (!ready)
        break;
      o->writing = 1;
      pthread_mutex_unlock(&o->mu);
      int bad = 0;
      out_batch *last = ready;
      for (out_batch *r = ready; r; r = r->next) {
        bad = bad || ordered_write(o, r) != 0;
        last = r;
      }
      pthread_mutex_lock(&o->mu);
      o->writing = 0;
      if (bad)
        atomic_store(&o->on, 0);
      last->next = o->spare;
      o->spare = ready;
    }
    if (o->waiting_bytes > ORDERED_MAX_BYTES)
      atomic_store(&o->on, 0); /* one case holds up too much: the journal writes them */
  }
  if (!atomic_load(&o->on) && !o->writing) {
    /* Not streaming: the thread keeps its own batch; drop what waits. */
    batch_free(o->waiting);
    o->waiting = NULL;
    o->waiting_bytes = 0;
  }
  if (!b && o->spare) {
    b = o->spare;
    o->spare = b->next;
  }
  pthread_mutex_unlock(&o->mu);
  if (!b) {
    b = calloc(1, sizeof *b);
    if (b && sb_grow(&b->text, THREAD_BATCH * 2048)) {
      free(b);
      b = NULL;
    }
  }
  if (b) {
    b->n = 0;
    b->text.len = 0;
    b->next = NULL;
  }
  return b;
}

/* Hands the batch over; returns the batch to fill next (the same one when
 * not streaming), or NULL after a failure (recorded in c->error). */
static out_batch *batch_flush(run_ctx *c, out_batch *b)
{
  if (b->n == 0)
    return b;
  iso_status st = journal_add(c->j, b->text.p, b->text.len, b->idx, b->out, b->n);
  if (st != ISO_OK) {
    fail_run(c, st);
    batch_free(b); /* not on the ordered writer's list yet */
    return NULL;
  }
  atomic_fetch_add(&c->ran, b->n);
  if (!atomic_load(&c->ord.on)) {
    b->n = 0;
    b->text.len = 0;
    return b;
  }
  out_batch *next = ordered_put(c, b);
  if (!next)
    fail_run(c, ISO_ENOMEM);
  return next;
}

static void *run_thread(void *arg)
{
  run_ctx *c = arg;
  out_batch *b = calloc(1, sizeof *b);
  iso_sweep_worker *w = iso__sweep_worker_new(c->s);
  if (!w || !b || sb_grow(&b->text, THREAD_BATCH * 2048))
    fail_run(c, ISO_ENOMEM);
  if (w)
    iso__sweep_worker_stop_on(w, c->stop);
  while (w && b && !(c->stop && *c->stop) && atomic_load(&c->error) == 0) {
    size_t first = atomic_fetch_add(&c->next, c->chunk);
    if (first >= c->n)
      break;
    size_t last = first + c->chunk < c->n ? first + c->chunk : c->n;
    for (size_t i = first; i < last && b; i++) {
      if (c->stop && *c->stop)
        break;
      if (iso__journal_done(c->j, i))
        continue;
      /* A batch holds consecutive cases only, and only modes cases (tens
       * of microseconds each): an optimize or response case may take long,
       * and the cases before it must not wait in the batch meanwhile. */
      if (b->n && (b->first + b->n != i || c->one_at_a_time) && !(b = batch_flush(c, b)))
        break;
      if (b->n == 0)
        b->since = now_seconds(); /* the batch's age counts from its first case's start */
      const char *line;
      size_t len;
      int out = iso__sweep_run_case(w, i, &line, &len);
      if (out < 0)
        break; /* stopped: not recorded, the case runs again next time */
      if (b->n == 0)
        b->first = i;
      sb_put(&b->text, line, len);
      if (b->text.oom) {
        fail_run(c, ISO_ENOMEM);
        break;
      }
      b->idx[b->n] = i;
      b->out[b->n++] = out;
      if (b->n == THREAD_BATCH || now_seconds() - b->since >= THREAD_BATCH_SECONDS)
        b = batch_flush(c, b);
    }
    if (b)
      b = batch_flush(c, b); /* the chunk's last lines: the next chunk is not adjacent */
  }
  if (b)
    b = batch_flush(c, b);
  batch_free(b);
  iso__sweep_worker_free(w);
  pthread_mutex_lock(&c->mu);
  c->running--;
  pthread_cond_signal(&c->cv);
  pthread_mutex_unlock(&c->mu);
  return NULL;
}

static void report_progress(const iso_sweep_run_options *o, const run_ctx *c, double t0)
{
  if (!o || !o->progress)
    return;
  iso_sweep_progress p = {iso__journal_count(c->j), c->n, iso__journal_failures(c->j),
                          iso__journal_unmet(c->j), atomic_load(&((run_ctx *)c)->ran),
                          now_seconds() - t0};
  o->progress(&p, o->user);
}

static size_t online_cores(void)
{
  long n = sysconf(_SC_NPROCESSORS_ONLN);
  return n > 0 ? (size_t)n : 1;
}

iso_status iso_sweep_run(const iso_sweep *s, const char *dir, const iso_sweep_run_options *o,
                         iso_sweep_run_stats *st_out)
{
  iso_sweep_run_stats st_local, *st = st_out ? st_out : &st_local;
  memset(st, 0, sizeof *st);
  if (!s || !dir || !*dir)
    return set_msg(st->message, sizeof st->message, ISO_EINVAL, "no sweep or no directory");
  if (o && (o->jobs > MAX_JOBS || o->progress_interval < 0))
    return set_msg(st->message, sizeof st->message, ISO_EINVAL,
                   "jobs must be at most %d and the progress interval >= 0", MAX_JOBS);
  double t0 = now_seconds();
  iso_journal *j = NULL;
  iso_status status = iso__journal_open(dir, s, o ? o->restart : 0, &j, st->message,
                                        sizeof st->message);
  if (status != ISO_OK)
    return status;
  size_t n = iso_sweep_case_count(s);
  st->total = n;
  st->resumed = iso__journal_count(j);
  size_t jobs = o && o->jobs ? o->jobs : online_cores();
  size_t left = n - st->resumed;
  if (jobs > left)
    jobs = left ? left : 1;

  run_ctx c = {.s = s, .j = j, .n = n, .stop = o ? o->stop : NULL,
               .one_at_a_time = iso_sweep_get_action(s) != ISO_SWEEP_MODES};
  /* Chunks of consecutive cases (whole batches) when there are many per
   * thread; one at a time when few, so slow cases still spread out. */
  c.chunk = n / (jobs * 64);
  c.chunk = c.chunk < 1 ? 1 : c.chunk > THREAD_BATCH ? THREAD_BATCH : c.chunk;
  atomic_init(&c.ord.on, 0);
  if (st->resumed == 0 && left > 0)
    ordered_start(&c, dir);
  j->sync_elsewhere = left > 0;
  atomic_init(&c.next, 0);
  atomic_init(&c.ran, 0);
  atomic_init(&c.error, 0);
  pthread_t *tid = calloc(jobs, sizeof *tid);
  if (!tid || pthread_mutex_init(&c.mu, NULL) != 0) {
    free(tid);
    ordered_end(&c, 0);
    iso__journal_close(j);
    return ISO_ENOMEM;
  }
  if (pthread_cond_init(&c.cv, NULL) != 0) {
    pthread_mutex_destroy(&c.mu);
    free(tid);
    ordered_end(&c, 0);
    iso__journal_close(j);
    return ISO_ENOMEM;
  }
  size_t started = 0;
  if (left > 0) {
    pthread_mutex_lock(&c.mu);
    for (; started < jobs; started++) {
      c.running++;
      if (pthread_create(&tid[started], NULL, run_thread, &c) != 0) {
        c.running--;
        break;
      }
    }
    /* This thread, otherwise idle while the workers run: progress, the
     * journal's fdatasync, and an early start of the results' writeback so
     * that their fsync at the end has little left to do. */
    double every = o && o->progress_interval > 0 ? o->progress_interval : 0.25;
    if (every > JOURNAL_SYNC_SECONDS / 2)
      every = JOURNAL_SYNC_SECONDS / 2;
    double next_report = now_seconds() + (o && o->progress_interval > 0 ? o->progress_interval
                                                                          : 0.25);
    while (c.running > 0) {
      struct timespec ts;
      clock_gettime(CLOCK_REALTIME, &ts);
      double t = (double)ts.tv_nsec * 1e-9 + every;
      ts.tv_sec += (time_t)t;
      ts.tv_nsec = (long)((t - floor(t)) * 1e9);
      pthread_cond_timedwait(&c.cv, &c.mu, &ts);
      if (c.running == 0)
        break;
      pthread_mutex_unlock(&c.mu);
      iso__journal_tick(j);
      ordered_writeback(&c);
      if (now_seconds() >= next_report) {
        report_progress(o, &c, t0);
        next_report += o && o->progress_interval > 0 ? o->progress_interval : 0.25;
      }
      pthread_mutex_lock(&c.mu);
    }
    pthread_mutex_unlock(&c.mu);
    for (size_t k = 0; k < started; k++)
      pthread_join(tid[k], NULL);
  }
  free(tid);
  pthread_cond_destroy(&c.cv);
  pthread_mutex_destroy(&c.mu);
  if (left > 0 && started == 0)
    atomic_store(&c.error, (int)ISO_ENOMEM);

  status = (iso_status)atomic_load(&c.error);
  iso_status fl = journal_flush(j);
  if (status == ISO_OK)
    status = fl;
  st->jobs = started;
  st->ran = atomic_load(&c.ran);
  st->done = iso__journal_count(j);
  st->failed = iso__journal_failures(j);
  st->unmet = iso__journal_unmet(j);
  st->ok = st->done - st->failed - st->unmet;
  report_progress(o, &c, t0);
  if (status == ISO_OK && st->done < n) {
    st->interrupted = 1;
    status = set_msg(st->message, sizeof st->message, ISO_EINTERRUPTED,
                     "interrupted: %zu of %zu cases done", st->done, n);
  }
  /* The results: already written in order while the cases ran (a fresh
   * run), else from the journal. */
  int streamed = ordered_end(&c, status == ISO_OK) == 0;
  if (status == ISO_OK && streamed) {
    sync_dir(dir);
  } else if (status == ISO_OK) {
    status = iso__journal_finish(j, s);
    if (status != ISO_OK)
      set_msg(st->message, sizeof st->message, status, "cannot write the results in %s: %s",
              dir, iso_strerror(status));
  } else if (!st->message[0] && status == ISO_EIO) {
    iso__journal_error_message(j, st->message, sizeof st->message);
  } else if (!st->message[0]) {
    set_msg(st->message, sizeof st->message, status, "%s", iso_strerror(status));
  }
  iso__journal_close(j);
  st->wall_seconds = now_seconds() - t0;
  st->cases_per_second = st->wall_seconds > 0 ? (double)st->ran / st->wall_seconds : 0;
  return status;
}
