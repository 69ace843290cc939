/*
 * objective_int.h - the objective's scoring of a solution it did not make
 * itself (robust samples, robust.c).
 */
#ifndef ISOLAYOUT_OBJECTIVE_INT_H
#define ISOLAYOUT_OBJECTIVE_INT_H

#include "isolayout/objective.h"

/* Scores every goal of o's design on ev->modes, the solution the caller
 * made for layout sm (ev->status its status), without gradients.  OUT:
 * ev's goals, assignment and counts.  Returns the worst item violation
 * over every goal (<= 0 when every goal is met), +inf when ev->status is
 * not ISO_OK.  The objective's last evaluation (iso_objective_last) is
 * not touched, but its cache of the last point is dropped. */
double iso__objective_score(iso_objective *o, const iso_model *sm, iso_evaluation *ev);

#endif
