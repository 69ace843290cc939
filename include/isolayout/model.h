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
 *   gravity divisor turning lbm into lbf s^2/in) or SI (m, N/m, kg, kg m^2).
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

typedef enum iso_units { ISO_UNITS_IN_LBF = 0, ISO_UNITS_SI } iso_units;

/* The gravity divisor used for in-lbf when the file gives none. */
#define ISO_GRAVITY_IN_LBF_DEFAULT 386.089
/* Standard gravity in m/s^2 (the "G" of SI environments). */
#define ISO_GRAVITY_SI 9.80665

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

/* ---- matrices (consistent units) ----------------------------------------- */
ISO_API void iso_model_mass_matrix(const iso_model *m, double M[6][6]);
ISO_API void iso_model_stiffness_matrix(const iso_model *m, double K[6][6]);

/* ---- names of things ----------------------------------------------------- */
ISO_API const char *iso_dof_name(int dof); /* "x" ... "rz" */
/* ISO_NDOF for an unknown name. */
ISO_API int iso_dof_from_name(const char *name);
ISO_API const char *iso_units_name(iso_units u);          /* "in-lbf" | "SI" */
ISO_API const char *iso_units_length(iso_units u);        /* "in" | "m" */
ISO_API const char *iso_units_force(iso_units u);         /* "lbf" | "N" */
ISO_API const char *iso_units_mass(iso_units u);          /* "lbm" | "kg" */
ISO_API const char *iso_units_mass_consistent(iso_units u); /* "lbf s^2/in" | "kg" */

#ifdef __cplusplus
}
#endif
#endif
