/*
 * objective.c - goal penalties and their analytic gradients
 * (formulas in isolayout/objective.h).
 *
 * Eigen-derivatives, with M independent of the variables and the modes
 * mass-normalized:
 *   d lambda_j / dp = phi_j^T K' phi_j
 *   d phi_j / dp    = sum_{k != j} phi_k (phi_k^T K' phi_j) / (lambda_j - lambda_k)
 * With Q = Phi K' Phi^T (Q_kj = phi_k^T K' phi_j) both come from one 6x6
 * product per variable.  KED_jk = phi_jk (M phi_j)_k differentiates to
 * phi'_jk (M phi_j)_k + phi_jk (M phi'_j)_k.  For repeated roots the
 * derivative does not exist; pairs closer than 1e-9 of the largest root are
 * left out of the sum.
 *
 * K' for one isolator field, with K_i = T^T kb T, T = [I | A(r)], A = -[r]x:
 *   position r_a:   T' = [0 | A(e_a)],  K' = T'^T kb T + T^T kb T'
 *   stiffness k_l:  kb' = u u^T with u = R e_l,  K' = (T^T u)(T^T u)^T
 *   rotation angle: kb' = R' D R^T + R D R'^T (R' from the Euler factors,
 *                   per degree),  K' = T^T kb' T
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "design_int.h"
#include "env_int.h"
#include "isolayout/frames.h"
#include "isolayout/objective.h"
#include "isolayout/response.h"
#include "model_int.h"
#include "objective_int.h"

#define PI 3.14159265358979323846

struct iso_objective {
  const iso_design *d;
  iso_model *m;      /* the working layout */
  iso_modal_work *w;
  double M[6][6];    /* constant: no variable touches the body */
  int hard_as_constraints;
  int need_assign;   /* some goal uses the mode -> DOF assignment */
  int need_ked_grad; /* some goal differentiates KED shares */
  size_t n;          /* variables */
  double *dlnf;      /* [n][6]    d ln f_j / dx_i */
  double *dked;      /* [n][6][6] d KED_jk / dx_i */
  double *dphi;      /* [n][6][6] d phi_jk / dx_i (frame shares, frames.c) */
  double *scratch;   /* [3n] penalty, worst-item and item gradients */
  iso_evaluation ev; /* the last evaluation */
  double *last_x;    /* [n] the point ev belongs to */
  int have_last;     /* ev and last_x are valid */
  int last_grad;     /* dlnf and dked belong to last_x too */
  /* environment goals */
  int has_env_goals;
  iso_env_ws *ws;    /* response buffers, kept between evaluations */
  iso_model *m2;     /* scratch layout for their finite differences */
  iso_modes md2;
  double *x2;        /* [n] */
  const double *cur_x; /* the point being scored */
  const iso_model *score_m; /* the layout whose modes are scored (o->m, or a
                               robust sample's) */
};

/* ---- assignment ---------------------------------------------------------- */

/* The assignment when every mode's largest share is strictly above its
 * other shares and those DOFs all differ: then it is the only optimum (any
 * other assignment gives some mode a strictly smaller share and none a
 * larger one).  1 when it applies (assign filled), else 0. */
static int assign_by_rows(const double ked[6][6], int assign[6])
{
  unsigned used = 0;
  for (int j = 0; j < 6; j++) {
    int k = 0;
    for (int l = 1; l < 6; l++)
      k = ked[j][l] > ked[j][k] ? l : k;
    for (int l = 0; l < 6; l++)
      if (l != k && !(ked[j][l] < ked[j][k]))
        return 0; /* a tie (or a NaN): the full search decides */
    if (used & (1u << k))
      return 0;
    used |= 1u << k;
    assign[j] = k;
  }
  return 1;
}

/* Popcounts of 0..63 (the modes a subset of DOFs has placed). */
static const signed char popcount6[64] = {
    0, 1, 1, 2, 1, 2, 2, 3, 1, 2, 2, 3, 2, 3, 3, 4, 1, 2, 2, 3, 2, 3, 3, 4, 2, 3, 3, 4, 3, 4, 4, 5,
    1, 2, 2, 3, 2, 3, 3, 4, 2, 3, 3, 4, 3, 4, 4, 5, 2, 3, 3, 4, 3, 4, 4, 5, 3, 4, 4, 5, 4, 5, 5, 6};

void iso_assign_modes(const double ked[6][6], int assign[6])
{
  if (assign_by_rows(ked, assign))
    return;
  /* Exact: best[mask] is the largest total share giving modes
   * 0..popcount(mask)-1 the DOFs in mask (64 subsets x 6). */
  double best[64];
  signed char pick[64];
  best[0] = 0;
  for (int mask = 1; mask < 64; mask++) {
    int j = popcount6[mask] - 1; /* the mode placed last */
    best[mask] = -1e300;
    pick[mask] = -1;
    for (int k = 0; k < 6; k++)
      if (mask & (1 << k)) {
        double v = best[mask ^ (1 << k)] + ked[j][k];
        if (v > best[mask]) {
          best[mask] = v;
          pick[mask] = (signed char)k;
        }
      }
  }
  int mask = 63;
  for (int j = 5; j >= 0; j--) {
    assign[j] = pick[mask];
    mask ^= 1 << pick[mask];
  }
}

/* ---- construction -------------------------------------------------------- */

iso_objective *iso_objective_new(const iso_model *base, const iso_design *d,
                                 int hard_as_constraints)
{
  iso_objective *o = calloc(1, sizeof *o);
  if (!o)
    return NULL;
  o->d = d;
  o->n = d->n_var;
  o->hard_as_constraints = hard_as_constraints;
  o->m = iso_model_clone(base);
  o->w = iso_modal_work_new();
  o->dlnf = calloc(o->n * 6, sizeof *o->dlnf);
  o->dked = calloc(o->n * 36, sizeof *o->dked);
  o->dphi = calloc(o->n * 36, sizeof *o->dphi);
  o->scratch = calloc(o->n * 3, sizeof *o->scratch);
  o->last_x = calloc(o->n ? o->n : 1, sizeof *o->last_x);
  if (!o->m || !o->w || !o->dlnf || !o->dked || !o->dphi || !o->scratch || !o->last_x) {
    iso_objective_free(o);
    return NULL;
  }
  iso_model_mass_matrix(o->m, o->M);
  for (size_t g = 0; g < d->n_goal; g++)
    o->has_env_goals |= d->goal[g].kind >= ISO_GOAL_GRMS;
  if (o->has_env_goals) {
    o->ws = iso__env_ws_new();
    o->m2 = iso_model_clone(base);
    o->x2 = calloc(o->n ? o->n : 1, sizeof *o->x2);
    if (!o->ws || !o->m2 || !o->x2) {
      iso_objective_free(o);
      return NULL;
    }
  }
  for (size_t g = 0; g < d->n_goal; g++) {
    if (d->goal[g].kind == ISO_GOAL_DECOUPLING || d->goal[g].kind == ISO_GOAL_TRA)
      o->need_assign = o->need_ked_grad = 1;
    if (d->goal[g].kind == ISO_GOAL_BAND && d->goal[g].dof >= 0)
      o->need_assign = 1;
  }
  return o;
}

void iso_objective_free(iso_objective *o)
{
  if (!o)
    return;
  iso_model_free(o->m);
  iso_modal_work_free(o->w);
  free(o->dlnf);
  free(o->dked);
  free(o->dphi);
  free(o->scratch);
  free(o->last_x);
  iso__env_ws_free(o->ws);
  iso_model_free(o->m2);
  free(o->x2);
  free(o);
}

size_t iso_objective_dimension(const iso_objective *o) { return o->n; }

iso_status iso_objective_model_at(const iso_objective *o, const double *x, iso_model *m)
{
  return iso_design_apply(o->d, x, m);
}

/* ---- K' ------------------------------------------------------------------ */

static void t_matrix(const double r[3], double T[3][6])
{
  const double a = r[0], b = r[1], c = r[2];
  const double A[3][3] = {{0, c, -b}, {-c, 0, a}, {b, -a, 0}};
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) {
      T[i][j] = i == j;
      T[i][3 + j] = A[i][j];
    }
}

/* dK += s * T^T X T for a 3x3 X. */
static void add_congruence(const double T[3][6], const double X[3][3], double s,
                           double dK[6][6])
{
  double XT[3][6];
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 6; j++)
      XT[i][j] = X[i][0] * T[0][j] + X[i][1] * T[1][j] + X[i][2] * T[2][j];
  for (int i = 0; i < 6; i++)
    for (int j = 0; j < 6; j++)
      dK[i][j] += s * (T[0][i] * XT[0][j] + T[1][i] * XT[1][j] + T[2][i] * XT[2][j]);
}

/* R' = dR/d(angle f) per degree, for R = Rz Ry Rx. */
static void rotation_derivative(const double deg[3], int f, double dR[3][3])
{
  const double d2r = PI / 180.0;
  double c[3], s[3];
  for (int i = 0; i < 3; i++) {
    c[i] = cos(deg[i] * d2r);
    s[i] = sin(deg[i] * d2r);
  }
  double Rx[3][3] = {{1, 0, 0}, {0, c[0], -s[0]}, {0, s[0], c[0]}};
  double Ry[3][3] = {{c[1], 0, s[1]}, {0, 1, 0}, {-s[1], 0, c[1]}};
  double Rz[3][3] = {{c[2], -s[2], 0}, {s[2], c[2], 0}, {0, 0, 1}};
  double dX[3][3] = {{0, 0, 0}, {0, -s[0], -c[0]}, {0, c[0], -s[0]}};
  double dY[3][3] = {{-s[1], 0, c[1]}, {0, 0, 0}, {-c[1], 0, -s[1]}};
  double dZ[3][3] = {{-s[2], -c[2], 0}, {c[2], -s[2], 0}, {0, 0, 0}};
  double (*F[3])[3] = {Rz, Ry, Rx}; /* factors, left to right */
  if (f == 0)
    F[2] = dX;
  else if (f == 1)
    F[1] = dY;
  else
    F[0] = dZ;
  double P[3][3];
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++)
      P[i][j] = F[0][i][0] * F[1][0][j] + F[0][i][1] * F[1][1][j] + F[0][i][2] * F[1][2][j];
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++)
      dR[i][j] = d2r * (P[i][0] * F[2][0][j] + P[i][1] * F[2][1][j] + P[i][2] * F[2][2][j]);
}

/* dK += s * dK/d(field) for one isolator. */
static void add_field_derivative(const iso_model *m, size_t iso, iso_field f, double s,
                                 double dK[6][6])
{
  const iso_mount *mt = &m->iso[iso];
  double r[3] = {mt->pos[0] - m->cg[0], mt->pos[1] - m->cg[1], mt->pos[2] - m->cg[2]};
  double T[3][6];
  t_matrix(r, T);
  if (f <= ISO_FIELD_Z) {
    double e[3] = {0, 0, 0}, Td[3][6];
    e[f - ISO_FIELD_X] = 1;
    t_matrix(e, Td);
    for (int i = 0; i < 3; i++)
      for (int j = 0; j < 3; j++)
        Td[i][j] = 0; /* T' = [0 | A(e_a)] */
    /* T'^T kb T + T^T kb T' */
    double P[3][6];
    for (int i = 0; i < 3; i++)
      for (int j = 0; j < 6; j++)
        P[i][j] = mt->kb[i][0] * T[0][j] + mt->kb[i][1] * T[1][j] + mt->kb[i][2] * T[2][j];
    for (int i = 0; i < 6; i++)
      for (int j = 0; j < 6; j++) {
        double v = 0;
        for (int l = 0; l < 3; l++)
          v += Td[l][i] * P[l][j] + P[l][i] * Td[l][j];
        dK[i][j] += s * v;
      }
    return;
  }
  double R[3][3];
  iso__rotation(mt->rot, R);
  double X[3][3];
  if (f <= ISO_FIELD_KZ) {
    int l = f - ISO_FIELD_KX;
    for (int i = 0; i < 3; i++)
      for (int j = 0; j < 3; j++)
        X[i][j] = R[i][l] * R[j][l];
  } else {
    double dR[3][3];
    rotation_derivative(mt->rot, f - ISO_FIELD_RX, dR);
    for (int i = 0; i < 3; i++)
      for (int j = 0; j < 3; j++) {
        double v = 0;
        for (int l = 0; l < 3; l++)
          v += mt->k[l] * (dR[i][l] * R[j][l] + R[i][l] * dR[j][l]);
        X[i][j] = v;
      }
  }
  add_congruence(T, X, s, dK);
}

/* d ln f and d KED for every variable at the current solution. */
static void mode_derivatives(iso_objective *o, const iso_modes *md)
{
  const double (*phi)[6] = md->shape;
  double lmax = md->lambda[5];
  for (size_t i = 0; i < o->n; i++) {
    const iso_var_int *v = &o->d->var[i];
    double dK[6][6];
    memset(dK, 0, sizeof dK);
    for (size_t l = 0; l < v->n_links; l++)
      add_field_derivative(o->m, v->links[l].isolator, v->links[l].field, v->links[l].factor,
                           dK);
    /* Q = Phi K' Phi^T */
    double KP[6][6], Q[6][6];
    for (int a = 0; a < 6; a++)
      for (int j = 0; j < 6; j++) {
        double s = 0;
        for (int b = 0; b < 6; b++)
          s += dK[a][b] * phi[j][b];
        KP[a][j] = s; /* (K' phi_j)_a */
      }
    for (int k = 0; k < 6; k++)
      for (int j = 0; j < 6; j++) {
        double s = 0;
        for (int a = 0; a < 6; a++)
          s += phi[k][a] * KP[a][j];
        Q[k][j] = s;
      }
    for (int j = 0; j < 6; j++)
      o->dlnf[6 * i + j] = md->lambda[j] > 0 ? Q[j][j] / (2.0 * md->lambda[j]) : 0.0;
    if (!o->need_ked_grad)
      continue;
    for (int j = 0; j < 6; j++) {
      double dphi[6] = {0, 0, 0, 0, 0, 0};
      for (int k = 0; k < 6; k++) {
        double gap = md->lambda[j] - md->lambda[k];
        if (k == j || fabs(gap) <= 1e-9 * lmax)
          continue;
        double c = Q[k][j] / gap;
        for (int a = 0; a < 6; a++)
          dphi[a] += c * phi[k][a];
      }
      memcpy(o->dphi + 36 * i + 6 * j, dphi, sizeof dphi);
      for (int k = 0; k < 6; k++) {
        double mp = 0, mdp = 0;
        for (int a = 0; a < 6; a++) {
          mp += o->M[k][a] * phi[j][a];
          mdp += o->M[k][a] * dphi[a];
        }
        o->dked[36 * i + 6 * j + k] = dphi[k] * mp + phi[j][k] * mdp;
      }
    }
  }
}

/* ---- goals --------------------------------------------------------------- */

/* One goal's items.  For each item: g and, with grad, dg/dx into dg[n].
 * Accumulates the penalty sum max(0,g)^2 and its gradient, and the worst
 * item (violation, with its gradient for constraints). */
typedef struct scorer {
  iso_objective *o;
  int want_grad;
  double pen, worst;
  double *dpen;   /* [n] */
  double *dworst; /* [n] */
  double *dg;     /* [n] scratch */
} scorer;

static void item(scorer *s, double g)
{
  size_t n = s->o->n;
  if (!isfinite(g)) {
    /* A value that is not a number never meets a goal (a NaN compares
     * false with everything and would slip past "g > 0" below): it scores
     * like a rejected layout, with no slope to follow. */
    g = sqrt(ISO_DEGENERATE_PENALTY);
    if (s->want_grad)
      memset(s->dg, 0, n * sizeof *s->dg);
  }
  if (g > 0) {
    s->pen += g * g;
    if (s->want_grad)
      for (size_t i = 0; i < n; i++)
        s->dpen[i] += 2.0 * g * s->dg[i];
  }
  if (g > s->worst) {
    s->worst = g;
    if (s->want_grad)
      memcpy(s->dworst, s->dg, n * sizeof *s->dg);
  }
}

static double floor_hz(double f) { return f > ISO_FREQ_FLOOR_HZ ? f : ISO_FREQ_FLOOR_HZ; }

/* d ln f_j (0 when the floor is active) times c into s->dg. */
static void dg_lnf(scorer *s, const iso_modes *md, int j, double c, int add)
{
  const iso_objective *o = s->o;
  int live = md->freq_hz[j] > ISO_FREQ_FLOOR_HZ;
  for (size_t i = 0; i < o->n; i++)
    s->dg[i] = (add ? s->dg[i] : 0.0) + (live ? c * o->dlnf[6 * i + j] : 0.0);
}

static void score_band(scorer *s, const iso_goal *g, const iso_evaluation *ev,
                       iso_goal_result *r)
{
  const iso_modes *md = &ev->modes;
  double lmin = log(g->min_hz > 0 ? g->min_hz : ISO_FREQ_FLOOR_HZ), lmax = log(g->max_hz);
  r->margin = INFINITY;
  for (int j = 0; j < 6; j++) {
    int sel = g->dof >= 0 ? ev->assignment[j] == g->dof : (int)((g->modes >> j) & 1u);
    if (!sel)
      continue;
    double f = md->freq_hz[j], lf = log(floor_hz(f));
    double below = lmin - lf, above = lf - lmax;
    if (s->want_grad)
      dg_lnf(s, md, j, below > above ? -1.0 : 1.0, 0);
    item(s, below > above ? below : above);
    double m = f - g->min_hz < g->max_hz - f ? f - g->min_hz : g->max_hz - f;
    if (m < r->margin) {
      r->margin = m;
      r->value = f;
    }
  }
}

static void score_target(scorer *s, const iso_goal *g, const iso_evaluation *ev,
                         iso_goal_result *r)
{
  /* Met inside [hz (1 - tol), hz (1 + tol)]; outside, the log distance to
   * the nearer end. */
  double f = ev->modes.freq_hz[g->mode], lf = log(floor_hz(f));
  double above = lf - log(g->hz * (1.0 + g->tolerance));
  double below = log(g->hz * (1.0 - g->tolerance)) - lf;
  if (s->want_grad)
    dg_lnf(s, &ev->modes, g->mode, above >= below ? 1.0 : -1.0, 0);
  item(s, above >= below ? above : below);
  r->value = f;
  r->margin = g->tolerance - fabs(f / g->hz - 1.0);
}

/* Decoupling (any frame) and tra: each selected mode's share of its
 * assigned DOF.  In a frame other than the model's the shares are
 * iso_modes_ked_frame()'s and the assignment is made on them; the frame
 * is resolved on the scored layout's body (a microsecond: a 3x3 Jacobi at
 * most), and the shares' gradient is analytic, from d phi
 * (iso_modes_ked_frame_derivative()).  A tra goal selects the mode
 * assigned to the roll DOF of the tra frame. */
static void score_decoupling(scorer *s, const iso_goal *g, const iso_evaluation *ev,
                             iso_goal_result *r)
{
  const iso_objective *o = s->o;
  const double(*ked)[6] = (const double(*)[6])ev->modes.ked;
  const int *assign = ev->assignment;
  double fked[6][6];
  int fassign[6];
  iso_frame_map map;
  int framed = g->frame.kind != ISO_FRAME_MODEL;
  r->value = INFINITY;
  if (framed) {
    if (iso_frame_resolve(o->score_m, &g->frame, &map) != ISO_OK) {
      item(s, NAN); /* the reader refuses such frames; a last guard */
      r->margin = -INFINITY;
      return;
    }
    iso_modes_ked_frame(&ev->modes, &map, fked);
    iso_assign_modes((const double(*)[6])fked, fassign);
    ked = (const double(*)[6])fked;
    assign = fassign;
  }
  for (int j = 0; j < 6; j++) {
    int k = assign[j];
    if (g->kind == ISO_GOAL_TRA ? k != map.roll_dof : !((g->dofs >> k) & 1u))
      continue;
    double share = ked[j][k];
    if (s->want_grad)
      for (size_t i = 0; i < o->n; i++) {
        if (!framed) {
          s->dg[i] = -o->dked[36 * i + 6 * j + k];
          continue;
        }
        double dk[6][6];
        iso_modes_ked_frame_derivative(&ev->modes, &map,
                                       (const double(*)[6])(o->dphi + 36 * i), dk);
        s->dg[i] = -dk[j][k];
      }
    item(s, g->min_fraction - share);
    if (share < r->value)
      r->value = share;
  }
  r->margin = r->value - g->min_fraction;
}

static void score_separation(scorer *s, const iso_goal *g, const iso_evaluation *ev,
                             iso_goal_result *r)
{
  const iso_modes *md = &ev->modes;
  double lr = log(g->min_ratio);
  r->value = INFINITY;
  for (int j = 0; j + 1 < 6; j++) {
    double ratio = floor_hz(md->freq_hz[j + 1]) / floor_hz(md->freq_hz[j]);
    if (s->want_grad) {
      dg_lnf(s, md, j + 1, -1.0, 0);
      dg_lnf(s, md, j, 1.0, 1);
    }
    item(s, lr - log(ratio));
    if (ratio < r->value)
      r->value = ratio;
  }
  r->margin = r->value - g->min_ratio;
}

/* ---- environment goals -------------------------------------------------- */

/* The goal's response value for layout m with modes md. */
static iso_status env_goal_value(iso_objective *o, const iso_goal *g, const iso_model *m,
                                 const iso_modes *md, double *v)
{
  double zeta[6] = {0, 0, 0, 0, 0, 0};
  iso_model_get_damping(m, zeta);
  if (g->kind == ISO_GOAL_TRANSMISSIBILITY) {
    double re[6], im[6], H[6][6];
    /* With loss factors, the exact complex solve (isolayout/response.h). */
    iso_status st = iso_modes_loss_matrix(m, md, H)
                        ? iso_transmissibility_loss(md, zeta, (const double(*)[6])H, g->input,
                                                    g->at_hz, re, im)
                        : iso_transmissibility(md, zeta, g->input, g->at_hz, re, im);
    if (st)
      return st;
    if (!g->has_at) {
      *v = hypot(re[g->dof], im[g->dof]);
      return ISO_OK;
    }
    double r[3] = {g->at[0] - m->cg[0], g->at[1] - m->cg[1], g->at[2] - m->cg[2]};
    double pr[3], pi[3];
    iso_point_motion(re, r, pr);
    iso_point_motion(im, r, pi);
    *v = 0;
    for (int l = 0; l < 3; l++)
      if (g->axis < 0 || g->axis == l) {
        double t = hypot(pr[l], pi[l]);
        if (!isfinite(t)) /* fmax would drop a NaN */
          return ISO_ENONFINITE;
        *v = fmax(*v, t);
      }
    return ISO_OK;
  }
  iso_env_query q = {ISO_EQ_CG, g->dof, {g->at[0], g->at[1], g->at[2]}, -1};
  switch (g->kind) {
  case ISO_GOAL_GRMS:
  case ISO_GOAL_PEAK_ACCELERATION:
    if (g->has_at) {
      q.what = ISO_EQ_POINT;
      q.dof = g->axis;
    }
    break;
  case ISO_GOAL_SWAY:
    q.what = ISO_EQ_SWAY;
    break;
  case ISO_GOAL_ISOLATOR_LOAD:
    q.what = ISO_EQ_LOAD;
    break;
  case ISO_GOAL_STATIC_DEFLECTION:
    if (g->dof < 0)
      q.what = ISO_EQ_DEFLECTION;
    break;
  case ISO_GOAL_MOUNT_FORCE:
    q.what = ISO_EQ_MOUNT_FORCE;
    q.dof = g->axis;
    q.iso = g->isolator[0] ? g->iso_index : -1; /* "" selects every isolator */
    break;
  case ISO_GOAL_TRANSMITTED_FORCE:
    q.what = ISO_EQ_TRANSMITTED;
    break;
  default:
    return ISO_EINVAL;
  }
  return iso__env_query(o->ws, m, md, zeta, g->env, &q, v);
}

/* g = ln(value / max); a response the layout cannot have (unrestrained
 * under a static load, an undamped resonance in a PSD band) scores like a
 * rejected layout.  A limit of 0 (pareto's limit on a quantity whose anchor
 * is exactly 0, e.g. the transmitted force of a pure moment; the reader
 * takes only limits > 0) is met by 0 alone, with g = 0. */
static double env_violation(iso_status st, double v, double max)
{
  if (st != ISO_OK || !isfinite(v))
    return sqrt(ISO_DEGENERATE_PENALTY);
  if (!(max > 0))
    return v > 0 ? sqrt(ISO_DEGENERATE_PENALTY) : 0.0;
  return log(fmax(v, 1e-300) / max);
}

/* Environment goals have no analytic gradient: central differences of g,
 * each a modal solve and a response at x +/- h e_i, h = 1e-6 of the
 * variable's range. */
static void env_goal_gradient(iso_objective *o, const iso_goal *g, double *dg)
{
  const iso_design *d = o->d;
  memcpy(o->x2, o->cur_x, o->n * sizeof *o->x2);
  for (size_t i = 0; i < o->n; i++) {
    double h = 1e-6 * (d->var[i].hi - d->var[i].lo), gs[2];
    for (int side = 0; side < 2; side++) {
      o->x2[i] = o->cur_x[i] + (side ? h : -h);
      double v = 0, K[6][6];
      iso_status st = iso_design_apply(d, o->x2, o->m2);
      if (st == ISO_OK) {
        iso_model_stiffness_matrix(o->m2, K);
        st = iso_modal_solve_matrices(o->w, o->M, K, o->m2->gravity, &o->md2);
        iso__env_ws_new_modes(o->ws);
      }
      if (st == ISO_OK)
        st = env_goal_value(o, g, o->m2, &o->md2, &v);
      gs[side] = env_violation(st, v, g->max);
    }
    o->x2[i] = o->cur_x[i];
    dg[i] = (gs[1] - gs[0]) / (2 * h);
  }
  iso__env_ws_new_modes(o->ws); /* the cache now holds a perturbed layout */
}

static void score_env(scorer *s, const iso_goal *g, const iso_evaluation *ev, iso_goal_result *r)
{
  iso_objective *o = s->o;
  double v = NAN;
  iso_status st = env_goal_value(o, g, o->score_m, &ev->modes, &v);
  if (st == ISO_OK && !isfinite(v))
    st = ISO_ENONFINITE; /* the analyses check their outputs; this is the last guard */
  if (s->want_grad)
    env_goal_gradient(o, g, s->dg);
  item(s, env_violation(st, v, g->max));
  /* No value (NaN) when there is no response: never a 0 that reads as met. */
  r->value = st == ISO_OK ? v : NAN;
  r->margin = st == ISO_OK ? g->max - v : -INFINITY;
}

typedef void (*score_fn)(scorer *, const iso_goal *, const iso_evaluation *,
                         iso_goal_result *);
static const score_fn scorers[ISO_GOAL_KIND_COUNT] = {
    score_band, score_target, score_decoupling, score_separation, score_decoupling, score_env,
    score_env,  score_env,    score_env,        score_env,        score_env,        score_env,
    score_env};

/* Solves at x and scores every goal.  With grad, fills df/dx (objective) or,
 * for only_goal >= 0, the constraint's gradient.  Returns f or c. */
/* The modal solution at x into o->ev, with the mode derivatives when grad.
 * NLopt asks for the objective and then each constraint at the same x, so
 * a repeated x reuses the last solution instead of solving again. */
static void solve_at(iso_objective *o, const double *x, int grad)
{
  iso_evaluation *ev = &o->ev;
  if (o->have_last && (o->last_grad || !grad) &&
      memcmp(o->last_x, x, o->n * sizeof *x) == 0)
    return;
  double K[6][6];
  ev->status = iso_design_apply(o->d, x, o->m);
  if (ev->status == ISO_OK) {
    iso_model_stiffness_matrix(o->m, K);
    ev->status = iso_modal_solve_matrices(o->w, o->M, K, o->m->gravity, &ev->modes);
  }
  if (ev->status == ISO_OK) {
    if (o->need_assign)
      iso_assign_modes(ev->modes.ked, ev->assignment);
    else
      for (int j = 0; j < 6; j++)
        ev->assignment[j] = ev->modes.dominant_dof[j];
    if (grad)
      mode_derivatives(o, &ev->modes);
  }
  if (o->ws)
    iso__env_ws_new_modes(o->ws);
  memcpy(o->last_x, x, o->n * sizeof *x);
  o->have_last = 1;
  o->last_grad = grad;
}

static double evaluate(iso_objective *o, const double *x, double *grad, long only_goal)
{
  const iso_design *d = o->d;
  size_t n = o->n;
  iso_evaluation *ev = &o->ev;
  if (grad)
    memset(grad, 0, n * sizeof *grad);
  solve_at(o, x, grad != NULL);
  o->cur_x = x;
  o->score_m = o->m;
  ev->n_goals = d->n_goal;
  if (ev->status != ISO_OK) {
    ev->n_satisfied = 0;
    for (size_t g = 0; g < d->n_goal; g++)
      ev->goal[g] = (iso_goal_result){NAN, -INFINITY, INFINITY, ISO_DEGENERATE_PENALTY, 0};
    ev->objective = ISO_DEGENERATE_PENALTY;
    return ISO_DEGENERATE_PENALTY;
  }

  double *dpen = o->scratch, *dworst = o->scratch + n, *dg = o->scratch + 2 * n;
  double f = 0, c = 0;
  for (size_t gi = 0; gi < d->n_goal; gi++) {
    /* A constraint scores its own goal only: the others were scored by the
     * objective call at the same x, and environment goals are not cheap. */
    if (only_goal >= 0 && (long)gi != only_goal)
      continue;
    const iso_goal *g = &d->goal[gi];
    int want = grad && (only_goal < 0 ? !(g->hard && o->hard_as_constraints)
                                      : (long)gi == only_goal);
    scorer s = {o, want, 0.0, -INFINITY, dpen, dworst, dg};
    if (want)
      memset(dpen, 0, n * sizeof *dpen);
    iso_goal_result *r = &ev->goal[gi];
    scorers[g->kind](&s, g, ev, r);
    r->violation = s.worst;
    r->penalty = g->weight * s.pen;
    r->satisfied = s.worst <= 0;
    if ((long)gi == only_goal) {
      c = s.worst;
      if (want)
        memcpy(grad, dworst, n * sizeof *grad);
      continue;
    }
    if (g->hard && o->hard_as_constraints)
      continue;
    /* The same expression the optimizer's reported objective uses, so the
     * two agree to the last bit. */
    f += r->penalty * (g->hard ? ISO_HARD_WEIGHT : 1.0);
    double w = g->weight * (g->hard ? ISO_HARD_WEIGHT : 1.0);
    if (want && only_goal < 0)
      for (size_t i = 0; i < n; i++)
        grad[i] += w * dpen[i];
  }
  if (only_goal >= 0)
    return c;
  ev->n_satisfied = 0;
  for (size_t gi = 0; gi < d->n_goal; gi++)
    ev->n_satisfied += (size_t)ev->goal[gi].satisfied;
  ev->objective = f;
  return f;
}

double iso_objective_eval(iso_objective *o, const double *x, double *grad, iso_evaluation *ev)
{
  double f = evaluate(o, x, grad, -1);
  if (ev)
    *ev = o->ev;
  return f;
}

double iso_objective_constraint(iso_objective *o, size_t goal, const double *x, double *grad)
{
  return evaluate(o, x, grad, (long)goal);
}

const iso_evaluation *iso_objective_last(const iso_objective *o) { return &o->ev; }

/* A robust sample (objective_int.h): the goals scored on ev->modes, which
 * the caller solved for layout sm; no gradient. */
double iso__objective_score(iso_objective *o, const iso_model *sm, iso_evaluation *ev)
{
  const iso_design *d = o->d;
  ev->n_goals = d->n_goal;
  ev->n_satisfied = 0;
  if (ev->status != ISO_OK)
    return INFINITY;
  if (o->need_assign)
    iso_assign_modes(ev->modes.ked, ev->assignment);
  else
    for (int j = 0; j < 6; j++)
      ev->assignment[j] = ev->modes.dominant_dof[j];
  if (o->ws)
    iso__env_ws_new_modes(o->ws);
  o->score_m = sm;
  double *s3 = o->scratch, worst = -INFINITY;
  for (size_t gi = 0; gi < d->n_goal; gi++) {
    const iso_goal *g = &d->goal[gi];
    scorer s = {o, 0, 0.0, -INFINITY, s3, s3 + o->n, s3 + 2 * o->n};
    iso_goal_result *r = &ev->goal[gi];
    scorers[g->kind](&s, g, ev, r);
    r->violation = s.worst;
    r->penalty = g->weight * s.pen;
    r->satisfied = s.worst <= 0;
    ev->n_satisfied += (size_t)r->satisfied;
    worst = s.worst > worst ? s.worst : worst;
  }
  o->score_m = o->m;
  o->have_last = 0; /* the response cache holds the sample's modes */
  return worst;
}
