/*
 * design_settings_read.c - the optimizer settings and the robust
 * tolerances of a design section, each value checked against its range
 * with a positioned diagnostic:
 *
 *   optimizer: {algorithm, local_algorithm, max_evaluations, max_seconds, seed,
 *               margin, max_combinations}       (docs/optimizer.md "Settings")
 *   robust: {stiffness, mass, cg, distribution, samples, seed, min_yield,
 *            smoothing, verify_samples}         (docs/optimizer.md "Robust layouts")
 *
 * Algorithm names are checked by NLopt's own table
 * (nlopt_algorithm_from_string).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <nlopt.h>

#include "design_read_int.h"

/* ---- optimizer ----------------------------------------------------------- */

static int read_name(iso_pctx *c, const ynode *e, char *dst, size_t size, const char *what)
{
  const char *s;
  if (iso__pstring(c, e, what, &s))
    return -1;
  if (strlen(s) >= size)
    return iso__pfail(c, e, "%s is too long", what);
  strcpy(dst, s);
  return 0;
}

/* An NLopt algorithm name, by NLopt's own table. */
static int algorithm_unknown(const char *name)
{
  return (int)nlopt_algorithm_from_string(name) < 0;
}

int iso__optimizer_read(iso_pctx *c, const ynode *n, iso_optimizer_settings *o)
{
  static const char *const keys[] = {"algorithm", "local_algorithm", "max_evaluations",
                                     "max_seconds", "seed", "margin", "max_combinations",
                                     NULL};
  if (iso__pexpect_map(c, n, "design.optimizer") ||
      iso__pcheck_keys(c, n, "design.optimizer", keys))
    return -1;
  const ynode *e;
  double v;
  if ((e = iso__pget(n, "algorithm"))) {
    if (read_name(c, e, o->algorithm, sizeof o->algorithm, "algorithm"))
      return -1;
    if (strcmp(o->algorithm, "auto") != 0 && algorithm_unknown(o->algorithm))
      return iso__pfail(c, e, "unknown algorithm '%s': use auto or an NLopt name such as "
                              "LN_BOBYQA, LD_MMA, GN_ISRES, G_MLSL_LDS, AUGLAG",
                        o->algorithm);
  }
  if ((e = iso__pget(n, "local_algorithm"))) {
    if (read_name(c, e, o->local_algorithm, sizeof o->local_algorithm, "local_algorithm"))
      return -1;
    if (algorithm_unknown(o->local_algorithm))
      return iso__pfail(c, e, "unknown local_algorithm '%s'", o->local_algorithm);
  }
  if ((e = iso__pget(n, "max_evaluations"))) {
    if (iso__pnumber(c, e, "max_evaluations", &v))
      return -1;
    if (v != floor(v) || v < 1 || v > 1e12)
      return iso__pfail(c, e, "max_evaluations must be an integer in [1, 1e12], got %g", v);
    o->max_evaluations = (size_t)v;
  }
  if ((e = iso__pget(n, "max_seconds"))) {
    if (iso__pnumber(c, e, "max_seconds", &o->max_seconds))
      return -1;
    if (o->max_seconds < 0)
      return iso__pfail(c, e, "max_seconds must be >= 0, got %g", o->max_seconds);
  }
  if ((e = iso__pget(n, "seed"))) {
    if (iso__pnumber(c, e, "seed", &v))
      return -1;
    if (v != floor(v) || v < 0 || v > 4294967295.0)
      return iso__pfail(c, e, "seed must be an integer in [0, 2^32), got %g", v);
    o->seed = (unsigned long)v;
  }
  if ((e = iso__pget(n, "max_combinations"))) {
    if (iso__pnumber(c, e, "max_combinations", &v))
      return -1;
    if (v != floor(v) || v < 1 || v > 1e9)
      return iso__pfail(c, e, "max_combinations must be an integer in [1, 1e9], got %g", v);
    o->max_combinations = (size_t)v;
  }
  if ((e = iso__pget(n, "margin"))) {
    if (iso__pnumber(c, e, "margin", &o->margin))
      return -1;
    if (!(o->margin >= 0 && o->margin <= 0.1))
      return iso__pfail(c, e, "margin must be in [0, 0.1], got %g", o->margin);
  }
  return 0;
}

/* ---- robust ---------------------------------------------------------------- */

/* A number in [lo, hi) (hi_open) or [lo, hi]. */
static int number_in(iso_pctx *c, const ynode *e, const char *what, double lo, double hi,
                     int hi_open, double *v)
{
  if (iso__pnumber(c, e, what, v))
    return -1;
  if (!(*v >= lo && (hi_open ? *v < hi : *v <= hi)))
    return iso__pfail(c, e, "%s must be in [%g, %g%c, got %g", what, lo, hi,
                      hi_open ? ')' : ']', *v);
  return 0;
}

/* An integer in [lo, hi] (range: how the message writes it). */
static int integer_in(iso_pctx *c, const ynode *e, const char *what, double lo, double hi,
                      const char *range, double *v)
{
  if (iso__pnumber(c, e, what, v))
    return -1;
  if (*v != floor(*v) || *v < lo || *v > hi)
    return iso__pfail(c, e, "%s must be an integer in %s, got %g", what, range, *v);
  return 0;
}

/* `robust: {stiffness, mass, cg, distribution, samples, seed, min_yield,
 * smoothing, verify_samples}` (docs/optimizer.md "Robust layouts"). */
int iso__robust_read(iso_pctx *c, const ynode *n, iso_robust_spec *r)
{
  static const char *const keys[] = {"stiffness", "mass",      "cg",        "distribution",
                                     "samples",   "seed",      "min_yield", "smoothing",
                                     "verify_samples", NULL};
  if (iso__pexpect_map(c, n, "design.robust") || iso__pcheck_keys(c, n, "design.robust", keys))
    return -1;
  *r = (iso_robust_spec){1, 0, 0, 0, 0, 64, 1, 0, 0.002, 10000};
  const ynode *e;
  double v;
  if ((e = iso__pget(n, "stiffness")) &&
      number_in(c, e, "robust stiffness (relative)", 0, 1, 1, &r->stiffness))
    return -1;
  if ((e = iso__pget(n, "mass")) && number_in(c, e, "robust mass (relative)", 0, 1, 1, &r->mass))
    return -1;
  if ((e = iso__pget(n, "cg"))) {
    if (iso__pnumber(c, e, "robust cg", &r->cg))
      return -1;
    if (!(r->cg >= 0 && isfinite(r->cg)))
      return iso__pfail(c, e, "robust cg (absolute, length units) must be finite and >= 0, "
                              "got %g", r->cg);
  }
  if ((e = iso__pget(n, "distribution"))) {
    const char *s;
    if (iso__pstring(c, e, "distribution", &s))
      return -1;
    if (strcmp(s, "normal") && strcmp(s, "uniform"))
      return iso__pfail(c, e, "robust distribution must be normal or uniform, got '%.40s'", s);
    r->uniform = !strcmp(s, "uniform");
  }
  if ((e = iso__pget(n, "samples"))) {
    if (integer_in(c, e, "robust samples", 1, 1e6, "[1, 10^6]", &v))
      return -1;
    r->samples = (size_t)v;
  }
  if ((e = iso__pget(n, "seed"))) {
    if (integer_in(c, e, "robust seed", 0, 4294967295.0, "[0, 2^32)", &v))
      return -1;
    r->seed = (unsigned long)v;
  }
  if ((e = iso__pget(n, "min_yield")) && number_in(c, e, "min_yield", 0, 1, 1, &r->min_yield))
    return -1;
  if ((e = iso__pget(n, "smoothing"))) {
    if (iso__pnumber(c, e, "smoothing", &r->smoothing))
      return -1;
    if (!(r->smoothing > 0 && r->smoothing <= 1))
      return iso__pfail(c, e, "smoothing must be in (0, 1], got %g", r->smoothing);
  }
  if ((e = iso__pget(n, "verify_samples"))) {
    if (integer_in(c, e, "verify_samples", 10000, 1e8, "[10000, 10^8]", &v))
      return -1;
    r->verify_samples = (size_t)v;
  }
  if (r->stiffness == 0 && r->mass == 0 && r->cg == 0)
    return iso__pfail(c, n, "design.robust needs a tolerance above 0 (stiffness, mass or cg)");
  return 0;
}
