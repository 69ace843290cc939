/*
 * modal_update.c - K_s phi = lambda M_s phi for a sample near a nominal
 * layout, solved in the nominal's modal basis (the fast path of robust
 * evaluations), with iso_modal_solve_matrices() as reference and fallback.
 *
 * Let Phi hold the nominal mass-normalized modes as columns (Phi^T M Phi =
 * I, Phi^T K Phi = Lambda).  A sample K_s, M_s near K, M is solved by
 *   M_s == M:  Phi' = Phi
 *   else:      B = Phi^T M_s Phi = L L^T (Cholesky; B is near I), and
 *              Phi' = Phi L^-T, so that Phi'^T M_s Phi' = I
 *   C = Phi'^T K_s Phi'      (near Lambda: off-diagonals are the coupling
 *                             the perturbation brings)
 *   C = Q D Q^T              (cyclic Jacobi, rotations applied to the
 *                             columns of Phi' as they are made)
 *   phi_s = Phi' Q, lambda_s = D, sorted ascending
 * so phi_s^T M_s phi_s = Q^T Q = I.  Nothing here needs Phi to be exact
 * eigenvectors of the nominal: any M-orthonormal basis gives the sample's
 * exact modes; a good one makes C nearly diagonal and the sweeps few.
 *
 * Jacobi (Golub & Van Loan, Matrix Computations, the section on Jacobi
 * methods: 2-by-2 Schur decomposition, orderings, convergence): a rotation
 * R = [c s; -s c] in the plane (p, q) maps
 *   C_pp, C_qq <- C_pp - m, C_qq + m,  m = s (2 c C_pq - s d),  d = C_qq - C_pp
 *   C_pq       <- (c^2 - s^2) C_pq - c s d
 *   C_rp, C_rq <- c C_rp - s C_rq, s C_rp + c C_rq            (r != p, q)
 *   phi_p, phi_q <- c phi_p - s phi_q, s phi_p + c phi_q
 * and zeroes C_pq for tan 2 phi = 2 C_pq / d.  Details:
 *   - Ordering: the round-robin (parallel) ordering, five rounds of three
 *     disjoint pairs per sweep.  Rotations on disjoint pairs commute, so a
 *     round's three angles are computed side by side: their division
 *     chains overlap instead of queueing.
 *   - Angle: for |C_pq| <= |d| / 2, u = tan(phi / 2) from the [1/2] Pade
 *     approximant u = x / (2 + 5 x^2 / 2), x = C_pq / d, of the exact u =
 *     x/2 - 5 x^3 / 8 + O(x^5) (error 0.66 x^5), and c = (1 - u^2) / (1 +
 *     u^2), s = 2 u / (1 + u^2): one division, no root, and c^2 + s^2 = 1
 *     to rounding whatever u is, so every rotation is orthogonal.  The
 *     angle is off by O(x^5), which leaves C_pq' = O(x^4) C_pq for the next
 *     sweep; convergence stays quadratic.  Larger |C_pq| take the exact
 *     angle (Rutishauser's t = sgn(d) 2 C_pq / (|d| + sqrt(d^2 + 4 C_pq^2))).
 *     C is scaled by a power of 2 before the sweeps (exact), so that the
 *     fourth powers in c, s neither overflow nor underflow.
 *   - Negligible pairs: |C_pq| <= eps max(|C_pp|, |C_qq|) is set to 0.
 *     That moves an eigenvalue by at most eps^2 max(C_pp, C_qq) and turns a
 *     shape by eps max(C_pp, C_qq) / gap, below the rounding of dsyev (whose
 *     eigenvalues are good to eps lambda_max absolute).
 *   - Finish: once eta = max |C_pq| / min |C_pp - C_qq| <= (eps / 32)^(1/3)
 *     the rest is done by second-order perturbation theory (second_order()
 *     below; its third-order terms stay below 32 eta^3 <= eps) in
 *     place of a last sweep and the check after it.  With 10 % stiffness
 *     changes two sweeps and the finish are the common case.
 * Convergence is quadratic once the off-diagonals are small against the
 * gaps (G&VL; Wilkinson, The Algebraic Eigenvalue Problem), so the ratio
 * max |C_pq| / |C_pp - C_qq| before the sweeps predicts their number.
 *
 * The fallback to LAPACK (reported in iso_modal_near_info) is taken when
 *   - the basis is unusable: the nominal has rigid-body roots, or two roots
 *     within min_gap (repeated roots: the nominal's shapes inside the pair
 *     are an arbitrary choice, and a sample's off-diagonal between them is
 *     as large as the gap it opens);
 *   - Phi^T M_s Phi is not positive definite (then M_s is not either, and
 *     iso_modal_solve_matrices() returns ISO_EMASS);
 *   - the coupling ratio exceeds max_coupling, or the sweeps max_sweeps;
 *   - a root falls at the rigid-body rounding bound of modal.c (64 n eps
 *     lambda_max; iso_modal_solve_matrices() tells rigid from unresolved);
 *   - the residual check fails: for every mode
 *       |K_s phi - lambda M_s phi|_inf / ((|K_s|_max + lambda |M_s|_max)
 *       |phi|_inf) <= max_residual,
 *     whose default 64 n eps sqrt(cond M) is a rounding bound (the
 *     Cholesky-reduced LAPACK solve meets 8 n eps sqrt(cond M) on the
 *     random layouts of tests/test_modal.c); cond M is estimated as
 *     max_k M_kk max_k (M^-1)_kk with M^-1 = Phi Phi^T.
 *
 * The derived outputs (frequency, sign convention, participation,
 * effective mass, ked, dominant DOF) have modal.c's definitions and
 * summation order; only ked is normalized by a product with 1 / sum
 * instead of a division (a last-bit difference).  Conventions (DOF order,
 * units, storage of shape[mode][dof]) are modal.h's.
 */
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <string.h>

#include "isolayout/modal.h"
#include "modal_update_int.h"

#define N6 6

/* Every helper of the solve is inlined into it: the Jacobi round, written
 * once for any three pairs, is instantiated with constant indices and
 * unrolled, and the whole solve is compiled once per instruction set it
 * is dispatched to (see iso_modal_solve_near() at the end). */
#if defined(__GNUC__)
#define ALWAYS_INLINE inline __attribute__((always_inline))
#else
#define ALWAYS_INLINE inline
#endif

/* The AVX2 build of the solve: GCC or Clang on x86-64 (target attribute,
 * __builtin_cpu_supports). */
#if defined(__GNUC__) && defined(__x86_64__)
#define ISO_NEAR_AVX2 1
#else
#define ISO_NEAR_AVX2 0
#endif

#define TWO_PI (2.0 * 3.14159265358979323846)

/* Every v[i] finite.  An IEEE double is an infinity or a NaN exactly when
 * its 11 exponent bits are all ones; adding 1 to the exponent field then
 * carries into bit 63, which no finite value reaches.  Integer and/add/or
 * with no branch, so the loop vectorizes. */
static ALWAYS_INLINE int all_finite(const double *v, size_t n)
{
  uint64_t acc = 0;
  for (size_t i = 0; i < n; i++) {
    uint64_t bits;
    memcpy(&bits, &v[i], sizeof bits);
    acc |= (bits & 0x7ff0000000000000u) + 0x0010000000000000u;
  }
  return (acc >> 63) == 0;
}

iso_status iso_modal_basis_set(iso_modal_basis *b, const iso_modes *nominal)
{
  if (!b || !nominal)
    return ISO_EINVAL;
  if (!all_finite(&nominal->mass[0][0], 36) || !all_finite(&nominal->shape[0][0], 36) ||
      !all_finite(nominal->lambda, 6))
    return ISO_ENONFINITE;
  for (int j = 1; j < 6; j++)
    if (!(nominal->lambda[j] >= nominal->lambda[j - 1]))
      return ISO_EINVAL;
  memcpy(b->mass, nominal->mass, sizeof b->mass);
  memcpy(b->shape, nominal->shape, sizeof b->shape);
  memcpy(b->lambda, nominal->lambda, sizeof b->lambda);
  b->min_gap = sqrt(DBL_EPSILON);
  b->max_coupling = 1.0;
  b->max_sweeps = 6;
  /* cond M ~ max_k M_kk max_k (M^-1)_kk, M^-1 = Phi Phi^T (Phi square and
   * Phi^T M Phi = I); within a factor n of the 2-norm condition number. */
  double mmax = 0, imax = 0;
  for (int k = 0; k < 6; k++) {
    double s = 0;
    for (int j = 0; j < 6; j++)
      s += nominal->shape[j][k] * nominal->shape[j][k];
    if (s > imax)
      imax = s;
    if (nominal->mass[k][k] > mmax)
      mmax = nominal->mass[k][k];
  }
  double cond = mmax * imax;
  b->max_residual = 64.0 * N6 * DBL_EPSILON * sqrt(cond > 1 ? cond : 1);
  b->n_rigid = nominal->n_rigid;
  return ISO_OK;
}

/* The basis can serve: no rigid-body root, no two roots within min_gap. */
static ALWAYS_INLINE int basis_usable(const iso_modal_basis *b)
{
  if (b->n_rigid != 0 || !(b->lambda[0] > 0))
    return 0;
  for (int j = 1; j < 6; j++)
    if (b->lambda[j] - b->lambda[j - 1] <= b->min_gap * b->lambda[j])
      return 0;
  return 1;
}

/* B = P M P^T (P = phi rows) = L L^T, then the rows of P become the rows of
 * L^-1 P, i.e. Phi' = Phi L^-T: forward substitution row by row.  Returns 0
 * when B is not positive definite. */
static ALWAYS_INLINE int reduce_mass(double P[6][6], const double M[6][6])
{
  double T[6][6], B[6][6], L[6][6];
  for (int j = 0; j < 6; j++)
    for (int k = 0; k < 6; k++) {
      double s = 0;
      for (int l = 0; l < 6; l++)
        s += M[k][l] * P[j][l];
      T[j][k] = s; /* (M phi_j)_k */
    }
  for (int i = 0; i < 6; i++)
    for (int j = i; j < 6; j++) {
      double s = 0;
      for (int k = 0; k < 6; k++)
        s += P[i][k] * T[j][k];
      B[i][j] = B[j][i] = s;
    }
  /* Cholesky, lower: L_jj = sqrt(B_jj - sum L_jl^2), L_ij = (B_ij - ...) / L_jj. */
  for (int j = 0; j < 6; j++) {
    double d = B[j][j];
    for (int l = 0; l < j; l++)
      d -= L[j][l] * L[j][l];
    if (!(d > 0))
      return 0;
    L[j][j] = sqrt(d);
    for (int i = j + 1; i < 6; i++) {
      double s = B[i][j];
      for (int l = 0; l < j; l++)
        s -= L[i][l] * L[j][l];
      L[i][j] = s / L[j][j];
    }
  }
  /* Phi' L^T = Phi: row j of P' is (P_j - sum_{i<j} L_ji P'_i) / L_jj. */
  for (int j = 0; j < 6; j++)
    for (int k = 0; k < 6; k++) {
      double s = P[j][k];
      for (int i = 0; i < j; i++)
        s -= L[j][i] * P[i][k];
      P[j][k] = s / L[j][j];
    }
  return 1;
}

/* C = P K P^T (P = basis rows), exactly symmetric. */
static ALWAYS_INLINE void project(const double P[6][6], const double K[6][6], double C[6][6])
{
  double T[6][6];
  for (int j = 0; j < 6; j++)
    for (int k = 0; k < 6; k++) {
      double s = 0;
      for (int l = 0; l < 6; l++)
        s += K[k][l] * P[j][l];
      T[j][k] = s; /* (K phi_j)_k */
    }
  for (int i = 0; i < 6; i++)
    for (int j = i; j < 6; j++) {
      double s = 0;
      for (int k = 0; k < 6; k++)
        s += P[i][k] * T[j][k];
      C[i][j] = C[j][i] = s;
    }
}

/* Whether a pair is below the Jacobi skip bound (see the file comment). */
static ALWAYS_INLINE int negligible(double cpq, double cpp, double cqq)
{
  double d = fabs(cpp) > fabs(cqq) ? fabs(cpp) : fabs(cqq);
  return fabs(cpq) <= DBL_EPSILON * d;
}

/* The rotation (c, s) for the pair C_pp, C_qq, C_pq = a, d = C_qq - C_pp
 * (see the file comment for the exact angle, tan 2 phi = 2 a / d).  For
 * |a| <= |d| / 2 the angle comes from u = tan(phi / 2) ~ a d / (2 d^2 +
 * 2.5 a^2), the [1/2] Pade approximant of u(x = a / d) = x/2 - 5 x^3 / 8 +
 * O(x^5) (its error is 0.66 x^5), through the rational form c = (1 - u^2) /
 * (1 + u^2), s = 2 u / (1 + u^2): with u = N / D that is
 *   c = (D^2 - N^2) / (D^2 + N^2),  s = 2 N D / (D^2 + N^2),
 * one division and no root, and c^2 + s^2 = 1 to rounding whatever u is.
 * The rotation leaves C_pq' = (c^2 - s^2) a - c s d = O(x^4) a, which the
 * next sweep removes (the convergence stays quadratic).  For |a| > |d| / 2
 * the exact angle: h = hypot(d, 2 a), t = sgn(d) 2 a / (|d| + h), c =
 * sqrt((|d| + h) / (2 h)), s = t c.  C is scaled to entries of order 1
 * before the sweeps, so the fourth powers do not overflow; they underflow
 * only for a pair of roots below 1e-77 of the largest, which takes x = a /
 * d first. */
static ALWAYS_INLINE void rotation(double a, double d, double *c, double *s)
{
  if (fabs(a) <= 0.5 * fabs(d)) {
    double N = a * d, D = 2 * d * d + 2.5 * a * a;
    double N2 = N * N, D2 = D * D;
    if (!(D2 > DBL_MIN)) {
      /* d so small (a pair of roots below 1e-77 of the largest) that the
       * fourth powers underflow: the same u from x = a / d. */
      N = a / d;
      D = 2 + 2.5 * N * N;
      N2 = N * N;
      D2 = D * D;
    }
    double r = 1.0 / (D2 + N2);
    *c = (D2 - N2) * r;
    *s = 2 * N * D * r;
  } else {
    /* hypot: no overflow or underflow in d^2 + 4 a^2 (a != 0 here) */
    double h = hypot(d, 2 * a), hp = fabs(d) + h;
    double t = (d >= 0 ? 2 * a : -2 * a) / hp;
    *c = sqrt(hp / (2 * h));
    *s = t * *c;
  }
}

/* One round of three rotations on the disjoint pairs (p0,q0), (p1,q1),
 * (p2,q2) covering 0..5.  They commute, so their angles are computed
 * together (independent root and division chains) and applied as one
 * congruence C <- J^T C J, P <- J^T P; a negligible pair is zeroed and
 * left alone. */
static ALWAYS_INLINE void jacobi_round(double C[6][6], double P[6][6], int p0, int q0, int p1,
                                       int q1, int p2, int q2)
{
  const int pp[3] = {p0, p1, p2}, qq[3] = {q0, q1, q2};
  double c[3] = {1, 1, 1}, s[3] = {0, 0, 0};
  int any = 0;
  for (int k = 0; k < 3; k++) {
    int p = pp[k], q = qq[k];
    double a = C[p][q];
    if (negligible(a, C[p][p], C[q][q])) {
      C[p][q] = C[q][p] = 0;
      continue;
    }
    any = 1;
    /* The 2x2 block under R = [c s; -s c]: the diagonal moves by
     * s (2 c a - s d) (trace kept), the off-diagonal is what the
     * approximate angle leaves (exactly 0 for the exact one, to rounding). */
    double d = C[q][q] - C[p][p];
    rotation(a, d, &c[k], &s[k]);
    double mv = s[k] * (2 * c[k] * a - s[k] * d);
    C[p][p] -= mv;
    C[q][q] += mv;
    C[p][q] = C[q][p] = (c[k] * c[k] - s[k] * s[k]) * a - c[k] * s[k] * d;
  }
  if (!any)
    return;
  /* Blocks between pairs k < l: B <- R_k^T B R_l, R = [c s; -s c]
   * (nothing to do between two pairs left alone). */
  for (int k = 0; k < 2; k++)
    for (int l = k + 1; l < 3; l++) {
      if (s[k] == 0 && s[l] == 0)
        continue;
      int p = pp[k], q = qq[k], u = pp[l], v = qq[l];
      double b00 = C[p][u], b01 = C[p][v], b10 = C[q][u], b11 = C[q][v];
      double x00 = c[l] * b00 - s[l] * b01, x01 = s[l] * b00 + c[l] * b01;
      double x10 = c[l] * b10 - s[l] * b11, x11 = s[l] * b10 + c[l] * b11;
      C[p][u] = C[u][p] = c[k] * x00 - s[k] * x10;
      C[p][v] = C[v][p] = c[k] * x01 - s[k] * x11;
      C[q][u] = C[u][q] = s[k] * x00 + c[k] * x10;
      C[q][v] = C[v][q] = s[k] * x01 + c[k] * x11;
    }
  for (int k = 0; k < 3; k++) {
    int p = pp[k], q = qq[k];
    if (s[k] == 0)
      continue;
    for (int j = 0; j < 6; j++) {
      double g = P[p][j], h = P[q][j];
      P[p][j] = c[k] * g - s[k] * h;
      P[q][j] = s[k] * g + c[k] * h;
    }
  }
}

/* The second-order (Rayleigh-Schroedinger) finish of C = D + E, E the
 * off-diagonal part, once eta = max |E| / min gap <= ETA_FINISH: with
 * R_ki = 1 / (d_i - d_k) (k != i, R_ii = 0), W = E o R (entrywise) and
 * G = E W,
 *   lambda_i = d_i + G_ii
 *   v_i      = e_i + sum_k (W_ki + G_ki R_ki) e_k - 1/2 sum_k W_ki^2 e_i,
 * exact but for the third-order terms: for the shapes some 25 products of
 * three factors |E| / gap (16 chains E_kl E_lm E_mi, the eigenvalue shift
 * and the normalization), so below 32 eta^3 <= eps; for the eigenvalues
 * below 32 eta^3 min gap.  The rows of P become v_i^T P, the sample's
 * modes.  It costs about half a sweep and replaces the last sweep and the
 * check after it. */
#define ETA_FINISH 1.9e-6 /* (DBL_EPSILON / 32)^(1/3) */
static ALWAYS_INLINE void second_order(const double C[6][6], double P[6][6], double lam[6])
{
  double E[6][6], R[6][6], W[6][6], G[6][6], V[6][6], Q[6][6];
  for (int i = 0; i < 6; i++) {
    E[i][i] = R[i][i] = 0;
    for (int k = i + 1; k < 6; k++) {
      E[i][k] = E[k][i] = C[i][k];
      R[k][i] = 1.0 / (C[i][i] - C[k][k]);
      R[i][k] = -R[k][i];
    }
  }
  for (int k = 0; k < 6; k++)
    for (int i = 0; i < 6; i++)
      W[k][i] = E[k][i] * R[k][i];
  for (int k = 0; k < 6; k++) {
    for (int i = 0; i < 6; i++)
      G[k][i] = E[k][0] * W[0][i];
    for (int l = 1; l < 6; l++)
      for (int i = 0; i < 6; i++)
        G[k][i] += E[k][l] * W[l][i];
  }
  double norm[6] = {0, 0, 0, 0, 0, 0};
  for (int k = 0; k < 6; k++)
    for (int i = 0; i < 6; i++) {
      V[k][i] = W[k][i] + G[k][i] * R[k][i];
      norm[i] += W[k][i] * W[k][i];
    }
  for (int i = 0; i < 6; i++) {
    V[i][i] = 1 - 0.5 * norm[i];
    lam[i] = C[i][i] + G[i][i];
  }
  for (int i = 0; i < 6; i++) {
    for (int j = 0; j < 6; j++)
      Q[i][j] = V[0][i] * P[0][j];
    for (int k = 1; k < 6; k++)
      for (int j = 0; j < 6; j++)
        Q[i][j] += V[k][i] * P[k][j];
  }
  memcpy(P, Q, sizeof Q);
}

/* What a pass over the 15 pairs finds, negligible pairs zeroed (as a
 * rotation would leave them): the largest |C_pq| and the smallest gap
 * |C_pp - C_qq|; with ratio set also the largest |C_pq| / gap (0 with no
 * pair left, INFINITY for a pair left with a zero gap).  Written with
 * selects, so that the pairs make independent chains. */
typedef struct pair_scan {
  double emax, gmin, ratio;
} pair_scan;

static ALWAYS_INLINE void scan_pair(double C[6][6], int p, int q, int ratio, pair_scan *sc)
{
  double a = C[p][q], app = fabs(C[p][p]), aqq = fabs(C[q][q]);
  double e = fabs(a) <= DBL_EPSILON * (app > aqq ? app : aqq) ? 0 : fabs(a);
  C[p][q] = C[q][p] = e == 0 ? 0 : a;
  double g = fabs(C[p][p] - C[q][q]);
  sc->gmin = g < sc->gmin ? g : sc->gmin;
  sc->emax = e > sc->emax ? e : sc->emax;
  if (ratio) {
    double r = g > 0 ? e / g : (e > 0 ? INFINITY : 0);
    sc->ratio = r > sc->ratio ? r : sc->ratio;
  }
}

static ALWAYS_INLINE pair_scan scan_pairs(double C[6][6], int ratio)
{
  pair_scan sc = {0, INFINITY, 0};
  for (int p = 0; p < 5; p++)
    for (int q = p + 1; q < 6; q++)
      scan_pair(C, p, q, ratio, &sc);
  return sc;
}

#define JACOBI_SWEEPS (-1)   /* more than max_sweeps needed */
#define JACOBI_COUPLING (-2) /* coupling above max_coupling before the sweeps */

/* Jacobi on C in the round-robin ordering (five rounds of three disjoint
 * pairs, each pair once per sweep), rotating the rows of P along, until
 * every pair is negligible or the rest is small enough for the
 * second-order finish.  Before the first sweep the coupling ratio
 * max |C_pq| / |C_pp - C_qq| (OUT: *coupling) must be at most
 * max_coupling.  OUT: lam, the eigenvalues in the order of the rows of P.
 * Returns the sweeps made, JACOBI_COUPLING or JACOBI_SWEEPS. */
static ALWAYS_INLINE int jacobi(double C[6][6], double P[6][6], int max_sweeps, double max_coupling,
                  double lam[6], double *coupling)
{
  int scan = 1;
  for (int sweep = 0;; sweep++) {
    if (scan || sweep == max_sweeps) {
      pair_scan sc = scan_pairs(C, sweep == 0);
      if (sweep == 0) {
        *coupling = sc.ratio;
        if (!(sc.ratio <= max_coupling))
          return JACOBI_COUPLING;
      }
      if (sc.emax == 0) {
        for (int j = 0; j < 6; j++)
          lam[j] = C[j][j];
        return sweep;
      }
      if (sc.emax <= ETA_FINISH * sc.gmin) {
        second_order(C, P, lam);
        return sweep;
      }
      /* With eta above 0.05 one sweep cannot bring it to ETA_FINISH (it
       * squares it, roughly), so the next pass is saved (but for the last
       * allowed sweep): a cost choice only, as the rounds check every pair
       * themselves. */
      scan = sc.emax <= 0.05 * sc.gmin;
    } else {
      scan = 1;
    }
    if (sweep == max_sweeps)
      return JACOBI_SWEEPS;
    jacobi_round(C, P, 0, 1, 2, 3, 4, 5);
    jacobi_round(C, P, 0, 2, 1, 4, 3, 5);
    jacobi_round(C, P, 0, 3, 1, 5, 2, 4);
    jacobi_round(C, P, 0, 4, 1, 3, 2, 5);
    jacobi_round(C, P, 0, 5, 1, 2, 3, 4);
  }
}

/* Fills out from the sample's M, K, gravity, the eigenvalues d[] and the
 * shapes P[] (rows) in Jacobi's order: sorted ascending, then modal.c's
 * derived outputs.  Returns the residual of the solution; a root at the
 * rigid-body bound gives INFINITY with *rigid set. */
/* The order of d[6] ascending, into idx; 1 when the lowest is a rigid
 * root (at the rounding bound of the largest), which the near solve does
 * not take. */
static ALWAYS_INLINE int sort_roots(const double d[6], int idx[6])
{
  for (int j = 0; j < 6; j++) {
    int i = j;
    while (i > 0 && d[idx[i - 1]] > d[j]) {
      idx[i] = idx[i - 1];
      i--;
    }
    idx[i] = j;
  }
  double lmax = fabs(d[idx[5]]) > fabs(d[idx[0]]) ? fabs(d[idx[5]]) : fabs(d[idx[0]]);
  return d[idx[0]] <= 64.0 * 6.0 * DBL_EPSILON * lmax;
}

/* The eigenvalues in order and each shape with modal.c's sign convention
 * (the largest-magnitude entry positive, the first one on a tie); big[j]
 * that entry's magnitude. */
static ALWAYS_INLINE void ordered_shapes(const double d[6], const double P[6][6], const int idx[6],
                           iso_modes *out, double big[6])
{
  for (int j = 0; j < 6; j++) {
    double l = d[idx[j]];
    out->lambda[j] = l;
    out->freq_hz[j] = sqrt(l) / TWO_PI;
    double phi[6], top = -1;
    int b = 0;
    for (int k = 0; k < 6; k++) {
      phi[k] = P[idx[j]][k];
      int more = fabs(phi[k]) > top;
      b = more ? k : b;
      top = more ? fabs(phi[k]) : top;
    }
    double sg = phi[b] < 0 ? -1.0 : 1.0;
    for (int k = 0; k < 6; k++)
      out->shape[j][k] = sg * phi[k];
    big[j] = top;
  }
}

/* Mode j's effective masses, KED shares (normalized) and dominant DOF
 * from its M phi_j (participation) and K phi_j (kp); returns the scaled
 * residual |K phi - lambda M phi| / ((kmax + lambda mmax) |phi|max). */
static ALWAYS_INLINE double mode_shares(iso_modes *out, int j, const double kp[6], double gravity,
                          double kmax, double mmax, double big)
{
  double (*ph)[6] = out->shape, (*mp)[6] = out->participation;
  double l = out->lambda[j], ked[6], ked_sum = 0, r = 0;
  for (int k = 0; k < 6; k++) {
    double m = mp[j][k];
    out->effective_mass[j][k] = m * m * gravity;
    out->effective_mass_total[k] += m * m * gravity;
    ked[k] = ph[j][k] * m;
    ked_sum += ph[j][k] * m;
    double e = fabs(kp[k] - l * m);
    r = e > r ? e : r;
  }
  /* phi^T M phi = 1 up to rounding; a zero (a basis that is not one)
   * gives NaN shares, which the finite check turns into the fallback */
  double inv = ked_sum != 0 ? 1.0 / ked_sum : NAN, top = -INFINITY;
  int dom = 0;
  for (int k = 0; k < 6; k++) {
    double x = ked[k] * inv;
    out->ked[j][k] = x;
    int more = x > top; /* the first of equal shares wins, as in modal.c */
    dom = more ? k : dom;
    top = more ? x : top;
  }
  out->dominant_dof[j] = dom;
  double scale = (kmax + l * mmax) * big;
  return scale > 0 ? r / scale : INFINITY;
}

static ALWAYS_INLINE double fill_modes(const double M[6][6], const double K[6][6], double gravity,
                         const double d[6], const double P[6][6], iso_modes *out, int *rigid)
{
  int idx[6];
  *rigid = sort_roots(d, idx);
  if (*rigid)
    return INFINITY;
  /* M and K are read once, into transposes (for the vectorized products
   * below); after that only locals are read, so the stores through out
   * cannot alias an input. */
  double MT[6][6], KT[6][6], kmax = 0, mmax = 0;
  for (int k = 0; k < 6; k++)
    for (int i = 0; i < 6; i++) {
      double m = M[k][i], kk = K[k][i];
      MT[i][k] = m;
      KT[i][k] = kk;
      mmax = fabs(m) > mmax ? fabs(m) : mmax;
      kmax = fabs(kk) > kmax ? fabs(kk) : kmax;
    }
  double big[6], kp[6][6], res = 0;
  ordered_shapes(d, P, idx, out, big);
  /* (M phi_j)_k = sum_i M_ki phi_ji, summed over i in order as modal.c
   * does, with the loop over k innermost (on the transposes) so that it
   * runs on vectors; the same for K phi_j, which the residual needs. */
  double (*ph)[6] = out->shape, (*mp)[6] = out->participation;
  for (int j = 0; j < 6; j++) {
    double mj[6] = {0, 0, 0, 0, 0, 0}, kj[6] = {0, 0, 0, 0, 0, 0}, pj[6];
    memcpy(pj, ph[j], sizeof pj);
    for (int i = 0; i < 6; i++)
      for (int k = 0; k < 6; k++) {
        mj[k] += MT[i][k] * pj[i];
        kj[k] += KT[i][k] * pj[i];
      }
    memcpy(mp[j], mj, sizeof mj);
    memcpy(kp[j], kj, sizeof kj);
  }
  for (int k = 0; k < 6; k++)
    out->effective_mass_total[k] = 0;
  out->n_rigid = 0;
  out->gravity = gravity;
  for (int j = 0; j < 6; j++) {
    double r = mode_shares(out, j, kp[j], gravity, kmax, mmax, big[j]);
    if (!(r <= res))
      res = r; /* NaN-safe: a NaN residual is kept */
  }
  /* Last, as M and K may be out->mass and out->stiffness themselves. */
  memmove(out->mass, M, sizeof out->mass);
  memmove(out->stiffness, K, sizeof out->stiffness);
  return res;
}

static ALWAYS_INLINE int modes_finite(const iso_modes *o)
{
  return all_finite(o->lambda, 6) && all_finite(o->freq_hz, 6) &&
         all_finite(&o->shape[0][0], 36) && all_finite(&o->participation[0][0], 36) &&
         all_finite(&o->effective_mass[0][0], 36) && all_finite(o->effective_mass_total, 6) &&
         all_finite(&o->ked[0][0], 36);
}

/* Scales C by a power of 2 (exact) to a largest diagonal entry in [1, 2),
 * for the rotations' fourth powers; returns the factor that undoes it.
 * The powers are made from the exponent bits (no libm call). */
static ALWAYS_INLINE double scale_pow2(double C[6][6])
{
  double cmax = 0;
  for (int j = 0; j < 6; j++)
    if (C[j][j] > cmax)
      cmax = C[j][j];
  uint64_t bits;
  memcpy(&bits, &cmax, sizeof bits);
  int e2 = (int)((bits >> 52) & 0x7ff) - 1023;
  if (e2 < -1000 || e2 > 1000)
    e2 = 0; /* zero, subnormal or beyond any physical range: unscaled */
  double down, up;
  bits = (uint64_t)(1023 - e2) << 52;
  memcpy(&down, &bits, sizeof down);
  bits = (uint64_t)(1023 + e2) << 52;
  memcpy(&up, &bits, sizeof up);
  for (int i = 0; i < 6; i++)
    for (int j = 0; j < 6; j++)
      C[i][j] *= down;
  return up;
}

static ALWAYS_INLINE iso_status near_solve(iso_modal_work *w, const iso_modal_basis *b,
                                            const double M[6][6], const double K[6][6],
                                            double gravity, iso_modes *out,
                                            iso_modal_near_info *info)
{
  iso_modal_near_info local;
  iso_modal_near_info *in = info ? info : &local;
  in->path = ISO_MODAL_PATH_LAPACK;
  in->reason = ISO_MODAL_FALLBACK_INPUT;
  in->sweeps = 0;
  in->coupling = NAN;
  in->residual = NAN;
  if (!w || !b || !out || !M || !K)
    return ISO_EINVAL;
  if (!all_finite(&M[0][0], 36) || !all_finite(&K[0][0], 36))
    return ISO_ENONFINITE;
  in->reason = ISO_MODAL_FALLBACK_BASIS;
  if (!basis_usable(b))
    goto lapack;

  /* The basis Phi' (rows), M_s-orthonormal. */
  double P[6][6], C[6][6];
  memcpy(P, b->shape, sizeof P);
  if (memcmp(M, b->mass, sizeof b->mass) != 0 && !reduce_mass(P, M)) {
    in->reason = ISO_MODAL_FALLBACK_MASS;
    goto lapack;
  }
  /* C = Phi'^T K_s Phi', nearly diagonal when the basis is good. */
  project(P, K, C);
  /* C scaled by a power of 2 (exact) for the rotations' fourth powers;
   * undone on the eigenvalues. */
  double up = scale_pow2(C);
  double d[6];
  int sweeps = jacobi(C, P, b->max_sweeps, b->max_coupling, d, &in->coupling);
  if (sweeps == JACOBI_COUPLING) {
    in->reason = ISO_MODAL_FALLBACK_COUPLING;
    goto lapack;
  }
  if (sweeps < 0) {
    in->sweeps = b->max_sweeps;
    in->reason = ISO_MODAL_FALLBACK_SWEEPS;
    goto lapack;
  }
  in->sweeps = sweeps;
  for (int j = 0; j < 6; j++)
    d[j] *= up;
  int rigid;
  in->residual = fill_modes(M, K, gravity, d, P, out, &rigid);
  if (rigid) {
    in->residual = NAN;
    in->reason = ISO_MODAL_FALLBACK_RIGID;
    goto lapack;
  }
  if (!(in->residual <= b->max_residual) || !modes_finite(out)) {
    in->reason = ISO_MODAL_FALLBACK_RESIDUAL;
    goto lapack;
  }
  in->path = ISO_MODAL_PATH_BASIS;
  in->reason = ISO_MODAL_FALLBACK_NONE;
  return ISO_OK;

lapack:
  in->path = ISO_MODAL_PATH_LAPACK;
  return iso_modal_solve_matrices(w, M, K, gravity, out);
}

/* The solve compiled twice: for the baseline instruction set and, where
 * the compiler can target it, for AVX2 (4-wide vectors for the 6-long rows
 * of the rotations and products).  Both are the same C with the same
 * operations in the same order (no contraction into FMA: ISO_FPFLAGS has
 * -ffp-contract=off, and no reassociation), so they give the same bits;
 * the test near_dispatch_bit_identical checks it on random samples.  The
 * public solve takes the AVX2 one when the CPU (and the OS) supports it. */
iso_status iso__modal_solve_near_generic(iso_modal_work *w, const iso_modal_basis *b,
                                         const double M[6][6], const double K[6][6],
                                         double gravity, iso_modes *out,
                                         iso_modal_near_info *info)
{
  return near_solve(w, b, M, K, gravity, out, info);
}

#if ISO_NEAR_AVX2
__attribute__((target("avx2"))) iso_status
iso__modal_solve_near_avx2(iso_modal_work *w, const iso_modal_basis *b, const double M[6][6],
                           const double K[6][6], double gravity, iso_modes *out,
                           iso_modal_near_info *info)
{
  return near_solve(w, b, M, K, gravity, out, info);
}

int iso__modal_near_avx2_available(void) { return __builtin_cpu_supports("avx2") != 0; }
#else
iso_status iso__modal_solve_near_avx2(iso_modal_work *w, const iso_modal_basis *b,
                                      const double M[6][6], const double K[6][6],
                                      double gravity, iso_modes *out, iso_modal_near_info *info)
{
  return near_solve(w, b, M, K, gravity, out, info);
}

int iso__modal_near_avx2_available(void) { return 0; }
#endif

iso_status iso_modal_solve_near(iso_modal_work *w, const iso_modal_basis *b,
                                const double M[6][6], const double K[6][6], double gravity,
                                iso_modes *out, iso_modal_near_info *info)
{
#if ISO_NEAR_AVX2
  if (__builtin_cpu_supports("avx2"))
    return iso__modal_solve_near_avx2(w, b, M, K, gravity, out, info);
#endif
  return near_solve(w, b, M, K, gravity, out, info);
}
