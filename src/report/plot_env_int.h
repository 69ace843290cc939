/*
 * plot_env_int.h - the static picture of an environment (plot_static.c),
 * which plot_env.c draws under its title (not API).
 */
#ifndef ISOLAYOUT_PLOT_ENV_INT_H
#define ISOLAYOUT_PLOT_ENV_INT_H

#include <plplot.h>

#include "isolayout/environment.h"
#include "isolayout/model.h"

/* Scratch of the static picture: [n] each, px and py [2 n + 4] (n the
 * isolators), allocated by the caller so nothing is allocated while
 * drawing. */
typedef struct iso__bar_work {
  double *frac, *defl, *other;
  PLFLT *px, *py;
} iso__bar_work;

/* Draws the bars of res (a static result, one row per isolator of m)
 * into the current page below its title; len_unit names the model's
 * length unit. */
void iso__plot_static(const iso_model *m, const iso_env_result *res, const char *len_unit,
                      const iso__bar_work *W);

#endif
