/*
 * plot_env_force.c - the panel of the total force into the structure in
 * an environment's picture (plot_env_int.h), below the accelerations of
 * a sine or psd environment: Fx, Fy, Fz (model frame) and |F| (dashed)
 * against frequency, log-log.
 *
 *   sine  the force amplitude of each component, s |T_c|, and the largest
 *         magnitude over a period, s max_t |Re(T e^(i w t))| (the
 *         components peak at different instants when out of phase);
 *   psd   the force PSD of each component, s |T_c|^2, and their sum
 *         (whose integral is the mean square of |F|),
 * with T the total force per G of base input or per unit of the load
 * (iso__force_curves(), force_curve.c) and s the input at that frequency.
 * The legend gives the result's values: each component's largest
 * amplitude (sine) or RMS (psd), and |F|'s largest value on the curve
 * (sine) or the result's RMS magnitude (psd).  Values at most 1e-12 of
 * the largest (in amplitude) are zero and left out of the lines.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include <plplot.h>

#include "force_curve_int.h"
#include "isolayout/modal.h"
#include "isolayout/model.h"
#include "plot_env_int.h"
#include "plot_int.h"

#define ZERO_REL 1e-12

static const char *const force_name[4] = {"Fx", "Fy", "Fz", "|F|"};
static const PLINT force_colour[4] = {C_RED, C_GREEN, C_BLUE, C_BLACK};

void iso__env_force_prepare(env_pic *E, double *cells)
{
  for (int c = 0; c < 4; c++)
    E->force[c] = NULL;
  if ((E->kind != ISO_ENV_SINE && E->kind != ISO_ENV_PSD) || E->n == 0 || !cells)
    return;
  double *F[4], zeta[6] = {0, 0, 0, 0, 0, 0};
  for (int c = 0; c < 4; c++)
    F[c] = cells + (size_t)c * E->n;
  if (iso_model_get_damping(E->m, zeta) != ISO_OK)
    memset(zeta, 0, sizeof zeta); /* no damping section: loss factors alone */
  iso_modal_work *w = iso_modal_work_new();
  iso_modes md;
  int ok = w && iso_modal_solve(w, E->m, &md) == ISO_OK &&
           iso__force_curves(E->m, &md, zeta, E->env, E->n, E->res->curve_x,
                             E->res->curve_input, F) == ISO_OK;
  iso_modal_work_free(w);
  if (ok)
    for (int c = 0; c < 4; c++)
      E->force[c] = F[c];
}

/* The legend: each component's value from the result, |F|'s from the
 * curve (sine) or the result (psd). */
static void force_legend(const env_pic *E, const int shown[4], double zero_amp)
{
  const iso_env_result *R = E->res;
  const int psd = E->kind == ISO_ENV_PSD;
  const char *unit = iso_units_force(iso_model_units(E->m));
  iso__env_legend g = {0};
  for (int c = 0; c < 4; c++) {
    double v = c < 3 ? R->transmitted[c]
               : psd ? R->transmitted_force
                     : iso__env_max_abs(E->force[3], E->n);
    char t[96], num[32];
    iso__env_fmt_value(num, sizeof num, v, zero_amp);
    if (psd)
      snprintf(t, sizeof t, "%s: %s %s RMS%s", force_name[c], num, unit,
               shown[c] || !strcmp(num, "0") ? "" : " (off scale)");
    else
      snprintf(t, sizeof t, "%s: max %s %s%s", force_name[c], num, unit,
               shown[c] || !strcmp(num, "0") ? "" : " (off scale)");
    iso__env_legend_add(&g, force_colour[c], c < 3 ? 1 : 2, c < 3 ? 1.6 : 1.2, t);
  }
  iso__env_legend_draw(&g);
}

void iso__env_force_panel(env_pic *E, PLFLT vy0, PLFLT vy1, double wlo, double whi)
{
  const int psd = E->kind == ISO_ENV_PSD;
  const size_t n = E->n;
  const char *unit = iso_units_force(iso_model_units(E->m));
  char ylabel[64];
  if (psd)
    snprintf(ylabel, sizeof ylabel, "PSD (%s#u2#d/Hz)", unit);
  else
    snprintf(ylabel, sizeof ylabel, "force amplitude (%s)", unit);
  /* log10 values into E->y (the acceleration panels are drawn) */
  double top = iso__env_max_abs(E->force[3], n);
  double floor_value = psd ? ZERO_REL * ZERO_REL * top : ZERO_REL * top;
  for (int c = 0; c < 4; c++)
    for (size_t i = 0; i < n; i++)
      E->y[c][i] = isfinite(E->x[i]) ? iso__log_value(E->force[c][i], floor_value) : NAN;
  double ylo = -1.0, yhi = 1.0, ltop = iso__log_value(top, floor_value);
  if (isfinite(ltop)) {
    double two[2] = {ltop - (psd ? 8.0 : 6.0), ltop}, span = psd ? 8.0 : 6.0;
    double lo = INFINITY;
    for (int c = 0; c < 4; c++)
      for (size_t i = 0; i < n; i++)
        if (isfinite(E->y[c][i]) && E->y[c][i] >= two[0] && E->y[c][i] < lo)
          lo = E->y[c][i];
    two[0] = lo;
    iso__log_range(two, 2, span, &ylo, &yhi);
  }
  plvpor(0.11, 0.65, vy0, vy1);
  plwind(wlo, whi, ylo, yhi);
  iso__env_freq_axes(wlo, whi, "bclnstv");
  iso__mtext("l", 4.0, 0.5, 0.5, ylabel);
  iso__mtext("t", 0.8, 0.5, 0.5, "total force into the structure");
  /* a sine at a few frequencies as dots, as the accelerations */
  int dots = E->kind == ISO_ENV_SINE && (!E->env->sweep || n < 20) && n <= 200;
  int shown[4] = {0, 0, 0, 0};
  for (int c = 0; c < 4; c++) { /* |F| last, dashed over the component it follows */
    size_t finite = 0;
    for (size_t i = 0; i < n; i++) {
      shown[c] |= isfinite(E->y[c][i]) && E->y[c][i] >= ylo;
      finite += isfinite(E->x[i]) && isfinite(E->y[c][i]);
    }
    plcol0(force_colour[c]);
    plwidth(c < 3 ? 1.6 : 1.2);
    pllsty(c < 3 ? 1 : 2);
    if (!dots || finite >= 2)
      iso__line_log(iso__env_thin(E, E->y[c]), E->tx, E->ty, NAN);
    for (size_t i = 0; dots && i < n; i++)
      if (isfinite(E->x[i]) && isfinite(E->y[c][i]) && E->y[c][i] >= ylo && E->y[c][i] <= yhi)
        iso__disc(E->x[i], E->y[c][i], c < 3 ? 0.9 : 0.6);
  }
  pllsty(1);
  plwidth(1.0);
  plcol0(C_BLACK);
  if (!shown[3])
    plptex(0.5 * (wlo + whi), 0.5 * (ylo + yhi), 1.0, 0.0, 0.5,
           isfinite(ltop) ? "no force in the range" : "zero or no finite values");
  force_legend(E, shown, ZERO_REL * (psd ? E->res->transmitted_force : top));
}
