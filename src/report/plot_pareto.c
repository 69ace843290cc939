/*
 * plot_pareto.c - the trade-off picture of `isolayout pareto`
 * (pareto.svg), drawn with the machinery of plot.c (plot_int.h).
 *
 * Objective 2 against objective 1, linear axes: the points on the front
 * as blue discs joined in order of objective 1, dominated points as grey
 * discs, each numbered as in pareto.csv; points that do not meet every
 * goal are not drawn and are counted in the title.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <plplot.h>

#include "plot_int.h"
#include "util_int.h"

/* [lo, hi] with 5 % room, widened when it is (nearly) one value: PLplot's
 * svg device cannot label an empty range. */
static void axis_range(const double *v, const int *use, size_t n, double *lo, double *hi)
{
  *lo = INFINITY;
  *hi = -INFINITY;
  for (size_t i = 0; i < n; i++)
    if (use[i] >= 0) {
      *lo = v[i] < *lo ? v[i] : *lo;
      *hi = v[i] > *hi ? v[i] : *hi;
    }
  if (!(*hi >= *lo))
    *lo = *hi = 0;
  double mag = fabs(*lo) > fabs(*hi) ? fabs(*lo) : fabs(*hi);
  if (*hi - *lo <= 1e-6 * mag) {
    double mid = 0.5 * (*lo + *hi), d = mag > 0 ? 0.01 * mag : 0.5;
    *lo = mid - d;
    *hi = mid + d;
  }
  double pad = 0.05 * (*hi - *lo);
  *lo -= pad;
  *hi += pad;
}

/* The front's points by objective 1 (a small insertion sort: n is at most
 * a few hundred). */
static size_t front_order(const double *v1, const int *kind, size_t n, size_t *idx)
{
  size_t k = 0;
  for (size_t i = 0; i < n; i++) {
    if (kind[i] != 1)
      continue;
    size_t j = k++;
    while (j > 0 && v1[idx[j - 1]] > v1[i]) {
      idx[j] = idx[j - 1];
      j--;
    }
    idx[j] = i;
  }
  return k;
}

static iso_status pareto_draw(const char *path, const double *v1, const double *v2,
                              const int *kind, const size_t *label, size_t n,
                              const char *name1, const char *name2)
{
  size_t *idx = malloc((n ? n : 1) * sizeof *idx);
  if (!idx)
    return ISO_ENOMEM;
  size_t left_out = 0, dominated = 0;
  for (size_t i = 0; i < n; i++) {
    left_out += kind[i] < 0;
    dominated += kind[i] == 0;
  }
  size_t nf = front_order(v1, kind, n, idx);
  double xlo, xhi, ylo, yhi;
  axis_range(v1, kind, n, &xlo, &xhi);
  axis_range(v2, kind, n, &ylo, &yhi);
  iso_picture pic;
  iso_status st = iso__pic_begin(&pic, 900, 600);
  if (st != ISO_OK) {
    free(idx);
    return st;
  }
  plvpor(0.12, 0.95, 0.12, 0.88);
  plwind(xlo, xhi, ylo, yhi);
  iso__axes("bcnst", "bcnstv");
  char t[512], lab[200];
  iso__pl_escape(lab, sizeof lab, name1);
  iso__mtext("b", 3.0, 0.5, 0.5, lab);
  iso__pl_escape(lab, sizeof lab, name2);
  iso__mtext("l", 5.0, 0.5, 0.5, lab);
  snprintf(t, sizeof t, "Trade-off: %zu points on the front, %zu dominated", nf, dominated);
  if (left_out)
    snprintf(t + strlen(t), sizeof t - strlen(t), ", %zu not meeting every goal (not drawn)",
             left_out);
  plschr(0.0, 1.0);
  iso__mtext("t", 1.5, 0.5, 0.5, t);
  plschr(0.0, 0.7);
  plcol0(C_BLUE);
  for (size_t k = 0; k + 1 < nf; k++)
    iso__line2(v1[idx[k]], v2[idx[k]], v1[idx[k + 1]], v2[idx[k + 1]]);
  for (size_t i = 0; i < n; i++) {
    if (kind[i] < 0)
      continue;
    plcol0(kind[i] ? C_BLUE : C_GRID);
    iso__disc(v1[i], v2[i], 1.2);
    plcol0(C_BLACK);
    snprintf(t, sizeof t, " %zu", label[i]);
    plptex(v1[i], v2[i], 1.0, 0.0, 0.0, t);
  }
  free(idx);
  return iso__pic_end(&pic, path);
}

typedef struct pareto_args {
  const double *v1, *v2;
  const int *kind;
  const size_t *label;
  size_t n;
  const char *name1, *name2;
} pareto_args;

static iso_status pareto_thunk(const char *path, const void *args)
{
  const pareto_args *a = args;
  return pareto_draw(path, a->v1, a->v2, a->kind, a->label, a->n, a->name1, a->name2);
}

/* Drawn in a child process (plot_child.c), like every picture. */
iso_status iso__plot_pareto(const char *path, const double *v1, const double *v2,
                            const int *kind, const size_t *label, size_t n,
                            const char *name1, const char *name2)
{
  pareto_args a = {v1, v2, kind, label, n, name1, name2};
  return iso__pic_isolated(path, pareto_thunk, &a);
}
