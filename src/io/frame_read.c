/*
 * frame_read.c - the `frame:` key of a decoupling goal (docs/optimizer.md,
 * "Frames"):
 *   frame: model | principal | tra
 *   frame: {axes: [[x1, x2, x3], [y1, y2, y3], [z1, z2, z3]], origin: cg | [x, y, z]}
 * Axes are direction cosines in the model frame, one row per frame axis,
 * checked like an isolator's axes (max |A A^T - I| <= ISO_AXES_TOLERANCE,
 * right-handed) and replaced by their polar factor; the origin is a point
 * of the model frame (default the CG).
 *
 * The top-level `frames:` section names frames of the second form,
 *   frames: {NAME: {axes: [...], origin: cg | [x, y, z]}, ...}
 * and a goal's `frame: NAME` (or `modes --frame NAME`) takes one of them;
 * the built-in names model, principal and tra are reserved.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "model_int.h"
#include "problem_int.h"

static int read_frame_axes(iso_pctx *c, const ynode *n, double A[3][3])
{
  if (n->kind != YN_SEQ || n->n != 3)
    return iso__pfail(c, n, "frame axes must be a list of 3 unit vectors [[x axis], "
                            "[y axis], [z axis]] in the model frame");
  for (size_t i = 0; i < 3; i++)
    if (iso__pvector(c, n->item[i], "frame axes row", 3, A[i]))
      return -1;
  double dev = iso__axes_deviation((const double(*)[3])A);
  if (!(dev <= ISO_AXES_TOLERANCE))
    return iso__pfail(c, n, "frame axes are not orthonormal: max |A A^T - I| is %.3g "
                            "(at most %g is rounding)",
                      dev, ISO_AXES_TOLERANCE);
  if (!(iso__det3((const double(*)[3])A) > 0))
    return iso__pfail(c, n, "frame axes are left-handed (det %.6g): z must be x cross y",
                      iso__det3((const double(*)[3])A));
  iso__orthonormalize(A);
  return 0;
}

int iso__frame_read(iso_pctx *c, const ynode *n, iso_frame *f)
{
  memset(f, 0, sizeof *f);
  if (n->kind == YN_SCALAR) {
    if (iso__frame_by_name(c->frames, n->text, f) == 0)
      return 0;
    char names[200];
    iso__frames_list(c->frames, names, sizeof names);
    return iso__pfail(c, n, "unknown frame '%.40s' (model, principal, tra, or {axes: "
                            "[[...], [...], [...]], origin: cg | [x, y, z]}, or %s)",
                      n->text, names);
  }
  static const char *const keys[] = {"axes", "origin", NULL};
  if (iso__pexpect_map(c, n, "frame") || iso__pcheck_keys(c, n, "frame", keys))
    return -1;
  const ynode *a = iso__prequire(c, n, "frame", "axes"), *o;
  if (!a || read_frame_axes(c, a, f->axes))
    return -1;
  f->kind = ISO_FRAME_AXES;
  if ((o = iso__pget(n, "origin"))) {
    if (o->kind == YN_SCALAR && strcmp(o->text, "cg") == 0)
      return 0;
    if (o->kind != YN_SEQ)
      return iso__pfail(c, o, "frame origin must be cg or a point [x, y, z]");
    if (iso__pvector(c, o, "frame origin", 3, f->origin))
      return -1;
    f->has_origin = 1;
  }
  return 0;
}

/* ---- the frames: section ------------------------------------------------- */

int iso__frame_by_name(const iso_frame_set *set, const char *name, iso_frame *f)
{
  static const iso_frame_kind named[] = {ISO_FRAME_MODEL, ISO_FRAME_PRINCIPAL, ISO_FRAME_TRA};
  memset(f, 0, sizeof *f);
  for (size_t k = 0; k < sizeof named / sizeof named[0]; k++)
    if (strcmp(name, iso_frame_kind_name(named[k])) == 0) {
      f->kind = named[k];
      return 0;
    }
  for (size_t i = 0; set && i < set->n; i++)
    if (strcmp(set->f[i].name, name) == 0) {
      *f = set->f[i].frame;
      return 0;
    }
  return -1;
}

void iso__frames_list(const iso_frame_set *set, char *out, size_t cap)
{
  size_t used = (size_t)snprintf(out, cap, "%s", set && set->n ? "a name of frames: " :
                                                 "a name of a top-level frames: section, "
                                                 "which this file has not");
  for (size_t i = 0; set && i < set->n && used < cap; i++)
    used += (size_t)snprintf(out + used, cap - used, "%s%.40s", i ? ", " : "", set->f[i].name);
  if (used >= cap && cap > 4)
    memcpy(out + cap - 4, "...", 4);
}

void iso__frames_free(iso_frame_set *set)
{
  if (!set)
    return;
  for (size_t i = 0; i < set->n; i++)
    free(set->f[i].name);
  free(set->f);
  set->f = NULL;
  set->n = 0;
}

/* One entry NAME: {axes, origin} of frames: (key k, value v), checked
 * against the reserved names and the entries before it. */
static int read_named_frame(iso_pctx *c, const ynode *map, size_t i, iso_named_frame *out)
{
  const ynode *k = map->item[2 * i], *v = map->item[2 * i + 1];
  if (k->kind != YN_SCALAR || k->len == 0 || strlen(k->text) != k->len)
    return iso__pfail(c, k, "a frame's name (a key of frames:) must be a plain, non-empty name");
  static const char *const reserved[] = {"model", "principal", "tra", "axes", "cg"};
  for (size_t r = 0; r < sizeof reserved / sizeof reserved[0]; r++)
    if (strcmp(k->text, reserved[r]) == 0)
      return iso__pfail(c, k, "frame name '%s' is reserved (model, principal and tra are "
                              "built in; axes and cg are keys): choose another name",
                        k->text);
  for (size_t j = 0; j < i; j++)
    if (strcmp(map->item[2 * j]->text, k->text) == 0)
      return iso__pfail(c, k, "duplicate frame name '%.40s' in frames: (first at line %d)",
                        k->text, map->item[2 * j]->line);
  char what[80];
  snprintf(what, sizeof what, "frames.%.40s", k->text);
  if (iso__pexpect_map(c, v, what) || iso__frame_read(c, v, &out->frame))
    return -1;
  if (!(out->name = malloc(k->len + 1)))
    return iso__poom(c, k, "out of memory");
  memcpy(out->name, k->text, k->len + 1);
  return 0;
}

int iso__frames_read(iso_pctx *c, const ynode *n, iso_frame_set *set)
{
  memset(set, 0, sizeof *set);
  if (iso__pexpect_map(c, n, "frames"))
    return -1;
  if (n->n == 0)
    return 0;
  if (!(set->f = calloc(n->n, sizeof *set->f)))
    return iso__poom(c, n, "out of memory reading %zu frames", n->n);
  for (size_t i = 0; i < n->n; i++) {
    if (read_named_frame(c, n, i, &set->f[i]))
      goto fail;
    set->n = i + 1;
  }
  return 0;
fail:
  iso__frames_free(set);
  return -1;
}
