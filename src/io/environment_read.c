/*
 * environment_read.c - the `environments:` section of a problem file
 * (format in docs/environments.md): the keys of each kind and their
 * numbers.  A time history's CSV loader and the checks of its samples are
 * in env_csv.c.  The writer that reads back to the same values is in
 * problem_write.c, with the rest of the problem-file writer.
 *
 *   environments:
 *     - {name: random_y, kind: psd, axis: y, psd: [[20, 0.01], [2000, 0.007]]}
 *     - {name: shock_y, kind: half_sine, axis: y, peak_g: 20, duration_ms: 11}
 *     - {name: recorded_z, kind: time_history, axis: z, file: shock_z.csv}
 *     - {name: sine_x, kind: sine, axis: x, amplitude_g: 2, frequency_hz: [10, 2000]}
 *     - {name: landing, kind: static, g: [0, -3, 1.5]}
 *
 * Like the rest of the loader, the first error stops the read with a
 * positioned diagnostic and everything built so far is freed.
 *
 * Besides each number's own range, the reader refuses the products the
 * analyses form from the input alone when they overflow a double: a
 * static load times the body's mass, an acceleration times G, a PSD's
 * mean square, (2 pi f)^2 of a frequency, a time step or a record's span.
 * What depends on the layout too (the samples a transient needs at a
 * 100th of the shortest period) is checked on the file's layout by the
 * problem loader (problem.c), and on every other layout by the analysis.
 */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "env_read_int.h"

#define PI 3.14159265358979323846

/* (2 pi f)^2, which every frequency response forms, is a double. */
static int frequency_usable(double f)
{
  double w = 2 * PI * f;
  return w * w <= DBL_MAX;
}

/* ---- freeing ------------------------------------------------------------- */

static void env_clear(iso_environment *e)
{
  free((void *)e->name);
  free((void *)e->f_hz);
  free((void *)e->value);
  free((void *)e->t_s);
}

void iso__env_free(iso_env_set *s)
{
  if (!s)
    return;
  for (size_t i = 0; i < s->n; i++)
    env_clear(&s->env[i]);
  free(s->env);
  free(s);
}

/* ---- keys ---------------------------------------------------------------- */

/* Every key any kind takes (for the "did you mean" check), and which kinds
 * take each one. */
static const char *const all_keys[] = {"name",   "kind",        "axis",       "psd",
                                       "peak_g", "duration_ms", "duration_s", "file",
                                       "samples", "amplitude_g", "frequency_hz", "sweep",
                                       "g",      "force",       "moment",     "at",
                                       NULL};
#define K(kind) (1u << (kind))
#define K_ALL (K(ISO_ENV_PSD) | K(ISO_ENV_HALF_SINE) | K(ISO_ENV_TIME_HISTORY) | K(ISO_ENV_SINE) | K(ISO_ENV_STATIC))
#define K_MOVING (K_ALL & ~K(ISO_ENV_STATIC))
#define K_LOAD (K(ISO_ENV_STATIC) | K(ISO_ENV_SINE) | K(ISO_ENV_PSD))
static const unsigned key_kinds[] = {K_ALL,
                                     K_ALL,
                                     K_MOVING,
                                     K(ISO_ENV_PSD),
                                     K(ISO_ENV_HALF_SINE),
                                     K(ISO_ENV_HALF_SINE),
                                     K(ISO_ENV_HALF_SINE),
                                     K(ISO_ENV_TIME_HISTORY),
                                     K(ISO_ENV_TIME_HISTORY),
                                     K(ISO_ENV_SINE),
                                     K(ISO_ENV_SINE),
                                     K(ISO_ENV_SINE),
                                     K(ISO_ENV_STATIC),
                                     K_LOAD,
                                     K_LOAD,
                                     K_LOAD};
static const char *const kind_keys[ISO_ENV_KIND_COUNT] = {
    "name, kind, axis (or force, moment, at), psd",
    "name, kind, axis, peak_g, duration_ms (or duration_s)",
    "name, kind, axis, file (or samples)",
    "name, kind, axis and amplitude_g (or force, moment, at), frequency_hz, sweep",
    "name, kind, g, force, moment, at"};

/* Keys valid for some kind but not for this one. */
static int check_kind_keys(iso_pctx *c, const ynode *map, const char *what, iso_env_kind kind)
{
  for (size_t i = 0; i < map->n; i++) {
    const ynode *k = map->item[2 * i];
    for (size_t j = 0; all_keys[j]; j++) {
      if (strcmp(k->text, all_keys[j]) != 0 || (key_kinds[j] & K(kind)))
        continue;
      if (kind == ISO_ENV_STATIC && j == 2)
        return iso__pfail(c, k,
                          "%s is static and takes no axis: its load factors g: [x, y, z] "
                          "give the direction",
                          what);
      return iso__pfail(c, k, "key '%s' does not apply to %s, a %s environment (its keys: %s)",
                        k->text, what, iso_env_kind_name(kind), kind_keys[kind]);
    }
  }
  return 0;
}

/* The key node of key in map (for errors about a key that must not be
 * there). */
static const ynode *key_node(const ynode *map, const char *key)
{
  for (size_t i = 0; i < map->n; i++)
    if (strcmp(map->item[2 * i]->text, key) == 0)
      return map->item[2 * i];
  return map;
}

/* ---- numbers ------------------------------------------------------------- */

static int dup_array(iso_pctx *c, const ynode *at, size_t n, double **out)
{
  *out = malloc((n ? n : 1) * sizeof **out);
  if (!*out)
    return iso__poom(c, at, "out of memory");
  return 0;
}

/* How a list of [x, y] pairs is named in messages. */
typedef struct pair_names {
  const char *key;    /* "psd" */
  const char *owner;  /* "a psd" (needs at least 2 ...) */
  const char *pair;   /* "point" */
  const char *label;  /* "a psd point" (must be a list of 2 numbers) */
  const char *x, *y;  /* "frequency", "value" */
  const char *after;  /* "above" */
  int positive_x, positive_y;
} pair_names;

/* A list of [x, y] pairs, at least 2; x strictly ascending; x > 0 and
 * y > 0 when asked.  Arrays are stored in *xs, *ys as soon as they exist
 * (the caller's environment owns them). */
static int read_pairs(iso_pctx *c, const ynode *v, const pair_names *pn, size_t *n,
                      const double **xs, const double **ys)
{
  if (v->kind != YN_SEQ)
    return iso__pfail(c, v, "%s must be a list of [%s, %s] %ss", pn->key, pn->x, pn->y,
                      pn->pair);
  if (v->n < 2)
    return iso__pfail(c, v, "%s: %s needs at least 2 %ss, got %zu", pn->key, pn->owner,
                      pn->pair, v->n);
  if (v->n > ENV_MAX_SAMPLES)
    return iso__pfail(c, v, "%s: more than %zu %ss", pn->key, ENV_MAX_SAMPLES, pn->pair);
  double *x, *y;
  if (dup_array(c, v, v->n, &x))
    return -1;
  *xs = x;
  if (dup_array(c, v, v->n, &y))
    return -1;
  *ys = y;
  for (size_t i = 0; i < v->n; i++) {
    const ynode *it = v->item[i];
    double p[2];
    if (iso__pvector(c, it, pn->label, 2, p))
      return -1;
    if (pn->positive_x && !(p[0] > 0))
      return iso__pfail(c, it->item[0], "%s: %s must be > 0, got %s", pn->key, pn->x,
                        it->item[0]->text);
    if (i > 0 && !(p[0] > x[i - 1]))
      return iso__pfail(c, it->item[0], "%s: %s %s is not %s the previous %s", pn->key, pn->x,
                        it->item[0]->text, pn->after, v->item[i - 1]->item[0]->text);
    if (pn->positive_y && !(p[1] > 0))
      return iso__pfail(c, it->item[1], "%s: %s must be > 0, got %s", pn->key, pn->y,
                        it->item[1]->text);
    x[i] = p[0];
    y[i] = p[1];
  }
  *n = v->n;
  return 0;
}

/* ---- one environment ----------------------------------------------------- */

static int read_axis(iso_pctx *c, const ynode *v, int *axis)
{
  const char *s;
  if (iso__pstring(c, v, "axis", &s))
    return -1;
  if (strlen(s) == 1 && s[0] >= 'x' && s[0] <= 'z') {
    *axis = s[0] - 'x';
    return 0;
  }
  return iso__pfail(c, v, "axis must be x, y or z, got '%.40s'", s);
}

static int read_psd(iso_pctx *c, const ynode *map, const char *what, iso_environment *e)
{
  const ynode *v = iso__prequire(c, map, what, "psd");
  if (!v)
    return -1;
  static const pair_names pn = {"psd",       "a psd", "point", "a psd point",
                                "frequency", "value", "above", 1, 1};
  if (read_pairs(c, v, &pn, &e->n, &e->f_hz, &e->value))
    return -1;
  /* The analysis forms (2 pi f)^2, S f at the nodes and the mean square,
   * the integral of S df.  On a segment S = S_a (f/f_a)^alpha, so with
   * L = ln(f_b/f_a), beta = alpha + 1 and P the larger of S f at its ends
   * the integral is P (1 - e^(-|beta| L)) / |beta| (P L for beta = 0):
   * formed so, it overflows only when the integral does. */
  double bound = 0;
  for (size_t i = 0; i < e->n; i++) {
    const ynode *it = v->item[i];
    if (!frequency_usable(e->f_hz[i]))
      return iso__pfail(c, it->item[0],
                        "psd: frequency %s Hz is too high to compute with ((2 pi f)^2 "
                        "overflows)",
                        it->item[0]->text);
    if (!isfinite(e->f_hz[i] * e->value[i]))
      return iso__pfail(c, it->item[1],
                        "psd: value %s G^2/Hz at %s Hz is too large to compute with (S f "
                        "overflows)",
                        it->item[1]->text, it->item[0]->text);
    if (i > 0) {
      double L = log(e->f_hz[i]) - log(e->f_hz[i - 1]);
      double P = fmax(e->value[i - 1] * e->f_hz[i - 1], e->value[i] * e->f_hz[i]);
      double beta = L > 0 ? fabs((log(e->value[i]) - log(e->value[i - 1])) / L + 1.0) : 0.0;
      bound += beta * L > 1e-8 ? P * -expm1(-beta * L) / beta : P * L;
    }
  }
  if (!isfinite(bound))
    return iso__pfail(c, v,
                      "psd: the mean square of this PSD (its integral over the band, in "
                      "G^2) overflows");
  return 0;
}

static int read_half_sine(iso_pctx *c, const ynode *map, const char *what, const iso_model *m,
                          iso_environment *e)
{
  const ynode *v = iso__prequire(c, map, what, "peak_g");
  if (!v || iso__pnumber(c, v, "peak_g", &e->peak_g))
    return -1;
  if (e->peak_g == 0)
    return iso__pfail(c, v, "peak_g must not be 0 (it may be negative)");
  if (!isfinite(e->peak_g * iso_model_g(m)))
    return iso__pfail(c, v, "peak_g %s G overflows when multiplied by G (%g %s/s^2)", v->text,
                      iso_model_g(m), iso_units_length(iso_model_units(m)));
  const ynode *ms = iso__pget(map, "duration_ms"), *s = iso__pget(map, "duration_s");
  if (ms && s)
    return iso__pfail(c, map, "%s takes exactly one of duration_ms or duration_s", what);
  if (!s && !(ms = iso__prequire(c, map, what, "duration_ms")))
    return -1;
  v = ms ? ms : s;
  double d;
  if (iso__pnumber(c, v, ms ? "duration_ms" : "duration_s", &d))
    return -1;
  if (!(d > 0))
    return iso__pfail(c, v, "%s must be > 0, got %s", ms ? "duration_ms" : "duration_s",
                      v->text);
  e->duration_s = ms ? d / 1000.0 : d;
  if (!(e->duration_s > 0))
    return iso__pfail(c, v, "duration_ms %s is too small", v->text);
  /* The pulse is sampled at (at least) 200 steps. */
  if (!(e->duration_s / 200 >= DBL_MIN))
    return iso__pfail(c, v, "%s %s is too small to sample (a 200th of it underflows)",
                      ms ? "duration_ms" : "duration_s", v->text);
  return 0;
}

/* base_dir joined with a relative path; an absolute path as it is. */
static char *join_path(const char *base_dir, const char *file)
{
  size_t lb = file[0] == '/' ? 0 : strlen(base_dir), lf = strlen(file);
  int slash = lb > 0 && base_dir[lb - 1] != '/';
  char *p = malloc(lb + (size_t)slash + lf + 1);
  if (!p)
    return NULL;
  memcpy(p, base_dir, lb);
  if (slash)
    p[lb] = '/';
  memcpy(p + lb + (size_t)slash, file, lf + 1);
  return p;
}

static int read_time_history(iso_pctx *c, const ynode *map, const char *what,
                             const char *base_dir, const iso_model *m, iso_environment *e)
{
  const double g_len = iso_model_g(m);
  const ynode *file = iso__pget(map, "file"), *samples = iso__pget(map, "samples");
  if (file && samples)
    return iso__pfail(c, map, "%s takes exactly one of file (a CSV) or samples", what);
  if (!file && !samples)
    return iso__pfail(c, map,
                      "%s needs file: (a CSV of time, acceleration) or samples: [[t, a], ...]",
                      what);
  static const pair_names pn = {"samples", "a time history", "sample", "a sample",
                                "time",    "acceleration",   "after",  0, 0};
  if (samples) {
    if (read_pairs(c, samples, &pn, &e->n, &e->t_s, &e->value))
      return -1;
    for (size_t i = 0; i < e->n; i++) {
      const ynode *it = samples->item[i];
      int bad = iso__env_sample_usable(g_len, e->t_s[0], i ? e->t_s[i - 1] : 0, e->t_s[i],
                                       e->value[i], i);
      if (bad == 1)
        return iso__pfail(c, it->item[1],
                          "samples: acceleration %s G overflows when multiplied by G (%g)",
                          it->item[1]->text, g_len);
      if (bad == 2)
        return iso__pfail(c, it->item[0], "samples: the time step from %s to %s s overflows",
                          samples->item[i - 1]->item[0]->text, it->item[0]->text);
      if (bad)
        return iso__pfail(c, it->item[0],
                          "samples: the record's span from its first time, %s s, to %s s "
                          "overflows",
                          samples->item[0]->item[0]->text, it->item[0]->text);
    }
    return 0;
  }
  const char *s;
  if (iso__pstring(c, file, "file", &s))
    return -1;
  if (!s[0])
    return iso__pfail(c, file, "file must not be empty");
  char *path = join_path(base_dir ? base_dir : "", s);
  if (!path)
    return iso__poom(c, file, "out of memory");
  int rc = iso__env_read_csv(c, file, s, path, g_len, e);
  free(path);
  return rc;
}

static int read_sine(iso_pctx *c, const ynode *map, const char *what, const iso_model *m,
                     iso_environment *e)
{
  const ynode *v = iso__pget(map, "amplitude_g");
  if (e->input == ISO_INPUT_LOAD && v)
    return iso__pfail(c, key_node(map, "amplitude_g"),
                      "%s is driven by a load: its force and moment are the amplitude, and "
                      "it takes no amplitude_g",
                      what);
  if (e->input == ISO_INPUT_BASE) {
    v = iso__prequire(c, map, what, "amplitude_g");
    if (!v || iso__pnumber(c, v, "amplitude_g", &e->amplitude_g))
      return -1;
    if (!(e->amplitude_g > 0))
      return iso__pfail(c, v, "amplitude_g must be > 0, got %s", v->text);
    if (!isfinite(e->amplitude_g * iso_model_g(m)))
      return iso__pfail(c, v, "amplitude_g %s G overflows when multiplied by G (%g %s/s^2)",
                        v->text, iso_model_g(m), iso_units_length(iso_model_units(m)));
  }
  if (!(v = iso__prequire(c, map, what, "frequency_hz")))
    return -1;
  size_t n = v->kind == YN_SEQ ? v->n : 1;
  if (v->kind == YN_MAP || n == 0)
    return iso__pfail(c, v,
                      "frequency_hz must be a frequency or a list: [from, to] for a sweep, "
                      "or the frequencies");
  double *f;
  if (dup_array(c, v, n, &f))
    return -1;
  e->f_hz = f;
  for (size_t i = 0; i < n; i++) {
    const ynode *it = v->kind == YN_SEQ ? v->item[i] : v;
    if (iso__pnumber(c, it, "a sine frequency", &f[i]))
      return -1;
    if (!(f[i] > 0))
      return iso__pfail(c, it, "sine frequencies must be > 0, got %s", it->text);
    if (!frequency_usable(f[i]))
      return iso__pfail(c, it,
                        "sine frequency %s Hz is too high to compute with ((2 pi f)^2 "
                        "overflows)",
                        it->text);
    if (i > 0 && !(f[i] > f[i - 1]))
      return iso__pfail(c, it,
                        "sine frequencies must be strictly ascending: %s is not above the "
                        "previous %s",
                        it->text, v->item[i - 1]->text);
  }
  e->n = n;
  e->sweep = n == 2;
  const ynode *sw = iso__pget(map, "sweep");
  if (sw) {
    if (iso__pbool(c, sw, "sweep", &e->sweep))
      return -1;
    if (e->sweep && n != 2)
      return iso__pfail(c, sw, "sweep: true needs exactly 2 frequencies [from, to], got %zu", n);
  }
  return 0;
}

/* force: [Fx, Fy, Fz], moment: [Mx, My, Mz], at: [x, y, z] (static, sine,
 * psd): a load on the body.  Sets e->has_load; the load's products must be
 * doubles (the moment of the force about the CG, as the analyses form it). */
static int read_load(iso_pctx *c, const ynode *map, const char *what, const iso_model *m,
                     iso_environment *e)
{
  const ynode *f = iso__pget(map, "force"), *mo = iso__pget(map, "moment");
  const ynode *at = iso__pget(map, "at");
  if (!f && !mo) {
    if (at)
      return iso__pfail(c, key_node(map, "at"),
                        "%s: 'at' places a load: it needs a force or a moment", what);
    return 0;
  }
  if ((f && iso__pvector(c, f, "force", 3, e->force)) ||
      (mo && iso__pvector(c, mo, "moment", 3, e->moment)) ||
      (at && iso__pvector(c, at, "at", 3, e->at)))
    return -1;
  int nonzero = 0;
  for (int a = 0; a < 3; a++)
    nonzero |= e->force[a] != 0 || e->moment[a] != 0;
  if (!nonzero)
    return iso__pfail(c, f ? f : mo, "%s: the load (force and moment) must not be all zero",
                      what);
  e->has_load = 1;
  e->has_at = at != NULL;
  double W[6];
  iso_load_at_cg(m, e->force, e->moment, at ? e->at : NULL, W);
  for (int a = 3; a < 6; a++)
    if (!isfinite(W[a]))
      return iso__pfail(c, at ? at : mo ? mo : f,
                        "%s: the load's moment about the CG overflows double precision", what);
  return 0;
}

static int read_static(iso_pctx *c, const ynode *map, const char *what, const iso_model *m,
                       iso_environment *e)
{
  if (read_load(c, map, what, m, e))
    return -1;
  const ynode *v = iso__pget(map, "g");
  if (!v && e->has_load)
    return 0; /* a load alone */
  if (!v)
    return iso__pfail(c, map, "%s is missing the required key 'g' (or a load: force, moment)",
                      what);
  if (iso__pvector(c, v, "g", 3, e->load_g))
    return -1;
  if (e->load_g[0] == 0 && e->load_g[1] == 0 && e->load_g[2] == 0 && !e->has_load)
    return iso__pfail(c, v, "g must not be all zero: a static load needs a direction");
  /* The load on the body, m a, as the analysis forms it (mass in consistent
   * units, times the factor, times G). */
  const double mc = iso_model_mass(m) / iso_model_gravity(m), g_len = iso_model_g(m);
  for (int a = 0; a < 3; a++)
    if (!isfinite(mc * e->load_g[a] * g_len))
      return iso__pfail(c, v->item[a],
                        "g: the load m a of %s G along %c on the body's %g %s overflows",
                        v->item[a]->text, "xyz"[a], iso_model_mass(m),
                        iso_units_mass(iso_model_units(m)));
  return 0;
}

static int read_env(iso_pctx *c, const ynode *n, size_t i, const char *base_dir,
                    const iso_model *m, iso_environment *e, const ynode **name_node)
{
  char what[96];
  snprintf(what, sizeof what, "environment %zu", i + 1);
  if (iso__pexpect_map(c, n, what) || iso__pcheck_keys(c, n, what, all_keys))
    return -1;
  e->axis = -1;
  const ynode *v;
  const char *s;
  if (!(v = iso__prequire(c, n, what, "name")) || iso__pstring(c, v, "environment name", &s))
    return -1;
  if (!s[0])
    return iso__pfail(c, v, "environment name must not be empty");
  *name_node = v;
  char *name = malloc(strlen(s) + 1);
  if (!name)
    return iso__poom(c, v, "out of memory");
  strcpy(name, s);
  e->name = name;
  snprintf(what, sizeof what, "environment '%.60s'", s);
  if (!(v = iso__prequire(c, n, what, "kind")) || iso__pstring(c, v, "kind", &s))
    return -1;
  int k;
  for (k = 0; k < ISO_ENV_KIND_COUNT; k++)
    if (strcmp(s, iso_env_kind_name((iso_env_kind)k)) == 0)
      break;
  if (k == ISO_ENV_KIND_COUNT)
    return iso__pfail(c, v,
                      "unknown environment kind '%.40s'; kinds are psd, half_sine, "
                      "time_history, sine, static",
                      s);
  e->kind = (iso_env_kind)k;
  if (check_kind_keys(c, n, what, e->kind))
    return -1;
  if (e->kind == ISO_ENV_SINE || e->kind == ISO_ENV_PSD) {
    if (read_load(c, n, what, m, e))
      return -1;
    e->input = e->has_load ? ISO_INPUT_LOAD : ISO_INPUT_BASE;
    if (e->has_load && (v = iso__pget(n, "axis")))
      return iso__pfail(c, key_node(n, "axis"),
                        "%s is driven by a load (force, moment) and takes no axis", what);
  }
  if (e->kind != ISO_ENV_STATIC && e->input == ISO_INPUT_BASE) {
    if (!(v = iso__prequire(c, n, what, "axis")) || read_axis(c, v, &e->axis))
      return -1;
  }
  switch (e->kind) {
  case ISO_ENV_PSD:
    return read_psd(c, n, what, e);
  case ISO_ENV_HALF_SINE:
    return read_half_sine(c, n, what, m, e);
  case ISO_ENV_TIME_HISTORY:
    return read_time_history(c, n, what, base_dir, m, e);
  case ISO_ENV_SINE:
    return read_sine(c, n, what, m, e);
  case ISO_ENV_STATIC:
  case ISO_ENV_KIND_COUNT:
    break;
  }
  return read_static(c, n, what, m, e);
}

/* ---- the section --------------------------------------------------------- */

int iso__env_read(iso_pctx *c, const ynode *n, const char *base_dir, const iso_model *m,
                  iso_env_set **out, iso_env_pos **pos)
{
  *out = NULL;
  *pos = NULL;
  if (iso__pexpect_seq(c, n, "environments"))
    return -1;
  iso_env_set *s = calloc(1, sizeof *s);
  iso_name_ref *refs = NULL;
  iso_env_pos *at = NULL;
  if (!s)
    return iso__poom(c, n, "out of memory");
  if (n->n) {
    s->env = calloc(n->n, sizeof *s->env);
    refs = malloc(n->n * sizeof *refs);
    at = malloc(n->n * sizeof *at);
    if (!s->env || !refs || !at) {
      iso__poom(c, n, "out of memory reading %zu environments", n->n);
      goto fail;
    }
  }
  for (size_t i = 0; i < n->n; i++) {
    s->n = i + 1;
    const ynode *name_node = NULL;
    if (read_env(c, n->item[i], i, base_dir, m, &s->env[i], &name_node))
      goto fail;
    refs[i] = (iso_name_ref){s->env[i].name, name_node, i};
    at[i] = (iso_env_pos){n->item[i]->line, n->item[i]->col};
  }
  /* Names are unique: sort, then compare neighbours (n log n).  The error
   * goes to the second use of a name that comes first in the file. */
  {
    const iso_name_ref *first = NULL, *dup = iso__find_duplicate(refs, n->n, &first);
    if (dup) {
      iso__pfail(c, dup->node, "duplicate environment name '%s' (first at line %d)", dup->name,
                 first->node->line);
      goto fail;
    }
  }
  free(refs);
  *out = s;
  *pos = at;
  return 0;
fail:
  free(refs);
  free(at);
  iso__env_free(s);
  return -1;
}
