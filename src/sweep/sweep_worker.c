/*
 * sweep_worker.c - the per-thread worker that turns a case index into its
 * journal line (sweep_int.h), and the corners of a tolerance study
 * (isolayout/sweep_run.h), which are scored by the same worker.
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
 */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "design_int.h"
#include "isolayout/environment.h"
#include "isolayout/objective.h"
#include "isolayout/optimize.h"
#include "isolayout/sweep_run.h"
#include "sweep_int.h"
#include "text_int.h"
#include "util_int.h"

static const char *const outcome_names[3] = {"ok", "unmet", "failed"};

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
  size_t *choice;           /* [n_disc] the chosen part of each part variable */
  int have_env;             /* response */
  double (*env)[10];        /* [n_env]: max sway, max load, cg[6], max mount force, total
                               transmitted force */
} case_result;

struct iso_sweep_worker {
  const iso_sweep *s;
  const iso_problem *p;
  iso_sweep_action action;
  unsigned outputs;    /* ISO__SWEEP_OUT_* */
  size_t n_col, n_var, n_env, n_disc;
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
  char **json_disc;    /* [n_disc] */
  char **json_env;     /* [n_env] */
  case_result r;
  iso_sbuf line, json;
  char msg[512];
  /* Set by the threaded runner: a long optimize case stops with the run,
   * and is then not recorded (it runs again when the run continues). */
  const volatile sig_atomic_t *stop;
  int interrupted;     /* the last case was cut short by *stop */
};

/* ", \"name\": " (the first of a list is used from its third byte). */
static char *json_key(const char *name)
{
  iso_sbuf b = {0};
  char *t = iso__strdup(name ? name : "");
  if (!t)
    return NULL;
  iso__clean_text(t);
  iso__sb_puts(&b, ", ");
  iso__sb_json_text(&b, t);
  iso__sb_puts(&b, ": ");
  free(t);
  if (b.oom) {
    iso__sb_free(&b);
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
  free_keys(w->json_disc, w->n_disc);
  free_keys(w->json_env, w->n_env);
  free(w->r.x);
  free(w->r.choice);
  free(w->r.env);
  iso__sb_free(&w->line);
  iso__sb_free(&w->json);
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
  w->n_disc = d ? iso_design_discrete_count(d) : 0;
  w->n_env = iso_problem_environment_count(w->p);
  w->values = calloc(w->n_col ? w->n_col : 1, sizeof *w->values);
  w->m = iso_model_clone(iso_problem_model(w->p));
  w->d = d ? iso_design_clone(d) : NULL;
  w->mw = iso_modal_work_new();
  w->json_col = calloc(w->n_col ? w->n_col : 1, sizeof *w->json_col);
  w->json_var = calloc(w->n_var ? w->n_var : 1, sizeof *w->json_var);
  w->json_env = calloc(w->n_env ? w->n_env : 1, sizeof *w->json_env);
  w->r.x = calloc(w->n_var ? w->n_var : 1, sizeof *w->r.x);
  w->r.choice = calloc(w->n_disc ? w->n_disc : 1, sizeof *w->r.choice);
  w->json_disc = calloc(w->n_disc ? w->n_disc : 1, sizeof *w->json_disc);
  w->r.env = calloc(w->n_env ? w->n_env : 1, sizeof *w->r.env);
  if (!w->values || !w->m || (d && !w->d) || !w->mw || !w->json_col || !w->json_var ||
      !w->json_env || !w->r.x || !w->r.env || !w->r.choice || !w->json_disc)
    goto fail;
  for (size_t k = 0; k < w->n_disc; k++)
    if (!(w->json_disc[k] = json_key(iso_design_discrete(d, k)->name)))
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
  if (iso__sb_grow(&w->line, 4096) || iso__sb_grow(&w->json, 4096))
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
    r->env[e][8] = res.max_mount_force;
    r->env[e][9] = res.transmitted_force;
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
  if (w->n_disc)
    memcpy(r->choice, res.choice, w->n_disc * sizeof *r->choice);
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
  size_t n = iso__format_double(t, v);
  iso__sb_putc(&w->line, ',');
  iso__sb_put(&w->line, t, n);
  if (json_prefix)
    iso__sb_puts(&w->json, json_prefix);
  if (n)
    iso__sb_put(&w->json, t, n);
  else
    iso__sb_put(&w->json, "null", 4);
}

static void put_count(iso_sweep_worker *w, size_t v, const char *json_key_text)
{
  char t[24];
  size_t n = iso__fmt_size(t, v);
  iso__sb_putc(&w->line, ',');
  iso__sb_put(&w->line, t, n);
  iso__sb_puts(&w->json, json_key_text);
  iso__sb_put(&w->json, t, n);
}

/* goals_met, goals (CSV) and each goal's kind, satisfied, value, margin
 * (JSON). */
static void format_goals(iso_sweep_worker *w)
{
  const case_result *r = &w->r;
  iso_sbuf *L = &w->line, *J = &w->json;
  char t[32];
  put_count(w, r->goals_met, ", \"goals_met\": ");
  iso__sb_putc(L, ',');
  iso__sb_put(L, t, iso__fmt_size(t, r->n_goals));
  iso__sb_puts(J, ", \"goals\": [");
  for (size_t g = 0; g < r->n_goals; g++) {
    iso__sb_puts(J, g ? ", {\"kind\": \"" : "{\"kind\": \"");
    iso__sb_puts(J, iso_goal_kind_name(w->goals.goal[g].kind));
    iso__sb_puts(J, r->goal[g].satisfied ? "\", \"satisfied\": true, \"value\": "
                                    : "\", \"satisfied\": false, \"value\": ");
    size_t n = iso__format_double(t, r->goal[g].value);
    iso__sb_put(J, n ? t : "null", n ? n : 4);
    iso__sb_puts(J, ", \"margin\": ");
    n = iso__format_double(t, r->goal[g].margin);
    iso__sb_put(J, n ? t : "null", n ? n : 4);
    iso__sb_putc(J, '}');
  }
  iso__sb_putc(J, ']');
}

/* optimize: evaluations and the best point. */
static void format_variables(iso_sweep_worker *w)
{
  const case_result *r = &w->r;
  if (r->have_x)
    put_count(w, r->evaluations, ", \"evaluations\": ");
  else {
    iso__sb_putc(&w->line, ',');
    iso__sb_puts(&w->json, ", \"evaluations\": null");
  }
  iso__sb_puts(&w->json, ", \"variables\": {");
  for (size_t v = 0; v < w->n_var; v++)
    put_number(w, r->have_x ? r->x[v] : NAN, w->json_var[v] + (v ? 0 : 2));
  iso__sb_putc(&w->json, '}');
  if (!w->n_disc)
    return;
  /* the chosen parts: text columns, null (an empty CSV field) without a result */
  iso__sb_puts(&w->json, ", \"parts\": {");
  for (size_t k = 0; k < w->n_disc; k++) {
    iso__sb_putc(&w->line, ',');
    iso__sb_puts(&w->json, w->json_disc[k] + (k ? 0 : 2));
    if (!r->have_x) {
      iso__sb_puts(&w->json, "null");
      continue;
    }
    const iso_discrete *v = iso_design_discrete(w->d, k);
    const char *name = iso_design_part(w->d, v->parts[r->choice[k]])->name;
    iso__sb_csv_text(&w->line, name);
    iso__sb_json_text(&w->json, name);
  }
  iso__sb_putc(&w->json, '}');
}

/* response: per environment the largest sway and load fractions and the
 * CG values. */
static void format_environments(iso_sweep_worker *w)
{
  const case_result *r = &w->r;
  iso__sb_puts(&w->json, ", \"environments\": {");
  for (size_t e = 0; e < w->n_env; e++) {
    const double *v = r->env[e];
    int ok = r->have_env;
    iso__sb_puts(&w->json, w->json_env[e] + (e ? 0 : 2));
    put_number(w, ok ? v[0] : NAN, "{\"max_sway\": ");
    put_number(w, ok ? v[1] : NAN, ", \"max_load\": ");
    for (int k = 0; k < 6; k++)
      put_number(w, ok ? v[2 + k] : NAN, k ? ", " : ", \"cg\": [");
    iso__sb_puts(&w->json, "]");
    put_number(w, ok ? v[8] : NAN, ", \"mount_force\": ");
    put_number(w, ok ? v[9] : NAN, ", \"transmitted_force\": ");
    iso__sb_puts(&w->json, "}");
  }
  iso__sb_putc(&w->json, '}');
}

/* "<i>\t<outcome>\t<csv>\t<json>\t<check>\n" into w->line. */
static void format_line(iso_sweep_worker *w, size_t i)
{
  const case_result *r = &w->r;
  iso_sbuf *L = &w->line, *J = &w->json;
  L->len = J->len = 0;
  L->oom = J->oom = 0;
  char t[24];
  size_t ni = iso__fmt_size(t, i);
  iso__sb_put(L, t, ni);
  iso__sb_putc(L, '\t');
  iso__sb_putc(L, (char)('0' + r->outcome));
  iso__sb_putc(L, '\t');
  /* case, outcome, reason */
  iso__sb_put(L, t, ni);
  iso__sb_putc(L, ',');
  iso__sb_puts(L, outcome_names[r->outcome]);
  iso__sb_putc(L, ',');
  iso__sb_csv_text(L, r->reason);
  iso__sb_puts(J, "{\"case\": ");
  iso__sb_put(J, t, ni);
  iso__sb_puts(J, ", \"outcome\": \"");
  iso__sb_puts(J, outcome_names[r->outcome]);
  iso__sb_puts(J, "\", \"reason\": ");
  iso__sb_json_text(J, r->reason);
  /* parameters */
  iso__sb_puts(J, ", \"parameters\": {");
  for (size_t c = 0; c < w->n_col; c++)
    put_number(w, w->values[c], w->json_col[c] + (c ? 0 : 2));
  iso__sb_putc(J, '}');
  /* frequencies, objective, goals */
  if (w->outputs & ISO__SWEEP_OUT_FREQUENCIES) {
    iso__sb_puts(J, ", \"frequencies_hz\": [");
    for (int j = 0; j < 6; j++)
      put_number(w, r->have_modes ? r->freq[j] : NAN, j ? ", " : NULL);
    iso__sb_puts(J, "]");
  }
  if (w->outputs & ISO__SWEEP_OUT_OBJECTIVE)
    put_number(w, r->objective, ", \"objective\": ");
  if (w->outputs & ISO__SWEEP_OUT_GOALS)
    format_goals(w);
  if (w->action == ISO_SWEEP_OPTIMIZE && w->d && (w->outputs & ISO__SWEEP_OUT_VARIABLES))
    format_variables(w);
  if (w->action == ISO_SWEEP_RESPONSE)
    format_environments(w);
  iso__sb_putc(J, '}');
  /* json, check */
  iso__sb_putc(L, '\t');
  iso__sb_put(L, J->p, J->len);
  char h[17];
  iso__hex16(h, iso__fnv1a(L->p, L->len));
  h[16] = '\n';
  iso__sb_putc(L, '\t');
  iso__sb_put(L, h, 17);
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
  iso__clean_text(r->reason);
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
