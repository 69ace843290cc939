/*
 * test_frames.c - issue 10 item 4: the torque roll axis, KED shares in any
 * frame, the tra goal and the elastic centre (src/core/frames.c), against
 * known answers and identities on seeded random inputs:
 *   - a diagonal inertia tensor: the TRA is the crank axis (angle 0);
 *   - J = R diag(J) R^T with R a rotation about z by a known angle, crank
 *     along x: the TRA's angle in closed form;
 *   - random J: J t is parallel to the crank axis;
 *   - a whole system turned by a seeded random R (inertia R J R^T,
 *     positions R p, mount axes R R_i): its principal-frame shares equal
 *     the unturned body's model-frame shares;
 *   - shares in seeded random frames (axes, origins) sum to 1 per mode; the
 *     model frame gives iso_modes.ked back;
 *   - mounts symmetric about the TRA: the tra goal's value is 1;
 *   - the elastic centre of a symmetric layout is its centre (residual 0),
 *     and a layout without one says so;
 *   - the analytic gradients of a framed decoupling goal and of a tra goal
 *     against central differences.
 */
#include "isolayout.h"
#include "layouts.h"

static void rot_z(double th, double R[3][3])
{
  double c = cos(th), s = sin(th);
  double T[3][3] = {{c, -s, 0}, {s, c, 0}, {0, 0, 1}};
  memcpy(R, T, sizeof T);
}

static void matmul3(const double A[3][3], const double B[3][3], double C[3][3])
{
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++)
      C[i][j] = A[i][0] * B[0][j] + A[i][1] * B[1][j] + A[i][2] * B[2][j];
}

/* R J R^T */
static void congruence3(const double R[3][3], const double J[3][3], double out[3][3])
{
  double RJ[3][3], Rt[3][3];
  matmul3(R, J, RJ);
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++)
      Rt[i][j] = R[j][i];
  matmul3(RJ, Rt, out);
}

/* A rotation R = Rz(c) Ry(b) Rx(a), angles in radians. */
static void euler(double a, double b, double c, double R[3][3])
{
  double deg[3] = {a * 180 / PI, b * 180 / PI, c * 180 / PI};
  iso_model *m = iso_model_new(ISO_UNITS_SI);
  iso_isolator iso = {NULL, {0, 0, 0}, {1, 1, 1}, {deg[0], deg[1], deg[2]}};
  iso_model_add_isolator(m, &iso);
  iso_model_isolator_rotation(m, 0, R);
  iso_model_free(m);
}

static iso_model *body(const double J[3][3], const double crank[3])
{
  iso_model *m = iso_model_new(ISO_UNITS_SI);
  iso_model_set_mass(m, 123.7);
  ASSERT_EQ_INT(iso_model_set_inertia(m, J), ISO_OK);
  if (crank)
    ASSERT_EQ_INT(iso_model_set_crank_axis(m, crank), ISO_OK);
  return m;
}

static void frames_tra_diagonal_is_crank(void)
{
  double J[3][3] = {{2.385, 0, 0}, {0, 5.17, 0}, {0, 0, 7.41}};
  for (int a = 0; a < 3; a++) {
    double c[3] = {0, 0, 0}, t[3], ang;
    c[a] = a == 1 ? -1 : 1;
    iso_model *m = body(J, c);
    ASSERT_EQ_INT(iso_model_tra(m, t, &ang), ISO_OK);
    for (int k = 0; k < 3; k++)
      ASSERT_NEAR(t[k], c[k], 4 * DBL_EPSILON);
    ASSERT_NEAR(ang, 0.0, 1e-12);
    iso_model_free(m);
  }
  iso_model *m = body(J, NULL);
  double t[3];
  ASSERT_EQ_INT(iso_model_tra(m, t, NULL), ISO_ENOTFOUND);
  iso_model_free(m);
}

static void frames_tra_known_angle(void)
{
  /* J = Rz(th) diag(J1, J2, J3) Rz(th)^T, c = e_x.  In the principal axes
   * c = (cos th, -sin th, 0), so J^-1 c = R (cos th / J1, -sin th / J2, 0)
   * and cos(angle) = (c^2/J1 + s^2/J2) / sqrt(c^2/J1^2 + s^2/J2^2). */
  const double J1 = 3.85, J2 = 9.13, J3 = 6.02;
  for (int i = 0; i < 7; i++) {
    double th = -1.1 + 0.37 * i, R[3][3], D[3][3] = {{J1, 0, 0}, {0, J2, 0}, {0, 0, J3}}, J[3][3];
    rot_z(th, R);
    congruence3(R, D, J);
    double c = cos(th), s = sin(th), e[3] = {1, 0, 0}, t[3], ang;
    iso_model *m = body(J, e);
    ASSERT_EQ_INT(iso_model_tra(m, t, &ang), ISO_OK);
    double cosang = (c * c / J1 + s * s / J2) / sqrt(c * c / (J1 * J1) + s * s / (J2 * J2));
    ASSERT_NEAR(ang, acos(fmin(1.0, cosang)) * 180 / PI, 1e-9);
    ASSERT_NEAR(t[2], 0.0, 1e-15);
    iso_model_free(m);
  }
}

static void frames_tra_random_parallel(void)
{
  uint64_t seed = 0x7241u;
  for (int trial = 0; trial < 200; trial++) {
    double R[3][3], J[3][3], D[3][3] = {{0}};
    euler(test_uniform(&seed, -PI, PI), test_uniform(&seed, -1.5, 1.5),
          test_uniform(&seed, -PI, PI), R);
    for (int k = 0; k < 3; k++)
      D[k][k] = test_uniform(&seed, 0.5, 9.5);
    congruence3(R, D, J);
    double c[3] = {test_uniform(&seed, -1, 1), test_uniform(&seed, -1, 1),
                   test_uniform(&seed, -1, 1)};
    double n = sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
    for (int k = 0; k < 3; k++)
      c[k] /= n;
    iso_model *m = body(J, c);
    double t[3], Jt[3], ang;
    ASSERT_EQ_INT(iso_model_tra(m, t, &ang), ISO_OK);
    for (int i = 0; i < 3; i++)
      Jt[i] = J[i][0] * t[0] + J[i][1] * t[1] + J[i][2] * t[2];
    double x[3] = {Jt[1] * c[2] - Jt[2] * c[1], Jt[2] * c[0] - Jt[0] * c[2],
                   Jt[0] * c[1] - Jt[1] * c[0]};
    double jn = sqrt(Jt[0] * Jt[0] + Jt[1] * Jt[1] + Jt[2] * Jt[2]);
    for (int k = 0; k < 3; k++)
      ASSERT_NEAR(x[k] / jn, 0.0, 1e-12);
    ASSERT_TRUE(ang >= 0 && ang < 90);
    /* the tra frame: its roll axis is the TRA, its axes orthonormal */
    iso_frame f = {ISO_FRAME_TRA, {{0}}, 0, {0, 0, 0}};
    iso_frame_map map;
    ASSERT_EQ_INT(iso_frame_resolve(m, &f, &map), ISO_OK);
    const double *ax = map.axes[map.roll_dof - 3];
    ASSERT_NEAR(fabs(ax[0] * t[0] + ax[1] * t[1] + ax[2] * t[2]), 1.0, 1e-12);
    for (int i = 0; i < 3; i++)
      for (int j = 0; j < 3; j++)
        ASSERT_NEAR(map.axes[i][0] * map.axes[j][0] + map.axes[i][1] * map.axes[j][1] +
                        map.axes[i][2] * map.axes[j][2],
                    (double)(i == j), 1e-12);
    iso_model_free(m);
  }
}

/* A random layout of n mounts with random axes on body J (not turned). */
typedef struct mounts {
  int n;
  double pos[MAXISO][3], k[MAXISO][3], A[MAXISO][3][3];
} mounts;

static void random_mounts(uint64_t *seed, mounts *u)
{
  u->n = 4 + (int)(test_rng_next(seed) % 5);
  for (int i = 0; i < u->n; i++) {
    for (int a = 0; a < 3; a++) {
      u->pos[i][a] = test_uniform(seed, -0.4, 0.4);
      u->k[i][a] = test_uniform(seed, 2e4, 9e4);
    }
    double R[3][3];
    euler(test_uniform(seed, -1, 1), test_uniform(seed, -1, 1), test_uniform(seed, -1, 1), R);
    for (int r = 0; r < 3; r++)
      for (int c = 0; c < 3; c++)
        u->A[i][r][c] = R[c][r]; /* axes = R^T */
  }
}

/* The layout u on inertia J, everything turned by Q (Q = I: as given). */
static iso_model *build(const mounts *u, const double J[3][3], const double Q[3][3])
{
  double JQ[3][3];
  congruence3(Q, J, JQ);
  iso_model *m = body(JQ, NULL);
  for (int i = 0; i < u->n; i++) {
    double p[3], RA[3][3], At[3][3], A[3][3];
    for (int a = 0; a < 3; a++)
      p[a] = Q[a][0] * u->pos[i][0] + Q[a][1] * u->pos[i][1] + Q[a][2] * u->pos[i][2];
    iso_isolator iso = {NULL, {p[0], p[1], p[2]}, {u->k[i][0], u->k[i][1], u->k[i][2]}, {0, 0, 0}};
    ASSERT_EQ_INT(iso_model_add_isolator(m, &iso), ISO_OK);
    /* local -> body R_i = A_i^T, turned: Q R_i; axes = (Q R_i)^T */
    for (int r = 0; r < 3; r++)
      for (int c = 0; c < 3; c++)
        At[r][c] = u->A[i][c][r];
    matmul3(Q, At, RA);
    for (int r = 0; r < 3; r++)
      for (int c = 0; c < 3; c++)
        A[r][c] = RA[c][r];
    ASSERT_EQ_INT(iso_model_set_isolator_axes(m, (size_t)i, A, 1e-9, NULL), ISO_OK);
  }
  return m;
}

static void frames_principal_equals_unrotated(void)
{
  uint64_t seed = 0x9e1au;
  iso_modal_work *w = iso_modal_work_new();
  for (int trial = 0; trial < 100; trial++) {
    double D[3][3] = {{0}}, Q[3][3], I[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    D[0][0] = test_uniform(&seed, 1.0, 2.0);
    D[1][1] = test_uniform(&seed, 3.0, 4.5);
    D[2][2] = test_uniform(&seed, 6.0, 8.0);
    /* Moderate angles: the principal axis nearest model axis a is R e_a. */
    euler(test_uniform(&seed, -0.5, 0.5), test_uniform(&seed, -0.5, 0.5),
          test_uniform(&seed, -0.5, 0.5), Q);
    mounts u;
    random_mounts(&seed, &u);
    iso_model *m0 = build(&u, D, I), *m1 = build(&u, D, Q);
    iso_modes r0, r1;
    ASSERT_EQ_INT(iso_modal_solve(w, m0, &r0), ISO_OK);
    ASSERT_EQ_INT(iso_modal_solve(w, m1, &r1), ISO_OK);
    iso_frame f = {ISO_FRAME_PRINCIPAL, {{0}}, 0, {0, 0, 0}};
    iso_frame_map map;
    ASSERT_EQ_INT(iso_frame_resolve(m1, &f, &map), ISO_OK);
    for (int i = 0; i < 3; i++)
      for (int k = 0; k < 3; k++)
        ASSERT_NEAR(map.axes[i][k], Q[k][i], 1e-10);
    double ked[6][6];
    iso_modes_ked_frame(&r1, &map, ked);
    for (int j = 0; j < 6; j++) {
      ASSERT_NEAR(r1.freq_hz[j], r0.freq_hz[j], 1e-10 * r0.freq_hz[5]);
      for (int k = 0; k < 6; k++)
        ASSERT_NEAR(ked[j][k], r0.ked[j][k], 1e-8);
    }
    iso_model_free(m0);
    iso_model_free(m1);
  }
  iso_modal_work_free(w);
}

static void frames_shares_sum_to_one(void)
{
  uint64_t seed = 0x5a4eu;
  iso_modal_work *w = iso_modal_work_new();
  for (int trial = 0; trial < 100; trial++) {
    double D[3][3] = {{2.385, 0.31, -0.2}, {0.31, 4.17, 0.12}, {-0.2, 0.12, 6.6}};
    double I[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, R[3][3];
    mounts u;
    random_mounts(&seed, &u);
    iso_model *m = build(&u, D, I);
    double c[3] = {0, 1, 0};
    ASSERT_EQ_INT(iso_model_set_crank_axis(m, c), ISO_OK);
    iso_modes r;
    ASSERT_EQ_INT(iso_modal_solve(w, m, &r), ISO_OK);
    euler(test_uniform(&seed, -PI, PI), test_uniform(&seed, -1.5, 1.5),
          test_uniform(&seed, -PI, PI), R);
    iso_frame frames[4] = {{ISO_FRAME_MODEL, {{0}}, 0, {0, 0, 0}},
                           {ISO_FRAME_PRINCIPAL, {{0}}, 0, {0, 0, 0}},
                           {ISO_FRAME_TRA, {{0}}, 0, {0, 0, 0}},
                           {ISO_FRAME_AXES, {{0}}, 1, {0, 0, 0}}};
    memcpy(frames[3].axes, R, sizeof R);
    for (int a = 0; a < 3; a++)
      frames[3].origin[a] = test_uniform(&seed, -0.7, 0.7);
    for (int fi = 0; fi < 4; fi++) {
      iso_frame_map map;
      double ked[6][6];
      ASSERT_EQ_INT(iso_frame_resolve(m, &frames[fi], &map), ISO_OK);
      iso_modes_ked_frame(&r, &map, ked);
      for (int j = 0; j < 6; j++) {
        double s = 0, big = 0;
        for (int k = 0; k < 6; k++) {
          s += ked[j][k];
          big = fmax(big, fabs(ked[j][k]));
          if (fi == 0)
            ASSERT_NEAR(ked[j][k], r.ked[j][k], 8 * DBL_EPSILON);
        }
        ASSERT_NEAR(s, 1.0, 64 * 6 * DBL_EPSILON * fmax(1.0, big));
      }
    }
    iso_model_free(m);
  }
  iso_modal_work_free(w);
}

/* Four equal mounts at (+-a, y0, +-c) about a body turned by Q: symmetric
 * about the TRA, so the roll about it is a mode: the tra goal's value is 1. */
static const char *tra_text(char *buf, size_t n, const double Q[3][3], const char *goal)
{
  double D[3][3] = {{3.1, 0, 0}, {0, 5.3, 0}, {0, 0, 4.4}}, J[3][3];
  congruence3(Q, D, J);
  int len = snprintf(buf, n,
                     "units: SI\nbody:\n  mass: 120\n  inertia: {tensor: [[%.17g, %.17g, %.17g], "
                     "[%.17g, %.17g, %.17g], [%.17g, %.17g, %.17g]]}\n  crank_axis: [%.17g, "
                     "%.17g, %.17g]\nisolators:\n",
                     J[0][0], J[0][1], J[0][2], J[1][0], J[1][1], J[1][2], J[2][0], J[2][1],
                     J[2][2], Q[0][1], Q[1][1], Q[2][1]);
  for (int i = 0; i < 4; i++) {
    double p[3] = {i & 1 ? 0.25 : -0.25, 0.05, i & 2 ? 0.18 : -0.18}, q[3];
    for (int a = 0; a < 3; a++)
      q[a] = Q[a][0] * p[0] + Q[a][1] * p[1] + Q[a][2] * p[2];
    len += snprintf(buf + len, n - (size_t)len,
                    "  - {position: [%.17g, %.17g, %.17g], stiffness: [3e5, 3e5, 3e5]}\n", q[0],
                    q[1], q[2]);
  }
  snprintf(buf + len, n - (size_t)len,
           "design:\n  variables:\n    - {name: k, set: [\"*.kx\"], bounds: [1e5, 9e5], start: "
           "3e5}\n  goals:\n    - %s\n",
           goal);
  return buf;
}

static void frames_tra_goal_symmetric(void)
{
  uint64_t seed = 0x71a0u;
  for (int trial = 0; trial < 20; trial++) {
    double Q[3][3];
    euler(test_uniform(&seed, -0.4, 0.4), test_uniform(&seed, -0.4, 0.4),
          test_uniform(&seed, -0.4, 0.4), Q);
    char text[4096];
    iso_problem *p = load_text(tra_text(text, sizeof text, Q, "tra: {min_fraction: 0.95}"));
    if (!p)
      return;
    const iso_design *d = iso_problem_design(p);
    iso_objective *o = iso_objective_new(iso_problem_model(p), d, 0);
    double x[1] = {3e5};
    iso_evaluation ev;
    iso_objective_eval(o, x, NULL, &ev);
    ASSERT_EQ_INT(ev.status, ISO_OK);
    ASSERT_NEAR(ev.goal[0].value, 1.0, 1e-10);
    ASSERT_TRUE(ev.goal[0].satisfied);
    iso_objective_free(o);
    iso_problem_free(p);
  }
}

static void frames_elastic_centre_symmetric(void)
{
  uint64_t seed = 0xec01u;
  for (int trial = 0; trial < 100; trial++) {
    double J[3][3] = {{2.385, 0, 0}, {0, 3.17, 0}, {0, 0, 4.41}};
    iso_model *m = body(J, NULL);
    double cg[3], ctr[3], R[3][3], A[3][3];
    for (int a = 0; a < 3; a++) {
      cg[a] = test_uniform(&seed, -0.2, 0.2);
      ctr[a] = test_uniform(&seed, -0.3, 0.3);
    }
    iso_model_set_cg(m, cg);
    euler(test_uniform(&seed, -1, 1), test_uniform(&seed, -1, 1), test_uniform(&seed, -1, 1), R);
    for (int r = 0; r < 3; r++)
      for (int c = 0; c < 3; c++)
        A[r][c] = R[c][r];
    double k[3] = {test_uniform(&seed, 1e4, 5e4), test_uniform(&seed, 1e4, 5e4),
                   test_uniform(&seed, 1e4, 5e4)};
    double h = test_uniform(&seed, -0.1, 0.1);
    for (int i = 0; i < 4; i++) {
      double off[3] = {i & 1 ? 0.3 : -0.3, i & 2 ? 0.2 : -0.2, i == 1 || i == 2 ? h : -h};
      iso_isolator iso = {NULL, {ctr[0] + off[0], ctr[1] + off[1], ctr[2] + off[2]},
                          {k[0], k[1], k[2]}, {0, 0, 0}};
      ASSERT_EQ_INT(iso_model_add_isolator(m, &iso), ISO_OK);
      ASSERT_EQ_INT(iso_model_set_isolator_axes(m, (size_t)i, A, 1e-9, NULL), ISO_OK);
    }
    double K[6][6], e[3], res;
    iso_model_stiffness_matrix(m, K);
    ASSERT_EQ_INT(iso_elastic_centre(K, cg, e, &res), ISO_OK);
    for (int a = 0; a < 3; a++)
      ASSERT_NEAR(e[a], ctr[a], 1e-12);
    ASSERT_TRUE(res <= ISO_ELASTIC_CENTRE_TOLERANCE);
    /* One mount made stiffer along another axis: no point decouples. */
    ASSERT_EQ_INT(iso_model_set_field(m, 0, ISO_FIELD_KX, 3.7 * k[0]), ISO_OK);
    iso_model_stiffness_matrix(m, K);
    ASSERT_EQ_INT(iso_elastic_centre(K, cg, e, &res), ISO_OK);
    ASSERT_TRUE(res > 1e-3);
    iso_model_free(m);
  }
}

/* Analytic gradient of a framed decoupling goal and of a tra goal against
 * central differences of the goal's violation. */
static void frames_goal_gradient_fd(void)
{
  uint64_t seed = 0x6ad1u;
  const char *goals[] = {"decoupling: {min_fraction: 0.999, frame: principal}",
                         "tra: {min_fraction: 0.999}",
                         "decoupling: {min_fraction: 0.999, dofs: [z, rx], frame: {axes: "
                         "[[0.8, 0.6, 0], [-0.6, 0.8, 0], [0, 0, 1]], origin: [0.1, 0, 0.2]}}"};
  int checked = 0;
  for (int gi = 0; gi < 3; gi++)
    for (int trial = 0; trial < 8; trial++) {
      double Q[3][3];
      euler(test_uniform(&seed, -0.4, 0.4), test_uniform(&seed, -0.4, 0.4),
            test_uniform(&seed, -0.4, 0.4), Q);
      char text[4096];
      tra_text(text, sizeof text, Q, goals[gi]);
      /* Variables that break the symmetry: one mount's position and stiffness. */
      char *dv = strstr(text, "  variables:\n");
      snprintf(dv, sizeof text - (size_t)(dv - text),
               "  variables:\n    - {name: a, set: [I1.x], bounds: [-0.4, 0.2], start: %.17g}\n"
               "    - {name: b, set: [I2.kz], bounds: [1e5, 9e5], start: %.17g}\n"
               "    - {name: c, set: [I3.z], bounds: [-0.4, 0.4], start: %.17g}\n"
               "  goals:\n    - %s\n",
               test_uniform(&seed, -0.35, -0.1), test_uniform(&seed, 2e5, 6e5),
               test_uniform(&seed, -0.3, 0.3), goals[gi]);
      iso_problem *p = load_text(text);
      if (!p)
        return;
      const iso_design *d = iso_problem_design(p);
      iso_objective *o = iso_objective_new(iso_problem_model(p), d, 1);
      double x[3], gr[3];
      for (size_t i = 0; i < 3; i++)
        x[i] = iso_design_variable(d, i)->start;
      iso_objective_constraint(o, 0, x, gr); /* the worst item's gradient, met or not */
      for (size_t i = 0; i < 3; i++) {
        const iso_variable *v = iso_design_variable(d, i);
        double h = 1e-6 * (v->hi - v->lo), xp[3], xm[3];
        memcpy(xp, x, sizeof x);
        memcpy(xm, x, sizeof x);
        xp[i] += h;
        xm[i] -= h;
        double fd = (iso_objective_constraint(o, 0, xp, NULL) -
                     iso_objective_constraint(o, 0, xm, NULL)) /
                    (2 * h);
        double scale = fmax(fabs(fd), fabs(gr[i]));
        if (scale * (v->hi - v->lo) < 1e-7)
          continue; /* flat */
        ASSERT_NEAR(gr[i], fd, 1e-4 * scale + 1e-9 / (v->hi - v->lo));
        checked++;
      }
      iso_objective_free(o);
      iso_problem_free(p);
    }
  ASSERT_TRUE(checked > 30);
}

static const test_case cases[] = {
    {"frames_tra_diagonal_is_crank", frames_tra_diagonal_is_crank},
    {"frames_tra_known_angle", frames_tra_known_angle},
    {"frames_tra_random_parallel", frames_tra_random_parallel},
    {"frames_principal_equals_unrotated", frames_principal_equals_unrotated},
    {"frames_shares_sum_to_one", frames_shares_sum_to_one},
    {"frames_tra_goal_symmetric", frames_tra_goal_symmetric},
    {"frames_elastic_centre_symmetric", frames_elastic_centre_symmetric},
    {"frames_goal_gradient_fd", frames_goal_gradient_fd},
};

TEST_MAIN(cases)
