/*
 * model_mount.c - the model's mount models (isolayout/model.h): rotation
 * orders, axes from CAD, static stiffness and loss factors of each
 * isolator, and the static stiffness and loss matrices of the layout.  The
 * mount-level formulas are in mount.c.
 */
#include <float.h>
#include <math.h>
#include <string.h>

#include "model_int.h"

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
  double dev = iso__axes_deviation(A);
  if (deviation)
    *deviation = dev;
  if (!(dev <= tol))
    return iso__model_error(m, ISO_ERANGE,
                            "axes are not orthonormal: max |A A^T - I| is %.3g, more than "
                            "the tolerance %g",
                            dev, tol);
  if (!(iso__det3(A) > 0))
    return iso__model_error(m, ISO_ERANGE,
                            "axes are left-handed (det %.6g): local z must be x cross y",
                            iso__det3(A));
  iso__orthonormalize(A);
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
    iso__mount_body_stiffness(mt, ks, kb);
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

/* ---- parts ---------------------------------------------------------------- */

static int part_values_ok(const iso_part *p)
{
  for (int l = 0; l < 3; l++) {
    if ((p->fields & ISO_PART_STIFFNESS) && !(p->stiffness[l] >= 0 && p->stiffness[l] <= DBL_MAX))
      return 0;
    if ((p->fields & ISO_PART_STATIC_STIFFNESS) &&
        !(p->static_stiffness[l] >= 0 && p->static_stiffness[l] <= DBL_MAX))
      return 0;
  }
  if ((p->fields & ISO_PART_RATED_LOAD) && !(p->rated_load >= 0 && p->rated_load <= DBL_MAX))
    return 0;
  if ((p->fields & ISO_PART_SWAY_SPACE) && !(p->sway_space >= 0 && p->sway_space <= DBL_MAX))
    return 0;
  if ((p->fields & ISO_PART_DYNAMIC_FACTOR) &&
      !(p->dynamic_factor >= 1 && p->dynamic_factor <= DBL_MAX))
    return 0;
  if ((p->fields & ISO_PART_LOSS_FACTOR) && !(p->loss_factor >= 0 && p->loss_factor <= DBL_MAX))
    return 0;
  return !((p->fields & ISO_PART_STATIC_STIFFNESS) && (p->fields & ISO_PART_DYNAMIC_FACTOR));
}

iso_status iso_model_apply_part(iso_model *m, size_t i, const iso_part *p)
{
  if (i >= m->n_iso)
    return iso__model_error(m, ISO_ENOTFOUND, "no isolator %zu", i + 1);
  if (!p || !p->name || strlen(p->name) >= ISO_PART_NAME_MAX || !part_values_ok(p))
    return iso__model_error(m, ISO_ERANGE, "part '%s' has a value out of range",
                            p && p->name ? p->name : "?");
  iso_mount *mt = &m->iso[i];
  if (p->fields & ISO_PART_STIFFNESS)
    memcpy(mt->k, p->stiffness, sizeof mt->k);
  if (p->fields & ISO_PART_RATED_LOAD)
    mt->rated_load = p->rated_load;
  if (p->fields & ISO_PART_SWAY_SPACE)
    mt->sway_space = p->sway_space;
  if (p->fields & ISO_PART_STATIC_STIFFNESS) {
    memcpy(mt->ks, p->static_stiffness, sizeof mt->ks);
    mt->has_ks = 1;
    mt->dyn_factor = 0;
  }
  if (p->fields & ISO_PART_DYNAMIC_FACTOR) {
    mt->has_ks = 0;
    mt->dyn_factor = p->dynamic_factor;
  }
  if (p->fields & ISO_PART_LOSS_FACTOR)
    mt->loss = p->loss_factor;
  strcpy(mt->part, p->name);
  iso__mount_refresh(mt);
  return ISO_OK;
}

const char *iso_model_isolator_part(const iso_model *m, size_t i)
{
  return i < m->n_iso ? m->iso[i].part : "";
}
