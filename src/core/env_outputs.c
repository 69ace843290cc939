/*
 * env_outputs.c - the outputs of the environment analyses and their modal
 * factors (env_out_int.h; equations in isolayout/environment.h).
 *
 * An output is a linear functional P . X of the CG's displacement or
 * acceleration X (t, theta): its modal coefficients c_j = P . phi_j, a kind
 * (absolute acceleration or relative displacement) and, for the totals
 * passed into the structure, the imaginary coefficients of K_eta and of the
 * modal viscous damping.  Per unit input (base acceleration along d, or a
 * load W at the CG), with D_j = w_j^2 - w^2 + 2 i zeta_j w_j w:
 *   acceleration  Y = u_d + sum_j c_j Gamma_jd w^2 / D_j    (u_d = 0 for a load)
 *   displacement  Y =      -sum_j c_j Gamma_jd / D_j        (Gamma_jd -> -phi_j . W)
 * and with loss factors the modal coordinates come from the exact complex
 * solve (iso_modal_loss_solve).  Moved out of environment.c unchanged.
 */
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "env_out_int.h"
#include "isolayout/response.h"
#include "loads_int.h"
#include "model_int.h"

/* The input index the modal factors take: the base axis, or 3 (no u_d
 * term) for a load. */
int iso__env_input_index(const iso_environment *env)
{
  return env->input == ISO_INPUT_LOAD ? 3 : env->axis;
}

/* The six CG DOFs (acceleration). */
void iso__env_cg_output(const iso_modes *md, int k, output *o)
{
  for (int j = 0; j < 6; j++) {
    o->P[j] = j == k;
    o->c[j] = md->shape[j][k];
  }
  o->kind = OUT_ACC;
  o->rotation = k >= 3;
  for (int d = 0; d < 3; d++)
    o->ud[d] = k == d;
  o->ud[3] = 0;
  memset(o->ci, 0, sizeof o->ci);
  memset(o->cv, 0, sizeof o->cv);
  o->role = ROLE_CG;
  o->comp = k;
  o->index = 0;
}

/* Motion along unit u (body axes) of the body point at offset r. */
void iso__env_along(const iso_modes *md, const double u[3], const double r[3], int kind,
                    output *o)
{
  double P[6] = {u[0], u[1], u[2], r[1] * u[2] - r[2] * u[1], r[2] * u[0] - r[0] * u[2],
                 r[0] * u[1] - r[1] * u[0]};
  memcpy(o->P, P, sizeof P);
  o->rotation = 0;
  for (int j = 0; j < 6; j++) {
    const double *p = md->shape[j];
    o->c[j] = P[0] * p[0] + P[1] * p[1] + P[2] * p[2] + P[3] * p[3] + P[4] * p[4] + P[5] * p[5];
  }
  o->kind = kind;
  for (int d = 0; d < 3; d++)
    o->ud[d] = u[d];
  o->ud[3] = 0;
  memset(o->ci, 0, sizeof o->ci);
  memset(o->cv, 0, sizeof o->cv);
  o->role = ROLE_POINT;
  o->comp = 0;
  o->index = 0;
}

/* Each isolator's deflection along its three local axes: o[3 i + l]. */
void iso__env_isolator_outputs(const iso_model *m, const iso_modes *md, output *o)
{
  for (size_t i = 0; i < m->n_iso; i++) {
    const iso_mount *mt = &m->iso[i];
    double r[3] = {mt->pos[0] - m->cg[0], mt->pos[1] - m->cg[1], mt->pos[2] - m->cg[2]};
    double R[3][3];
    iso__mount_rotation(mt, R);
    for (int l = 0; l < 3; l++) {
      double u[3] = {R[0][l], R[1][l], R[2][l]};
      output *ol = &o[3 * i + (size_t)l];
      iso__env_along(md, u, r, OUT_DISP, ol);
      ol->role = ROLE_ISOLATOR;
      ol->comp = l;
      ol->index = i;
    }
  }
}

/* The transmitted forces: 3 per isolator (model frame, its force on the
 * structure), then the 6 totals (force, moment about the CG), loads_int.h.
 * The static stiffness for a static environment. */
void iso__env_transmitted_outputs(const iso_model *m, const iso_modes *md, const double zeta[6],
                                  int use_static, output *o)
{
  const double r0[3] = {0, 0, 0};
  double P[3][6];
  for (size_t i = 0; i < m->n_iso; i++) {
    iso__mount_force_rows(m, i, use_static, P);
    for (int a = 0; a < 3; a++) {
      output *oa = &o[3 * i + (size_t)a];
      iso__env_along(md, r0, r0, OUT_DISP, oa);
      memcpy(oa->P, P[a], sizeof oa->P);
      for (int j = 0; j < 6; j++) {
        oa->c[j] = 0;
        for (int b = 0; b < 6; b++)
          oa->c[j] += P[a][b] * md->shape[j][b];
      }
      oa->role = ROLE_FORCE;
      oa->comp = a;
      oa->index = i;
    }
  }
  double K[6][6], KE[6][6];
  if (use_static && iso_model_has_static(m))
    iso_model_static_stiffness_matrix(m, K);
  else
    memcpy(K, md->stiffness, sizeof K);
  iso_model_loss_matrix(m, KE);
  for (int a = 0; a < 6; a++) {
    output *oa = &o[3 * m->n_iso + (size_t)a];
    iso__env_along(md, r0, r0, OUT_DISP, oa);
    memcpy(oa->P, K[a], sizeof oa->P);
    for (int j = 0; j < 6; j++) {
      double c = 0, ci = 0, mphi = 0;
      for (int b = 0; b < 6; b++) {
        c += K[a][b] * md->shape[j][b];
        ci += KE[a][b] * md->shape[j][b];
        mphi += md->mass[a][b] * md->shape[j][b];
      }
      oa->c[j] = c;
      /* Static: K_static X alone; K_eta and C X' have no static part. */
      oa->ci[j] = use_static ? 0.0 : ci;
      oa->cv[j] = use_static ? 0.0 : mphi * 2.0 * zeta[j] * sqrt(md->lambda[j]);
    }
    oa->role = ROLE_TOTAL;
    oa->comp = a;
  }
}

/* The output list of an analysis: 6 CG DOFs, 3 per point, 3 per isolator
 * (local-axis deflections), then the transmitted forces (3 per isolator, 6
 * totals).  Returns the count or 0 when out of memory. */
output *iso__env_make_outputs(const iso_model *m, const iso_modes *md, const double zeta[6],
                              int use_static, const double (*pts)[3], size_t n_pts,
                              size_t *count)
{
  size_t n = 6 + 3 * n_pts + 6 * m->n_iso + 6;
  output *o = malloc(n * sizeof *o);
  if (!o)
    return NULL;
  for (int k = 0; k < 6; k++)
    iso__env_cg_output(md, k, &o[k]);
  for (size_t p = 0; p < n_pts; p++) {
    double r[3] = {pts[p][0] - m->cg[0], pts[p][1] - m->cg[1], pts[p][2] - m->cg[2]};
    for (int l = 0; l < 3; l++) {
      double u[3] = {l == 0, l == 1, l == 2};
      output *ol = &o[6 + 3 * p + (size_t)l];
      iso__env_along(md, u, r, OUT_ACC, ol);
      ol->comp = l;
      ol->index = p;
    }
  }
  iso__env_isolator_outputs(m, md, o + 6 + 3 * n_pts);
  iso__env_transmitted_outputs(m, md, zeta, use_static, o + 6 + 3 * n_pts + 3 * m->n_iso);
  *count = n;
  return o;
}


/* A load input's modal forces into z (nothing for a base input). */
void iso__env_input_of(const iso_model *m, const iso_modes *md, const iso_environment *env,
                       damp *z)
{
  if (env->input != ISO_INPUT_LOAD)
    return;
  double W[6];
  iso__env_wrench(m, env, W);
  z->load = 1;
  for (int j = 0; j < 6; j++) {
    z->gload[j] = 0;
    for (int k = 0; k < 6; k++)
      z->gload[j] -= md->shape[j][k] * W[k];
  }
}

void iso__env_damp_of(const iso_model *m, const iso_modes *md, const double zeta[6], damp *z)
{
  static const double none[6] = {0, 0, 0, 0, 0, 0};
  if (!zeta) /* static analyses need no damping */
    zeta = none;
  memcpy(z->zeta, zeta, sizeof z->zeta);
  memcpy(z->grid, zeta, sizeof z->grid);
  z->has_loss = iso_modes_loss_matrix(m, md, z->H);
  z->load = 0;
  memset(z->gload, 0, sizeof z->gload);
  if (!z->has_loss)
    return;
  for (int j = 0; j < 6; j++)
    if (md->lambda[j] > 0 && z->H[j][j] > 0)
      z->grid[j] = zeta[j] + z->H[j][j] / (2 * md->lambda[j]);
}

void iso__env_modal_consts(const iso_modes *md, const damp *z, int d, modal_consts *mc)
{
  for (int j = 0; j < 6; j++) {
    mc->lam[j] = md->lambda[j];
    mc->c2[j] = 2.0 * z->zeta[j] * sqrt(md->lambda[j]);
    mc->g[j] = z->load ? z->gload[j] : md->participation[j][d];
  }
  mc->H = z->has_loss ? (const double(*)[6])z->H : NULL;
}

static void factors_modal(const modal_consts *mc, double w, modal_factors *mf);

/* With loss factors: the exact complex solve of the modal equations
 * (response.h), q = -A^-1 Gamma_d; the modal formula where A is singular
 * (a rigid-body mode at w = 0). */
void iso__env_factors_fast(const modal_consts *mc, double w, modal_factors *mf)
{
  mf->w = w;
  if (mc->H && w > 0 &&
      iso_modal_loss_solve(mc->lam, mc->c2, mc->H, mc->g, w, mf->dr, mf->di) == 0) {
    double w2 = w * w;
    for (int j = 0; j < 6; j++) {
      mf->ar[j] = -w2 * mf->dr[j];
      mf->ai[j] = -w2 * mf->di[j];
    }
    return;
  }
  factors_modal(mc, w, mf);
}

static void factors_modal(const modal_consts *mc, double w, modal_factors *mf)
{
  double w2 = w * w;
  mf->w = w;
  for (int j = 0; j < 6; j++) {
    double re = mc->lam[j] - w2, im = mc->c2[j] * w;
    double den = re * re + im * im;
    if (den > 0 && den <= DBL_MAX) {
      /* -1/D = -(re - i im)/den */
      double gi = mc->g[j] / den;
      mf->dr[j] = -gi * re;
      mf->di[j] = gi * im;
      mf->ar[j] = -w2 * mf->dr[j];
      mf->ai[j] = -w2 * mf->di[j];
    } else if (re == 0 && im == 0 && w == 0) { /* a rigid mode at w = 0 */
      mf->dr[j] = mf->di[j] = 0;
      mf->ar[j] = -mc->g[j];
      mf->ai[j] = 0;
    } else if (mc->lam[j] == 0 && im == 0) {
      /* A rigid mode below w ~ 1e-77 rad/s, where w^4 underflows: D = -w^2,
       * so w^2 / D = -1 exactly and -1 / D = 1 / w^2 (infinite when w^2
       * underflows too: the output checks report it). */
      mf->dr[j] = w2 > 0 ? mc->g[j] / w2 : mc->g[j] == 0 ? 0.0 : copysign(INFINITY, mc->g[j]);
      mf->di[j] = 0;
      mf->ar[j] = -mc->g[j];
      mf->ai[j] = 0;
    } else if (re == 0 && im == 0) {
      /* An undamped mode exactly at w: the response is infinite, and the
       * output checks report it. */
      mf->dr[j] = mf->ar[j] = INFINITY;
      mf->di[j] = mf->ai[j] = 0;
    } else {
      /* |D|^2 under- or overflows: -1/D by Smith's method. */
      double r, t, xr, xi;
      if (fabs(re) >= fabs(im)) {
        r = im / re;
        t = re + im * r;
        xr = -1.0 / t;
        xi = r / t;
      } else {
        r = re / im;
        t = im + re * r;
        xr = -r / t;
        xi = 1.0 / t;
      }
      mf->dr[j] = mc->g[j] * xr;
      mf->di[j] = mc->g[j] * xi;
      mf->ar[j] = -w2 * mf->dr[j];
      mf->ai[j] = -w2 * mf->di[j];
    }
  }
}

void iso__env_factors_at(const iso_modes *md, const damp *z, int d, double w,
                         modal_factors *mf)
{
  modal_consts mc;
  iso__env_modal_consts(md, z, d, &mc);
  iso__env_factors_fast(&mc, w, mf);
}

/* Y of an output per unit base acceleration (length/s^2). */
void iso__env_output_at(const output *o, const modal_factors *mf, int d, double *re, double *im)
{
  const double *fr = o->kind == OUT_ACC ? mf->ar : mf->dr;
  const double *fi = o->kind == OUT_ACC ? mf->ai : mf->di;
  double yr = o->kind == OUT_ACC ? o->ud[d] : 0.0, yi = 0;
  for (int j = 0; j < 6; j++) {
    yr += o->c[j] * fr[j];
    yi += o->c[j] * fi[j];
  }
  for (int j = 0; j < 6; j++) { /* a transmitted total's K_eta and C parts */
    double b = o->ci[j] + mf->w * o->cv[j];
    if (b != 0) {
      yr -= b * fi[j];
      yi += b * fr[j];
    }
  }
  *re = yr;
  *im = yi;
}

/* Physical scale of an output per G of input: translational
 * accelerations are G per G; rotational accelerations and displacements
 * are per length/s^2 and take G in length/s^2.  Per unit of a load
 * input: translational accelerations in G take 1 / G, the rest 1. */
double iso__env_output_scale(const output *o, const iso_environment *env, double g_len)
{
  double s = o->kind == OUT_DISP || o->rotation ? g_len : 1.0;
  return env->input == ISO_INPUT_LOAD ? s / g_len : s;
}
