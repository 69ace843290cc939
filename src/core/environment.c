/*
 * environment.c - responses of a solved layout to its environments
 * (see isolayout/environment.h for the output equations and units): the
 * workspace a goal's queries reuse between evaluations, the values of the
 * outputs per kind, the goal queries (iso__env_query) and the whole
 * analysis with its curves (iso_env_analyze).
 *
 * The mathematics of each kind (the PSD's quadrature, a transient's input
 * and series, the static deflection, a sine sweep's grid and peak) is in
 * env_kinds.c (env_kinds_int.h); the outputs and their modal factors are
 * in env_outputs.c (env_out_int.h); loads on the body and the isolators'
 * transmitted forces in loads.c.  Values: psd the RMS, half_sine and
 * time_history the peak of each output's series refined by the parabola
 * through the largest sample and its neighbours, sine the largest
 * amplitude over the sweep or the listed frequencies (a sine's total
 * transmitted force the exact largest |F(t)|), static the deflection.
 *
 * No non-finite number leaves this file as a result.  Every analysis checks
 * its outputs (values, isolator forces and fractions, curves) and returns
 * ISO_ENONFINITE, with the environment's quantity named in the model's
 * message (iso_model_errmsg()), when one of them overflowed; the maxima are
 * taken so that a NaN is seen, not skipped.  The robust forms used for
 * overflowing intermediates (a complex reciprocal by Smith's method, a norm
 * scaled by its largest term, log ratios as differences of logs) run only
 * where the plain form overflows, so finite results keep their bits.
 */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "env_int.h"
#include "env_kinds_int.h"
#include "isolayout/response.h"
#include "model_int.h"

#define PI 3.14159265358979323846

/* ---- values of outputs, with a reusable workspace ------------------------ */

struct iso_env_ws {
  /* The transient below belongs to (q_env, q_stamp): goals on the same
   * environment in one evaluation share one integration. */
  const iso_environment *q_env;
  unsigned long stamp, q_stamp;
  psd_plan plan;
  samples in;
  double *q, *qd; /* [6 n] modal transient */
  size_t qcap;
  double *grid;   /* sine sweep grid */
  double *y;      /* [n] one output's transient series */
  size_t ycap;
  output *out;    /* query outputs */
  double *val;
  size_t ocap;
};

iso_env_ws *iso__env_ws_new(void)
{
  iso_env_ws *ws = calloc(1, sizeof(iso_env_ws));
  if (ws)
    ws->stamp = 1;
  return ws;
}

void iso__env_ws_new_modes(iso_env_ws *ws) { ws->stamp++; }

void iso__env_ws_free(iso_env_ws *ws)
{
  if (!ws)
    return;
  free(ws->plan.f);
  free(ws->plan.wS);
  free(ws->in.t);
  free(ws->in.a);
  free(ws->q);
  free(ws->qd);
  free(ws->grid);
  free(ws->y);
  free(ws->out);
  free(ws->val);
  free(ws);
}

/* ws->y holds at least n samples; -1 when out of memory. */
static int series_buffer(iso_env_ws *ws, size_t n)
{
  if (n <= ws->ycap)
    return 0;
  free(ws->y);
  ws->y = malloc((n ? n : 1) * sizeof *ws->y);
  ws->ycap = ws->y ? n : 0;
  return ws->y ? 0 : -1;
}

#define SINE_GRID_CAP 8192

/* "the CG's peak acceleration in x", "the deflection of isolator I2 along
 * its local y axis", ... for messages about output o under env. */
static void output_name(const iso_model *m, const iso_environment *env, const output *o,
                        char *buf, size_t len)
{
  static const char *const what[ISO_ENV_KIND_COUNT][2] = {
      {"RMS acceleration", "RMS deflection"},
      {"peak acceleration", "peak deflection"},
      {"peak acceleration", "peak deflection"},
      {"acceleration amplitude", "deflection amplitude"},
      {"deflection", "deflection"}};
  int k = env->kind >= 0 && env->kind < ISO_ENV_KIND_COUNT ? (int)env->kind : 0;
  const char *q = what[k][o->kind == OUT_DISP];
  if (o->role == ROLE_CG)
    snprintf(buf, len, "the CG's %s in %s", what[k][env->kind == ISO_ENV_STATIC],
             iso_dof_name(o->comp));
  else if (o->role == ROLE_POINT)
    snprintf(buf, len, "the %s of point %zu along %c", q, o->index + 1, "xyz"[o->comp]);
  else if (o->role == ROLE_FORCE)
    snprintf(buf, len, "the transmitted force of isolator %s along %c",
             o->index < m->n_iso ? m->iso[o->index].name : "?", "xyz"[o->comp]);
  else if (o->role == ROLE_TOTAL)
    snprintf(buf, len, "the total transmitted %s %c", o->comp < 3 ? "force along" : "moment about",
             "xyz"[o->comp % 3]);
  else
    snprintf(buf, len, "the %s of isolator %s along its local %c axis", q,
             o->index < m->n_iso ? m->iso[o->index].name : "?", "xyz"[o->comp]);
}

/* ISO_OK when every value is finite, else ISO_ENONFINITE with the first
 * bad output named in the model's message. */
static iso_status check_values(const iso_model *m, const iso_environment *env, const output *o,
                               size_t n_out, const double *val)
{
  for (size_t i = 0; i < n_out; i++)
    if (!isfinite(val[i])) {
      char name[160];
      output_name(m, env, &o[i], name, sizeof name);
      return iso__model_error(m, ISO_ENONFINITE, "%s is not finite (%s): the response "
                              "overflows double precision",
                              name, isnan(val[i]) ? "NaN" : "infinite");
    }
  return ISO_OK;
}

/* The largest |y[k]| and where it is; a NaN is returned, not skipped. */
static double series_peak(const double *y, size_t n, size_t *at)
{
  double peak = 0;
  *at = 0;
  for (size_t k = 0; k < n; k++) {
    double a = fabs(y[k]);
    if (!(a <= peak)) { /* larger, or NaN */
      if (isnan(a))
        return a;
      peak = a;
      *at = k;
    }
  }
  return peak;
}

/* The stiffness that turns a deflection into a load: the static one for a
 * static environment, k otherwise. */
static double spring_rate(const iso_mount *mt, const iso_environment *env, int l)
{
  if (env->kind != ISO_ENV_STATIC)
    return mt->k[l];
  double ks[3];
  iso__mount_static_k(mt, ks);
  return ks[l];
}

/* sqrt(f0^2 + f1^2 + f2^2) as the analyses write it, with a norm scaled by
 * the largest term when the squares overflow. */
static double force_norm(const double f[3])
{
  double fsq = f[0] * f[0] + f[1] * f[1] + f[2] * f[2];
  if (fsq <= DBL_MAX)
    return sqrt(fsq);
  double big = fmax(fabs(f[0]), fmax(fabs(f[1]), fabs(f[2])));
  if (!(big <= DBL_MAX))
    return big + fabs(f[0]) + fabs(f[1]) + fabs(f[2]); /* inf or NaN: reported */
  double a = f[0] / big, b = f[1] / big, c = f[2] / big;
  return big * sqrt(a * a + b * b + c * c);
}

/* The peak of |y| over the samples, refined between them: the vertex of
 * the parabola through the largest sample and its neighbours (uniform
 * steps around it), so the peak is not cut by the sampling. */
static double refined_peak(const double *y, const double *t, size_t n)
{
  size_t at;
  double peak = series_peak(y, n, &at);
  if (at > 0 && at + 1 < n && isfinite(peak)) {
    double h0 = t[at] - t[at - 1], h1 = t[at + 1] - t[at];
    double curv = y[at - 1] - 2 * y[at] + y[at + 1];
    if (fabs(h0 - h1) <= 1e-9 * h1 && curv != 0) {
      double dy = y[at + 1] - y[at - 1];
      double v = y[at] - dy * dy / (8 * curv);
      if (!isfinite(v)) /* dy^2 overflows: the same vertex, divided first */
        v = y[at] - dy / (8 * curv) * dy;
      if (fabs(v) > peak && fabs(v) < 2 * peak)
        peak = fabs(v);
    }
  }
  return peak;
}

/* Transient environments: the modal time histories (kept in ws while the
 * environment and the modes stay), then each output's refined peak. */
static iso_status transient_values(iso_env_ws *ws, const iso_model *m, const iso_modes *md,
                                   const damp *z, const iso_environment *env, const output *o,
                                   size_t n_out, double *val)
{
  const double g_len = iso_model_g(m);
  iso_status st;
  if (ws->q_env != env || ws->q_stamp != ws->stamp) {
    ws->q_env = NULL;
    ws->in.n = 0;
    if ((st = iso__env_transient_input(m, md, env, g_len, &ws->in)))
      return st;
  }
  size_t n = ws->in.n;
  if (6 * n > ws->qcap) {
    free(ws->q);
    free(ws->qd);
    ws->q = malloc(6 * n * sizeof *ws->q);
    ws->qd = malloc(6 * n * sizeof *ws->qd);
    ws->qcap = ws->q && ws->qd ? 6 * n : 0;
    if (!ws->qcap)
      return ISO_ENOMEM;
  }
  if (ws->q_env != env || ws->q_stamp != ws->stamp) {
    iso__modal_transient(md, z->zeta, iso__env_input_index(env), ws->in.t, ws->in.a, n, ws->q,
                         ws->qd);
    ws->q_env = env;
    ws->q_stamp = ws->stamp;
  }
  if (series_buffer(ws, n))
    return ISO_ENOMEM;
  for (size_t i = 0; i < n_out; i++) {
    iso__env_transient_series(md, z->zeta, &o[i], ws->q, ws->qd, n, ws->y);
    double peak = refined_peak(ws->y, ws->in.t, n);
    /* translational accelerations in G; rotations rad/s^2; displacements */
    val[i] = o[i].kind == OUT_ACC && !o[i].rotation ? peak / g_len : peak;
  }
  return check_values(m, env, o, n_out, val);
}

/* A sine sweep's grid in ws->grid (its length in *ng); ISO_EINVAL with a
 * message for an undamped mode inside the sweep, ISO_ENOMEM. */
static iso_status sine_grid(iso_env_ws *ws, const iso_model *m, const iso_modes *md,
                            const damp *z, const iso_environment *env, size_t *ng)
{
  for (int j = 0; j < 6; j++)
    if (z->grid[j] <= 0 && md->freq_hz[j] >= env->f_hz[0] && md->freq_hz[j] <= env->f_hz[1])
      return iso__model_error(m, ISO_EINVAL,
                              "mode %d (%.6g Hz) is undamped and inside the sweep "
                              "(%g to %g Hz): its response is infinite",
                              j + 1, md->freq_hz[j], env->f_hz[0], env->f_hz[1]);
  if (!ws->grid && !(ws->grid = malloc(SINE_GRID_CAP * sizeof *ws->grid)))
    return ISO_ENOMEM;
  *ng = iso__env_sine_grid(md, z->grid, env->f_hz[0], env->f_hz[1], ws->grid, SINE_GRID_CAP);
  return ISO_OK;
}

/* The largest value of output o (n_o 1), or the largest |F(t)| of the
 * harmonic vector of outputs o[0..2] (n_o 3), over the sweep's grid
 * g[ng] (refined) or the listed frequencies, per unit input. */
static double sine_peak(const iso_modes *md, const damp *z, const iso_environment *env,
                        const output *o, int n_o, const double *g, size_t ng)
{
  const int d = iso__env_input_index(env);
  return env->sweep ? iso__env_sweep_peak(md, z, d, o, n_o, g, ng)
                    : iso__env_sine_top(md, z, d, o, n_o, env->f_hz, env->n);
}

/* Sine environments: the largest amplitude over the sweep or at the
 * listed frequencies. */
static iso_status sine_values(iso_env_ws *ws, const iso_model *m, const iso_modes *md,
                              const damp *z, const iso_environment *env, const output *o,
                              size_t n_out, double *val)
{
  const double g_len = iso_model_g(m);
  double A = env->input == ISO_INPUT_LOAD ? 1.0 : env->amplitude_g; /* the load is in W */
  size_t ng = 0;
  iso_status st = env->sweep ? sine_grid(ws, m, md, z, env, &ng) : ISO_OK;
  if (st)
    return st;
  for (size_t i = 0; i < n_out; i++)
    val[i] = A * sine_peak(md, z, env, &o[i], 1, ws->grid, ng) *
             iso__env_output_scale(&o[i], env, g_len);
  return check_values(m, env, o, n_out, val);
}

/* A sine's exact total transmitted force from the outputs o[0..2] of the
 * total's force components: the largest |F(t)| over the frequencies and
 * each period (the components peak at different frequencies and, out of
 * phase, at different instants: their norm is only a bound). */
static iso_status sine_total_force(iso_env_ws *ws, const iso_model *m, const iso_modes *md,
                                   const damp *z, const iso_environment *env, const output *o,
                                   double *force)
{
  double A = env->input == ISO_INPUT_LOAD ? 1.0 : env->amplitude_g;
  size_t ng = 0;
  iso_status st = env->sweep ? sine_grid(ws, m, md, z, env, &ng) : ISO_OK;
  if (st)
    return st;
  *force = A * sine_peak(md, z, env, o, 3, ws->grid, ng) *
           iso__env_output_scale(&o[0], env, iso_model_g(m));
  if (!isfinite(*force))
    return iso__model_error(m, ISO_ENONFINITE,
                            "the total transmitted force overflows double precision");
  return ISO_OK;
}

/* Physical values of n_out outputs under env (see the header comment for
 * their meaning per kind).  Buffers in ws grow as needed and are kept. */
static iso_status env_values(iso_env_ws *ws, const iso_model *m, const iso_modes *md,
                             const damp *z, const iso_environment *env, const output *o,
                             size_t n_out, double *val)
{
  const double g_len = iso_model_g(m);
  iso_status st;
  switch (env->kind) {
  case ISO_ENV_PSD:
    if ((st = iso__env_psd_mean_squares(m, md, z, env, o, n_out, val, &ws->plan)))
      return st;
    for (size_t i = 0; i < n_out; i++)
      val[i] = sqrt(val[i]) * iso__env_output_scale(&o[i], env, g_len);
    return check_values(m, env, o, n_out, val);
  case ISO_ENV_HALF_SINE:
  case ISO_ENV_TIME_HISTORY:
    return transient_values(ws, m, md, z, env, o, n_out, val);
  case ISO_ENV_SINE:
    return sine_values(ws, m, md, z, env, o, n_out, val);
  case ISO_ENV_STATIC: {
    double u[6] = {0, 0, 0, 0, 0, 0};
    if ((st = iso__env_static_deflection(m, md, env, g_len, u)))
      return st;
    /* Every output is the static value of its displacement P . u: CG DOFs
     * and points as deflections, isolators along their local axes. */
    for (size_t i = 0; i < n_out; i++) {
      double y = 0;
      for (int a = 0; a < 6; a++)
        y += o[i].P[a] * u[a];
      val[i] = y;
    }
    return check_values(m, env, o, n_out, val);
  }
  case ISO_ENV_KIND_COUNT:
    break;
  }
  return iso__model_error(m, ISO_EINVAL, "unknown environment kind");
}

/* Makes room for n outputs in ws. */
static iso_status reserve_outputs(iso_env_ws *ws, size_t n)
{
  if (n <= ws->ocap)
    return ISO_OK;
  free(ws->out);
  free(ws->val);
  ws->out = malloc(n * sizeof *ws->out);
  ws->val = malloc(n * sizeof *ws->val);
  ws->ocap = ws->out && ws->val ? n : 0;
  return ws->ocap ? ISO_OK : ISO_ENOMEM;
}

/* How many outputs a query needs. */
static size_t query_count(const iso_model *m, const iso_env_query *qr)
{
  return qr->what == ISO_EQ_CG            ? 1
         : qr->what == ISO_EQ_POINT       ? 3
         : qr->what == ISO_EQ_TRANSMITTED ? 3 * m->n_iso + 6
                                          : 3 * m->n_iso;
}

/* The outputs of a query into o[query_count()]: the CG DOF, the point's
 * three translations, the transmitted forces, or the isolators'
 * deflections. */
static void query_outputs(const iso_model *m, const iso_modes *md, const damp *z,
                          const iso_environment *env, const iso_env_query *qr, output *o)
{
  if (qr->what == ISO_EQ_TRANSMITTED) {
    iso__env_transmitted_outputs(m, md, z->zeta, env->kind == ISO_ENV_STATIC, o);
  } else if (qr->what == ISO_EQ_CG) {
    iso__env_cg_output(md, qr->dof, &o[0]);
  } else if (qr->what == ISO_EQ_POINT) {
    double r[3] = {qr->at[0] - m->cg[0], qr->at[1] - m->cg[1], qr->at[2] - m->cg[2]};
    for (int l = 0; l < 3; l++) {
      double u[3] = {l == 0, l == 1, l == 2};
      iso__env_along(md, u, r, OUT_ACC, &o[l]);
      o[l].comp = l;
    }
  } else {
    iso__env_isolator_outputs(m, md, o);
  }
}

/* The largest force into the structure over the isolators and axes the
 * query names, from their deflections v[3 n_iso]. */
static iso_status mount_force_max(const iso_model *m, const iso_environment *env,
                                  const iso_env_query *qr, const double *v, double *best)
{
  int freq = env->kind == ISO_ENV_SINE || env->kind == ISO_ENV_PSD;
  for (size_t i = 0; i < m->n_iso; i++) {
    if (qr->iso >= 0 && (size_t)qr->iso != i)
      continue;
    double h = freq ? hypot(1.0, m->iso[i].loss) : 1.0; /* k (1 + i eta) x */
    for (int l = 0; l < 3; l++) {
      if (qr->dof >= 0 && qr->dof != l)
        continue;
      double f = fabs(h * spring_rate(&m->iso[i], env, l) * v[3 * i + (size_t)l]);
      if (!isfinite(f))
        return iso__model_error(m, ISO_ENONFINITE,
                                "the transmitted force of isolator %s is not finite: it "
                                "overflows double precision",
                                m->iso[i].name);
      *best = f > *best ? f : *best;
    }
  }
  return ISO_OK;
}

/* The largest deflection, sway fraction or load fraction over the
 * isolators, from their deflections v[3 n_iso] (psd: 3 sigma). */
static iso_status isolator_max(const iso_model *m, const iso_environment *env,
                               iso_env_quantity what, const double *v, double *best)
{
  double sigma = env->kind == ISO_ENV_PSD ? 3.0 : 1.0;
  for (size_t i = 0; i < m->n_iso; i++) {
    const iso_mount *mt = &m->iso[i];
    double dmax = 0, f[3];
    for (int l = 0; l < 3; l++) {
      double dl = v[3 * i + (size_t)l];
      dmax = fabs(dl) > dmax ? fabs(dl) : dmax;
      f[l] = spring_rate(mt, env, l) * dl;
    }
    double q = what == ISO_EQ_DEFLECTION ? dmax
               : what == ISO_EQ_SWAY
                   ? (mt->sway_space > 0 ? sigma * dmax / mt->sway_space : 0)
                   : (mt->rated_load > 0 ? sigma * force_norm(f) / mt->rated_load : 0);
    if (!isfinite(q))
      return iso__model_error(m, ISO_ENONFINITE,
                              "the %s of isolator %s is not finite: it overflows double "
                              "precision",
                              what == ISO_EQ_SWAY   ? "sway fraction"
                              : what == ISO_EQ_LOAD ? "load fraction"
                                                    : "deflection",
                              mt->name);
    *best = q > *best ? q : *best;
  }
  return ISO_OK;
}

/* The query's scalar from the values v of its outputs. */
static iso_status query_value(const iso_model *m, const iso_environment *env,
                              const iso_env_query *qr, const double *v, double *value)
{
  double best = 0;
  iso_status st = ISO_OK;
  switch (qr->what) {
  case ISO_EQ_CG:
    best = fabs(v[0]);
    break;
  case ISO_EQ_POINT:
    for (int l = 0; l < 3; l++)
      if ((qr->dof < 0 || qr->dof == l) && fabs(v[l]) > best)
        best = fabs(v[l]);
    break;
  case ISO_EQ_TRANSMITTED:
    best = force_norm(v + 3 * m->n_iso);
    if (!isfinite(best))
      return iso__model_error(m, ISO_ENONFINITE,
                              "the total transmitted force overflows double precision");
    break;
  case ISO_EQ_MOUNT_FORCE:
    st = mount_force_max(m, env, qr, v, &best);
    break;
  case ISO_EQ_SWAY:
  case ISO_EQ_LOAD:
  case ISO_EQ_DEFLECTION:
    st = isolator_max(m, env, qr->what, v, &best);
    break;
  }
  if (st)
    return st;
  *value = best;
  return ISO_OK;
}

iso_status iso__env_query(iso_env_ws *ws, const iso_model *m, const iso_modes *md,
                          const double zeta[6], const iso_environment *env,
                          const iso_env_query *qr, double *value)
{
  /* Only the outputs the query needs. */
  size_t n = query_count(m, qr);
  iso_status st = reserve_outputs(ws, n ? n : 1);
  if (st)
    return st;
  damp z;
  iso__env_damp_of(m, md, zeta, &z);
  iso__env_input_of(m, md, env, &z);
  query_outputs(m, md, &z, env, qr, ws->out);
  if (qr->what == ISO_EQ_TRANSMITTED && env->kind == ISO_ENV_SINE) /* the exact total */
    return sine_total_force(ws, m, md, &z, env, ws->out + 3 * m->n_iso, value);
  if ((st = env_values(ws, m, md, &z, env, ws->out, n, ws->val)))
    return st;
  return query_value(m, env, qr, ws->val, value);
}

/* ---- the analysis -------------------------------------------------------- */

static const char *const kind_names[ISO_ENV_KIND_COUNT] = {"psd", "half_sine", "time_history",
                                                           "sine", "static"};

const char *iso_env_kind_name(iso_env_kind k)
{
  return k >= 0 && k < ISO_ENV_KIND_COUNT ? kind_names[k] : "?";
}

void iso_env_result_free(iso_env_result *res)
{
  if (!res)
    return;
  free(res->point);
  free(res->iso);
  free(res->curve_x);
  for (int k = 0; k < 6; k++)
    free(res->curve[k]);
  free(res->curve_input);
  memset(res, 0, sizeof *res);
}

/* Per-output values (physical units) into the result; ISO_ENONFINITE
 * when a force or a fraction overflows (the values were checked). */
static iso_status fill_result(const iso_model *m, const iso_environment *env, const double *val,
                              size_t n_pts, iso_env_result *res)
{
  for (int k = 0; k < 6; k++)
    res->cg[k] = val[k];
  for (size_t p = 0; p < n_pts; p++)
    for (int l = 0; l < 3; l++)
      res->point[p][l] = val[6 + 3 * p + (size_t)l];
  res->max_sway_fraction = res->max_load_fraction = NAN;
  double sigma = env->kind == ISO_ENV_PSD ? 3.0 : 1.0; /* psd values are RMS */
  for (size_t i = 0; i < m->n_iso; i++) {
    const iso_mount *mt = &m->iso[i];
    iso_env_isolator *r = &res->iso[i];
    double dmax = 0;
    for (int l = 0; l < 3; l++) {
      r->deflection[l] = val[6 + 3 * n_pts + 3 * i + (size_t)l];
      r->force[l] = spring_rate(mt, env, l) * r->deflection[l];
      if (!isfinite(r->force[l]))
        return iso__model_error(m, ISO_ENONFINITE,
                                "the force of isolator %s along its local %c axis is not "
                                "finite: it overflows double precision",
                                mt->name, "xyz"[l]);
      if (fabs(r->deflection[l]) > dmax)
        dmax = fabs(r->deflection[l]);
    }
    r->sway_fraction = mt->sway_space > 0 ? sigma * dmax / mt->sway_space : NAN;
    r->load_fraction = mt->rated_load > 0 ? sigma * force_norm(r->force) / mt->rated_load : NAN;
    /* NaN means "no limit" here; a limit's fraction must be a number. */
    if (mt->sway_space > 0 && !isfinite(r->sway_fraction))
      return iso__model_error(m, ISO_ENONFINITE,
                              "the sway fraction of isolator %s (deflection %g over a sway "
                              "space of %g) overflows double precision",
                              mt->name, sigma * dmax, mt->sway_space);
    if (mt->rated_load > 0 && !isfinite(r->load_fraction))
      return iso__model_error(m, ISO_ENONFINITE,
                              "the load fraction of isolator %s (a load of %g over a rated "
                              "load of %g) overflows double precision",
                              mt->name, sigma * force_norm(r->force), mt->rated_load);
    if (!isnan(r->sway_fraction) &&
        (isnan(res->max_sway_fraction) || r->sway_fraction > res->max_sway_fraction))
      res->max_sway_fraction = r->sway_fraction;
    if (!isnan(r->load_fraction) &&
        (isnan(res->max_load_fraction) || r->load_fraction > res->max_load_fraction))
      res->max_load_fraction = r->load_fraction;
  }
  return ISO_OK;
}

/* The transmitted forces (environment.h) from the values of the outputs
 * after the isolators' deflections; fill_result ran first (forces). */
static iso_status fill_transmitted(const iso_model *m, const iso_environment *env,
                                   const double *val, size_t n_pts, iso_env_result *res)
{
  /* k (1 + i eta) x: the hysteretic part in the frequency domain only. */
  int freq = env->kind == ISO_ENV_SINE || env->kind == ISO_ENV_PSD;
  const double *tv = val + 6 + 3 * n_pts + 3 * m->n_iso;
  res->max_mount_force = 0;
  for (size_t i = 0; i < m->n_iso; i++) {
    iso_env_isolator *r = &res->iso[i];
    double h = freq ? hypot(1.0, m->iso[i].loss) : 1.0;
    for (int l = 0; l < 3; l++) {
      r->transmitted[l] = h * r->force[l];
      r->transmitted_model[l] = h * tv[3 * i + (size_t)l];
      if (!isfinite(r->transmitted[l]) || !isfinite(r->transmitted_model[l]))
        return iso__model_error(m, ISO_ENONFINITE,
                                "the transmitted force of isolator %s is not finite: it "
                                "overflows double precision",
                                m->iso[i].name);
      if (fabs(r->transmitted[l]) > res->max_mount_force)
        res->max_mount_force = fabs(r->transmitted[l]);
    }
  }
  for (int a = 0; a < 6; a++)
    res->transmitted[a] = tv[3 * m->n_iso + (size_t)a];
  res->transmitted_force = force_norm(res->transmitted);
  if (!isfinite(res->transmitted_force))
    return iso__model_error(m, ISO_ENONFINITE,
                            "the total transmitted force overflows double precision");
  return ISO_OK;
}

static iso_status alloc_curves(iso_env_result *res, size_t n)
{
  res->n_curve = n;
  res->curve_x = malloc(n * sizeof *res->curve_x);
  res->curve_input = malloc(n * sizeof *res->curve_input);
  if (!res->curve_x || !res->curve_input)
    return ISO_ENOMEM;
  for (int k = 0; k < 6; k++)
    if (!(res->curve[k] = malloc(n * sizeof *res->curve[k])))
      return ISO_ENOMEM;
  return ISO_OK;
}

/* A PSD's curves: the response PSD of each CG output at 400 frequencies
 * spaced logarithmically over the band, and the input PSD S(f). */
static iso_status psd_curves(const iso_model *m, const iso_modes *md, const damp *z,
                             const iso_environment *env, const output *o, iso_env_result *res)
{
  const double g_len = iso_model_g(m);
  const int d = iso__env_input_index(env);
  size_t nc = 400;
  iso_status st = alloc_curves(res, nc);
  if (st)
    return st;
  double la = log(env->f_hz[0]), lb = log(env->f_hz[env->n - 1]);
  size_t s = 0;
  for (size_t k = 0; k < nc; k++) {
    double f = k == nc - 1 ? env->f_hz[env->n - 1]
                           : exp(la + (lb - la) * (double)k / (double)(nc - 1));
    while (s + 2 < env->n && f > env->f_hz[s + 1])
      s++;
    double lw = iso__env_log_ratio(env->f_hz[s + 1], env->f_hz[s]);
    double alpha = lw > 0 ? iso__env_log_ratio(env->value[s + 1], env->value[s]) / lw : 0.0;
    double fr = f / env->f_hz[s];
    double S = env->value[s] * pow(fr, alpha);
    if (!(S <= DBL_MAX)) /* (f/f_s)^alpha alone overflows: in logs */
      S = exp(log(env->value[s]) + alpha * iso__env_log_ratio(f, env->f_hz[s]));
    modal_factors mf;
    iso__env_factors_at(md, z, d, 2 * PI * f, &mf);
    res->curve_x[k] = f;
    res->curve_input[k] = S;
    for (int c = 0; c < 6; c++) {
      double re, im, sc = iso__env_output_scale(&o[c], env, g_len);
      iso__env_output_at(&o[c], &mf, d, &re, &im);
      res->curve[c][k] = (re * re + im * im) * S * sc * sc;
    }
  }
  return ISO_OK;
}

/* A sine's curves: each CG output's amplitude at 400 frequencies of the
 * sweep, or at the listed frequencies, and the input amplitude. */
static iso_status sine_curves(const iso_model *m, const iso_modes *md, const damp *z,
                              const iso_environment *env, const output *o, iso_env_result *res)
{
  const double g_len = iso_model_g(m);
  const int d = iso__env_input_index(env);
  size_t nc = env->sweep ? 400 : env->n;
  iso_status st = alloc_curves(res, nc);
  if (st)
    return st;
  for (size_t k = 0; k < nc; k++) {
    double f = env->f_hz[k < env->n ? k : 0];
    if (env->sweep) { /* f_hz[0] to f_hz[1] (a ratio past DBL_MAX in logs) */
      double fr = env->f_hz[1] / env->f_hz[0], t = (double)k / (double)(nc - 1);
      f = fr <= DBL_MAX
              ? env->f_hz[0] * pow(fr, t)
              : exp(log(env->f_hz[0]) + iso__env_log_ratio(env->f_hz[1], env->f_hz[0]) * t);
    }
    double A = env->input == ISO_INPUT_LOAD ? 1.0 : env->amplitude_g;
    res->curve_x[k] = f;
    res->curve_input[k] = A;
    for (int c = 0; c < 6; c++)
      res->curve[c][k] = A * iso__env_amplitude_at(md, z, d, &o[c], f) *
                         iso__env_output_scale(&o[c], env, g_len);
  }
  return ISO_OK;
}

/* A transient's curves: the input (G) and each CG output's series at no
 * more than 4000 of the samples.  env_values ran the transient just
 * before: ws holds q, q' and the input. */
static iso_status transient_curves(iso_env_ws *ws, const iso_model *m, const iso_modes *md,
                                   const damp *z, const output *o, iso_env_result *res)
{
  const double g_len = iso_model_g(m);
  size_t n = ws->in.n;
  size_t stride = n > 4000 ? (n + 3999) / 4000 : 1, nc = (n + stride - 1) / stride;
  iso_status st = alloc_curves(res, nc);
  if (st)
    return st;
  if (series_buffer(ws, n))
    return ISO_ENOMEM;
  for (size_t k = 0, c = 0; k < n; k += stride, c++) {
    res->curve_x[c] = ws->in.t[k];
    res->curve_input[c] = ws->in.a[k] / g_len;
  }
  for (int dof = 0; dof < 6; dof++) {
    iso__env_transient_series(md, z->zeta, &o[dof], ws->q, ws->qd, n, ws->y);
    for (size_t k = 0, c = 0; k < n; k += stride, c++)
      res->curve[dof][c] = dof < 3 ? ws->y[k] / g_len : ws->y[k];
  }
  return ISO_OK;
}

/* The curves of the CG outputs o[0..5] (see environment.h); a static
 * environment has none. */
static iso_status env_curves(iso_env_ws *ws, const iso_model *m, const iso_modes *md,
                             const damp *z, const iso_environment *env, const output *o,
                             iso_env_result *res)
{
  iso_status st = ISO_OK;
  if (env->kind == ISO_ENV_PSD)
    st = psd_curves(m, md, z, env, o, res);
  else if (env->kind == ISO_ENV_SINE)
    st = sine_curves(m, md, z, env, o, res);
  else if (env->kind == ISO_ENV_HALF_SINE || env->kind == ISO_ENV_TIME_HISTORY)
    st = transient_curves(ws, m, md, z, o, res);
  if (st)
    return st;
  /* The curves are results too (CSV, pictures). */
  for (size_t k = 0; k < res->n_curve; k++) {
    int bad = !isfinite(res->curve_x[k]) || !isfinite(res->curve_input[k]);
    for (int c = 0; c < 6 && !bad; c++)
      bad = !isfinite(res->curve[c][k]);
    if (bad)
      return iso__model_error(m, ISO_ENONFINITE,
                              "the response curve is not finite at %s %g: the response "
                              "overflows double precision",
                              env->kind == ISO_ENV_PSD || env->kind == ISO_ENV_SINE ? "f ="
                                                                                    : "t =",
                              res->curve_x[k]);
  }
  return ISO_OK;
}

iso_status iso_env_analyze(const iso_model *m, const iso_modes *md, const double zeta[6],
                           const iso_environment *env, const double (*points)[3],
                           size_t n_points, iso_env_result *res)
{
  memset(res, 0, sizeof *res);
  if (!env || env->kind < 0 || env->kind >= ISO_ENV_KIND_COUNT)
    return iso__model_error(m, ISO_EINVAL, "not an environment");
  if (env->kind != ISO_ENV_STATIC && env->input != ISO_INPUT_LOAD &&
      (env->axis < 0 || env->axis > 2))
    return iso__model_error(m, ISO_EINVAL, "the environment has no base input axis");
  if (env->input == ISO_INPUT_LOAD && env->kind != ISO_ENV_SINE && env->kind != ISO_ENV_PSD)
    return iso__model_error(m, ISO_EINVAL, "a load input drives only sine and psd environments");
  res->kind = env->kind;
  res->input = env->kind == ISO_ENV_STATIC ? (env->has_load ? ISO_INPUT_LOAD : ISO_INPUT_BASE)
                                           : env->input;
  res->n_points = n_points;
  res->n_iso = m->n_iso;
  size_t n_out = 0;
  damp z;
  iso__env_damp_of(m, md, zeta, &z);
  iso__env_input_of(m, md, env, &z);
  iso_env_ws *ws = iso__env_ws_new();
  output *o = iso__env_make_outputs(m, md, z.zeta, env->kind == ISO_ENV_STATIC, points,
                                    n_points, &n_out);
  double *val = calloc(n_out ? n_out : 1, sizeof *val);
  res->point = calloc(n_points ? n_points : 1, sizeof *res->point);
  res->iso = calloc(m->n_iso ? m->n_iso : 1, sizeof *res->iso);
  iso_status st = ISO_ENOMEM;
  if (ws && o && val && res->point && res->iso &&
      (st = env_values(ws, m, md, &z, env, o, n_out, val)) == ISO_OK &&
      (st = env_curves(ws, m, md, &z, env, o, res)) == ISO_OK)
    if ((st = fill_result(m, env, val, n_points, res)) == ISO_OK &&
        (st = fill_transmitted(m, env, val, n_points, res)) == ISO_OK &&
        env->kind == ISO_ENV_SINE) /* the exact total, not the components' bound */
      st = sine_total_force(ws, m, md, &z, env, o + 6 + 3 * n_points + 6 * m->n_iso,
                            &res->transmitted_force);
  free(o);
  free(val);
  iso__env_ws_free(ws);
  if (st == ISO_ENOMEM)
    iso__model_error(m, st, "out of memory");
  if (st)
    iso_env_result_free(res);
  return st;
}
