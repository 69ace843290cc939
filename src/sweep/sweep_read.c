/*
 * sweep_read.c - reading a sweep file (iso_sweep_load, iso_sweep_tolerance):
 * the sweep file through the problem reader's YAML tree and positioned
 * helpers, then the base problem, every parameter's field path resolved
 * into targets (body scalars, isolator fields, design bounds, damping), the
 * columns and the plan (docs/sweeps.md).
 */
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "design_int.h"
#include "isolayout/sweep.h"
#include "model_int.h"
#include "problem_int.h"
#include "rng_int.h"
#include "sweep_def_int.h"
#include "sweep_int.h"
#include "util_int.h"

/* ---- reading ------------------------------------------------------------- */

/* An integer-valued number in [lo, hi]. */
static int read_count(iso_pctx *c, const ynode *n, const char *what, double lo, double hi,
                      double *v)
{
  if (iso__pnumber(c, n, what, v))
    return -1;
  if (*v != floor(*v) || *v < lo || *v > hi)
    return iso__pfail(c, n, "%s must be an integer in [%.0f, %.0f], got %g", what, lo, hi, *v);
  return 0;
}

static int read_values(iso_pctx *c, const ynode *n, param *p)
{
  if (iso__pexpect_seq(c, n, "values"))
    return -1;
  if (n->n == 0)
    return iso__pfail(c, n, "values must list at least one value");
  if (!(p->values = malloc(n->n * sizeof *p->values)))
    return iso__poom(c, n, "out of memory");
  for (size_t i = 0; i < n->n; i++)
    if (iso__pnumber(c, n->item[i], "a value", &p->values[i]))
      return -1;
  p->n_values = n->n;
  p->levels = n->n;
  return 0;
}

static int read_range(iso_pctx *c, const ynode *n, iso_sweep_plan plan, param *p)
{
  static const char *const keys[] = {"from", "to", "count", "scale", NULL};
  if (iso__pexpect_map(c, n, "range") || iso__pcheck_keys(c, n, "range", keys))
    return -1;
  const ynode *from, *to, *e;
  if (!(from = iso__prequire(c, n, "range", "from")) ||
      iso__pnumber(c, from, "range from", &p->from))
    return -1;
  if (!(to = iso__prequire(c, n, "range", "to")) || iso__pnumber(c, to, "range to", &p->to))
    return -1;
  if ((e = iso__pget(n, "scale"))) {
    const char *s;
    if (iso__pstring(c, e, "range scale", &s))
      return -1;
    if (strcmp(s, "log") == 0)
      p->log = 1;
    else if (strcmp(s, "linear") != 0)
      return iso__pfail(c, e, "range scale must be linear or log, got '%.40s'", s);
  }
  if (p->log) {
    if (!(p->from > 0))
      return iso__pfail(c, from, "a log range needs from > 0, got %g", p->from);
    if (!(p->to > 0))
      return iso__pfail(c, to, "a log range needs to > 0, got %g", p->to);
  }
  if (p->from == p->to)
    return iso__pfail(c, to, "range from and to are both %g: use values for one value",
                      p->from);
  if ((e = iso__pget(n, "count"))) {
    double v;
    if (iso__pnumber(c, e, "range count", &v))
      return -1;
    if (v != floor(v) || v < 2 || v > MAX_GRID_CASES)
      return iso__pfail(c, e,
                        "range count must be an integer >= 2 (from and to are both points), "
                        "got %g",
                        v);
    p->count = (size_t)v;
  } else if (plan == ISO_PLAN_GRID) {
    return iso__pfail(c, n, "a grid range needs count (the number of points, >= 2)");
  }
  p->levels = p->count;
  return 0;
}

static int read_tolerance(iso_pctx *c, const ynode *n, iso_sweep_plan plan, param *p)
{
  static const char *const keys[] = {"relative", "distribution", NULL};
  if (plan == ISO_PLAN_GRID)
    return iso__pfail(c, n,
                      "a tolerance needs plan latin_hypercube or monte_carlo; a grid takes "
                      "values or range parameters");
  if (iso__pexpect_map(c, n, "tolerance") || iso__pcheck_keys(c, n, "tolerance", keys))
    return -1;
  const ynode *e;
  if (!(e = iso__prequire(c, n, "tolerance", "relative")) ||
      iso__pnumber(c, e, "tolerance relative", &p->relative))
    return -1;
  if (!(p->relative > 0 && p->relative < 1))
    return iso__pfail(c, e, "tolerance relative must be in (0, 1), got %g", p->relative);
  if ((e = iso__pget(n, "distribution"))) {
    const char *s;
    if (iso__pstring(c, e, "tolerance distribution", &s))
      return -1;
    if (strcmp(s, "uniform") == 0)
      p->uniform = 1;
    else if (strcmp(s, "normal") != 0)
      return iso__pfail(c, e, "tolerance distribution must be normal or uniform, got '%.40s'",
                        s);
  }
  return 0;
}

/* Field ownership by design variables: [n_iso * ISO_FIELD_COUNT], variable + 1. */
static size_t *driven_map(const iso_design *d, size_t n_iso)
{
  size_t *own = calloc(n_iso * ISO_FIELD_COUNT + 1, sizeof *own);
  if (!own || !d)
    return own;
  for (size_t v = 0; v < d->n_var; v++)
    for (size_t l = 0; l < d->var[v].n_links; l++) {
      const iso_link *k = &d->var[v].links[l];
      own[k->isolator * ISO_FIELD_COUNT + (size_t)k->field] = v + 1;
    }
  return own;
}

static int read_parameter(iso_pctx *c, const ynode *n, size_t pi, iso_sweep *s,
                          const size_t *driven)
{
  static const char *const keys[] = {"field", "values", "range", "tolerance", NULL};
  char what[48];
  snprintf(what, sizeof what, "parameter %zu", pi + 1);
  if (iso__pexpect_map(c, n, what) || iso__pcheck_keys(c, n, what, keys))
    return -1;
  param *p = &s->p[pi];
  const ynode *f, *values = iso__pget(n, "values"), *range = iso__pget(n, "range"),
                  *tol = iso__pget(n, "tolerance");
  const char *path;
  if (!(f = iso__prequire(c, n, what, "field")) || iso__pstring(c, f, "field", &path))
    return -1;
  if ((values != NULL) + (range != NULL) + (tol != NULL) != 1)
    return iso__pfail(c, n, "a parameter takes exactly one of values, range or tolerance");
  if (!(p->label = iso__strdup(path)))
    return iso__poom(c, f, "out of memory");
  if (iso__sweep_read_path(c, f, path, s->base, p))
    return -1;
  if (values) {
    p->kind = P_VALUES;
    if (read_values(c, values, p))
      return -1;
  } else if (range) {
    p->kind = P_RANGE;
    if (read_range(c, range, s->plan, p))
      return -1;
  } else {
    p->kind = P_TOLERANCE;
    if (read_tolerance(c, tol, s->plan, p))
      return -1;
  }
  const iso_model *m = iso_problem_model(s->base);
  const iso_design *d = iso_problem_design(s->base);
  for (size_t k = 0; k < p->n_target; k++) {
    const target *t = &p->t[k];
    if (t->kind == T_ISO && s->action == ISO_SWEEP_OPTIMIZE) {
      size_t v = driven[t->index * ISO_FIELD_COUNT + (size_t)t->sub];
      if (v)
        return iso__pfail(c, f,
                          "%s.%s is driven by design variable '%s': with action optimize the "
                          "optimizer sets it (sweep design.%s.lo or design.%s.hi instead)",
                          m->iso[t->index].name, iso_field_name((iso_field)t->sub),
                          d->var[v - 1].name, d->var[v - 1].name, d->var[v - 1].name);
    }
    if (t->kind == T_DAMPING && p->kind == P_TOLERANCE) {
      double z[6];
      if (iso_model_get_damping(m, z) != ISO_OK)
        return iso__pfail(c, f, "a tolerance on damping.ratio needs a base problem with "
                                "damping");
      for (int j = 1; j < 6; j++)
        if (z[j] != z[0])
          return iso__pfail(c, f, "a tolerance on damping.ratio needs a uniform damping ratio "
                                  "in the base problem (it has ratios)");
    }
    s->has_body |= t->kind == T_MASS || t->kind == T_CG || t->kind == T_INERTIA;
    s->has_damping |= t->kind == T_DAMPING;
    s->has_bounds |= t->kind == T_LO || t->kind == T_HI;
  }
  return 0;
}

/* Merge sort of column indices by (name, index). */
static void sort_columns(char *const *names, size_t *idx, size_t *tmp, size_t n)
{
  for (size_t w = 1; w < n; w *= 2) {
    for (size_t lo = 0; lo < n; lo += 2 * w) {
      size_t mid = lo + w < n ? lo + w : n, hi = lo + 2 * w < n ? lo + 2 * w : n;
      size_t a = lo, b = mid, o = lo;
      while (a < mid && b < hi) {
        int cmp = strcmp(names[idx[a]], names[idx[b]]);
        tmp[o++] = (cmp < 0 || (cmp == 0 && idx[a] < idx[b])) ? idx[a++] : idx[b++];
      }
      while (a < mid)
        tmp[o++] = idx[a++];
      while (b < hi)
        tmp[o++] = idx[b++];
    }
    memcpy(idx, tmp, n * sizeof *idx);
  }
}

/* Column names, and the check that no column is set by two parameters. */
static int make_columns(iso_pctx *c, const ynode *params, iso_sweep *s)
{
  size_t n = 0;
  for (size_t i = 0; i < s->n_param; i++) {
    s->p[i].col = n;
    n += s->p[i].kind == P_TOLERANCE ? s->p[i].n_target : 1;
  }
  s->col = calloc(n, sizeof *s->col);
  size_t *owner = malloc(n * sizeof *owner), *idx = malloc(n * sizeof *idx),
         *tmp = malloc(n * sizeof *tmp);
  int rc = 0;
  if (!s->col || !owner || !idx || !tmp) {
    rc = iso__poom(c, params, "out of memory");
    goto done;
  }
  s->n_col = n;
  for (size_t i = 0; i < s->n_param && !rc; i++) {
    const param *p = &s->p[i];
    size_t k = p->kind == P_TOLERANCE ? p->n_target : 1;
    for (size_t j = 0; j < k && !rc; j++) {
      s->col[p->col + j] = p->kind == P_TOLERANCE ? iso__sweep_target_name(s, &p->t[j]) : iso__strdup(p->label);
      owner[p->col + j] = i;
      if (!s->col[p->col + j])
        rc = iso__poom(c, params, "out of memory");
    }
  }
  if (rc)
    goto done;
  for (size_t j = 0; j < n; j++)
    idx[j] = j;
  sort_columns(s->col, idx, tmp, n);
  /* The earliest column that repeats an earlier one; indices ascend within
   * a name, so the one before it in sorted order is that name's first. */
  size_t dup = n, first = n;
  for (size_t j = 1; j < n; j++)
    if (strcmp(s->col[idx[j]], s->col[idx[j - 1]]) == 0 && (dup == n || idx[j] < dup)) {
      dup = idx[j];
      first = idx[j - 1];
    }
  if (dup < n) {
    const ynode *pn = params->item[owner[dup]];
    const ynode *fn = iso__pget(pn, "field");
    rc = iso__pfail(c, fn ? fn : pn, "column '%.80s' is set by two parameters (%zu and %zu)",
                    s->col[dup], owner[first] + 1, owner[dup] + 1);
  }
done:
  free(owner);
  free(idx);
  free(tmp);
  return rc;
}

static int make_plan(iso_pctx *c, const ynode *root, const ynode *params, iso_sweep *s)
{
  if (s->plan == ISO_PLAN_GRID) {
    double total = 1;
    for (size_t i = s->n_param; i-- > 0;) {
      param *p = &s->p[i];
      p->stride = (size_t)total;
      total *= (double)p->levels;
      if (total > MAX_GRID_CASES)
        return iso__pfail(c, params, "the grid has more than 10^9 cases (the product of every "
                                     "parameter's values or points)");
    }
    s->n_case = (size_t)total;
    return 0;
  }
  s->n_case = s->samples;
  if (s->plan != ISO_PLAN_LATIN_HYPERCUBE)
    return 0;
  size_t n_range = 0;
  for (size_t i = 0; i < s->n_param; i++)
    n_range += s->p[i].kind == P_RANGE;
  if ((double)n_range * (double)s->samples > MAX_LHS_ENTRIES)
    return iso__pfail(c, iso__pget(root, "samples"),
                      "latin_hypercube keeps samples x range parameters strata: %zu x %zu is "
                      "over the 10^8 limit",
                      s->samples, n_range);
  for (size_t i = 0; i < s->n_param; i++) {
    param *p = &s->p[i];
    if (p->kind != P_RANGE)
      continue;
    if (!(p->perm = malloc(s->samples * sizeof *p->perm)))
      return iso__poom(c, params, "out of memory for the latin hypercube strata");
    for (size_t k = 0; k < s->samples; k++)
      p->perm[k] = (uint32_t)k;
    /* Fisher-Yates from the stream (seed, PERM_TAG, parameter index). */
    iso_rng r = iso__rng_stream(s->seed, PERM_TAG, (uint64_t)i);
    for (size_t k = s->samples; k-- > 1;) {
      size_t j = (size_t)(iso__rng_uniform(&r) * (double)(k + 1));
      if (j > k)
        j = k;
      uint32_t t = p->perm[k];
      p->perm[k] = p->perm[j];
      p->perm[j] = t;
    }
  }
  return 0;
}

static int read_outputs(iso_pctx *c, const ynode *n, iso_sweep *s)
{
  static const char *const names[] = {"frequencies_hz", "goals", "objective", "variables", NULL};
  const iso_design *d = iso_problem_design(s->base);
  if (!n) {
    s->outputs = ISO__SWEEP_OUT_FREQUENCIES;
    if (d)
      s->outputs |= ISO__SWEEP_OUT_GOALS | ISO__SWEEP_OUT_OBJECTIVE | ISO__SWEEP_OUT_VARIABLES;
    return 0;
  }
  if (iso__pexpect_seq(c, n, "outputs"))
    return -1;
  if (n->n == 0)
    return iso__pfail(c, n, "outputs must list at least one of frequencies_hz, goals, "
                            "objective, variables");
  for (size_t i = 0; i < n->n; i++) {
    const char *o;
    if (iso__pstring(c, n->item[i], "an output", &o))
      return -1;
    int k;
    for (k = 0; names[k]; k++)
      if (strcmp(o, names[k]) == 0)
        break;
    if (!names[k]) {
      const char *hint = iso__sweep_nearest(o, names);
      if (hint)
        return iso__pfail(c, n->item[i], "unknown output '%.40s'; did you mean '%s'?", o, hint);
      return iso__pfail(c, n->item[i],
                        "unknown output '%.40s'; outputs are frequencies_hz, goals, objective, "
                        "variables",
                        o);
    }
    unsigned bit = 1u << k;
    if (s->outputs & bit)
      return iso__pfail(c, n->item[i], "output '%s' is listed twice", o);
    if (k > 0 && !d)
      return iso__pfail(c, n->item[i], "output '%s' needs a base problem with a design section",
                        o);
    s->outputs |= bit;
  }
  return 0;
}

/* Where the base problem is: relative paths are beside the sweep file. */
static char *resolve_base(const char *sweep_name, const char *base, int as_given)
{
  const char *slash = strrchr(sweep_name, '/');
  size_t dlen = !as_given && base[0] != '/' && slash ? (size_t)(slash - sweep_name) + 1 : 0;
  char *r = malloc(dlen + strlen(base) + 1);
  if (!r)
    return NULL;
  memcpy(r, sweep_name, dlen);
  strcpy(r + dlen, base);
  return r;
}

/* Loads the base problem (its bytes feed the fingerprint).  tol: a
 * tolerance study, whose read errors name the problem file itself. */
static iso_status load_base(iso_pctx *c, const ynode *at, const char *path, int tol,
                            iso_sweep *s, uint64_t *h)
{
  iso_diag bd;
  memset(&bd, 0, sizeof bd);
  snprintf(bd.file, sizeof bd.file, "%s", path);
  char *text;
  size_t len;
  iso_status st = iso__read_file(path, "problem file", &text, &len, &bd);
  if (st) {
    if (tol) {
      *c->diag = bd;
    } else {
      iso__pfail(c, at, "cannot read the base problem '%.400s': %s", path, bd.message);
    }
    return st;
  }
  *h = iso__fnv1a_block(*h, text, len);
  st = iso_problem_load_string(path, text, len, &s->base, c->diag);
  free(text);
  return st;
}

/* Reads a sweep from text.  name: for diagnostics and for resolving a
 * relative base.  tol: a generated tolerance study of the problem file
 * name (the text has no base key: the path, whatever bytes it holds, is
 * not YAML), whose diagnostics all name that file: a read error or an
 * error inside it at its own position, anything else (the generated text
 * has no position the user could look up) at 1:1.  h: the fingerprint so
 * far, which the base problem's bytes complete. */
/* One of a NULL-terminated list of names (what names the key): *k its
 * index, or -1 after "unknown ..." with a did-you-mean or the list. */
static int read_choice(iso_pctx *c, const ynode *n, const char *what,
                       const char *const *names, const char *list, int *k)
{
  const char *str;
  if (iso__pstring(c, n, what, &str))
    return -1;
  for (*k = 0; names[*k]; (*k)++)
    if (strcmp(str, names[*k]) == 0)
      return 0;
  const char *hint = iso__sweep_nearest(str, names);
  if (hint)
    return iso__pfail(c, n, "unknown %s '%.40s'; did you mean '%s'?", what, str, hint);
  return iso__pfail(c, n, "unknown %s '%.40s'; %ss are %s", what, str, what, list);
}

/* action, plan, samples and seed. */
static int read_settings(iso_pctx *c, const ynode *root, iso_sweep *s)
{
  static const char *const actions[] = {"modes", "optimize", "response", NULL};
  static const char *const plans[] = {"grid", "latin_hypercube", "monte_carlo", NULL};
  const ynode *n;
  int k;
  double v;
  s->seed = 1;
  if ((n = iso__pget(root, "action"))) {
    if (read_choice(c, n, "action", actions, "modes, optimize, response", &k))
      return -1;
    s->action = (iso_sweep_action)k;
  }
  if ((n = iso__pget(root, "plan"))) {
    if (read_choice(c, n, "plan", plans, "grid, latin_hypercube, monte_carlo", &k))
      return -1;
    s->plan = (iso_sweep_plan)k;
  }
  if ((n = iso__pget(root, "samples"))) {
    if (s->plan == ISO_PLAN_GRID)
      return iso__pfail(c, n, "samples applies to plans latin_hypercube and monte_carlo; a "
                              "grid has one case per combination of values");
    if (read_count(c, n, "samples", 1, MAX_SAMPLES, &v))
      return -1;
    s->samples = (size_t)v;
  } else if (s->plan != ISO_PLAN_GRID) {
    return iso__pfail(c, root, "plan %s needs samples (the number of cases)",
                      s->plan == ISO_PLAN_MONTE_CARLO ? "monte_carlo" : "latin_hypercube");
  }
  if ((n = iso__pget(root, "seed"))) {
    if (read_count(c, n, "seed", 0, MAX_SEED, &v))
      return -1;
    s->seed = (uint64_t)v;
  }
  return 0;
}

/* A sweep that optimizes searches one objective in each case: a base
 * problem whose design lists two (`isolayout pareto`) is refused at its
 * objective list, in the base problem's file.  ISO_OK or ISO_EPARSE. */
static iso_status check_objectives(iso_pctx *c, const char *base_path, const iso_sweep *s)
{
  const iso_design *d = iso_problem_design(s->base);
  size_t n = d ? iso_design_objective_count(d) : 0;
  if (s->action != ISO_SWEEP_OPTIMIZE || n < 2)
    return ISO_OK;
  snprintf(c->diag->file, sizeof c->diag->file, "%s", base_path);
  iso_problem_objective_position(s->base, 0, &c->diag->line, &c->diag->column);
  snprintf(c->diag->message, sizeof c->diag->message,
           "design.objective lists %zu objectives and a sweep optimizes one in each case: "
           "keep one objective (a mapping) for the sweep, or use `isolayout pareto` for "
           "their trade-off",
           n);
  return ISO_EPARSE;
}

/* The base problem (for a tolerance study, the file name itself), and what
 * the action needs of it.  ISO_OK; ISO_EPARSE or ISO_ENOMEM with the
 * diagnostic; *in_base when the diagnostic is the base problem's own. */
static iso_status read_base(iso_pctx *c, const char *name, const ynode *root, int tol,
                            iso_sweep *s, uint64_t *h, int *in_base)
{
  const ynode *n = NULL;
  const char *str;
  if (tol)
    str = name;
  else if (!(n = iso__prequire(c, root, "the sweep file", "base")) ||
           iso__pstring(c, n, "base", &str))
    return ISO_EPARSE;
  if (!str[0])
    return iso__pfail(c, n, "base must name the base problem file"), ISO_EPARSE;
  char *base_path = resolve_base(name, str, tol);
  if (!base_path)
    return iso__poom(c, tol ? root : n, "out of memory"), ISO_ENOMEM;
  iso_status st = load_base(c, tol ? root : n, base_path, tol, s, h);
  if (st == ISO_OK)
    st = check_objectives(c, base_path, s);
  free(base_path);
  if (st != ISO_OK) {
    *in_base = 1; /* an error inside the base keeps the base's FILE:LINE:COL */
    return st;
  }
  snprintf(c->diag->file, sizeof c->diag->file, "%s", name);
  n = iso__pget(root, "action");
  if (s->action == ISO_SWEEP_OPTIMIZE && !iso_problem_design(s->base))
    return iso__pfail(c, n, "action optimize needs a base problem with a design section"),
           ISO_EPARSE;
  if (s->action == ISO_SWEEP_RESPONSE && iso_problem_environment_count(s->base) == 0)
    return iso__pfail(c, n, "action response needs a base problem with an environments section"),
           ISO_EPARSE;
  return ISO_OK;
}

/* `parameters:`, the columns, the plan and the outputs. */
static iso_status read_parameters(iso_pctx *c, const ynode *root, iso_sweep *s)
{
  const iso_model *m = iso_problem_model(s->base);
  const ynode *params = iso__prequire(c, root, "the sweep file", "parameters");
  if (!params || iso__pexpect_seq(c, params, "parameters"))
    return ISO_EPARSE;
  if (params->n == 0)
    return iso__pfail(c, params, "parameters must list at least one parameter"), ISO_EPARSE;
  size_t *driven = NULL;
  if (!(s->p = calloc(params->n, sizeof *s->p)) ||
      !(driven = driven_map(iso_problem_design(s->base), m->n_iso)))
    return iso__poom(c, params, "out of memory"), ISO_ENOMEM;
  iso_status st = ISO_OK;
  for (size_t i = 0; i < params->n && st == ISO_OK; i++) {
    s->n_param = i + 1;
    if (read_parameter(c, params->item[i], i, s, driven))
      st = ISO_EPARSE;
    s->tolerance |= s->p[i].kind == P_TOLERANCE;
  }
  free(driven);
  if (st == ISO_OK && (make_columns(c, params, s) || make_plan(c, root, params, s) ||
                       read_outputs(c, iso__pget(root, "outputs"), s)))
    st = ISO_EPARSE;
  return st;
}

/* The isolators whose body-axis stiffness a case must recompute: 0, or -1
 * out of memory. */
static int make_refresh(iso_sweep *s)
{
  size_t n_iso = iso_problem_model(s->base)->n_iso;
  unsigned char *mark = calloc(n_iso + 1, 1);
  if (!mark)
    return -1;
  size_t count = 0;
  for (size_t i = 0; i < s->n_param; i++)
    for (size_t k = 0; k < s->p[i].n_target; k++) {
      const target *t = &s->p[i].t[k];
      if (t->kind == T_ISO && t->sub >= ISO_FIELD_KX && !mark[t->index]) {
        mark[t->index] = 1;
        count++;
      }
    }
  s->refresh = malloc((count + 1) * sizeof *s->refresh);
  if (s->refresh)
    for (size_t i = 0; i < n_iso; i++)
      if (mark[i])
        s->refresh[s->n_refresh++] = i;
  free(mark);
  return s->refresh ? 0 : -1;
}

static iso_status load_text(const char *name, const char *text, size_t len, int tol,
                            uint64_t h, iso_sweep **out, iso_diag *diag)
{
  *out = NULL;
  snprintf(diag->file, sizeof diag->file, "%s", name);
  iso_status st = iso__check_text(text, len, diag);
  if (st)
    return st;
  ytree *tree = NULL;
  st = iso__ytree_parse(text, len, &tree, diag);
  if (st != ISO_OK) {
    iso__diag_sanitize(diag);
    return st;
  }
  static const char *const keys[] = {"base",       "action",  "plan", "samples", "seed",
                                     "parameters", "outputs", NULL};
  iso_pctx c = {diag, 0, NULL};
  const ynode *root = iso__ytree_root(tree);
  int in_base = 0; /* the diagnostic is the base problem's own */
  iso_sweep *s = calloc(1, sizeof *s);
  if (!s) {
    iso__poom(&c, root, "out of memory");
    st = ISO_ENOMEM;
  } else if (iso__pexpect_map(&c, root, "the sweep file") ||
             iso__pcheck_keys(&c, root, "the sweep file", keys) ||
             read_settings(&c, root, s)) {
    st = ISO_EPARSE;
  } else if ((st = read_base(&c, name, root, tol, s, &h, &in_base)) == ISO_OK &&
             (st = read_parameters(&c, root, s)) == ISO_OK && make_refresh(s) != 0) {
    iso__poom(&c, iso__pget(root, "parameters"), "out of memory");
    st = ISO_ENOMEM;
  }
  if (st == ISO_EPARSE && c.oom)
    st = ISO_ENOMEM;
  if (st == ISO_OK) {
    s->fingerprint = h;
  } else {
    if (tol && !in_base) {
      snprintf(diag->file, sizeof diag->file, "%s", name);
      diag->line = diag->column = 1;
    }
    iso__diag_sanitize(diag);
    iso_sweep_free(s);
    s = NULL;
  }
  iso__ytree_free(tree);
  *out = s;
  return st;
}

iso_status iso_sweep_load(const char *path, iso_sweep **out, iso_diag *diag)
{
  *out = NULL;
  snprintf(diag->file, sizeof diag->file, "%s", path);
  char *text;
  size_t len;
  iso_status st = iso__read_file(path, "sweep file", &text, &len, diag);
  if (st)
    return st;
  /* The fingerprint: the sweep file's bytes, then the base problem's. */
  st = load_text(path, text, len, 0, iso__fnv1a_block(ISO__FNV_OFFSET, text, len), out, diag);
  free(text);
  return st;
}

iso_status iso_sweep_tolerance(const char *problem_path, double relative, int uniform,
                               size_t samples, unsigned long seed, iso_sweep **out,
                               iso_diag *diag)
{
  *out = NULL;
  /* An argument out of range has no position in the file: 1:1, as for
   * the other errors about the whole file. */
  snprintf(diag->file, sizeof diag->file, "%s", problem_path ? problem_path : "");
  diag->line = diag->column = 1;
  if (!problem_path || !problem_path[0]) {
    snprintf(diag->message, sizeof diag->message, "no problem file given");
    return ISO_EINVAL;
  }
  if (!(relative > 0 && relative < 1)) {
    snprintf(diag->message, sizeof diag->message,
             "the relative tolerance must be in (0, 1), got %g", relative);
    return ISO_EINVAL;
  }
  if (samples < 1 || (double)samples > MAX_SAMPLES) {
    snprintf(diag->message, sizeof diag->message,
             "samples must be in [1, 10^8], got %zu", samples);
    return ISO_EINVAL;
  }
  if ((double)seed > MAX_SEED) {
    snprintf(diag->message, sizeof diag->message, "seed must be in [0, 2^53], got %lu", seed);
    return ISO_EINVAL;
  }
  /* The sweep file this study is, in memory, but for its base: the path
   * goes to load_text() as it is (a path is bytes, not YAML text). */
  char settings[256];
  int sl = snprintf(settings, sizeof settings,
                    "action: modes\nplan: monte_carlo\nsamples: %zu\nseed: %lu\n"
                    "parameters:\n  - {field: \"*.k*\", tolerance: {relative: %.17g, "
                    "distribution: %s}}\n",
                    samples, seed, relative, uniform ? "uniform" : "normal");
  /* The fingerprint: the settings (not the path: the same study run from
   * another directory is the same study), then the problem's bytes. */
  uint64_t h = iso__fnv1a_block(ISO__FNV_OFFSET, "isolayout tolerance study\n", 26);
  h = iso__fnv1a_block(h, settings, (size_t)sl);
  return load_text(problem_path, settings, (size_t)sl, 1, h, out, diag);
}

