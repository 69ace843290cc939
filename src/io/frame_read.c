/*
 * frame_read.c - the `frame:` key of a decoupling goal (docs/optimizer.md,
 * "Frames"):
 *   frame: model | principal | tra
 *   frame: {axes: [[x1, x2, x3], [y1, y2, y3], [z1, z2, z3]], origin: cg | [x, y, z]}
 * Axes are direction cosines in the model frame, one row per frame axis,
 * checked like an isolator's axes (max |A A^T - I| <= ISO_AXES_TOLERANCE,
 * right-handed) and replaced by their polar factor; the origin is a point
 * of the model frame (default the CG).
 */
#include <math.h>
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
    static const iso_frame_kind named[] = {ISO_FRAME_MODEL, ISO_FRAME_PRINCIPAL,
                                           ISO_FRAME_TRA};
    for (size_t k = 0; k < sizeof named / sizeof named[0]; k++)
      if (strcmp(n->text, iso_frame_kind_name(named[k])) == 0) {
        f->kind = named[k];
        return 0;
      }
    return iso__pfail(c, n, "unknown frame '%.40s' (model, principal, tra, or {axes: "
                            "[[...], [...], [...]], origin: cg | [x, y, z]})",
                      n->text);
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
