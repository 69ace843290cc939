/*
 * isolayout/sanity.h - plausibility warnings for a solved layout
 * (src/core/sanity.c).
 */
#ifndef ISOLAYOUT_SANITY_H
#define ISOLAYOUT_SANITY_H

#include "isolayout/export.h"
#include "isolayout/modal.h"
#include "isolayout/model.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Warnings, not errors: results that are possible but unlikely for the
 * file's units, the usual sign of a file in one system typed as another
 * (a layout in mm-N-kg read as SI runs at 0.19 Hz and 870 Hz).  Checked:
 * a natural frequency (other than a rigid-body 0 Hz root) below
 * ISO_SANITY_F_LOW_HZ or above ISO_SANITY_F_HIGH_HZ; the static sag of
 * the CG under 1 G along x, y or z (static stiffness, translations only)
 * above ISO_SANITY_SAG_FRACTION of the layout's size, the diagonal of the
 * box around the isolators' positions (not checked for one isolator or
 * a layout with rigid-body modes). */
#define ISO_SANITY_F_LOW_HZ 0.5
#define ISO_SANITY_F_HIGH_HZ 2000.0
#define ISO_SANITY_SAG_FRACTION 0.1
#define ISO_SANITY_MAX 8

typedef struct iso_sanity {
  int n;                               /* warnings held */
  char text[ISO_SANITY_MAX][200];      /* one sentence each, no newline */
} iso_sanity;

/* Fills *out with the warnings for the solved layout; returns out->n. */
ISO_API int iso_sanity_check(const iso_model *m, const iso_modes *modes, iso_sanity *out);

#ifdef __cplusplus
}
#endif

#endif
