/*
 * layouts.h - helpers shared by the numerical test programs: the random
 * 6-DOF layouts of test_modal.c and test_frf.c (the layout struct, its
 * generator, the model built from it, and M and K assembled here from
 * model.h's stated conventions, independently of the library), the NEAR()
 * tolerance bookkeeping both use, and the problem texts and loader of
 * test_objective.c and test_optimize.c.  Everything is static (inline), so
 * a program uses what it needs and the rest costs nothing.
 */
#ifndef ISOLAYOUT_LAYOUTS_H
#define ISOLAYOUT_LAYOUTS_H

#include <stdarg.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "isolayout/modal.h"
#include "isolayout/model.h"
#include "isolayout/optimize.h"
#include "isolayout/problem.h"
#include "test.h"

#define PI 3.14159265358979323846
#define MAXISO 12 /* isolators a layout holds at the most */

/* ---- tolerance bookkeeping ----------------------------------------------- */

/* NEAR() is ASSERT_NEAR() that also records the largest |a - b| / tol
 * seen; with ISO_TEST_MARGINS set in the environment the program prints it
 * on exit (to show how much of each derived tolerance is used). */
static double margin_worst = 0;
static int margin_line = 0;
static inline void margin_report(void)
{
  if (getenv("ISO_TEST_MARGINS"))
    printf("  worst |a-b|/tol = %.3g at line %d\n", margin_worst, margin_line);
}
/* Records |a - b| / tol against the worst so far; returns tol. */
static inline double track(double a, double b, double tol, int line)
{
  static int registered = 0;
  if (!registered) {
    registered = 1;
    atexit(margin_report);
  }
  double q = tol > 0 ? fabs(a - b) / tol : (a == b ? 0 : INFINITY);
  if (q > margin_worst) {
    margin_worst = q;
    margin_line = line;
  }
  return tol;
}
#define NEAR(a, b, tol) ASSERT_NEAR(a, b, track((a), (b), (tol), __LINE__))

/* ---- rotations ------------------------------------------------------------- */

/* C = A B (C may be A or B). */
static inline void mat3_mul(const double A[3][3], const double B[3][3], double C[3][3])
{
  double T[3][3];
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++)
      T[i][j] = A[i][0] * B[0][j] + A[i][1] * B[1][j] + A[i][2] * B[2][j];
  memcpy(C, T, sizeof T);
}

/* Elementary rotations (right hand), angle in degrees. */
static inline void rot_axis(int axis, double deg, double R[3][3])
{
  double t = deg * PI / 180.0, c = cos(t), s = sin(t);
  memset(R, 0, 9 * sizeof(double));
  int i = (axis + 1) % 3, j = (axis + 2) % 3;
  R[axis][axis] = 1;
  R[i][i] = c;
  R[j][j] = c;
  R[i][j] = -s;
  R[j][i] = s;
}

/* R = Rz(ang[2]) Ry(ang[1]) Rx(ang[0]) as a product of matrices (model.h's
 * convention), built independently of the library's expansion. */
static inline void rot_zyx(const double ang[3], double R[3][3])
{
  double Rx[3][3], Ry[3][3], Rz[3][3];
  rot_axis(0, ang[0], Rx);
  rot_axis(1, ang[1], Ry);
  rot_axis(2, ang[2], Rz);
  mat3_mul(Ry, Rx, R);
  mat3_mul(Rz, R, R);
}

/* A uniformly random rotation from a random unit quaternion. */
static inline void random_rotation(uint64_t *s, double Q[3][3])
{
  double q[4], n2;
  do {
    n2 = 0;
    for (int i = 0; i < 4; i++) {
      q[i] = test_uniform(s, -1, 1);
      n2 += q[i] * q[i];
    }
  } while (n2 > 1 || n2 < 0.01);
  double n = sqrt(n2);
  double w = q[0] / n, x = q[1] / n, y = q[2] / n, z = q[3] / n;
  Q[0][0] = 1 - 2 * (y * y + z * z);
  Q[0][1] = 2 * (x * y - z * w);
  Q[0][2] = 2 * (x * z + y * w);
  Q[1][0] = 2 * (x * y + z * w);
  Q[1][1] = 1 - 2 * (x * x + z * z);
  Q[1][2] = 2 * (y * z - x * w);
  Q[2][0] = 2 * (x * z - y * w);
  Q[2][1] = 2 * (y * z + x * w);
  Q[2][2] = 1 - 2 * (x * x + y * y);
}

/* ---- layouts --------------------------------------------------------------- */

typedef struct layout {
  iso_units units;
  double g;          /* gravity divisor (1 in SI) */
  double mass;       /* input units */
  double J[3][3];    /* input units */
  double Jeig[3];    /* eigenvalues of J (as constructed) */
  double cg[3];
  int n;
  double pos[MAXISO][3];
  double k[MAXISO][3];
  double rot[MAXISO][3];
} layout;

/* How random_layout() orients the principal axes of the inertia tensor;
 * each draws its own random numbers, so the choice is part of a test's
 * random sequence. */
typedef enum layout_inertia {
  LAYOUT_J_DIAGONAL, /* along the body axes: J diagonal */
  LAYOUT_J_ROTATED,  /* a uniformly random rotation (random_rotation) */
  LAYOUT_J_EULER     /* Z-Y-X angles uniform in +-180, +-89, +-180 degrees */
} layout_inertia;

/* J = R diag(d) R^T, symmetrized so the model's symmetry check sees an
 * exactly symmetric tensor. */
static inline void spd_tensor(const double R[3][3], const double d[3], double J[3][3])
{
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++)
      J[i][j] = R[i][0] * d[0] * R[j][0] + R[i][1] * d[1] * R[j][1] + R[i][2] * d[2] * R[j][2];
  for (int i = 0; i < 3; i++)
    for (int j = i + 1; j < 3; j++)
      J[i][j] = J[j][i] = 0.5 * (J[i][j] + J[j][i]);
}

/* A random layout: 3..12 isolators, random positions, stiffnesses and
 * (for about half of them) rotations; inertia says how the principal axes
 * of the inertia tensor are drawn. */
static inline void random_layout(uint64_t *s, iso_units u, layout_inertia inertia, layout *L)
{
  memset(L, 0, sizeof *L);
  L->units = u;
  int si = u == ISO_UNITS_SI;
  L->g = si ? 1.0 : test_uniform(s, 380.0, 392.0);
  L->mass = si ? test_uniform(s, 0.73, 47.9) : test_uniform(s, 2.385, 83.7);
  double jlo = si ? 0.0043 : 15.7, jhi = si ? 2.71 : 3130.0;
  double d[3], R[3][3];
  for (int i = 0; i < 3; i++)
    d[i] = test_uniform(s, jlo, jhi);
  if (inertia == LAYOUT_J_ROTATED) {
    random_rotation(s, R);
  } else if (inertia == LAYOUT_J_EULER) {
    double ang[3] = {test_uniform(s, -180, 180), test_uniform(s, -89, 89),
                     test_uniform(s, -180, 180)};
    rot_zyx(ang, R);
  } else {
    memcpy(R, (double[3][3]){{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, sizeof R);
  }
  spd_tensor(R, d, L->J);
  memcpy(L->Jeig, d, sizeof d);
  double cgr = si ? 0.071 : 2.83, pr = si ? 0.317 : 12.41;
  double klo = si ? 2.17e4 : 143.0, khi = si ? 9.13e5 : 5270.0;
  for (int i = 0; i < 3; i++)
    L->cg[i] = test_uniform(s, -cgr, cgr);
  L->n = 3 + (int)(test_rng_next(s) % 10);
  for (int n = 0; n < L->n; n++) {
    for (int i = 0; i < 3; i++) {
      L->pos[n][i] = L->cg[i] + test_uniform(s, -pr, pr);
      L->k[n][i] = test_uniform(s, klo, khi);
    }
    if (test_rng_next(s) & 1) {
      L->rot[n][0] = test_uniform(s, -179.3, 179.3);
      L->rot[n][1] = test_uniform(s, -83.1, 83.1);
      L->rot[n][2] = test_uniform(s, -179.3, 179.3);
    }
  }
}

/* The library's model of L (NULL, and a failure, if it cannot be made). */
static inline iso_model *build_model(const layout *L)
{
  iso_model *m = iso_model_new(L->units);
  ASSERT_TRUE(m != NULL);
  if (!m)
    return NULL;
  if (L->units != ISO_UNITS_SI)
    ASSERT_EQ_INT(iso_model_set_gravity(m, L->g), ISO_OK);
  ASSERT_EQ_INT(iso_model_set_mass(m, L->mass), ISO_OK);
  ASSERT_EQ_INT(iso_model_set_inertia(m, L->J), ISO_OK);
  ASSERT_EQ_INT(iso_model_set_cg(m, L->cg), ISO_OK);
  for (int n = 0; n < L->n; n++) {
    iso_isolator iso;
    iso.name = NULL;
    memcpy(iso.position, L->pos[n], sizeof iso.position);
    memcpy(iso.stiffness, L->k[n], sizeof iso.stiffness);
    memcpy(iso.rotation_deg, L->rot[n], sizeof iso.rotation_deg);
    ASSERT_EQ_INT(iso_model_add_isolator(m, &iso), ISO_OK);
  }
  return m;
}

/* iso_modal_solve on a fresh model of L. */
static inline iso_status solve_layout(iso_modal_work *w, const layout *L, iso_modes *out)
{
  iso_model *m = build_model(L);
  if (!m)
    return ISO_ENOMEM;
  iso_status st = iso_modal_solve(w, m, out);
  iso_model_free(m);
  return st;
}

/* M and K assembled here from model.h's stated conventions: M =
 * diag(m,m,m,J)/g; each isolator adds T^T kb T with kb = R diag(k) R^T
 * and T the kinematics u = x + c ry - b rz, v = y + a rz - c rx,
 * w = z + b rx - a ry at offset (a, b, c) = position - cg.
 * own_mass() also gives M^-1 (J^-1 by its adjugate) unless Minv is NULL. */
static inline void own_mass(const layout *L, double M[6][6], double Minv[6][6])
{
  memset(M, 0, 36 * sizeof(double));
  for (int i = 0; i < 3; i++) {
    M[i][i] = L->mass / L->g;
    for (int j = 0; j < 3; j++)
      M[3 + i][3 + j] = L->J[i][j] / L->g;
  }
  if (!Minv)
    return;
  memset(Minv, 0, 36 * sizeof(double));
  const double (*J)[3] = L->J;
  double det = J[0][0] * (J[1][1] * J[2][2] - J[1][2] * J[2][1]) -
               J[0][1] * (J[1][0] * J[2][2] - J[1][2] * J[2][0]) +
               J[0][2] * (J[1][0] * J[2][1] - J[1][1] * J[2][0]);
  for (int i = 0; i < 3; i++) {
    Minv[i][i] = L->g / L->mass;
    for (int j = 0; j < 3; j++) {
      /* adjugate: (J^-1)_ij = cofactor_ji / det */
      int a = (j + 1) % 3, b = (j + 2) % 3, c = (i + 1) % 3, d = (i + 2) % 3;
      Minv[3 + i][3 + j] = (J[a][c] * J[b][d] - J[a][d] * J[b][c]) / det * L->g;
    }
  }
}

static inline void own_stiffness(const layout *L, double K[6][6])
{
  memset(K, 0, 36 * sizeof(double));
  for (int n = 0; n < L->n; n++) {
    double a = L->pos[n][0] - L->cg[0], b = L->pos[n][1] - L->cg[1],
           c = L->pos[n][2] - L->cg[2];
    double T[3][6] = {{1, 0, 0, 0, c, -b}, {0, 1, 0, -c, 0, a}, {0, 0, 1, b, -a, 0}};
    double R[3][3], kb[3][3];
    rot_zyx(L->rot[n], R);
    for (int i = 0; i < 3; i++)
      for (int j = 0; j < 3; j++)
        kb[i][j] = R[i][0] * L->k[n][0] * R[j][0] + R[i][1] * L->k[n][1] * R[j][1] +
                   R[i][2] * L->k[n][2] * R[j][2];
    for (int p = 0; p < 6; p++)
      for (int q = 0; q < 6; q++) {
        double sum = 0;
        for (int i = 0; i < 3; i++)
          for (int j = 0; j < 3; j++)
            sum += T[i][p] * kb[i][j] * T[j][q];
        K[p][q] += sum;
      }
  }
}

/* ---- problem texts --------------------------------------------------------- */

/* Loads a problem from text (NULL, and a failure showing the text, if it
 * does not load). */
static inline iso_problem *load_text(const char *text)
{
  iso_problem *p = NULL;
  iso_diag d;
  if (iso_problem_load_string("test.yaml", text, strlen(text), &p, &d) != ISO_OK) {
    FAILF("the test problem does not load: %s:%d:%d: %s\n--- text:\n%s---", d.file, d.line,
          d.column, d.message, text);
    return NULL;
  }
  return p;
}

/* load_text() of a printf format (the text at most 16 KiB). */
static inline iso_problem *load_fmt(const char *fmt, ...) __attribute__((format(printf, 1, 2)));
static inline iso_problem *load_fmt(const char *fmt, ...)
{
  char text[16384];
  va_list ap;
  va_start(ap, fmt);
  int k = vsnprintf(text, sizeof text, fmt, ap);
  va_end(ap);
  if (k < 0 || (size_t)k >= sizeof text) {
    FAILF("problem text too long");
    return NULL;
  }
  return load_text(text);
}

/* The rule of "best" (docs/optimizer.md "Parts") for problems with no hard
 * goal and the margin objective, as brute force applies it: a satisfied
 * result beats an unsatisfied one; two satisfied ones compare by the
 * margin (the objective; all items the settings' margin inside exactly
 * when it is at least that margin, so this order agrees with "inside
 * first"); two unsatisfied ones by the penalty. */
static inline int brute_beats(const iso_optimize_result *a, const iso_optimize_result *b)
{
  int sa = a->outcome == ISO_OPT_SATISFIED, sb = b->outcome == ISO_OPT_SATISFIED;
  if (sa != sb)
    return sa;
  if (sa)
    return a->objective_value > b->objective_value;
  return a->objective < b->objective;
}

/* Four isolators of zero stiffness around the body (in-lbf): every mode is
 * rigid until the design gives them stiffness.  A problem text goes on
 * with "design:". */
#define ZERO_K_LAYOUT_TEXT \
    "units: in-lbf\n" \
    "body: {mass: 35, inertia: [804, 1213, 1035]}\n" \
    "defaults: {stiffness: [0, 0, 0]}\n" \
    "isolators:\n" \
    "  - {name: I1, position: [5, -3.9, -5.3]}\n" \
    "  - {name: I2, position: [5, -3.9, 5.3]}\n" \
    "  - {name: I3, position: [-5, -3.9, 5.3]}\n" \
    "  - {name: I4, position: [-5, -3.9, -5.3]}\n"

/* Three isolators (SI) whose stiffness overflows to infinity, and the
 * modal solve rejects the layout, once I1 is moved far enough out along x.
 * A problem text goes on with "design:". */
#define FAR_OUT_LAYOUT_TEXT \
    "units: SI\n" \
    "body: {mass: 20, inertia: [2, 3, 2.5]}\n" \
    "defaults: {stiffness: [30000, 200000, 300000]}\n" \
    "isolators:\n" \
    "  - {name: I1, position: [0.3, 0, 0.25]}\n" \
    "  - {name: I2, position: [-0.3, 0, -0.25]}\n" \
    "  - {name: I3, position: [0.3, 0, -0.25]}\n"

#endif
