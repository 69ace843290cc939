/*
 * loads.c - loads on the body (a force F and a moment M applied at a point
 * `at` of the body) and the forces the isolators pass into the structure.
 *
 * Conventions (kinematics of the seed document): X = (x, y, z, rx, ry, rz)
 * is the CG's displacement; the body point at offset r = p - cg moves
 * t + theta x r.  A load (F, M at `at`) is the generalized force at the CG
 *   W = (F, M + (at - cg) x F).
 * Isolator i, with local axes R (columns in the model frame) and local
 * stiffnesses k_l, deflects delta = t + theta x r_i; the force it passes
 * into the structure is f = R diag(k) R^T delta (the body gets -f), so the
 * sum over the isolators of (f_i, r_i x f_i) is K X.  In the frequency
 * domain the isolator's complex stiffness is k (1 + i eta_i), so its force
 * is (1 + i eta_i) times the elastic one; the modal viscous damping C =
 * M Phi diag(2 zeta_j w_j) Phi^T M acts between body and base as a whole
 * and enters the total only: T = (K + i K_eta + i w C) X.
 *
 * Harmonic load at w, base still: (K + i K_eta - w^2 M + i w C) X = W, in
 * the modal coordinates of K (X = Phi q, Phi^T M Phi = I):
 *   (Lambda - w^2 I + i w diag(2 zeta_j w_j) + i Phi^T K_eta Phi) q = Phi^T W,
 * an exact change of basis, solved by LU (iso_modal_loss_solve, zgesv).
 */
#include <math.h>
#include <string.h>

#include "isolayout/response.h"
#include "loads_int.h"
#include "model_int.h"

#define PI 3.14159265358979323846

void iso_load_at_cg(const iso_model *m, const double force[3], const double moment[3],
                    const double at[3], double W[6])
{
  static const double zero[3] = {0, 0, 0};
  const double *F = force ? force : zero, *M = moment ? moment : zero;
  double r[3] = {0, 0, 0};
  if (at)
    for (int a = 0; a < 3; a++)
      r[a] = at[a] - m->cg[a];
  W[0] = F[0];
  W[1] = F[1];
  W[2] = F[2];
  W[3] = M[0] + r[1] * F[2] - r[2] * F[1];
  W[4] = M[1] + r[2] * F[0] - r[0] * F[2];
  W[5] = M[2] + r[0] * F[1] - r[1] * F[0];
}

void iso__env_wrench(const iso_model *m, const iso_environment *env, double W[6])
{
  if (!env->has_load) {
    memset(W, 0, 6 * sizeof *W);
    return;
  }
  iso_load_at_cg(m, env->force, env->moment, env->has_at ? env->at : NULL, W);
}

void iso__static_load(const iso_model *m, const iso_modes *md, const iso_environment *env,
                      double g_len, double W[6])
{
  iso__env_wrench(m, env, W);
  for (int a = 0; a < 3; a++)
    if (env->load_g[a] != 0)
      W[a] += md->mass[a][a] * env->load_g[a] * g_len;
}

void iso__mount_force_rows(const iso_model *m, size_t i, int use_static, double P[3][6])
{
  const iso_mount *mt = &m->iso[i];
  double R[3][3], k[3];
  iso__mount_rotation(mt, R);
  if (use_static)
    iso__mount_static_k(mt, k);
  else
    memcpy(k, mt->k, sizeof k);
  double r[3] = {mt->pos[0] - m->cg[0], mt->pos[1] - m->cg[1], mt->pos[2] - m->cg[2]};
  for (int a = 0; a < 3; a++) {
    /* Kb[a][b] = sum_l R[a][l] k_l R[b][l]: F_a = Kb[a] . (t + theta x r) */
    double kb[3];
    for (int b = 0; b < 3; b++)
      kb[b] = R[a][0] * k[0] * R[b][0] + R[a][1] * k[1] * R[b][1] + R[a][2] * k[2] * R[b][2];
    P[a][0] = kb[0];
    P[a][1] = kb[1];
    P[a][2] = kb[2];
    /* kb . (theta x r) = theta . (r x kb) */
    P[a][3] = r[1] * kb[2] - r[2] * kb[1];
    P[a][4] = r[2] * kb[0] - r[0] * kb[2];
    P[a][5] = r[0] * kb[1] - r[1] * kb[0];
  }
}

/* The steady state at f_hz of the modal system driven by g (the solve
 * takes q = -A^-1 g): X = Phi q and T = (K + i K_eta + i w C) X. */
static iso_status input_frf(const iso_model *m, const iso_modes *md, const double zeta[6],
                            const double g[6], double f_hz, double x_re[6], double x_im[6],
                            double t_re[6], double t_im[6])
{
  static const double none[6] = {0, 0, 0, 0, 0, 0};
  if (!zeta)
    zeta = none;
  const double w = 2 * PI * f_hz;
  double H[6][6], c2[6], qr[6], qi[6];
  if (!iso_modes_loss_matrix(m, md, H))
    memset(H, 0, sizeof H);
  for (int j = 0; j < 6; j++)
    c2[j] = 2.0 * zeta[j] * sqrt(md->lambda[j]);
  if (iso_modal_loss_solve(md->lambda, c2, (const double(*)[6])H, g, w, qr, qi))
    return iso__model_error(m, ISO_ERANGE,
                            "the response at %g Hz is singular (an undamped mode there, "
                            "or a rigid-body mode at 0 Hz)",
                            f_hz);
  for (int k = 0; k < 6; k++) {
    x_re[k] = x_im[k] = 0;
    for (int j = 0; j < 6; j++) {
      x_re[k] += md->shape[j][k] * qr[j];
      x_im[k] += md->shape[j][k] * qi[j];
    }
  }
  if (!t_re || !t_im)
    return ISO_OK;
  double Keta[6][6];
  iso_model_loss_matrix(m, Keta);
  for (int a = 0; a < 6; a++) {
    double re = 0, im = 0;
    for (int b = 0; b < 6; b++) {
      re += md->stiffness[a][b] * x_re[b] - Keta[a][b] * x_im[b];
      im += md->stiffness[a][b] * x_im[b] + Keta[a][b] * x_re[b];
    }
    /* i w C X = i w sum_j (M phi_j)_a 2 zeta_j w_j q_j */
    for (int j = 0; j < 6; j++) {
      double mphi = 0;
      for (int b = 0; b < 6; b++)
        mphi += md->mass[a][b] * md->shape[j][b];
      double cw = w * c2[j] * mphi;
      re -= cw * qi[j];
      im += cw * qr[j];
    }
    t_re[a] = re;
    t_im[a] = im;
  }
  return ISO_OK;
}

iso_status iso_load_frf(const iso_model *m, const iso_modes *md, const double zeta[6],
                        const double W[6], double f_hz, double x_re[6], double x_im[6],
                        double t_re[6], double t_im[6])
{
  if (!m || !md || !W || !(f_hz >= 0) || !isfinite(f_hz))
    return ISO_EINVAL;
  double g[6];
  for (int j = 0; j < 6; j++) {
    g[j] = 0; /* -Phi^T W */
    for (int k = 0; k < 6; k++)
      g[j] -= md->shape[j][k] * W[k];
  }
  return input_frf(m, md, zeta, g, f_hz, x_re, x_im, t_re, t_im);
}

iso_status iso_base_frf(const iso_model *m, const iso_modes *md, const double zeta[6],
                        int axis, double f_hz, double x_re[6], double x_im[6], double t_re[6],
                        double t_im[6])
{
  if (!m || !md || axis < 0 || axis > 2 || !(f_hz > 0) || !isfinite(f_hz))
    return ISO_EINVAL;
  double g[6];
  for (int j = 0; j < 6; j++)
    g[j] = md->participation[j][axis];
  return input_frf(m, md, zeta, g, f_hz, x_re, x_im, t_re, t_im);
}

void iso_isolator_force(const iso_model *m, size_t i, const double x_re[6],
                        const double x_im[6], double f_re[3], double f_im[3])
{
  double P[3][6];
  iso__mount_force_rows(m, i, 0, P);
  double eta = m->iso[i].loss;
  for (int a = 0; a < 3; a++) {
    double re = 0, im = 0;
    for (int b = 0; b < 6; b++) {
      re += P[a][b] * x_re[b];
      im += P[a][b] * x_im[b];
    }
    /* (1 + i eta)(re + i im) */
    f_re[a] = re - eta * im;
    f_im[a] = im + eta * re;
  }
}
