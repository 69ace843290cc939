/*
 * env_kinds.c - the mathematics of each kind of environment, for the
 * analyses and goal queries of environment.c: the PSD's quadrature, a
 * transient's sampling and modal time series, the static deflection and a
 * sine sweep's grid and peak (declared in env_kinds_int.h).
 *
 * Every output is a linear functional of the modes (env_outputs.c): per
 * unit base acceleration along axis d, with D_j = w_j^2 - w^2 + 2 i zeta_j
 * w_j w,
 *   acceleration  Y = u_d + sum_j c_j Gamma_jd w^2 / D_j
 *   displacement  Y =      -sum_j c_j Gamma_jd / D_j
 *
 * psd: mean square = integral of |Y|^2 S(f) df over the PSD's band, S
 * log-log between its points (a power law on each segment).  The integral
 * is Gauss-Legendre on sub-intervals cut at the PSD's points, on a
 * logarithmic grid and densely around every natural frequency (steps that
 * scale with zeta_j f_j), so the resonance peaks are resolved whatever the
 * damping; all modes and their cross terms are in Y (no sum of squares).
 * half_sine, time_history: the base input as piecewise-linear samples for
 * the modal transient (transient.c, exact for piecewise-linear input), 100
 * steps per shortest period.  sine: |Y| on a grid dense around the modes,
 * the peak refined by golden-section search.  static: K u = F with F the
 * body's inertial load m a on the translations.
 *
 * Counts of samples are formed in double and compared with their limits
 * before any conversion to an integer; log ratios that overflow are taken
 * as differences of logs, so finite results keep their bits.
 */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <lapacke.h>

#include "env_int.h"
#include "env_kinds_int.h"
#include "force_curve_int.h"
#include "loads_int.h"
#include "model_int.h"

#define PI 3.14159265358979323846

/* ---- psd ----------------------------------------------------------------- */

/* Cut points for the integral over [fa, fb]: the ends, a log grid with
 * per_decade points, and around each natural frequency f_j inside,
 * f_j (1 + zeta_j u) for the offsets below. */
static const double window_u[] = {-24, -12, -6, -3, -2, -1.5, -1, -0.6, -0.3, 0,
                                  0.3, 0.6, 1,  1.5, 2,  3,   6,  12,   24};
#define N_WINDOW (sizeof window_u / sizeof window_u[0])

/* ln(a / b) for a, b > 0: the log of the ratio, or the difference of the
 * logs when the ratio over- or underflows (so that the usual case keeps
 * its bits). */
double iso__env_log_ratio(double a, double b)
{
  double r = a / b;
  return r > 0 && r <= DBL_MAX ? log(r) : log(a) - log(b);
}

static int cmp_double(const void *a, const void *b)
{
  double x = *(const double *)a, y = *(const double *)b;
  return x < y ? -1 : x > y;
}

/* Gauss-Legendre, 5 points on [-1, 1]. */
static const double gl_x[5] = {-0.9061798459386640, -0.5384693101056831, 0.0,
                               0.5384693101056831, 0.9061798459386640};
static const double gl_w[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889,
                               0.4786286704993665, 0.2369268850561891};

/* Room for one more pair in the arrays *x, *y of n used and *cap held
 * (first: the first capacity, doubled after); -1 when out of memory (each
 * array that grew is kept). */
static int reserve_pair(double **x, double **y, size_t n, size_t *cap, size_t first)
{
  if (n < *cap)
    return 0;
  size_t c = *cap ? 2 * *cap : first;
  double *a = realloc(*x, c * sizeof *a);
  if (!a)
    return -1;
  *x = a;
  double *b = realloc(*y, c * sizeof *b);
  if (!b)
    return -1;
  *y = b;
  *cap = c;
  return 0;
}

static int plan_push(psd_plan *p, double f, double ws)
{
  if (reserve_pair(&p->f, &p->wS, p->n_nodes, &p->cap, 1024))
    return -1;
  p->f[p->n_nodes] = f;
  p->wS[p->n_nodes] = ws;
  p->n_nodes++;
  return 0;
}

/* Quadrature nodes and weights (times S) for the PSD environment. */
static iso_status psd_nodes(const iso_model *m, const iso_modes *md, const double zeta[6],
                            const iso_environment *env, psd_plan *p)
{
  const double per_decade = 32;
  double cuts[4096];
  p->n_nodes = 0;
  for (size_t s = 0; s + 1 < env->n; s++) {
    double fa = env->f_hz[s], fb = env->f_hz[s + 1];
    double la = log(fa), lb = log(fb);
    /* Neighbouring frequencies can share a logarithm: a segment of no
     * width in ln f, whose weights below are 0 whatever its slope. */
    double alpha =
        lb > la ? iso__env_log_ratio(env->value[s + 1], env->value[s]) / (lb - la) : 0.0;
    size_t nc = 0;
    cuts[nc++] = fa;
    cuts[nc++] = fb;
    /* At most 32 per decade of the doubles' ~630 decades; the loop keeps
     * 4000 of them. */
    double ngd = ceil((lb - la) / log(10.0) * per_decade);
    if (!(ngd >= 0 && ngd <= 1e6))
      return iso__model_error(m, ISO_EINVAL, "the PSD's frequencies %g and %g Hz are not usable",
                              fa, fb);
    size_t ng = (size_t)ngd;
    for (size_t k = 1; k < ng && nc < 4000; k++)
      cuts[nc++] = exp(la + (lb - la) * (double)k / (double)ng);
    for (int j = 0; j < 6; j++) {
      double fj = md->freq_hz[j];
      if (fj <= 0)
        continue;
      if (zeta[j] <= 0 && fj >= fa && fj <= fb) /* infinite response */
        return iso__model_error(m, ISO_EINVAL,
                                "mode %d (%.6g Hz) is undamped and inside the PSD band "
                                "(%g to %g Hz): its response is infinite",
                                j + 1, fj, env->f_hz[0], env->f_hz[env->n - 1]);
      for (size_t u = 0; u < N_WINDOW && nc < 4090; u++) {
        double f = fj * (1.0 + zeta[j] * window_u[u]);
        if (f > fa && f < fb)
          cuts[nc++] = f;
      }
    }
    qsort(cuts, nc, sizeof *cuts, cmp_double);
    /* In u = ln f: integral of Y^2 S df = integral of Y^2 (S f) du, and
     * S f = S_a exp((alpha + 1)(u - la)) fa is one exponential per node. */
    double lsa = log(env->value[s]) + la;
    for (size_t k = 0; k + 1 < nc; k++) {
      if (!(cuts[k + 1] > cuts[k]))
        continue;
      double ua = log(cuts[k]), ub = log(cuts[k + 1]);
      double mid = 0.5 * (ua + ub), half = 0.5 * (ub - ua);
      for (int g = 0; g < 5; g++) {
        double u = mid + half * gl_x[g];
        if (plan_push(p, exp(u), half * gl_w[g] * exp(lsa + (alpha + 1) * (u - la))))
          return ISO_ENOMEM;
      }
    }
  }
  return ISO_OK;
}

/* Mean squares of the outputs (per G^2 of input, i.e. in output units^2
 * when multiplied by G_len^2 for physical outputs). */
iso_status iso__env_psd_mean_squares(const iso_model *m, const iso_modes *md, const damp *z,
                                     const iso_environment *env, const output *o, size_t n_out,
                                     double *ms, psd_plan *plan)
{
  iso_status st = psd_nodes(m, md, z->grid, env, plan);
  if (st)
    return st;
  memset(ms, 0, n_out * sizeof *ms);
  modal_consts mc;
  iso__env_modal_consts(md, z, iso__env_input_index(env), &mc);
  for (size_t k = 0; k < plan->n_nodes; k++) {
    modal_factors mf;
    iso__env_factors_fast(&mc, 2 * PI * plan->f[k], &mf);
    for (size_t i = 0; i < n_out; i++) {
      double re, im;
      iso__env_output_at(&o[i], &mf, iso__env_input_index(env), &re, &im);
      ms[i] += plan->wS[k] * (re * re + im * im);
    }
  }
  return ISO_OK;
}



/* ---- transient ----------------------------------------------------------- */

/* Sampling of a transient: uniform steps no longer than a 100th of the
 * shortest period (and a 200th of a pulse), continued 1.5 longest periods
 * past the end of the input so that the residual response is seen. */
static double shortest_period(const iso_modes *md)
{
  double fmax = 0;
  for (int j = 0; j < 6; j++)
    fmax = md->freq_hz[j] > fmax ? md->freq_hz[j] : fmax;
  return fmax > 0 ? 1.0 / fmax : INFINITY;
}

static double longest_period(const iso_modes *md)
{
  double fmin = INFINITY;
  for (int j = 0; j < 6; j++)
    if (md->freq_hz[j] > 0 && md->freq_hz[j] < fmin)
      fmin = md->freq_hz[j];
  return isfinite(fmin) ? 1.0 / fmin : 0.0;
}

static int push_sample(samples *s, double t, double a)
{
  if (reserve_pair(&s->t, &s->a, s->n, &s->cap, 4096))
    return -1;
  s->t[s->n] = t;
  s->a[s->n] = a;
  s->n++;
  return 0;
}

/* The most samples a transient takes (the modal states alone are 96 bytes
 * a sample). */
#define TRANSIENT_MAX_SAMPLES 50000000.0

/* The sampling of a transient for the modes md, in doubles (the counts are
 * compared with the limit before anything converts them): h the step after
 * the input (a 100th of the shortest period), h1 the step of a half-sine's
 * pulse, the steps of the input (pulse or record, every record step
 * subdivided to at most h) and of the free response after it (1.5 longest
 * periods). */
typedef struct transient_plan {
  double h, h1, tail, step; /* s; step: the tail's step */
  double n_input, n_tail;   /* steps */
} transient_plan;

static void plan_transient(const iso_modes *md, const iso_environment *env, transient_plan *tp)
{
  double tmin = shortest_period(md);
  tp->tail = 1.5 * longest_period(md);
  tp->h = tmin / 100;
  if (env->kind == ISO_ENV_HALF_SINE) {
    double tau = env->duration_s;
    tp->h1 = tau / 200 < tp->h ? tau / 200 : tp->h; /* during the pulse */
    tp->n_input = tp->h1 > 0 ? ceil(tau / tp->h1) : INFINITY;
    tp->step = tp->h;
    tp->n_tail = ceil(tp->tail / tp->h); /* after it: h, the period's 100th */
    return;
  }
  /* time_history: each step of the record in ceil(dt / h) (h infinite when
   * there are no elastic modes: the record's own steps). */
  tp->h1 = tp->h;
  double n = 0;
  for (size_t k = 1; k < env->n && n <= TRANSIENT_MAX_SAMPLES; k++) {
    double sub = ceil((env->t_s[k] - env->t_s[k - 1]) / tp->h);
    n += sub > 1 ? sub : 1.0;
    if (!(sub == sub))
      n = NAN;
  }
  tp->n_input = n;
  double t0 = env->t_s[0], t_end = env->t_s[env->n - 1];
  tp->step = isfinite(tp->h) ? tp->h : (t_end - t0) / (double)(env->n - 1);
  tp->n_tail = ceil(tp->tail / tp->step) + 1.0;
}

/* ISO_OK when the plan is within the limit, else ISO_ERANGE with why it
 * is not in why. */
static iso_status plan_within_limit(const transient_plan *tp, const iso_environment *env,
                                    char *why, size_t why_len)
{
  double n = tp->n_input + tp->n_tail;
  if (n <= TRANSIENT_MAX_SAMPLES)
    return ISO_OK;
  if (env->kind == ISO_ENV_HALF_SINE)
    snprintf(why, why_len,
             "a half-sine of %.4g s needs %.3g time steps (steps of %.3g s: a 200th of the "
             "pulse or a 100th of the layout's shortest period, whichever is shorter; then "
             "%.3g s of free response), more than the %.0f a transient may take",
             env->duration_s, n, tp->h1, tp->tail, TRANSIENT_MAX_SAMPLES);
  else
    snprintf(why, why_len,
             "the record of %.4g s (%.6g to %.6g s) needs %.3g time steps of at most %.3g s "
             "(a 100th of the layout's shortest period; then %.3g s of free response), more "
             "than the %.0f a transient may take",
             env->t_s[env->n - 1] - env->t_s[0], env->t_s[0], env->t_s[env->n - 1], n, tp->h,
             tp->tail, TRANSIENT_MAX_SAMPLES);
  return ISO_ERANGE;
}

iso_status iso__env_transient_size(const iso_modes *md, const iso_environment *env,
                                   double *n_samples, char *why, size_t why_len)
{
  transient_plan tp;
  plan_transient(md, env, &tp);
  *n_samples = tp.n_input + tp.n_tail;
  return plan_within_limit(&tp, env, why, why_len);
}

/* The base input of a transient environment as piecewise-linear samples. */
iso_status iso__env_transient_input(const iso_model *m, const iso_modes *md,
                                    const iso_environment *env, double g_len, samples *s)
{
  char why[400];
  transient_plan tp;
  plan_transient(md, env, &tp);
  if (plan_within_limit(&tp, env, why, sizeof why))
    return iso__model_error(m, ISO_ERANGE, "%s", why);
  double h = tp.h;
  if (env->kind == ISO_ENV_HALF_SINE) {
    double tau = env->duration_s;
    size_t np = (size_t)tp.n_input, nt = (size_t)tp.n_tail; /* both within the limit */
    double h1 = tau / (double)np;
    /* t accumulated, not k h: equal steps stay bitwise equal, and the
     * integrator reuses its step coefficients (transient.c). */
    double t = 0;
    for (size_t k = 0; k <= np; k++, t += h1) {
      double a = k < np ? env->peak_g * g_len * sin(PI * (double)k / (double)np) : 0.0;
      if (push_sample(s, k == np ? tau : t, a))
        return ISO_ENOMEM;
    }
    t = tau;
    for (size_t k = 1; k <= nt; k++)
      if (push_sample(s, t += h, 0.0))
        return ISO_ENOMEM;
    return ISO_OK;
  }
  /* time_history: the record, each step subdivided to at most h (exact:
   * the input is linear between samples), then a step back to zero and
   * zero input for the tail. */
  for (size_t k = 0; k < env->n; k++) {
    if (k > 0) {
      double t0 = env->t_s[k - 1], t1 = env->t_s[k];
      double subd = ceil((t1 - t0) / h); /* within the limit: counted above */
      size_t sub = subd > 1 ? (size_t)subd : 1;
      double step = sub > 1 ? (t1 - t0) / (double)sub : 0.0, t = t0;
      for (size_t q = 1; q < sub; q++) {
        double u = (double)q / (double)sub;
        t += step;
        if (push_sample(s, t,
                        g_len * (env->value[k - 1] + u * (env->value[k] - env->value[k - 1]))))
          return ISO_ENOMEM;
      }
    }
    if (push_sample(s, env->t_s[k], g_len * env->value[k]))
      return ISO_ENOMEM;
  }
  double t_end = env->t_s[env->n - 1];
  double step = tp.step;
  size_t nt = (size_t)(tp.n_tail - 1.0);
  double t = t_end;
  for (size_t k = 1; k <= nt + 1; k++)
    if (push_sample(s, t += step, 0.0))
      return ISO_ENOMEM;
  return ISO_OK;
}

/* The whole series y[k] of an output: mode by mode over contiguous q, q'
 * (in an order the compiler vectorizes). */
void iso__env_transient_series(const iso_modes *md, const double zeta[6], const output *o,
                               const double *q, const double *qd, size_t n, double *y)
{
  memset(y, 0, n * sizeof *y);
  for (int j = 0; j < 6; j++) {
    double wq, wqd;
    if (o->kind == OUT_DISP) {
      wq = o->c[j];
      wqd = o->cv[j]; /* a transmitted total's C q' (0 otherwise) */
    } else {
      wq = -o->c[j] * md->lambda[j];
      wqd = -o->c[j] * 2.0 * zeta[j] * sqrt(md->lambda[j]);
    }
    const double *qj = q + (size_t)j * n, *qdj = qd + (size_t)j * n;
    if (wqd != 0)
      for (size_t k = 0; k < n; k++)
        y[k] += wq * qj[k] + wqd * qdj[k];
    else
      for (size_t k = 0; k < n; k++)
        y[k] += wq * qj[k];
  }
}

/* ---- static -------------------------------------------------------------- */

iso_status iso__env_static_deflection(const iso_model *m, const iso_modes *md,
                                      const iso_environment *env, double g_len, double u[6])
{
  if (md->n_rigid > 0)
    return iso__model_error(m, ISO_ERANGE,
                            "the layout is unrestrained (%d rigid-body mode%s at 0 Hz): "
                            "no static equilibrium",
                            md->n_rigid, md->n_rigid > 1 ? "s" : "");
  double K[36], F[6] = {0, 0, 0, 0, 0, 0};
  /* The static stiffness (static_stiffness, dynamic_factor) where the
   * isolators give one; the modes' K otherwise (the same bits as before). */
  if (iso_model_has_static(m))
    iso_model_static_stiffness_matrix(m, (double(*)[6])K);
  else
    memcpy(K, md->stiffness, sizeof K);
  /* m a on the translations plus the force and moment at `at`. */
  iso__static_load(m, md, env, g_len, F);
  for (int a = 0; a < 6; a++)
    if (!isfinite(F[a]))
      return iso__model_error(m, ISO_ENONFINITE,
                              a < 3 ? "the load along %c (m a and the force) overflows"
                                    : "the moment about %c at the CG overflows",
                              "xyz"[a % 3]);
  lapack_int info = LAPACKE_dposv(LAPACK_COL_MAJOR, 'U', 6, 1, K, 6, F, 6); /* K symmetric */
  if (info != 0)
    return iso__model_error(m, ISO_ERANGE,
                            "the stiffness matrix is not positive definite: no static "
                            "equilibrium");
  memcpy(u, F, sizeof F);
  return ISO_OK;
}

/* ---- sine ---------------------------------------------------------------- */

/* |Y| of output o at f_hz (per unit base acceleration). */
double iso__env_amplitude_at(const iso_modes *md, const damp *z, int d, const output *o,
                             double f_hz)
{
  modal_factors mf;
  iso__env_factors_at(md, z, d, 2 * PI * f_hz, &mf);
  double re, im;
  iso__env_output_at(o, &mf, d, &re, &im);
  return hypot(re, im);
}

/* The sweep grid: 200 points per decade plus every natural frequency's
 * window; sorted. */
size_t iso__env_sine_grid(const iso_modes *md, const double zeta[6], double fa, double fb,
                          double *g, size_t cap)
{
  size_t n = 0;
  double la = log(fa), lb = log(fb);
  /* At most 200 per decade of the doubles' ~630 decades, at least one step
   * (neighbouring frequencies can share a logarithm); compared before the
   * conversion. */
  double ngd = ceil((lb - la) / log(10.0) * 200);
  size_t ng = ngd >= 1 && ngd < (double)(cap / 2) ? (size_t)ngd : ngd >= 1 ? cap / 2 - 1 : 1;
  for (size_t k = 0; k <= ng; k++)
    g[n++] = exp(la + (lb - la) * (double)k / (double)ng);
  g[0] = fa;
  g[ng] = fb;
  for (int j = 0; j < 6; j++)
    for (size_t u = 0; u < N_WINDOW && n < cap; u++) {
      double f = md->freq_hz[j] * (1.0 + zeta[j] * window_u[u] / 4);
      if (f > fa && f < fb)
        g[n++] = f;
    }
  qsort(g, n, sizeof *g, cmp_double);
  return n;
}

/* The largest |F(t)| over a period at f_hz of the harmonic vector whose
 * components are outputs o[0..2] (per unit input): the major semi-axis of
 * the ellipse it traces (iso__harmonic_peak()). */
static double harmonic_at(const iso_modes *md, const damp *z, int d, const output *o,
                          double f_hz)
{
  modal_factors mf;
  iso__env_factors_at(md, z, d, 2 * PI * f_hz, &mf);
  double re[3], im[3];
  for (int c = 0; c < 3; c++)
    iso__env_output_at(&o[c], &mf, d, &re[c], &im[c]);
  return iso__harmonic_peak(re, im);
}

/* |Y| of o (n_o 1) or the largest |F(t)| of o[0..2] (n_o 3) at f_hz. */
static double value_at(const iso_modes *md, const damp *z, int d, const output *o, int n_o,
                       double f_hz)
{
  return n_o == 3 ? harmonic_at(md, z, d, o, f_hz) : iso__env_amplitude_at(md, z, d, o, f_hz);
}

double iso__env_sine_top(const iso_modes *md, const damp *z, int d, const output *o, int n_o,
                         const double *f, size_t n)
{
  double top = 0;
  for (size_t k = 0; k < n; k++) {
    double v = value_at(md, z, d, o, n_o, f[k]);
    top = v > top || isnan(v) ? v : top;
    if (isnan(top))
      break;
  }
  return top;
}

/* Largest |Y| over [fa, fb]: grid maximum, then golden-section search on
 * the bracket around it. */
double iso__env_sweep_peak(const iso_modes *md, const damp *z, int d, const output *o, int n_o,
                           const double *g, size_t n)
{
  size_t best = 0;
  double top = -1;
  for (size_t k = 0; k < n; k++) {
    double v = value_at(md, z, d, o, n_o, g[k]);
    if (isnan(v))
      return v; /* seen, not skipped: the caller's check reports it */
    if (v > top) {
      top = v;
      best = k;
    }
  }
  if (best == 0 || best + 1 >= n || !isfinite(top))
    return top;
  double a = g[best - 1], b = g[best + 1];
  const double r = 0.6180339887498949;
  double x1 = b - r * (b - a), x2 = a + r * (b - a);
  double f1 = value_at(md, z, d, o, n_o, x1);
  double f2 = value_at(md, z, d, o, n_o, x2);
  for (int it = 0; it < 60 && b - a > 1e-13 * b; it++) {
    if (f1 > f2) {
      b = x2;
      x2 = x1;
      f2 = f1;
      x1 = b - r * (b - a);
      f1 = value_at(md, z, d, o, n_o, x1);
    } else {
      a = x1;
      x1 = x2;
      f1 = f2;
      x2 = a + r * (b - a);
      f2 = value_at(md, z, d, o, n_o, x2);
    }
  }
  if (isnan(f1) || isnan(f2))
    return NAN;
  double v = f1 > f2 ? f1 : f2;
  return v > top ? v : top;
}
