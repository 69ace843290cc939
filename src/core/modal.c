/*
 * modal.c - K phi = lambda M phi for the 6-DOF rigid body (seed eq. 27-29).
 *
 * The solve follows LAPACK's dsygv (itype 1) step by step, with the
 * Cholesky factor of M kept in the workspace: M does not change between
 * the evaluations of an optimizer or a sweep over stiffness and position,
 * so the factorization (dpotrf) and its inverse (dtrtri) are recomputed
 * only when M differs from the cached one.  Then
 *   C = L^-1 K L^-T            (M = L L^T; the reduction dsygst performs)
 *   C y = lambda y             (dsyev, QL/QR on the tridiagonal form)
 *   phi = L^-T y               (the back-transformation dsygv performs)
 * so phi^T M phi = y^T y = 1.  dsyev's scratch is sized by one lwork query;
 * a solve allocates nothing and, when M is unchanged, calls dsyev alone.
 *
 * Storage: LAPACK is called column-major on symmetric or triangular data
 * whose row-major view is documented at each call.  dsyev returns the
 * eigenvectors as columns, i.e. row j of the row-major array is y_j.
 *
 * Rigid-body roots: an unrestrained DOF gives an eigenvalue that is zero up
 * to rounding (either sign).  Roots below 64 n eps times the largest are
 * reported as 0 Hz and counted in n_rigid; that bound is the size of the
 * rounding of the eigensolver, not a physical threshold.  Such a root is
 * either a DOF the isolators leave free or a mode the solve cannot resolve
 * next to the largest (a body whose mass and inertia are out of scale with
 * each other, say a mass of 1e-50 beside an inertia of 804: the roots span
 * more than the 1/eps that double precision holds).  K alone tells the two
 * apart: its null space does not depend on M, and its eigenvalues after the
 * scaling D^-1/2 K D^-1/2 (D = diag K) do not depend on the units of
 * translations and rotations.  When the solve finds more such roots than K
 * has null directions, the modes are not resolved and the solve returns
 * ISO_ERANGE instead of calling them rigid.  The check runs only when some
 * root is below the bound, so a restrained layout costs nothing for it.
 *
 * Every output is checked finite, at the cost of a dozen comparisons: C
 * before the eigensolver (then lambda and y are finite), and per mode the
 * sum phi^T M phi of the kinetic-energy products and the effective masses'
 * totals (sums of squares: finite only when every participation, effective
 * mass, shape entry and share is).  A body so light or so stiff that K/M
 * overflows gives ISO_ENONFINITE, never NaN frequencies.
 */
#include <dlfcn.h>
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <lapacke.h>

#include "isolayout/modal.h"
#include "model_int.h"

struct iso_modal_work {
  double mcache[36]; /* M the factor below belongs to (row-major) */
  int have_factor;   /* mcache and linv are valid */
  double linv[36];   /* L^-1, lower triangular, row-major */
  double c[36];      /* C, then its eigenvectors y_j as rows */
  double w[6];       /* eigenvalues */
  lapack_int lwork;  /* length of work */
  double *work;
};

/* The build runs on the reference BLAS (CMakeLists.txt); a build made with
 * ISOLAYOUT_REFERENCE_LAPACK=OFF may get OpenBLAS, whose threads make a 6x6
 * solve slower: pin it to one thread when it is the BLAS in use (looked up
 * at run time, so any LAPACK works). */
static void single_thread_blas(void)
{
  void (*set_threads)(int);
  *(void **)&set_threads = dlsym(RTLD_DEFAULT, "openblas_set_num_threads");
  if (set_threads)
    set_threads(1);
}

iso_modal_work *iso_modal_work_new(void)
{
  iso_modal_work *w = calloc(1, sizeof *w);
  if (!w)
    return NULL;
  single_thread_blas();
  /* lwork query for dsyev on a 6x6 problem. */
  double q = 0;
  for (int i = 0; i < 6; i++)
    w->c[7 * i] = 1;
  lapack_int info = LAPACKE_dsyev_work(LAPACK_COL_MAJOR, 'V', 'U', 6, w->c, 6, w->w, &q, -1);
  /* q is a small count from LAPACK; the bound keeps the conversion defined
   * whatever a LAPACK build answers. */
  w->lwork = (info == 0 && q >= 17 && q <= 65536) ? (lapack_int)q : 17; /* 17 = 3n - 1 */
  w->work = malloc((size_t)w->lwork * sizeof *w->work);
  if (!w->work) {
    free(w);
    return NULL;
  }
  return w;
}

/* L^-1 of M = L L^T into w->linv.  Returns ISO_EMASS when M is not
 * positive definite. */
static iso_status factor_mass(iso_modal_work *w, const double M[6][6])
{
  double *a = w->linv;
  memcpy(a, M, sizeof w->linv);
  /* Column-major 'U': M = U^T U with U in the upper triangle, whose
   * row-major view is L = U^T in the lower triangle. */
  lapack_int info = LAPACKE_dpotrf_work(LAPACK_COL_MAJOR, 'U', 6, a, 6);
  if (info > 0)
    return ISO_EMASS;
  if (info < 0)
    return ISO_EBUG;
  /* U^-1 in place; its row-major view is (U^-1)^T = L^-1. */
  info = LAPACKE_dtrtri_work(LAPACK_COL_MAJOR, 'U', 'N', 6, a, 6);
  if (info != 0)
    return info > 0 ? ISO_EMASS : ISO_EBUG;
  for (int r = 0; r < 6; r++)
    for (int c = r + 1; c < 6; c++)
      a[6 * r + c] = 0; /* the strict upper triangle still holds M */
  memcpy(w->mcache, M, sizeof w->mcache);
  w->have_factor = 1;
  return ISO_OK;
}

void iso_modal_work_free(iso_modal_work *w)
{
  if (!w)
    return;
  free(w->work);
  free(w);
}

static int all_finite(const double *v, size_t n)
{
  for (size_t i = 0; i < n; i++)
    if (!isfinite(v[i]))
      return 0;
  return 1;
}

static int finite36(const double A[6][6]) { return all_finite(&A[0][0], 36); }

/* How many directions K leaves unrestrained, judged on K alone: the
 * eigenvalues of D^-1/2 K D^-1/2 (D = diag K; a zero diagonal means a zero
 * row, K being positive semi-definite) at or below the solver's rounding
 * bound, 64 n eps times the largest.  -1 when LAPACK fails. */
static int stiffness_nullity(iso_modal_work *w, const double K[6][6])
{
  double s[6], a[36], ev[6];
  for (int i = 0; i < 6; i++)
    s[i] = K[i][i] > 0 ? 1.0 / sqrt(K[i][i]) : 0.0;
  for (int i = 0; i < 6; i++)
    for (int j = 0; j < 6; j++)
      a[6 * i + j] = s[i] * K[i][j] * s[j];
  lapack_int info = LAPACKE_dsyev_work(LAPACK_COL_MAJOR, 'N', 'U', 6, a, 6, ev, w->work,
                                       w->lwork);
  if (info != 0)
    return -1;
  double emax = fabs(ev[5]) > fabs(ev[0]) ? fabs(ev[5]) : fabs(ev[0]);
  int n = 0;
  for (int j = 0; j < 6; j++)
    n += ev[j] <= 64.0 * 6.0 * DBL_EPSILON * emax;
  return n;
}

/* C = Li K Li^T with Li = L^-1 lower triangular (the workspace's): T = Li K,
 * then the upper triangle of T Li^T, mirrored so that C is exactly
 * symmetric. */
static void reduce_stiffness(iso_modal_work *w, const double K[6][6])
{
  const double *Li = w->linv;
  double T[6][6];
  for (int r = 0; r < 6; r++)
    for (int c = 0; c < 6; c++) {
      double s = 0;
      for (int l = 0; l <= r; l++)
        s += Li[6 * r + l] * K[l][c];
      T[r][c] = s;
    }
  for (int r = 0; r < 6; r++)
    for (int c = r; c < 6; c++) {
      double s = 0;
      for (int l = 0; l <= c; l++)
        s += T[r][l] * Li[6 * c + l];
      w->c[6 * r + c] = w->c[6 * c + r] = s;
    }
}

/* Eigenvalues and rigid-body roots (lambda, freq_hz, n_rigid) from the
 * solve's w->w.  ISO_OK; ISO_ECONVERGE or ISO_ERANGE when roots at the
 * rounding bound are not free directions of K (see the file comment). */
static iso_status eigenvalues(iso_modal_work *w, const double K[6][6], iso_modes *out)
{
  double lmax = fabs(w->w[5]) > fabs(w->w[0]) ? fabs(w->w[5]) : fabs(w->w[0]);
  double rigid = 64.0 * 6.0 * DBL_EPSILON * lmax;
  out->n_rigid = 0;
  for (int j = 0; j < 6; j++) {
    double l = w->w[j];
    if (l <= rigid) {
      l = 0;
      out->n_rigid++;
    }
    out->lambda[j] = l;
    out->freq_hz[j] = sqrt(l) / (2.0 * 3.14159265358979323846);
  }
  if (out->n_rigid > 0) {
    int free_dirs = stiffness_nullity(w, K);
    if (free_dirs < 0)
      return ISO_ECONVERGE;
    if (out->n_rigid > free_dirs)
      return ISO_ERANGE;
  }
  return ISO_OK;
}

/* Mode j's mass-normalized shape phi_j = Li^T y_j (the largest-magnitude
 * entry positive, the first one on a tie), its participation Gamma_jk =
 * (M phi_j)_k, effective masses and KED shares phi_jk (M phi_j)_k, and its
 * dominant DOF.  ISO_ENONFINITE when a product passes the doubles. */
static iso_status mode_outputs(const iso_modal_work *w, const double M[6][6], double gravity,
                               int j, iso_modes *out)
{
  const double *Li = w->linv;
  double *phi = out->shape[j];
  const double *y = &w->c[6 * j];
  for (int k = 0; k < 6; k++) {
    double s = 0;
    for (int r = k; r < 6; r++)
      s += Li[6 * r + k] * y[r];
    phi[k] = s;
  }
  int big = 0;
  for (int k = 1; k < 6; k++)
    if (fabs(phi[k]) > fabs(phi[big]))
      big = k;
  if (phi[big] < 0)
    for (int k = 0; k < 6; k++)
      phi[k] = -phi[k];
  double ked_sum = 0;
  for (int k = 0; k < 6; k++) {
    double mp = 0;
    for (int l = 0; l < 6; l++)
      mp += M[k][l] * phi[l];
    out->participation[j][k] = mp;
    out->effective_mass[j][k] = mp * mp * gravity;
    out->effective_mass_total[k] += mp * mp * gravity;
    out->ked[j][k] = phi[k] * mp;
    ked_sum += phi[k] * mp;
  }
  /* A shape, participation or product past the doubles shows here and in
   * the totals (phi^T M phi is 1 up to rounding). */
  if (!(ked_sum > 0 && ked_sum <= DBL_MAX))
    return ISO_ENONFINITE;
  /* phi^T M phi = 1 up to rounding; normalizing makes rows sum to 1. */
  int dom = 0;
  for (int k = 0; k < 6; k++) {
    out->ked[j][k] /= ked_sum;
    if (out->ked[j][k] > out->ked[j][dom])
      dom = k;
  }
  out->dominant_dof[j] = dom;
  return ISO_OK;
}

iso_status iso_modal_solve_matrices(iso_modal_work *w, const double M[6][6],
                                    const double K[6][6], double gravity,
                                    iso_modes *out)
{
  if (!finite36(M) || !finite36(K))
    return ISO_ENONFINITE;
  memcpy(out->mass, M, sizeof out->mass);
  memcpy(out->stiffness, K, sizeof out->stiffness);
  if (!w->have_factor || memcmp(w->mcache, M, sizeof w->mcache) != 0) {
    w->have_factor = 0;
    iso_status st = factor_mass(w, M);
    if (st)
      return st;
  }
  reduce_stiffness(w, K);
  /* K / M overflows for a body too light (or too stiffly held) for double
   * precision: there are no finite modes to find. */
  if (!all_finite(w->c, 36))
    return ISO_ENONFINITE;
  lapack_int info = LAPACKE_dsyev_work(LAPACK_COL_MAJOR, 'V', 'U', 6, w->c, 6, w->w,
                                       w->work, w->lwork);
  if (info < 0)
    return ISO_EBUG;
  if (info > 0)
    return ISO_ECONVERGE;
  iso_status st = eigenvalues(w, K, out);
  if (st != ISO_OK)
    return st;
  out->gravity = gravity;
  for (int k = 0; k < 6; k++)
    out->effective_mass_total[k] = 0;
  for (int j = 0; j < 6; j++)
    if ((st = mode_outputs(w, M, gravity, j, out)) != ISO_OK)
      return st;
  return all_finite(out->effective_mass_total, 6) ? ISO_OK : ISO_ENONFINITE;
}

iso_status iso_modal_solve(iso_modal_work *w, const iso_model *m, iso_modes *out)
{
  double M[6][6], K[6][6];
  iso_model_mass_matrix(m, M);
  iso_model_stiffness_matrix(m, K);
  return iso_modal_solve_matrices(w, M, K, m->gravity, out);
}

double iso_modes_residual(const iso_modes *r)
{
  double kn = 0, mn = 0, res = 0;
  for (int i = 0; i < 6; i++)
    for (int j = 0; j < 6; j++) {
      if (fabs(r->stiffness[i][j]) > kn)
        kn = fabs(r->stiffness[i][j]);
      if (fabs(r->mass[i][j]) > mn)
        mn = fabs(r->mass[i][j]);
    }
  double scale = kn > r->lambda[5] * mn ? kn : r->lambda[5] * mn;
  if (scale == 0)
    scale = 1;
  for (int j = 0; j < 6; j++)
    for (int i = 0; i < 6; i++) {
      double s = 0;
      for (int l = 0; l < 6; l++)
        s += (r->stiffness[i][l] - r->lambda[j] * r->mass[i][l]) * r->shape[j][l];
      if (fabs(s) > res)
        res = fabs(s);
    }
  return res / scale;
}
