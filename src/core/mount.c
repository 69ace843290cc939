/*
 * mount.c - what an isolator is beyond three springs: its orientation
 * (rotation order, axes from CAD), its static stiffness and its
 * hysteretic loss factor (see isolayout/model.h, "mount models").
 *
 * Orientation.  R maps local to body axes, so its columns are the local
 * axes in the body frame and the mount's stiffness is kb = R diag(k) R^T.
 * With angles (rx, ry, rz) in degrees and a rotation order "abc", R =
 * Ra Rb Rc (the default "zyx": R = Rz(rz) Ry(ry) Rx(rx)), where
 *   Rx = [1 0 0; 0 c -s; 0 s c], Ry = [c 0 s; 0 1 0; -s 0 c],
 *   Rz = [c -s 0; s c 0; 0 0 1].
 * With axes A (rows: local x, y, z in the model frame) R = A^T R(angles);
 * the angles are 0 unless a design turns the isolator.  Axes within
 * ISO_AXES_TOLERANCE of orthonormal are replaced by the nearest
 * orthonormal matrix (the polar factor, by the Newton-Schulz iteration
 * A <- (3 A - A A^T A) / 2, which converges quadratically from there).
 *
 * Static stiffness.  ks along the local axes, given, or k / dynamic_factor
 * (the factor >= 1: an elastomer is stiffer under vibration than under a
 * steady load), or k.  The static matrix is assembled like K from
 * R diag(ks) R^T.
 *
 * Loss factor.  A hysteretic mount's complex stiffness is k (1 + i eta);
 * the loss matrix is sum_i eta_i T_i^T kb_i T_i, so that the dynamic
 * stiffness is K + i K_eta.
 */
#include <ctype.h>
#include <float.h>
#include <math.h>
#include <string.h>

#include "model_int.h"

static const char *const order_names[ISO_ROT_ORDER_COUNT] = {"zyx", "zxy", "yxz",
                                                              "yzx", "xzy", "xyz"};

const char *iso_rotation_order_name(iso_rotation_order o)
{
  return o >= 0 && o < ISO_ROT_ORDER_COUNT ? order_names[o] : "?";
}

iso_rotation_order iso_rotation_order_from_name(const char *name)
{
  for (int o = 0; o < ISO_ROT_ORDER_COUNT; o++) {
    const char *a = order_names[o], *b = name;
    while (*a && *b && *a == tolower((unsigned char)*b))
      a++, b++;
    if (!*a && !*b)
      return (iso_rotation_order)o;
  }
  return ISO_ROT_ORDER_COUNT;
}

/* The rotation by deg degrees about axis (0 x, 1 y, 2 z). */
static void axis_rotation(int axis, double deg, double R[3][3])
{
  const double t = deg * (3.14159265358979323846 / 180.0), c = cos(t), s = sin(t);
  int p = (axis + 1) % 3, q = (axis + 2) % 3;
  memset(R, 0, 9 * sizeof(double));
  R[axis][axis] = 1;
  R[p][p] = c;
  R[p][q] = -s;
  R[q][p] = s;
  R[q][q] = c;
}

static void mat_mul(const double A[3][3], const double B[3][3], double C[3][3])
{
  double T[3][3];
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++)
      T[i][j] = A[i][0] * B[0][j] + A[i][1] * B[1][j] + A[i][2] * B[2][j];
  memcpy(C, T, sizeof T);
}

/* R of the angles in the given order. */
static void ordered_rotation(int order, const double deg[3], double R[3][3])
{
  if (order == ISO_ROT_ZYX) { /* today's formula, bit for bit */
    iso__rotation(deg, R);
    return;
  }
  const char *name = order_names[order];
  double F[3][3];
  axis_rotation(name[0] - 'x', deg[name[0] - 'x'], R);
  for (int k = 1; k < 3; k++) {
    axis_rotation(name[k] - 'x', deg[name[k] - 'x'], F);
    mat_mul(R, F, R);
  }
}

void iso__mount_rotation(const iso_mount *mt, double R[3][3])
{
  ordered_rotation(mt->rot_order, mt->rot, R);
  if (!mt->has_axes)
    return;
  double At[3][3];
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++)
      At[i][j] = mt->axes[j][i];
  if (mt->rot[0] == 0 && mt->rot[1] == 0 && mt->rot[2] == 0)
    memcpy(R, At, sizeof At);
  else
    mat_mul(At, R, R);
}

void iso__mount_static_k(const iso_mount *mt, double ks[3])
{
  for (int l = 0; l < 3; l++)
    ks[l] = mt->has_ks ? mt->ks[l] : mt->dyn_factor > 0 ? mt->k[l] / mt->dyn_factor : mt->k[l];
}

/* ---- orientation ---------------------------------------------------------- */

iso_status iso_model_set_rotation_order(iso_model *m, size_t i, iso_rotation_order order)
{
  if (i >= m->n_iso)
    return iso__model_error(m, ISO_ENOTFOUND, "no isolator %zu", i + 1);
  if (order < 0 || order >= ISO_ROT_ORDER_COUNT)
    return iso__model_error(m, ISO_EINVAL, "unknown rotation order");
  m->iso[i].rot_order = order;
  iso__mount_refresh(&m->iso[i]);
  return ISO_OK;
}

iso_rotation_order iso_model_rotation_order(const iso_model *m, size_t i)
{
  return i < m->n_iso ? (iso_rotation_order)m->iso[i].rot_order : ISO_ROT_ZYX;
}

/* max |A A^T - I| */
static double orthonormal_deviation(const double A[3][3])
{
  double dev = 0;
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) {
      double s = A[i][0] * A[j][0] + A[i][1] * A[j][1] + A[i][2] * A[j][2] - (i == j);
      dev = fabs(s) > dev || isnan(s) ? fabs(s) : dev;
    }
  return dev;
}

static double det3(const double A[3][3])
{
  return A[0][0] * (A[1][1] * A[2][2] - A[1][2] * A[2][1]) -
         A[0][1] * (A[1][0] * A[2][2] - A[1][2] * A[2][0]) +
         A[0][2] * (A[1][0] * A[2][1] - A[1][1] * A[2][0]);
}

/* The polar factor of A, near orthonormal: Newton-Schulz steps until the
 * deviation stops falling. */
static void orthonormalize(double A[3][3])
{
  double dev = orthonormal_deviation(A);
  for (int it = 0; it < 60 && dev > 0; it++) {
    double B[3][3], AAt[3][3], N[3][3];
    for (int i = 0; i < 3; i++)
      for (int j = 0; j < 3; j++)
        AAt[i][j] = A[i][0] * A[j][0] + A[i][1] * A[j][1] + A[i][2] * A[j][2];
    mat_mul(AAt, A, N);
    for (int i = 0; i < 3; i++)
      for (int j = 0; j < 3; j++)
        B[i][j] = 1.5 * A[i][j] - 0.5 * N[i][j];
    double d2 = orthonormal_deviation(B);
    if (!(d2 < dev))
      break;
    memcpy(A, B, sizeof B);
    dev = d2;
  }
}

iso_status iso_model_set_isolator_axes(iso_model *m, size_t i, const double axes[3][3],
                                       double tol, double *deviation)
{
  if (i >= m->n_iso)
    return iso__model_error(m, ISO_ENOTFOUND, "no isolator %zu", i + 1);
  iso_mount *mt = &m->iso[i];
  if (!axes) {
    mt->has_axes = 0;
    iso__mount_refresh(mt);
    return ISO_OK;
  }
  double A[3][3];
  memcpy(A, axes, sizeof A);
  for (int k = 0; k < 9; k++)
    if (!isfinite(A[k / 3][k % 3]))
      return iso__model_error(m, ISO_ERANGE, "axes must be finite");
  double dev = orthonormal_deviation(A);
  if (deviation)
    *deviation = dev;
  if (!(dev <= tol))
    return iso__model_error(m, ISO_ERANGE,
                            "axes are not orthonormal: max |A A^T - I| is %.3g, more than "
                            "the tolerance %g",
                            dev, tol);
  if (!(det3(A) > 0))
    return iso__model_error(m, ISO_ERANGE,
                            "axes are left-handed (det %.6g): local z must be x cross y",
                            det3(A));
  orthonormalize(A);
  memcpy(mt->axes, A, sizeof A);
  mt->has_axes = 1;
  iso__mount_refresh(mt);
  return ISO_OK;
}

int iso_model_get_isolator_axes(const iso_model *m, size_t i, double axes[3][3])
{
  if (i >= m->n_iso || !m->iso[i].has_axes)
    return 0;
  memcpy(axes, m->iso[i].axes, sizeof m->iso[i].axes);
  return 1;
}

void iso_model_isolator_rotation(const iso_model *m, size_t i, double R[3][3])
{
  if (i < m->n_iso)
    iso__mount_rotation(&m->iso[i], R);
}

/* ---- static stiffness and loss -------------------------------------------- */

iso_status iso_model_set_isolator_static(iso_model *m, size_t i, const double ks[3],
                                         double dynamic_factor)
{
  if (i >= m->n_iso)
    return iso__model_error(m, ISO_ENOTFOUND, "no isolator %zu", i + 1);
  iso_mount *mt = &m->iso[i];
  if (ks) {
    for (int l = 0; l < 3; l++)
      if (!(ks[l] >= 0 && ks[l] <= DBL_MAX))
        return iso__model_error(m, ISO_ERANGE, "static_stiffness must be finite and >= 0");
    memcpy(mt->ks, ks, sizeof mt->ks);
    mt->has_ks = 1;
    mt->dyn_factor = 0;
    return ISO_OK;
  }
  if (dynamic_factor != 0 && !(dynamic_factor >= 1 && dynamic_factor <= DBL_MAX))
    return iso__model_error(m, ISO_ERANGE, "dynamic_factor must be >= 1, got %g",
                            dynamic_factor);
  mt->has_ks = 0;
  mt->dyn_factor = dynamic_factor;
  return ISO_OK;
}

void iso_model_get_isolator_static(const iso_model *m, size_t i, double ks[3], int *has_ks,
                                   double *dynamic_factor)
{
  if (i >= m->n_iso)
    return;
  const iso_mount *mt = &m->iso[i];
  if (ks)
    iso__mount_static_k(mt, ks);
  if (has_ks)
    *has_ks = mt->has_ks;
  if (dynamic_factor)
    *dynamic_factor = mt->dyn_factor;
}

iso_status iso_model_set_isolator_loss_factor(iso_model *m, size_t i, double eta)
{
  if (i >= m->n_iso)
    return iso__model_error(m, ISO_ENOTFOUND, "no isolator %zu", i + 1);
  if (!(eta >= 0 && eta <= DBL_MAX))
    return iso__model_error(m, ISO_ERANGE, "loss_factor must be finite and >= 0, got %g", eta);
  m->iso[i].loss = eta;
  return ISO_OK;
}

double iso_model_isolator_loss_factor(const iso_model *m, size_t i)
{
  return i < m->n_iso ? m->iso[i].loss : 0;
}

int iso_model_has_loss(const iso_model *m)
{
  for (size_t i = 0; i < m->n_iso; i++)
    if (m->iso[i].loss > 0)
      return 1;
  return 0;
}

int iso_model_has_static(const iso_model *m)
{
  for (size_t i = 0; i < m->n_iso; i++)
    if (m->iso[i].has_ks || m->iso[i].dyn_factor > 0)
      return 1;
  return 0;
}

/* kb of stiffnesses k along the mount's axes. */
static void body_stiffness(const iso_mount *mt, const double k[3], double kb[3][3])
{
  double R[3][3];
  iso__mount_rotation(mt, R);
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++)
      kb[i][j] = R[i][0] * k[0] * R[j][0] + R[i][1] * k[1] * R[j][1] + R[i][2] * k[2] * R[j][2];
}

void iso_model_static_stiffness_matrix(const iso_model *m, double K[6][6])
{
  if (!iso_model_has_static(m)) {
    iso_model_stiffness_matrix(m, K);
    return;
  }
  memset(K, 0, 36 * sizeof(double));
  for (size_t n = 0; n < m->n_iso; n++) {
    const iso_mount *mt = &m->iso[n];
    double r[3] = {mt->pos[0] - m->cg[0], mt->pos[1] - m->cg[1], mt->pos[2] - m->cg[2]};
    double ks[3], kb[3][3];
    iso__mount_static_k(mt, ks);
    body_stiffness(mt, ks, kb);
    iso__add_mount_stiffness(kb, r, K);
  }
}

void iso_model_loss_matrix(const iso_model *m, double K[6][6])
{
  memset(K, 0, 36 * sizeof(double));
  for (size_t n = 0; n < m->n_iso; n++) {
    const iso_mount *mt = &m->iso[n];
    if (!(mt->loss > 0))
      continue;
    double r[3] = {mt->pos[0] - m->cg[0], mt->pos[1] - m->cg[1], mt->pos[2] - m->cg[2]};
    double kb[3][3];
    for (int i = 0; i < 3; i++)
      for (int j = 0; j < 3; j++)
        kb[i][j] = mt->loss * mt->kb[i][j];
    iso__add_mount_stiffness(kb, r, K);
  }
}
