/*
 * optimize_int.h - the continuous search (optimize.c), which the mixed
 * search of parts (discrete.c) runs for each combination of parts.
 */
#ifndef ISOLAYOUT_OPTIMIZE_INT_H
#define ISOLAYOUT_OPTIMIZE_INT_H

#include "isolayout/optimize.h"

/* iso_optimize() of the continuous variables alone, base's parts as they
 * are (the design's discrete variables are not searched). */
iso_status iso__optimize_continuous(const iso_model *base, const iso_design *d,
                                    const iso_optimize_options *opt, iso_optimize_result *res);

#endif
