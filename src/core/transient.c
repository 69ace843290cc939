/*
 * transient.c - modal transient response to a piecewise-linear base
 * acceleration: the exact (ramp-invariant, first-order-hold) discretization
 * of every mode (see env_int.h for the interface).
 *
 * Each mode j is the single-degree-of-freedom system
 *
 *   x'' + 2 zeta w x' + w^2 x = f(t),   f = -Gamma_j,axis a(t),
 *
 * w = sqrt(lambda_j) rad/s (0 for a rigid-body mode), 0 <= zeta < 1, at rest
 * at t[0].  Over a step of length h the input is the ramp
 * f(t_k + s) = f_k (1 - s/h) + f_k+1 s/h, and the state z = [x, x'] advances
 * exactly by
 *
 *   z_k+1 = Phi(h) z_k + int_0^h Phi(h - s) [0, 1]^T f(t_k + s) ds,
 *
 * Phi the state-transition matrix.  With the impulse response
 * g(t) = e^(-zeta w t) sin(w_d t) / w_d, w_d = w sqrt(1 - zeta^2), and the
 * dimensionless step theta = w h, the step is (derivation: I0 = int_0^h g,
 * I1 = int_0^h s g(s) ds, then I0 = h^2 A, I1 = h^3 B):
 *
 *   x_k+1 = x_k + d11 x_k + h G x'_k          + h^2 (B f_k + N f_k+1)
 *   x'_k+1 = x'_k - w^2 h G x_k + d22 x'_k    + h ((G - A) f_k + A f_k+1)
 *
 * where, with E = e^(-zeta theta), phi = theta sqrt(1 - zeta^2),
 * S = sin(phi) / sqrt(1 - zeta^2) (= theta sinc phi), c = cos phi:
 *
 *   G = E S / theta                 (Phi12 = h G, Phi21 = -w^2 h G)
 *   d11 = Phi11 - 1 = E (c + zeta S) - 1
 *   d22 = Phi22 - 1 = E (c - zeta S) - 1
 *   A = -d11 / theta^2              (A = 1/2 at theta = 0)
 *   N = A - B = [theta - 2 zeta + E (2 zeta c + (2 zeta^2 - 1) S)] / theta^3
 *
 * N is the response to a unit-slope ramp, x_r(h) / h^3, from the closed form
 *   x_r(t) = t/w^2 - 2 zeta/w^3 + e^(-zeta w t) [2 zeta/w^3 cos w_d t
 *            + (2 zeta^2 - 1)/(w^2 w_d) sin w_d t].
 * The state is kept as increments (Phi - I) so that, for small theta, the
 * O(theta^2) departure of Phi from I is held to full relative precision: a
 * rounding of Phi11 itself would shift the modal frequency by a relative
 * eps / theta^2.
 *
 * The closed forms cancel for small theta (d11, A, N lose 1/theta^2 and
 * 1/theta^3).  There the same quantities come from the Taylor series of
 * the normalized impulse response g(y) = sum_n g_n y^n / n! (unit w):
 * g_0 = 0, g_1 = 1, g_n+2 = -2 zeta g_n+1 - g_n, so |g_n| <= n for
 * 0 <= zeta < 1 (g_n = sin(n alpha) / sin(alpha), cos alpha = -zeta).  With
 * p_n = theta^(n-1) / n!,
 *
 *   G = sum g_n p_n,  A = sum g_n p_n / (n+1),  B = sum g_n p_n / (n+2),
 *   N = sum g_n p_n / ((n+1)(n+2)),  G - A = sum g_n p_n n / (n+1),
 *   d22 = theta sum g_n+1 p_n,  d11 = -theta^2 A     (n >= 1).
 *
 * At theta = 0 (a rigid-body mode) the series gives exactly G = 1, A = 1/2,
 * B = 1/3, N = 1/6, d11 = d22 = 0: the double integral of the ramp,
 * x_k+1 = x_k + h x'_k + h^2 (f_k/3 + f_k+1/6), x'_k+1 = x'_k + h (f_k + f_k+1)/2.
 *
 * The coefficients depend on h only, so they are computed when a step
 * length differs from the previous one (exact comparison); uniform
 * sampling costs eight multiplies and eight adds per sample and mode.
 *
 * Sources: D. O. Smallwood, "An improved recursive formula for calculating
 * shock response spectra", Shock and Vibration Bulletin 51 (1981) - the
 * ramp-invariant digital filter; the closed forms above are the standard
 * underdamped SDOF free and ramp responses (e.g. Clough & Penzien,
 * Dynamics of Structures), rederived for this file.  Accuracy (checked by
 * tests/test_transient.c): each coefficient to a few eps relative to its
 * scale for every theta; a step's result to ~(4 + theta) eps, theta eps
 * being the phase rounding of w h itself.
 */
#include <float.h>
#include <math.h>

#include "env_int.h"

/* Largest theta = w h evaluated by the Taylor series.  Below it the closed
 * forms lose up to 1/theta^3 to cancellation; at it the series terms
 * theta^(n-1) n / n! still fall monotonically (no cancellation among them)
 * and reach DBL_EPSILON within about 20 terms. */
#define SERIES_THETA_MAX 1.0
/* Series truncation: stop when the bound on the next term, (n+2) p_n+1,
 * is below this fraction of the smallest sum being formed. */
#define SERIES_REL_TOL (DBL_EPSILON / 4)
/* Safety cap on series terms: with theta <= 1, (n+2) p_n+1 < DBL_EPSILON^2
 * well before this, so the cap is never what stops a converging series. */
#define SERIES_MAX_TERMS 40

/* The dimensionless step of one mode (see the file comment). */
typedef struct unit_step {
  double G, A, B, N, GmA; /* forcing and Phi12 factors */
  double d11, d22;        /* Phi11 - 1, Phi22 - 1 */
} unit_step;

/* One step's coefficients for one mode, input a (not f) at both ends. */
typedef struct step_coef {
  double d11, p12, p21, d22; /* Phi - I */
  double x0, x1;             /* x increment per a_k, per a_k+1 */
  double v0, v1;             /* x' increment per a_k, per a_k+1 */
} step_coef;

static double min_abs(double a, double b)
{
  return fabs(a) < fabs(b) ? fabs(a) : fabs(b);
}

/* Taylor series of the unit step, theta <= SERIES_THETA_MAX. */
static void unit_step_series(double theta, double zeta, unit_step *u)
{
  double g_prev = 0.0, g = 1.0; /* g_n-1, g_n, from n = 1 */
  double p = 1.0;               /* p_n = theta^(n-1) / n! */
  double G = 0, A = 0, B = 0, N = 0, GmA = 0, S22 = 0;
  for (int n = 1; n <= SERIES_MAX_TERMS; n++) {
    double dn = (double)n;
    double g_next = -2.0 * zeta * g - g_prev; /* g_n+1 */
    double tg = g * p;
    G += tg;
    A += tg / (dn + 1.0);
    B += tg / (dn + 2.0);
    N += tg / ((dn + 1.0) * (dn + 2.0));
    GmA += tg * dn / (dn + 1.0);
    S22 += g_next * p;
    p *= theta / (dn + 1.0);
    g_prev = g;
    g = g_next;
    /* Every sum's next term is at most (n+2) p_n+1 in magnitude. */
    double smallest = min_abs(min_abs(G, A), min_abs(min_abs(B, N), min_abs(GmA, S22)));
    if ((dn + 2.0) * p <= SERIES_REL_TOL * smallest)
      break;
  }
  u->G = G;
  u->A = A;
  u->B = B;
  u->N = N;
  u->GmA = GmA;
  u->d11 = -theta * theta * A;
  u->d22 = theta * S22;
}

/* Closed forms of the unit step, theta > SERIES_THETA_MAX, 0 <= zeta < 1. */
static void unit_step_closed(double theta, double zeta, unit_step *u)
{
  double r = sqrt((1.0 - zeta) * (1.0 + zeta)); /* sqrt(1 - zeta^2) */
  double phi = r * theta;
  double E = exp(-zeta * theta);
  double c = cos(phi);
  double S = sin(phi) / r; /* theta sinc(phi) */
  double th2 = theta * theta;
  u->G = E * S / theta;
  u->d11 = E * (c + zeta * S) - 1.0;
  u->d22 = E * (c - zeta * S) - 1.0;
  u->A = -u->d11 / th2;
  u->N = (theta - 2.0 * zeta + E * (2.0 * zeta * c + (2.0 * zeta * zeta - 1.0) * S)) /
         (th2 * theta);
  u->B = u->A - u->N;
  u->GmA = u->G - u->A;
}

/* Coefficients of one step of length h for a mode with natural frequency w
 * (rad/s), damping zeta and participation gamma (f = -gamma a). */
static void step_coefs(double w, double zeta, double gamma, double h, step_coef *c)
{
  double theta = w * h;
  unit_step u;
  if (theta <= SERIES_THETA_MAX)
    unit_step_series(theta, zeta, &u);
  else
    unit_step_closed(theta, zeta, &u);
  double hf = -gamma * h; /* f = -gamma a */
  c->d11 = u.d11;
  c->d22 = u.d22;
  c->p12 = h * u.G;
  c->p21 = -w * theta * u.G; /* -w^2 h G */
  c->x0 = hf * h * u.B;
  c->x1 = hf * h * u.N;
  c->v0 = hf * u.GmA;
  c->v1 = hf * u.A;
}

void iso__modal_transient(const iso_modes *md, const double zeta[6], int axis,
                          const double *t, const double *a, size_t n, double *q, double *qd)
{
  if (n == 0)
    return;
  for (int j = 0; j < 6; j++) {
    double *qj = q + (size_t)j * n, *qdj = qd + (size_t)j * n;
    double w = md->lambda[j] > 0 ? sqrt(md->lambda[j]) : 0.0;
    double gamma = md->participation[j][axis];
    double x = 0.0, v = 0.0; /* at rest at t[0] */
    double h_prev = NAN;     /* no coefficients yet: NaN equals no step */
    step_coef c = {0};
    qj[0] = 0.0;
    qdj[0] = 0.0;
    for (size_t k = 0; k + 1 < n; k++) {
      double h = t[k + 1] - t[k];
      if (h != h_prev) {
        step_coefs(w, zeta[j], gamma, h, &c);
        h_prev = h;
      }
      double dx = c.d11 * x + c.p12 * v + c.x0 * a[k] + c.x1 * a[k + 1];
      double dv = c.p21 * x + c.d22 * v + c.v0 * a[k] + c.v1 * a[k + 1];
      x += dx;
      v += dv;
      qj[k + 1] = x;
      qdj[k + 1] = v;
    }
  }
}
