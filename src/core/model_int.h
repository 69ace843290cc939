/*
 * model_int.h - the model's private layout, shared by the library's own
 * modules (the modal solve reads it directly on its hot path).
 */
#ifndef ISOLAYOUT_MODEL_INT_H
#define ISOLAYOUT_MODEL_INT_H

#include "isolayout/model.h"

typedef struct iso_mount {
  char *name;      /* owned, unique */
  double pos[3];   /* model frame */
  double k[3];     /* local axes */
  double rot[3];   /* degrees */
  int rot_order;   /* iso_rotation_order of rot */
  int has_axes;    /* axes[][] given: R = axes^T R(rot) */
  double axes[3][3]; /* rows: local x, y, z in the model frame, orthonormal */
  double kb[3][3]; /* R diag(k) R^T, body axes; kept current by setters */
  double ks[3];    /* static stiffness along local axes, if has_ks */
  int has_ks;      /* ks given explicitly */
  double dyn_factor; /* k / k_static, >= 1; 0 = not given */
  double loss;     /* hysteretic loss factor eta, >= 0 */
  double rated_load; /* force units; 0 = no limit */
  double sway_space; /* length; 0 = no limit */
  char part[ISO_PART_NAME_MAX]; /* the catalog part it is, "" = none */
} iso_mount;

struct iso_model {
  char *name;           /* owned, may be NULL */
  iso_units units;
  double gravity;       /* lbm -> lbf s^2/in divisor; 1 in SI */
  double mass;          /* input units */
  double inertia[3][3]; /* input units, about the CG */
  double cg[3];         /* model frame */
  size_t n_iso, cap_iso;
  iso_mount *iso;       /* [cap_iso], first n_iso used */
  int has_body_size;    /* body.size given */
  double body_size[3];  /* lx, ly, lz of the body's box, centred on the CG (length) */
  int has_crank;        /* body.crank_axis given */
  double crank[3];      /* the crank axis, unit, model frame */
  int has_damping;
  double zeta[6];       /* by ascending mode */
  char errmsg[256];
};

/* Records a printf-style message in m->errmsg and returns status. */
iso_status iso__model_error(const iso_model *m, iso_status status,
                            const char *fmt, ...) ISO_PRINTF(3, 4);

/* The rule on a field's value that every setter and reader applies: a
 * stiffness (kx, ky, kz) is never negative.  1 when value breaks it. */
int iso__field_negative(iso_field f, double value);

/* The storage of one field of an isolator. */
double *iso__field_slot(iso_mount *mt, iso_field f);

/* ---- one mount (mount.c): formulas that need no model ---- */

/* Recomputes mt->kb after a change of mt->k or mt->rot. */
void iso__mount_refresh(iso_mount *mt);
/* R = Rz(rz) Ry(ry) Rx(rx) for angles in degrees. */
void iso__rotation(const double deg[3], double R[3][3]);
/* The local->body rotation of a mount: its axes, order and angles. */
void iso__mount_rotation(const iso_mount *mt, double R[3][3]);
/* The mount's static stiffness along its local axes. */
void iso__mount_static_k(const iso_mount *mt, double ks[3]);

/* Adds the isolator's T^T kb T, at offset r from the CG, to K. */
void iso__add_mount_stiffness(const double kb[3][3], const double r[3],
                              double K[6][6]);
/* kb of stiffnesses k along the mount's axes. */
void iso__mount_body_stiffness(const iso_mount *mt, const double k[3], double kb[3][3]);
/* max |A A^T - I|; the determinant; the polar factor of a near-orthonormal
 * A (Newton-Schulz steps until the deviation stops falling). */
double iso__axes_deviation(const double A[3][3]);
double iso__det3(const double A[3][3]);
void iso__orthonormalize(double A[3][3]);

#endif
