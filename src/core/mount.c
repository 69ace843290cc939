/*
 * mount.c - what an isolator is beyond three springs: its orientation
 * (rotation order, axes from CAD), its static stiffness and its
 * hysteretic loss factor (see isolayout/model.h, "mount models").  The
 * formulas of one mount, which need no model; the model's setters and
 * matrices built from them are in model_mount.c.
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

/* max |A A^T - I| */
double iso__axes_deviation(const double A[3][3])
{
  double dev = 0;
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) {
      double s = A[i][0] * A[j][0] + A[i][1] * A[j][1] + A[i][2] * A[j][2] - (i == j);
      dev = fabs(s) > dev || isnan(s) ? fabs(s) : dev;
    }
  return dev;
}

double iso__det3(const double A[3][3])
{
  return A[0][0] * (A[1][1] * A[2][2] - A[1][2] * A[2][1]) -
         A[0][1] * (A[1][0] * A[2][2] - A[1][2] * A[2][0]) +
         A[0][2] * (A[1][0] * A[2][1] - A[1][1] * A[2][0]);
}

/* The polar factor of A, near orthonormal: Newton-Schulz steps until the
 * deviation stops falling. */
void iso__orthonormalize(double A[3][3])
{
  double dev = iso__axes_deviation(A);
  for (int it = 0; it < 60 && dev > 0; it++) {
    double B[3][3], AAt[3][3], N[3][3];
    for (int i = 0; i < 3; i++)
      for (int j = 0; j < 3; j++)
        AAt[i][j] = A[i][0] * A[j][0] + A[i][1] * A[j][1] + A[i][2] * A[j][2];
    mat_mul(AAt, A, N);
    for (int i = 0; i < 3; i++)
      for (int j = 0; j < 3; j++)
        B[i][j] = 1.5 * A[i][j] - 0.5 * N[i][j];
    double d2 = iso__axes_deviation(B);
    if (!(d2 < dev))
      break;
    memcpy(A, B, sizeof B);
    dev = d2;
  }
}

/* kb of stiffnesses k along the mount's axes. */
void iso__mount_body_stiffness(const iso_mount *mt, const double k[3], double kb[3][3])
{
  double R[3][3];
  iso__mount_rotation(mt, R);
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++)
      kb[i][j] = R[i][0] * k[0] * R[j][0] + R[i][1] * k[1] * R[j][1] + R[i][2] * k[2] * R[j][2];
}

void iso__rotation(const double deg[3], double R[3][3])
{
  const double d2r = 3.14159265358979323846 / 180.0;
  double cx = cos(deg[0] * d2r), sx = sin(deg[0] * d2r);
  double cy = cos(deg[1] * d2r), sy = sin(deg[1] * d2r);
  double cz = cos(deg[2] * d2r), sz = sin(deg[2] * d2r);
  /* Rz * Ry * Rx written out. */
  R[0][0] = cz * cy;
  R[0][1] = cz * sy * sx - sz * cx;
  R[0][2] = cz * sy * cx + sz * sx;
  R[1][0] = sz * cy;
  R[1][1] = sz * sy * sx + cz * cx;
  R[1][2] = sz * sy * cx - cz * sx;
  R[2][0] = -sy;
  R[2][1] = cy * sx;
  R[2][2] = cy * cx;
}

/* kb = R diag(k) R^T; exact diag(k) when there is no rotation, so that an
 * unrotated isolator carries no rounding from cos(0) and sin(0). */
void iso__mount_refresh(iso_mount *mt)
{
  if (!mt->has_axes && mt->rot[0] == 0 && mt->rot[1] == 0 && mt->rot[2] == 0) {
    memset(mt->kb, 0, sizeof mt->kb);
    for (int i = 0; i < 3; i++)
      mt->kb[i][i] = mt->k[i];
    return;
  }
  double R[3][3];
  iso__mount_rotation(mt, R);
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) {
      double s = 0;
      for (int l = 0; l < 3; l++)
        s += R[i][l] * mt->k[l] * R[j][l];
      mt->kb[i][j] = s;
    }
}

void iso__add_mount_stiffness(const double kb[3][3], const double r[3], double K[6][6])
{
  /* A = -[r]x maps theta to the translation theta x r. */
  const double a = r[0], b = r[1], c = r[2];
  const double A[3][3] = {{0, c, -b}, {-c, 0, a}, {b, -a, 0}};
  double KA[3][3]; /* kb A */
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++)
      KA[i][j] = kb[i][0] * A[0][j] + kb[i][1] * A[1][j] + kb[i][2] * A[2][j];
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) {
      K[i][j] += kb[i][j];
      K[i][3 + j] += KA[i][j];
      K[3 + j][i] += KA[i][j];
      K[3 + i][3 + j] += A[0][i] * KA[0][j] + A[1][i] * KA[1][j] + A[2][i] * KA[2][j];
    }
}
