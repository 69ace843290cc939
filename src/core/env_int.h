/*
 * env_int.h - environments inside the library: the parsed set a problem
 * owns, the modal transient integrator, and the goal queries.  The reader
 * is in the io layer (env_read_int.h).
 */
#ifndef ISOLAYOUT_ENV_INT_H
#define ISOLAYOUT_ENV_INT_H

#include <stdio.h>

#include "isolayout/environment.h"

typedef struct iso_env_set {
  size_t n;
  iso_environment *env; /* [n]; names and arrays owned (freed by iso__env_free) */
} iso_env_set;

void iso__env_free(iso_env_set *s);

/* Modal transient response to a base acceleration along axis (0..2) that is
 * piecewise linear through (t[k], a[k]), k < n, a in length/s^2, starting at
 * rest.  For every mode j, with q_j'' + 2 zeta_j w_j q_j' + w_j^2 q_j =
 * -Gamma_j,axis a(t), writes q[j*n + k] = q_j(t[k]) and qd[j*n + k] =
 * q_j'(t[k]), exactly for piecewise-linear input (first-order-hold /
 * ramp-invariant discretization; rigid modes, w_j = 0, integrated exactly
 * too).  t strictly ascending, t[0] is the start.  No allocation. */
void iso__modal_transient(const iso_modes *md, const double zeta[6], int axis,
                          const double *t, const double *a, size_t n, double *q, double *qd);

/* The samples a transient environment (half_sine, time_history) takes for
 * the modes md, as a double (*n_samples; the analysis refuses more than
 * 5e7).  ISO_OK, or ISO_ERANGE with the reason in why[why_len] ("a
 * half-sine of 1e+04 s needs 6e+07 time steps ..."): the loader's check of
 * a problem's start layout and the analysis share this count. */
iso_status iso__env_transient_size(const iso_modes *md, const iso_environment *env,
                                   double *n_samples, char *why, size_t why_len);

/* A scalar response for a design goal, computed with a workspace that keeps
 * its buffers between evaluations. */
typedef enum iso_env_quantity {
  ISO_EQ_CG,        /* |value| of CG DOF dof */
  ISO_EQ_POINT,     /* largest |value| of the point's translations (dof = axis or -1) */
  ISO_EQ_SWAY,      /* largest sway fraction over isolators with a sway space */
  ISO_EQ_LOAD,      /* largest load fraction over isolators with a rated load */
  ISO_EQ_DEFLECTION, /* largest |deflection| of an isolator along its local axes */
  ISO_EQ_MOUNT_FORCE, /* largest |force into the structure| along local axes (dof: one
                         axis or -1; iso: one isolator or -1) */
  ISO_EQ_TRANSMITTED  /* |total force into the structure| (environment.h transmitted_force) */
} iso_env_quantity;

typedef struct iso_env_query {
  iso_env_quantity what;
  int dof;
  double at[3]; /* model frame */
  long iso;     /* ISO_EQ_MOUNT_FORCE: the isolator, -1 = every one */
} iso_env_query;

typedef struct iso_env_ws iso_env_ws;
iso_env_ws *iso__env_ws_new(void);
void iso__env_ws_free(iso_env_ws *ws);
/* Tells the workspace the modes changed: cached transients are stale. */
void iso__env_ws_new_modes(iso_env_ws *ws);
iso_status iso__env_query(iso_env_ws *ws, const iso_model *m, const iso_modes *md,
                          const double zeta[6], const iso_environment *env,
                          const iso_env_query *q, double *value);

#endif
