/*
 * test_loads.c - loads on the body and transmitted forces against known
 * answers: the rotation M / k_theta of a symmetric layout under a static
 * torque; the closed-form shares of a force off the CG; static equilibrium
 * (the isolators' forces and moments sum to the applied load) on seeded
 * random layouts and loads; the SDOF force transmissibility
 * |k + i c w| / |k - m w^2 + i c w| (and with a loss factor); the identity
 * "force into the structure = -M times the body's absolute acceleration"
 * for base input (sine, psd, half-sine) on random coupled layouts; base-input
 * mount forces against a direct complex solve of the physical system.
 */
#include <complex.h>
#include <lapacke.h>

#include "isolayout.h"
#include "test.h"

#define PI 3.14159265358979323846

/* Four isolators at (+-a, 0, +-c) in the CG plane (SI): every DOF
 * decoupled. */
static const double A_ = 0.31, C_ = 0.23;
static iso_model *plane_layout(double mass, const double k[3], double zeta)
{
  iso_model *m = iso_model_new(ISO_UNITS_SI);
  iso_model_set_mass(m, mass);
  double J[3][3] = {{2.385, 0, 0}, {0, 3.17, 0}, {0, 0, 2.71}};
  iso_model_set_inertia(m, J);
  const double pos[4][2] = {{A_, C_}, {A_, -C_}, {-A_, C_}, {-A_, -C_}};
  for (int i = 0; i < 4; i++) {
    iso_isolator iso = {NULL, {pos[i][0], 0, pos[i][1]}, {k[0], k[1], k[2]}, {0, 0, 0}};
    iso_model_add_isolator(m, &iso);
  }
  double z[6] = {zeta, zeta, zeta, zeta, zeta, zeta};
  iso_model_set_damping(m, z);
  return m;
}

static void solve(const iso_model *m, iso_modes *md)
{
  iso_modal_work *w = iso_modal_work_new();
  ASSERT_EQ_INT(iso_modal_solve(w, m, md), ISO_OK);
  iso_modal_work_free(w);
}

static iso_environment static_load(const double F[3], const double M[3], const double *at)
{
  iso_environment e;
  memset(&e, 0, sizeof e);
  e.name = "load";
  e.kind = ISO_ENV_STATIC;
  e.axis = -1;
  e.has_load = 1;
  memcpy(e.force, F, sizeof e.force);
  memcpy(e.moment, M, sizeof e.moment);
  if (at) {
    e.has_at = 1;
    memcpy(e.at, at, sizeof e.at);
  }
  return e;
}

/* A static torque on the symmetric layout: theta = M / k_theta, k_theta =
 * sum of k r^2 over the springs that the rotation stretches (the seed's
 * kinematics: rx stretches y and z springs by -c rx and b rx, ...). */
static void static_torque_symmetric(void)
{
  const double k[3] = {31000, 47000, 39000};
  iso_model *m = plane_layout(12.5, k, 0.05);
  iso_modes md;
  solve(m, &md);
  const double F[3] = {0, 0, 0}, M[3] = {23.85, -41.7, 17.3};
  iso_environment e = static_load(F, M, NULL);
  iso_env_result r;
  ASSERT_EQ_INT(iso_env_analyze(m, &md, NULL, &e, NULL, 0, &r), ISO_OK);
  ASSERT_EQ_INT(r.input, ISO_INPUT_LOAD);
  double kx = 4 * k[1] * C_ * C_;                 /* rx: y springs at z = +-c (y = 0) */
  double ky = 4 * (k[0] * C_ * C_ + k[2] * A_ * A_); /* ry: x springs at z, z springs at x */
  double kz = 4 * k[1] * A_ * A_;                 /* rz: y springs at x = +-a */
  ASSERT_REL(r.cg[3], M[0] / kx, 1e-12);
  ASSERT_REL(r.cg[4], M[1] / ky, 1e-12);
  ASSERT_REL(r.cg[5], M[2] / kz, 1e-12);
  for (int d = 0; d < 3; d++)
    ASSERT_NEAR(r.cg[d], 0, 1e-15);
  /* The structure takes the torque and no net force. */
  for (int a = 0; a < 3; a++) {
    ASSERT_NEAR(r.transmitted[a], 0, 1e-12);
    ASSERT_REL(r.transmitted[3 + a], M[a], 1e-12);
  }
  iso_env_result_free(&r);
  iso_model_free(m);
}

/* A force Fx at (0, h, 0) on the symmetric layout: x = Fx / 4 kx and the
 * moment -h Fx about z, rz = -h Fx / (4 ky a^2); the isolator at x = +-a
 * takes ky (+-a) rz along y and Fx / 4 along x.  A force Fy through
 * isolator 1's spring line (at its position) adds Fy / 4 to each y spring
 * and the moments Fy a about z and -Fy c about x. */
static void static_force_off_cg(void)
{
  const double k[3] = {31000, 47000, 39000}, h = 0.137, Fx = 238.5, Fy = -117.0;
  iso_model *m = plane_layout(12.5, k, 0.05);
  iso_modes md;
  solve(m, &md);
  const double F[3] = {Fx, 0, 0}, M[3] = {0, 0, 0}, at[3] = {0, h, 0};
  iso_environment e = static_load(F, M, at);
  iso_env_result r;
  ASSERT_EQ_INT(iso_env_analyze(m, &md, NULL, &e, NULL, 0, &r), ISO_OK);
  double rz = -h * Fx / (4 * k[1] * A_ * A_);
  ASSERT_REL(r.cg[0], Fx / (4 * k[0]), 1e-12);
  ASSERT_REL(r.cg[5], rz, 1e-12);
  for (size_t i = 0; i < 4; i++) {
    double xi = i < 2 ? A_ : -A_;
    ASSERT_REL(r.iso[i].transmitted_model[0], Fx / 4, 1e-12);
    ASSERT_REL(r.iso[i].transmitted_model[1], k[1] * xi * rz, 1e-12);
    ASSERT_REL(r.iso[i].transmitted[1], r.iso[i].force[1], 0);
  }
  iso_env_result_free(&r);
  const double F2[3] = {0, Fy, 0}, at2[3] = {A_, 0, C_};
  e = static_load(F2, M, at2);
  ASSERT_EQ_INT(iso_env_analyze(m, &md, NULL, &e, NULL, 0, &r), ISO_OK);
  double y = Fy / (4 * k[1]), rx = -Fy * C_ / (4 * k[1] * C_ * C_),
         rzz = Fy * A_ / (4 * k[1] * A_ * A_);
  for (size_t i = 0; i < 4; i++) {
    double xi = i < 2 ? A_ : -A_, zi = i % 2 == 0 ? C_ : -C_;
    /* v = y + a rz - c rx */
    ASSERT_REL(r.iso[i].transmitted_model[1], k[1] * (y + xi * rzz - zi * rx), 1e-12);
  }
  /* isolator 1, on the force's line, takes Fy / 4 + Fy / 4 + Fy / 4 */
  ASSERT_REL(r.iso[0].transmitted_model[1], 0.75 * Fy, 1e-12);
  iso_env_result_free(&r);
  iso_model_free(m);
}

/* R = Rz Ry Rx (degrees), the default rotation order, built here. */
static void rot3(const double deg[3], double R[3][3])
{
  double cx = cos(deg[0] * PI / 180), sx = sin(deg[0] * PI / 180);
  double cy = cos(deg[1] * PI / 180), sy = sin(deg[1] * PI / 180);
  double cz = cos(deg[2] * PI / 180), sz = sin(deg[2] * PI / 180);
  double Rx[3][3] = {{1, 0, 0}, {0, cx, -sx}, {0, sx, cx}};
  double Ry[3][3] = {{cy, 0, sy}, {0, 1, 0}, {-sy, 0, cy}};
  double Rz[3][3] = {{cz, -sz, 0}, {sz, cz, 0}, {0, 0, 1}};
  double T[3][3];
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) {
      T[i][j] = 0;
      for (int l = 0; l < 3; l++)
        T[i][j] += Ry[i][l] * Rx[l][j];
    }
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) {
      R[i][j] = 0;
      for (int l = 0; l < 3; l++)
        R[i][j] += Rz[i][l] * T[l][j];
    }
}

/* A seeded random coupled layout of n isolators (SI), rotated, with
 * static stiffness (a dynamic factor) and loss factors when asked. */
static iso_model *random_layout(uint64_t *seed, size_t n, int extras)
{
  iso_model *m = iso_model_new(ISO_UNITS_SI);
  iso_model_set_mass(m, test_uniform(seed, 5, 40));
  double J[3][3] = {{test_uniform(seed, 0.3, 2), 0, 0}, {0, test_uniform(seed, 0.3, 2), 0},
                    {0, 0, test_uniform(seed, 0.3, 2)}};
  iso_model_set_inertia(m, J);
  double cg[3] = {test_uniform(seed, -0.05, 0.05), test_uniform(seed, -0.05, 0.05),
                  test_uniform(seed, -0.05, 0.05)};
  iso_model_set_cg(m, cg);
  for (size_t i = 0; i < n; i++) {
    iso_isolator iso = {NULL,
                        {test_uniform(seed, -0.4, 0.4), test_uniform(seed, -0.3, -0.1),
                         test_uniform(seed, -0.4, 0.4)},
                        {test_uniform(seed, 2e4, 9e4), test_uniform(seed, 2e4, 9e4),
                         test_uniform(seed, 2e4, 9e4)},
                        {test_uniform(seed, -40, 40), test_uniform(seed, -40, 40),
                         test_uniform(seed, -40, 40)}};
    iso_model_add_isolator(m, &iso);
    if (extras) {
      ASSERT_EQ_INT(iso_model_set_isolator_static(m, i, NULL, test_uniform(seed, 1, 1.8)),
                    ISO_OK);
      ASSERT_EQ_INT(iso_model_set_isolator_loss_factor(m, i, test_uniform(seed, 0, 0.3)),
                    ISO_OK);
    }
  }
  double z[6];
  for (int j = 0; j < 6; j++)
    z[j] = test_uniform(seed, 0.02, 0.15);
  iso_model_set_damping(m, z);
  return m;
}

/* Static equilibrium: sum f_i = m a + F and sum r_i x f_i = M + (at - cg)
 * x F on seeded random layouts, loads and points; the local-axis forces
 * rotate into the model-frame ones. */
static void static_equilibrium_random(void)
{
  uint64_t seed = 2385;
  for (int trial = 0; trial < 40; trial++) {
    size_t n = 3 + (size_t)(trial % 5);
    iso_model *m = random_layout(&seed, n, trial % 2);
    iso_modes md;
    solve(m, &md);
    double F[3], M[3], at[3], g[3];
    for (int a = 0; a < 3; a++) {
      F[a] = test_uniform(&seed, -300, 300);
      M[a] = test_uniform(&seed, -40, 40);
      at[a] = test_uniform(&seed, -0.5, 0.5);
      g[a] = trial % 3 ? test_uniform(&seed, -4, 4) : 0;
    }
    iso_environment e = static_load(F, M, at);
    memcpy(e.load_g, g, sizeof g);
    iso_env_result r;
    ASSERT_EQ_INT(iso_env_analyze(m, &md, NULL, &e, NULL, 0, &r), ISO_OK);
    double cg[3], mass = iso_model_mass(m);
    iso_model_get_cg(m, cg);
    double want[6], r0[3] = {at[0] - cg[0], at[1] - cg[1], at[2] - cg[2]};
    for (int a = 0; a < 3; a++)
      want[a] = F[a] + mass * g[a] * 9.80665;
    want[3] = M[0] + r0[1] * F[2] - r0[2] * F[1];
    want[4] = M[1] + r0[2] * F[0] - r0[0] * F[2];
    want[5] = M[2] + r0[0] * F[1] - r0[1] * F[0];
    double sum[6] = {0, 0, 0, 0, 0, 0}, scale = 0;
    for (size_t i = 0; i < n; i++) {
      iso_isolator iso;
      iso_model_get_isolator(m, i, &iso);
      const double *f = r.iso[i].transmitted_model;
      double ri[3] = {iso.position[0] - cg[0], iso.position[1] - cg[1], iso.position[2] - cg[2]};
      for (int a = 0; a < 3; a++) {
        sum[a] += f[a];
        scale = fmax(scale, fabs(f[a]));
      }
      sum[3] += ri[1] * f[2] - ri[2] * f[1];
      sum[4] += ri[2] * f[0] - ri[0] * f[2];
      sum[5] += ri[0] * f[1] - ri[1] * f[0];
      double R[3][3];
      rot3(iso.rotation_deg, R);
      for (int a = 0; a < 3; a++) {
        double fa = 0;
        for (int l = 0; l < 3; l++)
          fa += R[a][l] * r.iso[i].transmitted[l];
        ASSERT_NEAR(fa, f[a], 1e3 * DBL_EPSILON * scale);
      }
    }
    double tol = 1e3 * DBL_EPSILON * (double)n * scale;
    for (int a = 0; a < 6; a++) {
      ASSERT_NEAR(sum[a], want[a], tol);
      ASSERT_NEAR(r.transmitted[a], want[a], tol);
    }
    iso_env_result_free(&r);
    iso_model_free(m);
  }
}

/* The SDOF along y of the symmetric layout: m, K = 4 ky, c = 2 zeta
 * sqrt(K m), eta on every isolator. */
static void sdof_force_transmissibility(void)
{
  const double k[3] = {31000, 47000, 39000}, mass = 12.5;
  for (int v = 0; v < 2; v++) {
    double zeta = v == 0 ? 0.07 : 0, eta = v == 0 ? 0 : 0.13;
    iso_model *m = plane_layout(mass, k, zeta);
    for (size_t i = 0; i < 4; i++)
      iso_model_set_isolator_loss_factor(m, i, eta);
    iso_modes md;
    solve(m, &md);
    double K = 4 * k[1], c = 2 * zeta * sqrt(K * mass), F0 = 23.85;
    double fn = sqrt(K / mass) / (2 * PI);
    const double ratios[] = {1e-4, 0.5, 0.93, 1.0, 1.7, 6.0};
    for (size_t q = 0; q < sizeof ratios / sizeof ratios[0]; q++) {
      double f = ratios[q] * fn, w = 2 * PI * f;
      double complex kc = K * (1 + I * eta) + I * c * w;
      double complex X = F0 / (kc - mass * w * w);
      double tr = cabs(kc) / cabs(kc - mass * w * w);
      /* the library's frf of a load */
      double W[6], xr[6], xi[6], tre[6], tim[6];
      iso_load_at_cg(m, (double[3]){0, F0, 0}, NULL, NULL, W);
      ASSERT_EQ_INT(iso_load_frf(m, &md, (double[6]){zeta, zeta, zeta, zeta, zeta, zeta}, W,
                                 f, xr, xi, tre, tim),
                    ISO_OK);
      ASSERT_REL(hypot(xr[1], xi[1]), cabs(X), 1e-10);
      ASSERT_REL(hypot(tre[1], tim[1]) / F0, tr, 1e-10);
      if (q == 0)
        ASSERT_NEAR(hypot(tre[1], tim[1]) / F0, 1.0, 1e-7);
      /* a sine environment driven by the load at f */
      iso_environment e;
      memset(&e, 0, sizeof e);
      e.name = "sine";
      e.kind = ISO_ENV_SINE;
      e.axis = -1;
      e.input = ISO_INPUT_LOAD;
      e.has_load = 1;
      e.force[1] = F0;
      e.n = 1;
      e.f_hz = &f;
      iso_env_result r;
      ASSERT_EQ_INT(iso_env_analyze(m, &md, (double[6]){zeta, zeta, zeta, zeta, zeta, zeta},
                                    &e, NULL, 0, &r),
                    ISO_OK);
      ASSERT_REL(r.transmitted[1], tr * F0, 1e-10);
      ASSERT_REL(r.transmitted_force, tr * F0, 1e-10);
      ASSERT_REL(r.cg[1], w * w * cabs(X) / 9.80665, 1e-10);
      /* each isolator passes |k (1 + i eta)| |X| */
      for (size_t i = 0; i < 4; i++) {
        ASSERT_REL(r.iso[i].deflection[1], cabs(X), 1e-10);
        ASSERT_REL(r.iso[i].transmitted[1], k[1] * hypot(1, eta) * cabs(X), 1e-10);
        ASSERT_REL(r.iso[i].transmitted_model[1], k[1] * hypot(1, eta) * cabs(X), 1e-10);
      }
      iso_env_result_free(&r);
    }
    iso_model_free(m);
  }
}

/* Base input: what the isolators and dampers pass into the structure is
 * what holds the body, -M times its absolute acceleration (force and
 * moment about the CG), for any layout; sine at one frequency, psd (RMS),
 * half-sine (peaks).  And the isolators' model-frame forces against a
 * direct complex solve of (K + i K_eta - w^2 M + i w C) X = -M e_d. */
static void base_forces_direct(void)
{
  uint64_t seed = 771;
  for (int trial = 0; trial < 20; trial++) {
    iso_model *m = random_layout(&seed, 4 + (size_t)(trial % 3), 1);
    iso_modes md;
    solve(m, &md);
    double zeta[6];
    iso_model_get_damping(m, zeta);
    int d = trial % 3;
    double f = test_uniform(&seed, 0.5, 2.0) * md.freq_hz[trial % 6], Ag = 2.385;
    iso_environment e;
    memset(&e, 0, sizeof e);
    e.name = "sine";
    e.kind = ISO_ENV_SINE;
    e.axis = d;
    e.amplitude_g = Ag;
    e.n = 1;
    e.f_hz = &f;
    iso_env_result r;
    ASSERT_EQ_INT(iso_env_analyze(m, &md, zeta, &e, NULL, 0, &r), ISO_OK);
    /* the direct solve */
    const double w = 2 * PI * f, a = Ag * 9.80665;
    double KE[6][6];
    iso_model_loss_matrix(m, KE);
    lapack_complex_double Am[36], b[6];
    lapack_int ipiv[6];
    for (int i = 0; i < 6; i++) {
      for (int j = 0; j < 6; j++) {
        double cij = 0; /* C = M Phi diag(2 zeta w) Phi^T M */
        for (int q = 0; q < 6; q++) {
          double mi = 0, mj = 0;
          for (int l = 0; l < 6; l++) {
            mi += md.mass[i][l] * md.shape[q][l];
            mj += md.mass[j][l] * md.shape[q][l];
          }
          cij += mi * mj * 2 * zeta[q] * sqrt(md.lambda[q]);
        }
        Am[6 * i + j] = md.stiffness[i][j] - w * w * md.mass[i][j] + I * (KE[i][j] + w * cij);
      }
      b[i] = -md.mass[i][d] * a;
    }
    ASSERT_EQ_INT(LAPACKE_zgesv(LAPACK_ROW_MAJOR, 6, 1, Am, 6, ipiv, b, 1), 0);
    double cg[3];
    iso_model_get_cg(m, cg);
    for (size_t i = 0; i < iso_model_isolator_count(m); i++) {
      iso_isolator iso;
      iso_model_get_isolator(m, i, &iso);
      double R[3][3], ri[3];
      rot3(iso.rotation_deg, R);
      for (int l = 0; l < 3; l++)
        ri[l] = iso.position[l] - cg[l];
      double complex dl[3] = {b[0] + b[4] * ri[2] - b[5] * ri[1], b[1] + b[5] * ri[0] - b[3] * ri[2],
                              b[2] + b[3] * ri[1] - b[4] * ri[0]};
      double eta = iso_model_isolator_loss_factor(m, i);
      for (int p = 0; p < 3; p++) {
        double complex fp = 0;
        for (int l = 0; l < 3; l++) { /* R diag(k (1 + i eta)) R^T delta */
          double complex loc = 0;
          for (int q = 0; q < 3; q++)
            loc += R[q][l] * dl[q];
          fp += R[p][l] * iso.stiffness[l] * (1 + I * eta) * loc;
        }
        ASSERT_REL(r.iso[i].transmitted_model[p], cabs(fp), 1e-8);
      }
    }
    /* the total holds the body: T = -M A_abs = (K + i K_eta + i w C) X */
    double mass = iso_model_mass(m);
    for (int p = 0; p < 3; p++)
      ASSERT_REL(r.transmitted[p], mass * r.cg[p] * 9.80665, 1e-8);
    iso_env_result_free(&r);
    /* the same identity for a half-sine, peak against peak (the same samples) */
    iso_environment h;
    memset(&h, 0, sizeof h);
    h.name = "shock";
    h.kind = ISO_ENV_HALF_SINE;
    h.axis = d;
    h.peak_g = 11.7;
    h.duration_s = 0.3 / md.freq_hz[0];
    ASSERT_EQ_INT(iso_env_analyze(m, &md, zeta, &h, NULL, 0, &r), ISO_OK);
    ASSERT_REL(r.transmitted[d], mass * r.cg[d] * 9.80665, 1e-6);
    iso_env_result_free(&r);
    iso_model_free(m);
  }
}

/* A flat force PSD S (N^2/Hz along y) on the SDOF: RMS of the force into
 * the structure = sqrt(integral |TR|^2 S df) and of the deflection sqrt(
 * integral |1 / (k - m w^2 + i c w)|^2 S df), Simpson's rule on a fine log
 * grid here. */
static void psd_load_sdof(void)
{
  const double k[3] = {31000, 47000, 39000}, mass = 12.5, S = 3.7;
  for (int v = 0; v < 2; v++) {
    double zeta = v == 0 ? 0.05 : 0.01, eta = v == 0 ? 0 : 0.2;
    iso_model *m = plane_layout(mass, k, zeta);
    for (size_t i = 0; i < 4; i++)
      iso_model_set_isolator_loss_factor(m, i, eta);
    iso_modes md;
    solve(m, &md);
    double K = 4 * k[1], c = 2 * zeta * sqrt(K * mass);
    double fn = sqrt(K / mass) / (2 * PI);
    const double f[2] = {fn / 20, fn * 20}, val[2] = {S, S};
    iso_environment e;
    memset(&e, 0, sizeof e);
    e.name = "road";
    e.kind = ISO_ENV_PSD;
    e.axis = -1;
    e.input = ISO_INPUT_LOAD;
    e.has_load = 1;
    e.force[1] = 1;
    e.n = 2;
    e.f_hz = f;
    e.value = val;
    iso_env_result r;
    ASSERT_EQ_INT(iso_env_analyze(m, &md, (double[6]){zeta, zeta, zeta, zeta, zeta, zeta}, &e,
                                  NULL, 0, &r),
                  ISO_OK);
    const size_t n = 400000; /* even */
    double la = log(f[0]), lb = log(f[1]), h = (lb - la) / (double)n, st = 0, sx = 0;
    for (size_t q = 0; q <= n; q++) {
      double fq = exp(la + h * (double)q), w = 2 * PI * fq;
      double complex kc = K * (1 + I * eta) + I * c * w, den = kc - mass * w * w;
      double wt = (q == 0 || q == n) ? 1 : q % 2 ? 4 : 2;
      st += wt * fq * S * creal(kc * conj(kc)) / creal(den * conj(den));
      sx += wt * fq * S / creal(den * conj(den));
    }
    st *= h / 3;
    sx *= h / 3;
    ASSERT_REL(r.transmitted[1], sqrt(st), 1e-8);
    ASSERT_REL(r.iso[0].deflection[1], sqrt(sx), 1e-8);
    ASSERT_REL(r.iso[0].transmitted[1], k[1] * hypot(1, eta) * sqrt(sx), 1e-8);
    iso_env_result_free(&r);
    iso_model_free(m);
  }
}

/* mount_force and transmitted_force goals: their values against the
 * closed forms of the symmetric layout (a torque Mz: each isolator takes
 * Mz / (4 a) along y; a force and gravity: the total is their sum), then
 * the goals written and read back. */
static const char goal_problem[] =
    "units: SI\n"
    "body: {mass: 12.5, inertia: [2.385, 3.17, 2.71]}\n"
    "defaults: {stiffness: [31000, 47000, 39000]}\n"
    "isolators:\n"
    "  - {name: I1, position: [0.31, 0, 0.23]}\n"
    "  - {name: I2, position: [0.31, 0, -0.23]}\n"
    "  - {name: I3, position: [-0.31, 0, 0.23]}\n"
    "  - {name: I4, position: [-0.31, 0, -0.23]}\n"
    "damping: {ratio: 0.05}\n"
    "environments:\n"
    "  - {name: torque, kind: static, moment: [0, 0, 40]}\n"
    "  - {name: push, kind: static, g: [0, -1, 0], force: [100, 0, 0], at: [0, 0.137, 0]}\n"
    "design:\n"
    "  variables:\n"
    "    - {name: ky, set: [\"*.ky\"], bounds: [20000, 90000], start: 47000}\n"
    "  goals:\n"
    "    - mount_force: {environment: torque, max: 100}\n"
    "    - mount_force: {environment: torque, isolator: I3, axis: x, max: 100}\n"
    "    - transmitted_force: {environment: push, max: 1000}\n";

static void goal_values(const iso_problem *p, double v[3])
{
  const iso_design *d = iso_problem_design(p);
  iso_objective *o = iso_objective_new(iso_problem_model(p), d, 0);
  ASSERT_TRUE(o != NULL);
  if (!o)
    return;
  double x = 47000;
  iso_evaluation ev;
  iso_objective_eval(o, &x, NULL, &ev);
  ASSERT_EQ_INT(ev.n_goals, 3);
  for (size_t g = 0; g < 3 && g < ev.n_goals; g++)
    v[g] = ev.goal[g].value;
  iso_objective_free(o);
}

static void goals_mount_and_transmitted(void)
{
  iso_problem *p = NULL;
  iso_diag diag;
  ASSERT_EQ_INT(iso_problem_load_string("goals.yaml", goal_problem, strlen(goal_problem), &p,
                                        &diag),
                ISO_OK);
  if (!p)
    return;
  double v[3] = {0, 0, 0};
  goal_values(p, v);
  ASSERT_REL(v[0], 40 / (4 * A_), 1e-12);
  ASSERT_NEAR(v[1], 0, 1e-12); /* a torque about z bends no x spring */
  ASSERT_REL(v[2], hypot(100, 12.5 * 9.80665), 1e-12);
  /* written and read back: the same goals, the same values */
  char *buf = NULL;
  size_t len = 0;
  FILE *f = open_memstream(&buf, &len);
  ASSERT_TRUE(f != NULL);
  if (!f) {
    iso_problem_free(p);
    return;
  }
  ASSERT_EQ_INT(iso_problem_write(f, iso_problem_model(p), iso_problem_design(p), NULL), ISO_OK);
  ASSERT_EQ_INT(iso_problem_write_environments(f, p), ISO_OK);
  fclose(f);
  iso_problem *q = NULL;
  ASSERT_EQ_INT(iso_problem_load_string("written.yaml", buf, len, &q, &diag), ISO_OK);
  if (q) {
    ASSERT_TRUE(strstr(buf, "isolator: \"I3\", axis: x") != NULL ||
                strstr(buf, "isolator: I3, axis: x") != NULL);
    double w[3] = {1, 1, 1};
    goal_values(q, w);
    for (int g = 0; g < 3; g++)
      ASSERT_REL(w[g], v[g], 0);
    iso_problem_free(q);
  } else {
    fprintf(stderr, "%s\n", buf);
  }
  free(buf);
  iso_problem_free(p);
}

static const test_case cases[] = {
    {"goals_mount_and_transmitted", goals_mount_and_transmitted},
    {"psd_load_sdof", psd_load_sdof},
    {"static_torque_symmetric", static_torque_symmetric},
    {"static_force_off_cg", static_force_off_cg},
    {"static_equilibrium_random", static_equilibrium_random},
    {"sdof_force_transmissibility", sdof_force_transmissibility},
    {"base_forces_direct", base_forces_direct},
};

TEST_MAIN(cases)
