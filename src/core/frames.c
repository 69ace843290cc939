/*
 * frames.c - KED shares in any frame, the torque roll axis (TRA) and the
 * elastic centre (formulas in isolayout/frames.h).
 *
 * Conventions: DOFs x, y, z, rx, ry, rz of the CG in the model frame;
 * [r]x is the cross-product matrix ([r]x v = r x v); a frame's axes are
 * the rows of A.  The principal axes come from cyclic Jacobi rotations on
 * the 3x3 inertia tensor (Golub & Van Loan, "Matrix Computations", 4th
 * ed., 8.5), which need no workspace and give the same answer on every
 * platform.  The TRA is J^-1 c (e.g. Jeong & Singh, J. Sound Vib. 245
 * (2001) 385-415, eq. 5).
 */
#include <float.h>
#include <math.h>
#include <string.h>

#include "isolayout/frames.h"
#include "isolayout/modal.h"
#include "model_int.h"

#define PI 3.14159265358979323846

static const char *const frame_names[] = {"model", "principal", "tra", "axes"};

const char *iso_frame_kind_name(iso_frame_kind k)
{
  return k >= ISO_FRAME_MODEL && k <= ISO_FRAME_AXES ? frame_names[k] : "?";
}

/* ---- 3x3 helpers --------------------------------------------------------- */

static void cross_matrix(const double r[3], double X[3][3])
{
  X[0][0] = 0, X[0][1] = -r[2], X[0][2] = r[1];
  X[1][0] = r[2], X[1][1] = 0, X[1][2] = -r[0];
  X[2][0] = -r[1], X[2][1] = r[0], X[2][2] = 0;
}

static double det3(const double A[3][3])
{
  return A[0][0] * (A[1][1] * A[2][2] - A[1][2] * A[2][1]) -
         A[0][1] * (A[1][0] * A[2][2] - A[1][2] * A[2][0]) +
         A[0][2] * (A[1][0] * A[2][1] - A[1][1] * A[2][0]);
}

/* x = B^-1 b by Cramer's rule; 0 when B is singular to within 1e3 eps of
 * the product of its row norms (then x is left unset). */
static int solve3(const double B[3][3], const double b[3], double x[3])
{
  double d = det3(B), scale = 1;
  for (int i = 0; i < 3; i++)
    scale *= sqrt(B[i][0] * B[i][0] + B[i][1] * B[i][1] + B[i][2] * B[i][2]);
  if (!(fabs(d) > 1e3 * DBL_EPSILON * scale))
    return 0;
  for (int c = 0; c < 3; c++) {
    double Bc[3][3];
    memcpy(Bc, B, sizeof Bc);
    for (int i = 0; i < 3; i++)
      Bc[i][c] = b[i];
    x[c] = det3(Bc) / d;
  }
  return 1;
}

/* Eigenvectors of symmetric J as the columns of V (cyclic Jacobi). */
static void jacobi3(const double J[3][3], double V[3][3])
{
  double a[3][3];
  memcpy(a, J, sizeof a);
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++)
      V[i][j] = i == j;
  for (int sweep = 0; sweep < 50; sweep++) {
    double off = fabs(a[0][1]) + fabs(a[0][2]) + fabs(a[1][2]);
    double diag = fabs(a[0][0]) + fabs(a[1][1]) + fabs(a[2][2]);
    if (!(off > DBL_EPSILON * DBL_EPSILON * diag))
      break;
    for (int p = 0; p < 2; p++)
      for (int q = p + 1; q < 3; q++) {
        if (a[p][q] == 0)
          continue;
        /* The rotation that zeroes a[p][q] (Golub & Van Loan alg. 8.5.1). */
        double tau = (a[q][q] - a[p][p]) / (2 * a[p][q]);
        double t = (tau >= 0 ? 1.0 : -1.0) / (fabs(tau) + sqrt(1 + tau * tau));
        double c = 1 / sqrt(1 + t * t), s = t * c;
        for (int k = 0; k < 3; k++) { /* a = a G */
          double akp = a[k][p], akq = a[k][q];
          a[k][p] = c * akp - s * akq;
          a[k][q] = s * akp + c * akq;
        }
        for (int k = 0; k < 3; k++) { /* a = G^T a */
          double apk = a[p][k], aqk = a[q][k];
          a[p][k] = c * apk - s * aqk;
          a[q][k] = s * apk + c * aqk;
        }
        for (int k = 0; k < 3; k++) {
          double vkp = V[k][p], vkq = V[k][q];
          V[k][p] = c * vkp - s * vkq;
          V[k][q] = s * vkp + c * vkq;
        }
      }
  }
}

/* The principal axes as frame rows: column perm[i] of V is frame axis i,
 * the permutation with the largest sum of squared diagonal cosines. */
static void principal_axes(const double J[3][3], double A[3][3])
{
  static const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2},
                                  {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  double V[3][3];
  jacobi3(J, V);
  int best = 0;
  double best_score = -1;
  for (int p = 0; p < 6; p++) {
    double s = 0;
    for (int i = 0; i < 3; i++)
      s += V[i][perms[p][i]] * V[i][perms[p][i]];
    if (s > best_score + 1e-12) {
      best_score = s;
      best = p;
    }
  }
  for (int i = 0; i < 3; i++) {
    int col = perms[best][i];
    double sign = V[i][col] < 0 ? -1.0 : 1.0;
    for (int k = 0; k < 3; k++)
      A[i][k] = sign * V[k][col];
  }
  if (det3(A) < 0) {
    int w = 0;
    for (int i = 1; i < 3; i++)
      w = fabs(A[i][i]) < fabs(A[w][w]) ? i : w;
    for (int k = 0; k < 3; k++)
      A[w][k] = -A[w][k];
  }
}

/* ---- the torque roll axis ------------------------------------------------ */

iso_status iso_model_tra(const iso_model *m, double tra[3], double *angle_deg)
{
  if (!m || !tra)
    return ISO_EINVAL;
  if (!m->has_crank)
    return ISO_ENOTFOUND;
  double t[3];
  if (!solve3(m->inertia, m->crank, t))
    return ISO_EINVAL; /* the model refuses an inertia that is not positive definite */
  double n = sqrt(t[0] * t[0] + t[1] * t[1] + t[2] * t[2]), dot = 0;
  for (int a = 0; a < 3; a++) {
    tra[a] = t[a] / n;
    dot += tra[a] * m->crank[a];
  }
  if (angle_deg) {
    /* atan2 of |c x t| and c . t keeps small angles accurate. */
    const double *c = m->crank;
    double x[3] = {c[1] * tra[2] - c[2] * tra[1], c[2] * tra[0] - c[0] * tra[2],
                   c[0] * tra[1] - c[1] * tra[0]};
    *angle_deg = atan2(sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]), dot) * 180 / PI;
  }
  return ISO_OK;
}

/* The tra frame's axes (rows) and its roll DOF: the model axes turned by
 * the smallest rotation taking s e_a (a the model axis nearest the crank
 * axis, s the sign of that component) onto the TRA t (Rodrigues). */
static void tra_axes(const double c[3], const double t[3], double A[3][3], int *roll)
{
  int a = 0;
  for (int i = 1; i < 3; i++)
    a = fabs(c[i]) > fabs(c[a]) ? i : a;
  double s = c[a] < 0 ? -1.0 : 1.0, u[3] = {0, 0, 0};
  u[a] = s;
  double w[3] = {u[1] * t[2] - u[2] * t[1], u[2] * t[0] - u[0] * t[2],
                 u[0] * t[1] - u[1] * t[0]};
  double cs = u[0] * t[0] + u[1] * t[1] + u[2] * t[2];
  /* R = cs I + [w]x + w w^T / (1 + cs); cs > 0 unless t is opposite u,
   * which a positive definite J never gives for the nearest axis. */
  double X[3][3];
  cross_matrix(w, X);
  for (int i = 0; i < 3; i++)
    for (int k = 0; k < 3; k++) {
      double R_ki = (k == i ? cs : 0.0) + X[k][i] + w[k] * w[i] / (1 + cs);
      A[i][k] = R_ki; /* row i = R e_i */
    }
  *roll = 3 + a;
}

/* ---- frames -------------------------------------------------------------- */

static int axes_ok(const double A[3][3])
{
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) {
      double d = A[i][0] * A[j][0] + A[i][1] * A[j][1] + A[i][2] * A[j][2];
      if (!(fabs(d - (i == j)) <= ISO_AXES_TOLERANCE))
        return 0;
    }
  return det3(A) > 0;
}

/* S and W = S^-T from A and r_o = origin - cg. */
static void frame_matrices(iso_frame_map *map, const double r[3])
{
  double X[3][3], AX[3][3], XAt[3][3];
  const double(*A)[3] = (const double(*)[3])map->axes;
  cross_matrix(r, X);
  for (int i = 0; i < 3; i++)
    for (int k = 0; k < 3; k++) {
      double s = 0, u = 0;
      for (int l = 0; l < 3; l++) {
        s += A[i][l] * X[l][k];  /* A [r]x */
        u += X[i][l] * A[k][l];  /* [r]x A^T */
      }
      AX[i][k] = s;
      XAt[i][k] = u;
    }
  memset(map->S, 0, sizeof map->S);
  memset(map->W, 0, sizeof map->W);
  for (int i = 0; i < 3; i++)
    for (int k = 0; k < 3; k++) {
      map->S[i][k] = A[i][k];
      map->S[3 + i][3 + k] = A[i][k];
      map->S[i][3 + k] = -AX[i][k];
      /* S^-1 = [[A^T, [r]x A^T], [0, A^T]]; W is its transpose. */
      map->W[i][k] = A[i][k];
      map->W[3 + i][3 + k] = A[i][k];
      map->W[3 + i][k] = XAt[k][i];
    }
}

iso_status iso_frame_resolve(const iso_model *m, const iso_frame *f, iso_frame_map *map)
{
  if (!m || !f || !map)
    return ISO_EINVAL;
  map->roll_dof = -1;
  switch (f->kind) {
  case ISO_FRAME_MODEL:
    for (int i = 0; i < 3; i++)
      for (int k = 0; k < 3; k++)
        map->axes[i][k] = i == k;
    break;
  case ISO_FRAME_PRINCIPAL:
    principal_axes(m->inertia, map->axes);
    break;
  case ISO_FRAME_TRA: {
    double t[3];
    iso_status st = iso_model_tra(m, t, NULL);
    if (st)
      return st;
    tra_axes(m->crank, t, map->axes, &map->roll_dof);
    break;
  }
  case ISO_FRAME_AXES:
    if (!axes_ok(f->axes))
      return ISO_EINVAL;
    memcpy(map->axes, f->axes, sizeof map->axes);
    break;
  default:
    return ISO_EINVAL;
  }
  double r[3] = {0, 0, 0};
  for (int a = 0; a < 3; a++) {
    map->origin[a] = f->has_origin ? f->origin[a] : m->cg[a];
    r[a] = map->origin[a] - m->cg[a];
  }
  frame_matrices(map, r);
  return ISO_OK;
}

/* v = B u for 6x6 B. */
static void mul6(const double B[6][6], const double u[6], double v[6])
{
  for (int k = 0; k < 6; k++) {
    double s = 0;
    for (int l = 0; l < 6; l++)
      s += B[k][l] * u[l];
    v[k] = s;
  }
}

void iso_modes_ked_frame(const iso_modes *md, const iso_frame_map *map, double ked[6][6])
{
  for (int j = 0; j < 6; j++) {
    double p[6], mp[6], wmp[6];
    mul6(map->S, md->shape[j], p);
    mul6(md->mass, md->shape[j], mp);
    mul6(map->W, mp, wmp);
    for (int k = 0; k < 6; k++)
      ked[j][k] = p[k] * wmp[k];
  }
}

void iso_modes_ked_frame_derivative(const iso_modes *md, const iso_frame_map *map,
                                    const double dphi[6][6], double dked[6][6])
{
  for (int j = 0; j < 6; j++) {
    double p[6], dp[6], mp[6], wmp[6], mdp[6], wmdp[6];
    mul6(map->S, md->shape[j], p);
    mul6(map->S, dphi[j], dp);
    mul6(md->mass, md->shape[j], mp);
    mul6(map->W, mp, wmp);
    mul6(md->mass, dphi[j], mdp);
    mul6(map->W, mdp, wmdp);
    for (int k = 0; k < 6; k++)
      dked[j][k] = dp[k] * wmp[k] + p[k] * wmdp[k];
  }
}

/* ---- the elastic centre -------------------------------------------------- */

iso_status iso_elastic_centre(const double K[6][6], const double cg[3], double e[3],
                              double *residual)
{
  if (!K || !cg || !e || !residual)
    return ISO_EINVAL;
  /* K_tr(r) = K_tr + sum_a r_a K_tt G_a, G_a = [e_a]x: columns B_a =
   * vec(K_tt G_a) of a 9x3 least-squares problem, normal equations N r =
   * -B^T vec(K_tr). */
  double B[3][9], ktr[9], nt = 0, nr = 0, nrr = 0;
  for (int a = 0; a < 3; a++) {
    double ea[3] = {0, 0, 0}, G[3][3];
    ea[a] = 1;
    cross_matrix(ea, G);
    for (int i = 0; i < 3; i++)
      for (int k = 0; k < 3; k++) {
        double s = 0;
        for (int l = 0; l < 3; l++)
          s += K[i][l] * G[l][k];
        B[a][3 * i + k] = s;
      }
  }
  for (int i = 0; i < 3; i++)
    for (int k = 0; k < 3; k++) {
      ktr[3 * i + k] = K[i][3 + k];
      nr += K[i][3 + k] * K[i][3 + k];
      nt += K[i][k] * K[i][k];
      nrr += K[3 + i][3 + k] * K[3 + i][3 + k];
    }
  double N[3][3], b[3], r[3];
  for (int a = 0; a < 3; a++) {
    b[a] = 0;
    for (int q = 0; q < 9; q++)
      b[a] -= B[a][q] * ktr[q];
    for (int c = 0; c < 3; c++) {
      N[a][c] = 0;
      for (int q = 0; q < 9; q++)
        N[a][c] += B[a][q] * B[c][q];
    }
  }
  if (!solve3(N, b, r))
    return ISO_ENOTFOUND;
  double res = 0, rn = sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
  for (int q = 0; q < 9; q++) {
    double v = ktr[q] + r[0] * B[0][q] + r[1] * B[1][q] + r[2] * B[2][q];
    res += v * v;
  }
  /* The coupling's own size, the offset's, and the coupling a lever of the
   * layout's size gives (sqrt(|K_tt| |K_rr|)): a layout decoupled at the CG
   * has K_tr and r of rounding only, and its residual must be rounding too. */
  double scale = fmax(fmax(sqrt(nr), sqrt(nt) * rn), sqrt(sqrt(nt) * sqrt(nrr)));
  *residual = scale > 0 ? sqrt(res) / scale : 0.0;
  for (int a = 0; a < 3; a++)
    e[a] = cg[a] + r[a];
  return ISO_OK;
}
