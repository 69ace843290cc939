/*
 * robust.c - the yield of a layout under tolerances (isolayout/robust.h;
 * formulas in docs/optimizer.md "Robust layouts").
 *
 * Sample i of a set is a function of (seed, i) alone, drawn as a tolerance
 * study draws case i (src/sweep/sweep.c, docs/sweeps.md): the splitmix64
 * stream (seed, 0, i), Box-Muller from two uniforms (cosine half) for a
 * normal, one uniform for a uniform.  So a verification set with seed S
 * draws exactly the stiffness factors of `isolayout tolerance best.yaml
 * --relative R --seed S`.
 *
 * The search's set keeps its factors (samples x (3 n_iso + 4) doubles) and,
 * when only stiffnesses vary, builds each sample's K as a sum of rank-one
 * terms of the layout at x,
 *   K_s = sum over isolators i and axes a of f_ia k_ia (T_i^T u_ia)(T_i^T u_ia)^T
 * (u_ia the isolator's axis a in body axes, T_i = [I | -[r_i]x]), which is
 * the model's K = sum T_i^T R_i diag(k_i) R_i^T T_i split by axis, then
 * solves it in the nominal modal basis (iso_modal_solve_near()).  With a
 * mass or CG tolerance, or environment goals (which read the layout, not
 * only its modes), each sample's layout is built through the model's
 * setters and both matrices assembled.  The verification set always builds
 * the layout through the setters and solves it with LAPACK.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "design_int.h"
#include "isolayout/robust.h"
#include "isolayout/wilson.h"
#include "model_int.h"
#include "objective_int.h"

#define GOLDEN 0x9e3779b97f4a7c15ULL
#define TWO_PI 6.283185307179586476925286766559
#define VERIFY_TAG 0x524f425553545652ULL /* "ROBUSTVR" */

struct iso_robust {
  iso_robust_spec spec;
  const iso_design *d;
  size_t n_iso, n_draw; /* draws per sample: 3 n_iso (+1 mass) (+3 cg) */
  size_t samples;
  uint64_t seed;
  int exact;
  int model_path;       /* a mass or CG tolerance: samples through the setters */
  double *draw;         /* [samples][n_draw] factors and offsets (exact: [n_draw]) */
  unsigned char *neg;   /* [samples] a stiffness factor below 0 (search set) */
  double (*Ka)[6][6];   /* [3 n_iso] rank-one terms at the current layout */
  iso_model *m;         /* the layout at x */
  iso_model *sm;        /* a sample's layout */
  iso_objective *score; /* scores a sample's goals */
  iso_modal_work *w;
  iso_evaluation ev;    /* a sample's solution and scoring */
  iso_modes nom;        /* the nominal when the caller gives none */
};

/* ---- random numbers: those of docs/sweeps.md ------------------------------ */

static uint64_t mix64(uint64_t z)
{
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

static uint64_t next(uint64_t *s)
{
  *s += GOLDEN;
  return mix64(*s);
}

static double uniform01(uint64_t *s) { return (double)(next(s) >> 11) * 0x1p-53; }

static double normal01(uint64_t *s)
{
  double u1 = (double)((next(s) >> 11) + 1) * 0x1p-53;
  double u2 = uniform01(s);
  return sqrt(-2.0 * log(u1)) * cos(TWO_PI * u2);
}

/* One draw: a unit-free deviation for tolerance t (factor - 1, or offset). */
static double deviation(uint64_t *s, double t, int uniform)
{
  return uniform ? t * (2.0 * uniform01(s) - 1.0) : t / 3.0 * normal01(s);
}

uint64_t iso_robust_verify_seed(uint64_t seed) { return mix64(seed ^ VERIFY_TAG) >> 32; }

/* Sample i's draws into row[n_draw]: stiffness factors, mass factor, CG
 * offsets (the last two only when their tolerance is not 0). */
static void draw_sample(const iso_robust *r, size_t i, double *row)
{
  uint64_t s = mix64(mix64(r->seed) ^ ((uint64_t)i * GOLDEN)); /* stream(seed, 0, i) */
  const iso_robust_spec *t = &r->spec;
  size_t k = 0;
  for (; k < 3 * r->n_iso; k++)
    row[k] = t->stiffness > 0 ? 1.0 + deviation(&s, t->stiffness, t->uniform) : 1.0;
  row[k++] = t->mass > 0 ? 1.0 + deviation(&s, t->mass, t->uniform) : 1.0;
  for (int a = 0; a < 3; a++)
    row[k++] = t->cg > 0 ? deviation(&s, t->cg, t->uniform) : 0.0;
}

/* ---- construction --------------------------------------------------------- */

iso_robust *iso_robust_new(const iso_model *base, const iso_design *d,
                           const iso_robust_spec *spec, size_t samples, uint64_t seed,
                           int exact)
{
  if (!base || !d || !spec || samples == 0)
    return NULL;
  iso_robust *r = calloc(1, sizeof *r);
  if (!r)
    return NULL;
  r->spec = *spec;
  r->d = d;
  r->n_iso = base->n_iso;
  r->n_draw = 3 * r->n_iso + 4;
  r->samples = samples;
  r->seed = seed;
  r->exact = exact;
  /* Environment goals read the layout itself (isolator loads, sway,
   * damping), not only its modes: their samples are built as layouts too. */
  int env_goals = 0;
  for (size_t g = 0; g < d->n_goal; g++)
    env_goals |= d->goal[g].kind >= ISO_GOAL_GRMS;
  r->model_path = exact || spec->mass > 0 || spec->cg > 0 || env_goals;
  size_t rows = exact ? 1 : samples;
  r->draw = malloc(rows * r->n_draw * sizeof *r->draw);
  r->neg = calloc(rows, 1);
  r->Ka = malloc((3 * r->n_iso + 1) * sizeof *r->Ka);
  r->m = iso_model_clone(base);
  r->sm = iso_model_clone(base);
  r->score = iso_objective_new(base, d, 0);
  r->w = iso_modal_work_new();
  if (!r->draw || !r->neg || !r->Ka || !r->m || !r->sm || !r->score || !r->w) {
    iso_robust_free(r);
    return NULL;
  }
  if (!exact)
    for (size_t i = 0; i < samples; i++) {
      double *row = r->draw + i * r->n_draw;
      draw_sample(r, i, row);
      for (size_t k = 0; k < 3 * r->n_iso; k++)
        r->neg[i] |= row[k] < 0;
    }
  return r;
}

void iso_robust_free(iso_robust *r)
{
  if (!r)
    return;
  free(r->draw);
  free(r->neg);
  free(r->Ka);
  iso_model_free(r->m);
  iso_model_free(r->sm);
  iso_objective_free(r->score);
  iso_modal_work_free(r->w);
  free(r);
}

/* ---- one sample ------------------------------------------------------------- */

/* The rank-one terms k_ia (T^T u)(T^T u)^T of the layout r->m. */
static void rank_one_terms(iso_robust *r)
{
  const iso_model *m = r->m;
  for (size_t i = 0; i < r->n_iso; i++) {
    const iso_mount *mt = &m->iso[i];
    double R[3][3];
    iso__rotation(mt->rot, R);
    double c[3] = {mt->pos[0] - m->cg[0], mt->pos[1] - m->cg[1], mt->pos[2] - m->cg[2]};
    for (int a = 0; a < 3; a++) {
      double u[3] = {R[0][a], R[1][a], R[2][a]};
      /* T^T u = (u, r x u): force along u at offset r from the CG */
      double v[6] = {u[0], u[1], u[2], c[1] * u[2] - c[2] * u[1], c[2] * u[0] - c[0] * u[2],
                     c[0] * u[1] - c[1] * u[0]};
      double *K = r->Ka[3 * i + (size_t)a][0]; /* the upper triangle, packed by rows */
      int t = 0;
      for (int p = 0; p < 6; p++)
        for (int q = p; q < 6; q++)
          K[t++] = mt->k[a] * v[p] * v[q];
    }
  }
}

/* Sample row's layout through the model's setters into r->sm.  ISO_OK, or
 * the setter's status (a negative stiffness, a mass not > 0). */
static iso_status sample_model(iso_robust *r, const double *row)
{
  iso_model *sm = r->sm, *m = r->m;
  iso_status st = ISO_OK;
  for (size_t i = 0; i < r->n_iso && st == ISO_OK; i++)
    for (int a = 0; a < 3 && st == ISO_OK; a++) {
      iso_field f = (iso_field)(ISO_FIELD_KX + a);
      double k = iso_model_get_field(m, i, f);
      st = r->spec.stiffness > 0 ? iso_model_set_field(sm, i, f, k * row[3 * i + (size_t)a])
                                 : iso_model_set_field(sm, i, f, k);
    }
  const double *tail = row + 3 * r->n_iso;
  if (st == ISO_OK)
    st = iso_model_set_mass(sm, r->spec.mass > 0 ? m->mass * tail[0] : m->mass);
  double cg[3] = {m->cg[0] + tail[1], m->cg[1] + tail[2], m->cg[2] + tail[3]};
  if (st == ISO_OK)
    st = iso_model_set_cg(sm, r->spec.cg > 0 ? cg : m->cg);
  return st;
}

/* Sample i solved and scored: its worst violation (+inf: no solution). */
static double score_sample(iso_robust *r, size_t i, const iso_modal_basis *b,
                           const double M[6][6], iso_robust_result *out)
{
  iso_evaluation *ev = &r->ev;
  double *row = r->exact ? r->draw : r->draw + i * r->n_draw;
  if (r->exact)
    draw_sample(r, i, row);
  double g = iso_model_gravity(r->m);
  if (r->model_path) {
    ev->status = sample_model(r, row);
    if (ev->status == ISO_OK && r->exact) {
      ev->status = iso_modal_solve(r->w, r->sm, &ev->modes);
    } else if (ev->status == ISO_OK) {
      double Ms[6][6], Ks[6][6];
      iso_model_mass_matrix(r->sm, Ms);
      iso_model_stiffness_matrix(r->sm, Ks);
      iso_modal_near_info info;
      ev->status = iso_modal_solve_near(r->w, b, Ms, Ks, g, &ev->modes, &info);
      out->fallbacks += info.path == ISO_MODAL_PATH_LAPACK;
    }
  } else if (r->neg[i]) {
    ev->status = ISO_ERANGE; /* a negative stiffness: the case fails, as in a sweep */
  } else {
    /* the 21 entries of the upper triangle, then mirrored: K_s exactly
     * symmetric */
    double up[21] = {0}, Ks[6][6];
    for (size_t t = 0; t < 3 * r->n_iso; t++) {
      double f = row[t];
      const double *K = r->Ka[t][0];
      for (int e = 0; e < 21; e++)
        up[e] += f * K[e];
    }
    int e = 0;
    for (int p = 0; p < 6; p++)
      for (int q = p; q < 6; q++, e++)
        Ks[p][q] = Ks[q][p] = up[e];
    iso_modal_near_info info;
    ev->status = iso_modal_solve_near(r->w, b, M, Ks, g, &ev->modes, &info);
    out->fallbacks += info.path == ISO_MODAL_PATH_LAPACK;
  }
  if (ev->status != ISO_OK)
    out->unsolved++;
  return iso__objective_score(r->score, r->sm, ev);
}

/* ---- the set ----------------------------------------------------------------- */

iso_status iso_robust_eval(iso_robust *r, const double *x, const iso_modes *nominal,
                           iso_robust_result *out)
{
  if (!r || !x || !out)
    return ISO_EINVAL;
  memset(out, 0, sizeof *out);
  iso_status st = iso_design_apply(r->d, x, r->m);
  if (st == ISO_OK)
    st = iso_design_apply(r->d, x, r->sm); /* the fields no tolerance touches */
  if (st != ISO_OK)
    return st;
  iso_modal_basis b;
  double M[6][6];
  iso_model_mass_matrix(r->m, M);
  if (!r->exact) {
    if (!nominal) {
      if ((st = iso_modal_solve(r->w, r->m, &r->nom)) != ISO_OK)
        return st;
      nominal = &r->nom;
    }
    if ((st = iso_modal_basis_set(&b, nominal)) != ISO_OK)
      return st;
    if (!r->model_path)
      rank_one_terms(r);
  }
  double sum = 0, width = r->spec.smoothing > 0 ? r->spec.smoothing : 0.002;
  for (size_t i = 0; i < r->samples; i++) {
    double v = score_sample(r, i, &b, M, out);
    out->passed += v <= 0;
    sum += v == INFINITY ? 0.0 : 1.0 / (1.0 + exp(v / width));
  }
  out->samples = r->samples;
  out->yield = (double)out->passed / (double)r->samples;
  out->smoothed = sum / (double)r->samples;
  iso_wilson_interval(out->passed, out->samples, ISO_ROBUST_Z95, &out->lo, &out->hi);
  return ISO_OK;
}

iso_status iso_robust_verify(const iso_model *base, const iso_design *d,
                             const iso_robust_spec *spec, const double *x,
                             iso_robust_result *out)
{
  if (!base || !d || !spec || !x || !out)
    return ISO_EINVAL;
  size_t n = spec->verify_samples ? spec->verify_samples : 10000;
  iso_robust *r = iso_robust_new(base, d, spec, n, iso_robust_verify_seed(spec->seed), 1);
  if (!r)
    return ISO_ENOMEM;
  iso_status st = iso_robust_eval(r, x, NULL, out);
  iso_robust_free(r);
  return st;
}
