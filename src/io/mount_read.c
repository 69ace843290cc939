/*
 * mount_read.c - the mount-model keys of an isolator or of `defaults:`
 * (docs/problem-format.md, "Mount models"): axes, rotation_order,
 * static_stiffness, dynamic_factor, loss_factor.
 *
 * An isolator's own key wins over the default.  Conflicts are errors at
 * the mapping that holds both keys: axes with rotation (or with
 * rotation_order), static_stiffness with dynamic_factor.  Axes from
 * `defaults` apply to an isolator that gives neither axes nor rotation;
 * an isolator's own static_stiffness or dynamic_factor replaces either
 * default.
 */
#include <stdio.h>
#include <string.h>

#include "model_int.h"
#include "problem_int.h"

static int read_axes(iso_pctx *c, const ynode *n, double A[3][3])
{
  if (n->kind != YN_SEQ || n->n != 3)
    return iso__pfail(c, n, "axes must be a list of 3 direction-cosine vectors "
                            "[[x of local x, y, z], [local y], [local z]]");
  for (size_t i = 0; i < 3; i++)
    if (iso__pvector(c, n->item[i], "axes row", 3, A[i]))
      return -1;
  return 0;
}

static int read_order(iso_pctx *c, const ynode *n, int *order)
{
  const char *s;
  if (iso__pstring(c, n, "rotation_order", &s))
    return -1;
  iso_rotation_order o = iso_rotation_order_from_name(s);
  if (o == ISO_ROT_ORDER_COUNT)
    return iso__pfail(c, n, "rotation_order must be one of zyx zxy yxz yzx xzy xyz (the "
                            "factors of R left to right), got '%.40s'",
                      s);
  *order = (int)o;
  return 0;
}

static int read_nonneg(iso_pctx *c, const ynode *n, const char *what, double *v)
{
  if (iso__pnumber(c, n, what, v))
    return -1;
  if (!(*v >= 0))
    return iso__pfail(c, n, "%s must be >= 0, got %g", what, *v);
  return 0;
}

int iso__mount_keys_read(iso_pctx *c, const ynode *map, const char *what, iso_mount_keys *k)
{
  memset(k, 0, sizeof *k);
  k->at = map;
  const ynode *v;
  if ((v = iso__pget(map, "axes"))) {
    if (iso__pget(map, "rotation"))
      return iso__pfail(c, map, "%s gives both axes and rotation; give one (axes are the "
                                "direction cosines of the rotation)", what);
    if (iso__pget(map, "rotation_order"))
      return iso__pfail(c, map, "%s gives both axes and rotation_order; rotation_order "
                                "applies to rotation angles", what);
    if (read_axes(c, v, k->axes))
      return -1;
    k->axes_node = v;
  }
  if ((v = iso__pget(map, "rotation_order"))) {
    if (read_order(c, v, &k->order))
      return -1;
    k->order_node = v;
  }
  if (iso__pget(map, "static_stiffness") && iso__pget(map, "dynamic_factor"))
    return iso__pfail(c, map, "%s gives both static_stiffness and dynamic_factor; give one "
                              "(dynamic_factor = stiffness / static_stiffness)", what);
  if ((v = iso__pget(map, "static_stiffness"))) {
    if (iso__pvector(c, v, "static_stiffness", 3, k->ks))
      return -1;
    for (size_t i = 0; i < 3; i++)
      if (!(k->ks[i] >= 0))
        return iso__pfail(c, v->item[i], "static_stiffness must be >= 0, got %g", k->ks[i]);
    k->ks_node = v;
  }
  if ((v = iso__pget(map, "dynamic_factor"))) {
    if (iso__pnumber(c, v, "dynamic_factor", &k->df))
      return -1;
    if (!(k->df >= 1))
      return iso__pfail(c, v, "dynamic_factor must be >= 1 (dynamic over static stiffness; "
                              "an elastomer is stiffer under vibration), got %g", k->df);
    k->df_node = v;
  }
  if ((v = iso__pget(map, "loss_factor"))) {
    if (read_nonneg(c, v, "loss_factor", &k->loss))
      return -1;
    k->loss_node = v;
  }
  return 0;
}

int iso__mount_keys_apply(iso_pctx *c, const iso_mount_keys *own, const iso_mount_keys *dflt,
                          int own_rotation, iso_model *m, size_t i)
{
  const iso_mount_keys *ax = own->axes_node ? own : (!own_rotation && dflt->axes_node) ? dflt
                                                                                      : NULL;
  if (ax && ax == dflt && own->order_node)
    return iso__pfail(c, own->order_node, "rotation_order applies to rotation angles, and this "
                                          "isolator takes its axes from defaults (give it a "
                                          "rotation to use angles)");
  if (ax) {
    double dev;
    if (iso_model_set_isolator_axes(m, i, (const double(*)[3])ax->axes, ISO_AXES_TOLERANCE,
                                    &dev))
      return iso__pfail(c, ax->axes_node, "%s", iso_model_errmsg(m));
  } else {
    const iso_mount_keys *o = own->order_node ? own : dflt->order_node ? dflt : NULL;
    if (o && iso_model_set_rotation_order(m, i, (iso_rotation_order)o->order))
      return iso__pfail(c, o->order_node, "%s", iso_model_errmsg(m));
  }
  const iso_mount_keys *st =
      own->ks_node || own->df_node ? own : dflt->ks_node || dflt->df_node ? dflt : NULL;
  if (st && iso_model_set_isolator_static(m, i, st->ks_node ? st->ks : NULL, st->df))
    return iso__pfail(c, st->ks_node ? st->ks_node : st->df_node, "%s", iso_model_errmsg(m));
  const iso_mount_keys *lo = own->loss_node ? own : dflt->loss_node ? dflt : NULL;
  if (lo && iso_model_set_isolator_loss_factor(m, i, lo->loss))
    return iso__pfail(c, lo->loss_node, "%s", iso_model_errmsg(m));
  return 0;
}
