/*
 * loads_int.h - loads on the body and the forces the isolators pass into
 * the structure, as linear functionals of the body's displacement X (6, at
 * the CG; environment.c turns them into outputs of every analysis).
 */
#ifndef ISOLAYOUT_LOADS_INT_H
#define ISOLAYOUT_LOADS_INT_H

#include <stddef.h>

#include "isolayout/environment.h"

/* Rows P[a] (a = model x, y, z) of isolator i's force on the structure in
 * the model frame: F_a = P[a] . X, F = R diag(k) R^T (t + theta x r), with
 * the static stiffness when use_static.  (The hysteretic part of a
 * frequency-domain force is (1 + i eta_i) times this.) */
void iso__mount_force_rows(const iso_model *m, size_t i, int use_static, double P[3][6]);

/* The generalized load of a static environment at the CG: the body's mass
 * times its load factors (G in length/s^2: g_len) on the translations plus
 * the force and moment at `at` (iso_load_at_cg).  OUT: W[6]. */
void iso__static_load(const iso_model *m, const iso_modes *md, const iso_environment *env,
                      double g_len, double W[6]);

/* The load of a sine or psd environment driven by a load, at the CG. */
void iso__env_wrench(const iso_model *m, const iso_environment *env, double W[6]);

#endif
