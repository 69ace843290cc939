/*
 * model.c - the rigid body on n isolators (see isolayout/model.h).
 *
 * Mass matrix: M = diag(m, m, m, J) / g where J is the inertia tensor
 * about the CG and g the gravity divisor (1 in SI).
 * Stiffness: each isolator i at offset r = position - cg contributes
 * T^T kb T with T = [I | -[r]x] (so that d = t + theta x r, the seed's
 * u = x + c ry - b rz, v = y + a rz - c rx, w = z + b rx - a ry) and
 * kb = R diag(k) R^T its stiffness in body axes.
 */
#include <ctype.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "isolayout/environment.h"
#include "model_int.h"
#include "util_int.h"

static const char *const field_names[ISO_FIELD_COUNT] = {
    "x", "y", "z", "kx", "ky", "kz", "rx", "ry", "rz"};
static const char *const dof_names[ISO_NDOF] = {"x", "y", "z", "rx", "ry", "rz"};

iso_status iso__model_error(const iso_model *m, iso_status status,
                            const char *fmt, ...)
{
  va_list ap;
  /* errmsg is diagnostic state, not part of the model's value. */
  iso_model *mm = (iso_model *)m;
  va_start(ap, fmt);
  vsnprintf(mm->errmsg, sizeof mm->errmsg, fmt, ap);
  va_end(ap);
  return status;
}

static int all_finite(const double *v, size_t n)
{
  for (size_t i = 0; i < n; i++)
    if (!isfinite(v[i]))
      return 0;
  return 1;
}

iso_model *iso_model_new(iso_units units)
{
  iso_model *m = calloc(1, sizeof *m);
  if (!m)
    return NULL;
  m->units = units;
  m->gravity = units == ISO_UNITS_SI        ? 1.0
               : units == ISO_UNITS_MM_N_KG ? ISO_MASS_DIVISOR_MM
                                            : ISO_GRAVITY_IN_LBF_DEFAULT;
  return m;
}

void iso_model_free(iso_model *m)
{
  if (!m)
    return;
  for (size_t i = 0; i < m->n_iso; i++)
    free(m->iso[i].name);
  free(m->iso);
  free(m->name);
  free(m);
}

iso_model *iso_model_clone(const iso_model *m)
{
  iso_model *c = malloc(sizeof *c);
  if (!c)
    return NULL;
  *c = *m;
  c->name = NULL;
  c->iso = NULL;
  c->n_iso = c->cap_iso = 0;
  if (m->name && !(c->name = iso__strdup(m->name)))
    goto fail;
  if (m->n_iso) {
    c->iso = malloc(m->n_iso * sizeof *c->iso);
    if (!c->iso)
      goto fail;
    c->cap_iso = m->n_iso;
    for (size_t i = 0; i < m->n_iso; i++) {
      c->iso[i] = m->iso[i];
      if (!(c->iso[i].name = iso__strdup(m->iso[i].name)))
        goto fail;
      c->n_iso = i + 1;
    }
  }
  return c;
fail:
  iso_model_free(c);
  return NULL;
}

const char *iso_model_errmsg(const iso_model *m) { return m->errmsg; }

/* ---- body ---------------------------------------------------------------- */

iso_units iso_model_units(const iso_model *m) { return m->units; }

iso_status iso_model_set_name(iso_model *m, const char *name)
{
  char *d = iso__strdup(name ? name : "");
  if (!d)
    return ISO_ENOMEM;
  free(m->name);
  m->name = d;
  return ISO_OK;
}

const char *iso_model_name(const iso_model *m) { return m->name ? m->name : ""; }

iso_status iso_model_set_gravity(iso_model *m, double g)
{
  if (m->units != ISO_UNITS_IN_LBF)
    return iso__model_error(m, ISO_EINVAL, "gravity applies to in-lbf units only");
  if (!isfinite(g) || g <= 0)
    return iso__model_error(m, ISO_ERANGE, "gravity must be finite and > 0, got %g", g);
  m->gravity = g;
  return ISO_OK;
}

double iso_model_gravity(const iso_model *m) { return m->gravity; }

double iso_model_g(const iso_model *m)
{
  if (m->units == ISO_UNITS_MM_N_KG)
    return ISO_GRAVITY_MM;
  return m->units == ISO_UNITS_SI ? ISO_GRAVITY_SI : m->gravity;
}

iso_status iso_model_set_mass(iso_model *m, double mass)
{
  if (!isfinite(mass) || mass <= 0)
    return iso__model_error(m, ISO_ERANGE, "mass must be finite and > 0, got %g", mass);
  m->mass = mass;
  return ISO_OK;
}

double iso_model_mass(const iso_model *m) { return m->mass; }

iso_status iso_model_set_inertia(iso_model *m, const double J[3][3])
{
  if (!all_finite(&J[0][0], 9))
    return iso__model_error(m, ISO_ERANGE, "inertia must be finite");
  /* The checks run on A = J 2^-e, e the exponent of J's largest entry: an
   * exact scaling (a power of two), so that they do not depend on the units
   * and no product of entries over- or underflows (an inertia of 1e-170 is
   * as positive definite as one of 1, and one of 1e300 as symmetric). */
  double big = 0;
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++)
      big = fabs(J[i][j]) > big ? fabs(J[i][j]) : big;
  int e = 0;
  if (big > 0)
    frexp(big, &e);
  double A[3][3];
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++)
      A[i][j] = ldexp(J[i][j], -e);
  double scale = fabs(A[0][0]) + fabs(A[1][1]) + fabs(A[2][2]);
  for (int i = 0; i < 3; i++)
    for (int j = i + 1; j < 3; j++)
      if (fabs(A[i][j] - A[j][i]) > 1e-12 * scale)
        return iso__model_error(m, ISO_ERANGE,
                                "inertia tensor is not symmetric (entry %d,%d is %g, "
                                "entry %d,%d is %g)",
                                i + 1, j + 1, J[i][j], j + 1, i + 1, J[j][i]);
  /* Positive definite iff the leading principal minors are > 0 (Sylvester). */
  double d1 = A[0][0];
  double d2 = A[0][0] * A[1][1] - A[0][1] * A[1][0];
  double d3 = A[0][0] * (A[1][1] * A[2][2] - A[1][2] * A[2][1]) -
              A[0][1] * (A[1][0] * A[2][2] - A[1][2] * A[2][0]) +
              A[0][2] * (A[1][0] * A[2][1] - A[1][1] * A[2][0]);
  if (!(d1 > 0 && d2 > 0 && d3 > 0))
    return iso__model_error(m, ISO_ERANGE, "inertia tensor is not positive definite");
  /* The mean of J and J^T, halved before the sum so that entries near
   * DBL_MAX do not overflow (the same bits otherwise: halving is exact). */
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++)
      m->inertia[i][j] = i == j ? J[i][i] : 0.5 * J[i][j] + 0.5 * J[j][i];
  return ISO_OK;
}

void iso_model_get_inertia(const iso_model *m, double J[3][3])
{
  memcpy(J, m->inertia, sizeof m->inertia);
}

iso_status iso_model_set_cg(iso_model *m, const double cg[3])
{
  if (!all_finite(cg, 3))
    return iso__model_error(m, ISO_ERANGE, "cg must be finite");
  memcpy(m->cg, cg, sizeof m->cg);
  return ISO_OK;
}

void iso_model_get_cg(const iso_model *m, double cg[3]) { memcpy(cg, m->cg, sizeof m->cg); }

/* ---- isolators ----------------------------------------------------------- */

size_t iso_model_isolator_count(const iso_model *m) { return m->n_iso; }

static iso_status check_isolator(const iso_model *m, const iso_isolator *iso)
{
  if (!all_finite(iso->position, 3))
    return iso__model_error(m, ISO_ERANGE, "isolator position must be finite");
  if (!all_finite(iso->rotation_deg, 3))
    return iso__model_error(m, ISO_ERANGE, "isolator rotation must be finite");
  for (int i = 0; i < 3; i++)
    if (!isfinite(iso->stiffness[i]) || iso->stiffness[i] < 0)
      return iso__model_error(m, ISO_ERANGE,
                              "isolator stiffness must be finite and >= 0, got %g",
                              iso->stiffness[i]);
  return ISO_OK;
}

iso_status iso_model_add_isolator(iso_model *m, const iso_isolator *iso)
{
  iso_status st = check_isolator(m, iso);
  if (st)
    return st;
  if (m->n_iso == m->cap_iso) {
    size_t cap = m->cap_iso ? 2 * m->cap_iso : 8;
    iso_mount *p = realloc(m->iso, cap * sizeof *p);
    if (!p)
      return iso__model_error(m, ISO_ENOMEM, "out of memory adding isolator");
    m->iso = p;
    m->cap_iso = cap;
  }
  iso_mount *mt = &m->iso[m->n_iso];
  char buf[32];
  if (!iso->name)
    snprintf(buf, sizeof buf, "I%zu", m->n_iso + 1);
  mt->name = iso__strdup(iso->name ? iso->name : buf);
  if (!mt->name)
    return iso__model_error(m, ISO_ENOMEM, "out of memory adding isolator");
  memcpy(mt->pos, iso->position, sizeof mt->pos);
  memcpy(mt->k, iso->stiffness, sizeof mt->k);
  memcpy(mt->rot, iso->rotation_deg, sizeof mt->rot);
  mt->rated_load = mt->sway_space = 0;
  mt->rot_order = ISO_ROT_ZYX;
  mt->has_axes = mt->has_ks = 0;
  memset(mt->axes, 0, sizeof mt->axes);
  memset(mt->ks, 0, sizeof mt->ks);
  mt->dyn_factor = mt->loss = 0;
  mt->part[0] = '\0';
  iso__mount_refresh(mt);
  m->n_iso++;
  return ISO_OK;
}

iso_status iso_model_get_isolator(const iso_model *m, size_t i, iso_isolator *out)
{
  if (i >= m->n_iso)
    return ISO_ENOTFOUND;
  const iso_mount *mt = &m->iso[i];
  out->name = mt->name;
  memcpy(out->position, mt->pos, sizeof mt->pos);
  memcpy(out->stiffness, mt->k, sizeof mt->k);
  memcpy(out->rotation_deg, mt->rot, sizeof mt->rot);
  return ISO_OK;
}

iso_status iso_model_find_isolator(const iso_model *m, const char *name, size_t *index)
{
  for (size_t i = 0; i < m->n_iso; i++)
    if (strcmp(m->iso[i].name, name) == 0) {
      *index = i;
      return ISO_OK;
    }
  return ISO_ENOTFOUND;
}

double *iso__field_slot(iso_mount *mt, iso_field f)
{
  switch (f) {
  case ISO_FIELD_X:
  case ISO_FIELD_Y:
  case ISO_FIELD_Z:
    return &mt->pos[f - ISO_FIELD_X];
  case ISO_FIELD_KX:
  case ISO_FIELD_KY:
  case ISO_FIELD_KZ:
    return &mt->k[f - ISO_FIELD_KX];
  case ISO_FIELD_RX:
  case ISO_FIELD_RY:
  case ISO_FIELD_RZ:
    return &mt->rot[f - ISO_FIELD_RX];
  case ISO_FIELD_COUNT:
    break;
  }
  return NULL;
}

double iso_model_get_field(const iso_model *m, size_t i, iso_field f)
{
  if (i >= m->n_iso || f >= ISO_FIELD_COUNT || f < 0)
    return NAN;
  return *iso__field_slot(&((iso_model *)m)->iso[i], f);
}

int iso__field_negative(iso_field f, double value)
{
  return f >= ISO_FIELD_KX && f <= ISO_FIELD_KZ && value < 0;
}

iso_status iso_model_set_field(iso_model *m, size_t i, iso_field f, double value)
{
  if (i >= m->n_iso)
    return iso__model_error(m, ISO_ENOTFOUND, "no isolator %zu", i + 1);
  if (f >= ISO_FIELD_COUNT || f < 0)
    return iso__model_error(m, ISO_EINVAL, "unknown isolator field");
  if (!isfinite(value))
    return iso__model_error(m, ISO_ERANGE, "%s of %s must be finite",
                            field_names[f], m->iso[i].name);
  if (iso__field_negative(f, value))
    return iso__model_error(m, ISO_ERANGE, "%s of %s must be >= 0, got %g",
                            field_names[f], m->iso[i].name, value);
  iso_mount *mt = &m->iso[i];
  *iso__field_slot(mt, f) = value;
  if (f >= ISO_FIELD_KX)
    iso__mount_refresh(mt);
  return ISO_OK;
}

const char *iso_field_name(iso_field f)
{
  return f >= 0 && f < ISO_FIELD_COUNT ? field_names[f] : "?";
}

iso_field iso_field_from_name(const char *name)
{
  for (int f = 0; f < ISO_FIELD_COUNT; f++)
    if (strcmp(name, field_names[f]) == 0)
      return (iso_field)f;
  return ISO_FIELD_COUNT;
}

iso_status iso_model_set_isolator_limits(iso_model *m, size_t i, double rated_load,
                                         double sway_space)
{
  if (i >= m->n_iso)
    return iso__model_error(m, ISO_ENOTFOUND, "no isolator %zu", i + 1);
  if (!(rated_load >= 0 && isfinite(rated_load)) || !(sway_space >= 0 && isfinite(sway_space)))
    return iso__model_error(m, ISO_ERANGE, "rated_load and sway_space must be finite and >= 0");
  m->iso[i].rated_load = rated_load;
  m->iso[i].sway_space = sway_space;
  return ISO_OK;
}

void iso_model_get_isolator_limits(const iso_model *m, size_t i, double *rated_load,
                                   double *sway_space)
{
  *rated_load = i < m->n_iso ? m->iso[i].rated_load : 0;
  *sway_space = i < m->n_iso ? m->iso[i].sway_space : 0;
}

/* ---- damping ------------------------------------------------------------- */

iso_status iso_model_set_damping(iso_model *m, const double zeta[6])
{
  for (int j = 0; j < 6; j++)
    if (!(zeta[j] >= 0 && zeta[j] < 1))
      return iso__model_error(m, ISO_ERANGE,
                              "damping ratio must be in [0, 1), got %g", zeta[j]);
  memcpy(m->zeta, zeta, sizeof m->zeta);
  m->has_damping = 1;
  return ISO_OK;
}

iso_status iso_model_get_damping(const iso_model *m, double zeta[6])
{
  if (!m->has_damping)
    return ISO_ENOTFOUND;
  memcpy(zeta, m->zeta, sizeof m->zeta);
  return ISO_OK;
}

iso_status iso_model_set_body_size(iso_model *m, const double size[3])
{
  for (int a = 0; a < 3; a++)
    if (!(size[a] > 0 && isfinite(size[a])))
      return iso__model_error(m, ISO_ERANGE, "body size must be finite and > 0, got %g",
                              size[a]);
  memcpy(m->body_size, size, sizeof m->body_size);
  m->has_body_size = 1;
  return ISO_OK;
}

iso_status iso_model_get_body_size(const iso_model *m, double size[3])
{
  if (!m->has_body_size)
    return ISO_ENOTFOUND;
  memcpy(size, m->body_size, sizeof m->body_size);
  return ISO_OK;
}

iso_status iso_model_set_crank_axis(iso_model *m, const double c[3])
{
  double n = sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
  if (!(isfinite(n) && fabs(n - 1.0) <= ISO_AXES_TOLERANCE))
    return iso__model_error(m, ISO_ERANGE,
                            "the crank axis must be a unit vector, got [%g, %g, %g] "
                            "of length %g",
                            c[0], c[1], c[2], n);
  for (int a = 0; a < 3; a++)
    m->crank[a] = c[a] / n;
  m->has_crank = 1;
  return ISO_OK;
}

iso_status iso_model_get_crank_axis(const iso_model *m, double c[3])
{
  if (!m->has_crank)
    return ISO_ENOTFOUND;
  memcpy(c, m->crank, sizeof m->crank);
  return ISO_OK;
}

/* ---- matrices ------------------------------------------------------------ */

void iso_model_mass_matrix(const iso_model *m, double M[6][6])
{
  memset(M, 0, 36 * sizeof(double));
  double g = m->gravity;
  for (int i = 0; i < 3; i++) {
    M[i][i] = m->mass / g;
    for (int j = 0; j < 3; j++)
      M[3 + i][3 + j] = m->inertia[i][j] / g;
  }
}

void iso_model_stiffness_matrix(const iso_model *m, double K[6][6])
{
  memset(K, 0, 36 * sizeof(double));
  for (size_t n = 0; n < m->n_iso; n++) {
    const iso_mount *mt = &m->iso[n];
    double r[3] = {mt->pos[0] - m->cg[0], mt->pos[1] - m->cg[1], mt->pos[2] - m->cg[2]};
    iso__add_mount_stiffness(mt->kb, r, K);
  }
}

/* ---- names --------------------------------------------------------------- */

const char *iso_dof_name(int dof) { return dof >= 0 && dof < ISO_NDOF ? dof_names[dof] : "?"; }

int iso_dof_from_name(const char *name)
{
  for (int k = 0; k < ISO_NDOF; k++)
    if (strcmp(name, dof_names[k]) == 0)
      return k;
  return ISO_NDOF;
}

static const char *const unit_names[3][5] = {
    {"in-lbf", "in", "lbf", "lbm", "lbf s^2/in"},
    {"SI", "m", "N", "kg", "kg"},
    {"mm-N-kg", "mm", "N", "kg", "N s^2/mm"}};

static const char *unit_word(iso_units u, int w)
{
  return unit_names[u == ISO_UNITS_SI ? 1 : u == ISO_UNITS_MM_N_KG ? 2 : 0][w];
}

const char *iso_units_name(iso_units u) { return unit_word(u, 0); }
const char *iso_units_length(iso_units u) { return unit_word(u, 1); }
const char *iso_units_force(iso_units u) { return unit_word(u, 2); }
const char *iso_units_mass(iso_units u) { return unit_word(u, 3); }
const char *iso_units_mass_consistent(iso_units u) { return unit_word(u, 4); }

int iso_units_from_name(const char *name)
{
  for (int u = 0; u < 3; u++) {
    const char *a = unit_names[u][0], *b = name;
    while (*a && *b && tolower((unsigned char)*a) == tolower((unsigned char)*b))
      a++, b++;
    if (!*a && !*b)
      return u == 0 ? ISO_UNITS_IN_LBF : u == 1 ? ISO_UNITS_SI : ISO_UNITS_MM_N_KG;
  }
  return -1;
}
