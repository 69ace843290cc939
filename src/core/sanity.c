/*
 * sanity.c - plausibility warnings for a solved layout (isolayout/sanity.h,
 * "plausibility"): natural frequencies outside [0.5 Hz, 2 kHz] and a 1 G
 * static sag over 10 % of the layout's size.  The sag along axis d is the
 * CG translation u_d of K_s u = m G e_d (K_s the static stiffness matrix,
 * m the mass in consistent units, G the file's gravity), solved by
 * Cholesky; the size is the diagonal of the isolators' bounding box.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include <lapacke.h>

#include "isolayout/modal.h"
#include "isolayout/sanity.h"

/* The next free warning, or NULL when they are all used. */
static char *slot(iso_sanity *s)
{
  return s->n < ISO_SANITY_MAX ? s->text[s->n++] : NULL;
}

#define SLOT_SIZE sizeof(((iso_sanity *)0)->text[0])

static double layout_size(const iso_model *m)
{
  size_t n = iso_model_isolator_count(m);
  double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
  for (size_t i = 0; i < n; i++)
    for (int a = 0; a < 3; a++) {
      double x = iso_model_get_field(m, i, (iso_field)(ISO_FIELD_X + a));
      lo[a] = x < lo[a] ? x : lo[a];
      hi[a] = x > hi[a] ? x : hi[a];
    }
  return n < 2 ? 0 : sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
                          (hi[2] - lo[2]) * (hi[2] - lo[2]));
}

static void check_sag(const iso_model *m, const iso_modes *md, iso_sanity *s)
{
  double size = layout_size(m);
  if (!(size > 0) || md->n_rigid > 0)
    return;
  double K[6][6], L[36];
  iso_model_static_stiffness_matrix(m, K);
  memcpy(L, K, sizeof L);
  if (LAPACKE_dpotrf(LAPACK_ROW_MAJOR, 'U', 6, L, 6) != 0)
    return;
  const char *len = iso_units_length(iso_model_units(m));
  double worst = 0;
  int at = -1;
  for (int d = 0; d < 3; d++) {
    double F[6] = {0, 0, 0, 0, 0, 0};
    F[d] = md->mass[d][d] * iso_model_g(m);
    if (LAPACKE_dpotrs(LAPACK_ROW_MAJOR, 'U', 6, 1, L, 6, F, 1) != 0)
      return;
    if (fabs(F[d]) > worst)
      worst = fabs(F[d]), at = d;
  }
  char *t;
  if (at >= 0 && worst > ISO_SANITY_SAG_FRACTION * size && (t = slot(s)))
    snprintf(t, SLOT_SIZE,
             "the static sag under 1 G (%.4g %s along %s) is over 10 %% of the layout's size "
             "(%.4g %s): check the units of the stiffnesses, the mass and the positions",
             worst, len, iso_dof_name(at), size, len);
}

int iso_sanity_check(const iso_model *m, const iso_modes *md, iso_sanity *s)
{
  memset(s, 0, sizeof *s);
  const char *u = iso_units_name(iso_model_units(m));
  for (int j = 0; j < 6; j++) {
    double f = md->freq_hz[j];
    int low = md->lambda[j] > 0 && f < ISO_SANITY_F_LOW_HZ, high = f > ISO_SANITY_F_HIGH_HZ;
    char *t;
    if ((low || high) && (t = slot(s)))
      snprintf(t, SLOT_SIZE,
               "mode %d at %.4g Hz is %s: implausible for isolators; is the file really in "
               "%s?",
               j + 1, f, low ? "below 0.5 Hz" : "above 2 kHz", u);
  }
  check_sag(m, md, s);
  return s->n;
}
