/*
 * isolayout/model.h - the rigid body on n isolators.
 *
 * A model holds the body (mass, inertia tensor about the CG, CG position),
 * the isolators (position in the model frame, three stiffnesses along the
 * isolator's local axes, the local->body rotation) and the modal damping.
 *
 * Conventions (used by every module):
 *   DOF order x, y, z, rx, ry, rz (rotations about X, Y, Z, right hand).
 *   An isolator at offset r = position - cg = (a, b, c) moves
 *     u = x + c*ry - b*rz,  v = y + a*rz - c*rx,  w = z + b*rx - a*ry,
 *   i.e. d = t + theta x r.
 *   Rotation angles are degrees, R = Rz(rz) Ry(ry) Rx(rx) maps local to
 *   body axes, and the isolator's stiffness in body axes is R diag(k) R^T.
 *   Units are in-lbf (in, lbf/in, mass in lbm, inertia in lbm in^2, a
 *   gravity divisor turning lbm into lbf s^2/in), SI (m, N/m, kg, kg m^2)
 *   or mm-N-kg (mm, N/mm, kg, kg mm^2, a divisor of 1000 turning kg into
 *   N s^2/mm).  Beyond its springs an isolator can carry a rotation order or
 *   axes, a static stiffness and a loss factor ("mount models" below).
 *   Matrices returned by the model are in consistent units
 *   (lbf s^2/in or kg based): the input mass divided by the gravity
 *   divisor (1 in SI).
 *
 * Ownership: iso_model_new() returns a model the caller frees with
 * iso_model_free() (which accepts NULL).  Setters copy their arguments.
 * Strings returned by getters belong to the model and stay valid until the
 * model is changed or freed.  A model is not thread-safe; give each thread
 * its own copy (iso_model_clone()).
 */
#ifndef ISOLAYOUT_MODEL_H
#define ISOLAYOUT_MODEL_H

#include <stddef.h>

#include "isolayout/export.h"
#include "isolayout/status.h"

#ifdef __cplusplus
extern "C" {
#endif

#define ISO_NDOF 6

typedef enum iso_dof {
  ISO_DOF_X = 0,
  ISO_DOF_Y,
  ISO_DOF_Z,
  ISO_DOF_RX,
  ISO_DOF_RY,
  ISO_DOF_RZ
} iso_dof;

/* mm-N-kg: lengths mm, forces N, masses kg, inertias kg mm^2, stiffness
 * N/mm.  It is solved, like in-lbf, in the consistent system its lengths
 * and forces make: masses over a divisor of 1000 (kg -> N s^2/mm), G =
 * 9806.65 mm/s^2; frequencies are those of the same problem in SI. */
typedef enum iso_units { ISO_UNITS_IN_LBF = 0, ISO_UNITS_SI, ISO_UNITS_MM_N_KG } iso_units;

/* The gravity divisor used for in-lbf when the file gives none. */
#define ISO_GRAVITY_IN_LBF_DEFAULT 386.089
/* Standard gravity in m/s^2 (the "G" of SI environments). */
#define ISO_GRAVITY_SI 9.80665
/* mm-N-kg: the kg -> N s^2/mm divisor and G in mm/s^2. */
#define ISO_MASS_DIVISOR_MM 1000.0
#define ISO_GRAVITY_MM 9806.65

/* A scalar field of an isolator, as design variables and sweeps name them. */
typedef enum iso_field {
  ISO_FIELD_X = 0, /* position, model frame */
  ISO_FIELD_Y,
  ISO_FIELD_Z,
  ISO_FIELD_KX, /* stiffness along local axes */
  ISO_FIELD_KY,
  ISO_FIELD_KZ,
  ISO_FIELD_RX, /* rotation, degrees */
  ISO_FIELD_RY,
  ISO_FIELD_RZ,
  ISO_FIELD_COUNT
} iso_field;

/* One isolator, as passed to and read from a model. */
typedef struct iso_isolator {
  const char *name;       /* unique; NULL on input means "I<index+1>" */
  double position[3];     /* model frame (in | m) */
  double stiffness[3];    /* kx ky kz along local axes (lbf/in | N/m), >= 0 */
  double rotation_deg[3]; /* local->body rotation angles, degrees */
} iso_isolator;

typedef struct iso_model iso_model;

ISO_API iso_model *iso_model_new(iso_units units);
ISO_API void iso_model_free(iso_model *m);
/* A deep copy, or NULL when out of memory. */
ISO_API iso_model *iso_model_clone(const iso_model *m);
/* The message of the last failed setter, "" if none. */
ISO_API const char *iso_model_errmsg(const iso_model *m);

/* ---- body ---------------------------------------------------------------- */
ISO_API iso_units iso_model_units(const iso_model *m);
ISO_API iso_status iso_model_set_name(iso_model *m, const char *name);
ISO_API const char *iso_model_name(const iso_model *m); /* "" if unset */
/* in-lbf only: lbm -> lbf s^2/in divisor, > 0.  ISO_EINVAL in SI. */
ISO_API iso_status iso_model_set_gravity(iso_model *m, double g);
/* The divisor (1 in SI). */
ISO_API double iso_model_gravity(const iso_model *m);
/* The "G" of load factors: the divisor in in-lbf (in/s^2), 9.80665 in SI. */
ISO_API double iso_model_g(const iso_model *m);
/* Mass in input units (lbm | kg), finite and > 0. */
ISO_API iso_status iso_model_set_mass(iso_model *m, double mass);
ISO_API double iso_model_mass(const iso_model *m);
/* Inertia tensor about the CG in input units, as the matrix holds it:
 * [[Ixx,Ixy,Ixz],[Ixy,Iyy,Iyz],[Ixz,Iyz,Izz]]; must be symmetric (to
 * 1e-12 relative) and positive definite. */
ISO_API iso_status iso_model_set_inertia(iso_model *m, const double J[3][3]);
ISO_API void iso_model_get_inertia(const iso_model *m, double J[3][3]);
ISO_API iso_status iso_model_set_cg(iso_model *m, const double cg[3]);
ISO_API void iso_model_get_cg(const iso_model *m, double cg[3]);

/* ---- isolators ----------------------------------------------------------- */
ISO_API size_t iso_model_isolator_count(const iso_model *m);
/* Appends a copy.  Stiffness must be finite and >= 0, positions and angles
 * finite.  Name uniqueness is the caller's to keep (the problem parser
 * checks it); iso_model_find_isolator() returns the first match. */
ISO_API iso_status iso_model_add_isolator(iso_model *m, const iso_isolator *iso);
/* OUT: *out (its name points into the model). */
ISO_API iso_status iso_model_get_isolator(const iso_model *m, size_t i,
                                          iso_isolator *out);
/* Index of the isolator named name, or ISO_ENOTFOUND. */
ISO_API iso_status iso_model_find_isolator(const iso_model *m, const char *name,
                                           size_t *index);
ISO_API double iso_model_get_field(const iso_model *m, size_t i, iso_field f);
ISO_API iso_status iso_model_set_field(iso_model *m, size_t i, iso_field f,
                                       double value);
/* "x", "kx", "rz", ... ; ISO_FIELD_COUNT for an unknown name. */
ISO_API const char *iso_field_name(iso_field f);
ISO_API iso_field iso_field_from_name(const char *name);
/* Isolator i's limits, which the environment analyses compare with
 * (isolayout/environment.h sway and load fractions): rated_load in force
 * units, sway_space in length; 0 means "no limit". */
ISO_API iso_status iso_model_set_isolator_limits(iso_model *m, size_t i, double rated_load,
                                                 double sway_space);
ISO_API void iso_model_get_isolator_limits(const iso_model *m, size_t i, double *rated_load,
                                           double *sway_space);

/* ---- mount models (isolayout/model.h, src/core/mount.c) -------------------
 * Orientation: R maps local to body axes.  By default R = Rz(rz) Ry(ry)
 * Rx(rx) of the rotation angles; a rotation order names the three factors
 * left to right ("xyz": R = Rx Ry Rz), the angles staying per axis.  Axes
 * (direction cosines of the local x, y, z in the model frame, as the rows
 * of a matrix A) give R = A^T R(angles) (angles 0 unless a design turns
 * the isolator further).  Static stiffness: static analyses use ks, given
 * or k / dynamic_factor; everything else uses k.  Loss factor eta: the
 * frequency-domain analyses use k (1 + i eta). */
typedef enum iso_rotation_order {
  ISO_ROT_ZYX = 0, /* R = Rz Ry Rx, the default */
  ISO_ROT_ZXY,
  ISO_ROT_YXZ,
  ISO_ROT_YZX,
  ISO_ROT_XZY,
  ISO_ROT_XYZ,
  ISO_ROT_ORDER_COUNT
} iso_rotation_order;

/* The largest deviation |A A^T - I| (entrywise) of axes that are
 * orthonormalized rather than refused. */
#define ISO_AXES_TOLERANCE 1e-3

/* "zyx", ...; "?" for an unknown order. */
ISO_API const char *iso_rotation_order_name(iso_rotation_order o);
/* Case-insensitive; ISO_ROT_ORDER_COUNT for an unknown name. */
ISO_API iso_rotation_order iso_rotation_order_from_name(const char *name);
ISO_API iso_status iso_model_set_rotation_order(iso_model *m, size_t i,
                                                iso_rotation_order order);
ISO_API iso_rotation_order iso_model_rotation_order(const iso_model *m, size_t i);
/* Sets isolator i's axes (rows: local x, y, z in the model frame).  A
 * within tol of orthonormal (max |A A^T - I| <= tol) is replaced by the
 * nearest orthonormal matrix; beyond it, or left-handed (det A < 0), the
 * call fails with ISO_ERANGE.  OUT: *deviation (may be NULL), the
 * max |A A^T - I| found.  NULL axes clears them. */
ISO_API iso_status iso_model_set_isolator_axes(iso_model *m, size_t i, const double axes[3][3],
                                               double tol, double *deviation);
/* 1 and OUT: axes when isolator i has axes, else 0. */
ISO_API int iso_model_get_isolator_axes(const iso_model *m, size_t i, double axes[3][3]);
/* The local->body rotation R of isolator i (its columns are the local axes). */
ISO_API void iso_model_isolator_rotation(const iso_model *m, size_t i, double R[3][3]);
/* Static stiffness of isolator i: ks (along local axes, >= 0) or, with ks
 * NULL, dynamic_factor >= 1 (ks = k / factor); ks NULL and factor 0 clear it. */
ISO_API iso_status iso_model_set_isolator_static(iso_model *m, size_t i, const double ks[3],
                                                 double dynamic_factor);
/* OUT: ks[3] (the static stiffness in use), *has_ks, *dynamic_factor (0 if
 * none); pointers may be NULL. */
ISO_API void iso_model_get_isolator_static(const iso_model *m, size_t i, double ks[3],
                                           int *has_ks, double *dynamic_factor);
/* Hysteretic loss factor eta >= 0 of isolator i (0: none). */
ISO_API iso_status iso_model_set_isolator_loss_factor(iso_model *m, size_t i, double eta);
ISO_API double iso_model_isolator_loss_factor(const iso_model *m, size_t i);
/* 1 when any isolator has a loss factor > 0. */
ISO_API int iso_model_has_loss(const iso_model *m);
/* 1 when any isolator has a static stiffness of its own. */
ISO_API int iso_model_has_static(const iso_model *m);
/* Static stiffness matrix (K of the ks); K itself when no isolator has one. */
ISO_API void iso_model_static_stiffness_matrix(const iso_model *m, double K[6][6]);
/* The hysteretic matrix sum_i eta_i K_i (K_i isolator i's share of K). */
ISO_API void iso_model_loss_matrix(const iso_model *m, double K[6][6]);

/* ---- parts (a catalog's mounts; docs/problem-format.md "Catalog") ---------
 * A part is a mount one can buy: the fields it lists are set together on
 * every isolator that is that part, and the isolator remembers the part's
 * name (best.yaml writes `part:` back rather than the fields). */
#define ISO_PART_NAME_MAX 64 /* a part's name is shorter than this */
enum {
  ISO_PART_STIFFNESS = 1u << 0,        /* stiffness[3] */
  ISO_PART_RATED_LOAD = 1u << 1,       /* rated_load */
  ISO_PART_SWAY_SPACE = 1u << 2,       /* sway_space */
  ISO_PART_STATIC_STIFFNESS = 1u << 3, /* static_stiffness[3] */
  ISO_PART_DYNAMIC_FACTOR = 1u << 4,   /* dynamic_factor */
  ISO_PART_LOSS_FACTOR = 1u << 5       /* loss_factor */
};

typedef struct iso_part {
  const char *name;        /* unique in its catalog, shorter than ISO_PART_NAME_MAX */
  unsigned fields;         /* ISO_PART_* bits: what the part sets */
  double stiffness[3];     /* along local axes (force/length), >= 0 */
  double rated_load;       /* force; 0 = no limit */
  double sway_space;       /* length; 0 = no limit */
  double static_stiffness[3]; /* >= 0 */
  double dynamic_factor;   /* >= 1 */
  double loss_factor;      /* >= 0 */
} iso_part;

/* Makes isolator i part p: sets every field p lists (the others stay) and
 * records its name.  ISO_ENOTFOUND, ISO_ERANGE (a value out of its range,
 * or a name too long; nothing changed). */
ISO_API iso_status iso_model_apply_part(iso_model *m, size_t i, const iso_part *p);
/* The name of the part isolator i is, "" when none. */
ISO_API const char *iso_model_isolator_part(const iso_model *m, size_t i);

/* ---- damping ------------------------------------------------------------- */
/* Modal damping ratios, one per mode in ascending frequency, in [0, 1). */
ISO_API iso_status iso_model_set_damping(iso_model *m, const double zeta[6]);
/* ISO_ENOTFOUND when the model has no damping. */
ISO_API iso_status iso_model_get_damping(const iso_model *m, double zeta[6]);
/* The body's size [lx, ly, lz] (length units), a box centred on the CG, for
 * pictures only: the analysis never reads it.  ISO_ERANGE unless every
 * side is finite and > 0; get: ISO_ENOTFOUND when none was set. */
ISO_API iso_status iso_model_set_body_size(iso_model *m, const double size[3]);
ISO_API iso_status iso_model_get_body_size(const iso_model *m, double size[3]);
/* The crank axis (the direction of the torque about the crankshaft, model
 * frame), for the torque roll axis (frames.h, iso_model_tra()).  The set
 * stores c / |c|; ISO_ERANGE unless c is finite with | |c| - 1 | <=
 * ISO_AXES_TOLERANCE (a unit vector to the rounding of a CAD export).  get:
 * ISO_ENOTFOUND when none was set. */
ISO_API iso_status iso_model_set_crank_axis(iso_model *m, const double c[3]);
ISO_API iso_status iso_model_get_crank_axis(const iso_model *m, double c[3]);

/* ---- matrices (consistent units) ----------------------------------------- */
ISO_API void iso_model_mass_matrix(const iso_model *m, double M[6][6]);
ISO_API void iso_model_stiffness_matrix(const iso_model *m, double K[6][6]);

/* ---- names of things ----------------------------------------------------- */
ISO_API const char *iso_dof_name(int dof); /* "x" ... "rz" */
/* ISO_NDOF for an unknown name. */
ISO_API int iso_dof_from_name(const char *name);
ISO_API const char *iso_units_name(iso_units u);          /* "in-lbf" | "SI" | "mm-N-kg" */
ISO_API const char *iso_units_length(iso_units u);        /* "in" | "m" | "mm" */
ISO_API const char *iso_units_force(iso_units u);         /* "lbf" | "N" | "N" */
ISO_API const char *iso_units_mass(iso_units u);          /* "lbm" | "kg" | "kg" */
/* "lbf s^2/in" | "kg" | "N s^2/mm" */
ISO_API const char *iso_units_mass_consistent(iso_units u);
/* The units named name (case-insensitive), or -1 when none is. */
ISO_API int iso_units_from_name(const char *name);

#ifdef __cplusplus
}
#endif
#endif
