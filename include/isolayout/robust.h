/*
 * isolayout/robust.h - the yield of a layout under tolerances (the design
 * section's `robust:`, iso_robust_spec in isolayout/design.h; formulas in
 * docs/optimizer.md "Robust layouts").
 *
 * A robust set is a fixed list of samples: sample i draws, from the
 * splitmix64 stream (seed, 0, i) that `isolayout tolerance` uses
 * (docs/sweeps.md "Random numbers"), one factor per isolator stiffness
 * axis (isolator order, then kx ky kz), then a mass factor (when the mass
 * tolerance is not 0), then a CG offset per axis (when the CG tolerance is
 * not 0).  Normal: factor 1 + (t/3) z, offset (t/3) z; uniform: factor
 * 1 + t (2u - 1), offset t (2u - 1).  A sample passes when its layout
 * meets every goal.  Its worst normalized violation v (the largest item g
 * over every goal, objective.h) is smoothed into
 *   p = 1 / (1 + exp(v / width))
 * (0 for a sample with no solution: a negative stiffness, a rejected
 * layout), and the smoothed yield is the mean of p.
 *
 * The search's set (exact = 0) keeps its factors and solves each sample in
 * the nominal layout's modal basis (iso_modal_solve_near()), so every
 * layout is scored on the same samples (common random numbers): the yield
 * is a deterministic function of x.  The verification set (exact = 1)
 * draws each sample when it is scored and solves it with LAPACK
 * (iso_modal_solve(), as `isolayout tolerance` does), so its memory does
 * not grow with the number of draws.
 *
 * Ownership: iso_robust_new() copies the model and the spec; the design
 * must outlive the set.  A set holds its own workspaces: one per thread.
 */
#ifndef ISOLAYOUT_ROBUST_H
#define ISOLAYOUT_ROBUST_H

#include <stddef.h>
#include <stdint.h>

#include "isolayout/design.h"
#include "isolayout/export.h"
#include "isolayout/modal.h"
#include "isolayout/model.h"
#include "isolayout/wilson.h"

#ifdef __cplusplus
extern "C" {
#endif

#define ISO_ROBUST_Z95 1.959963984540054 /* the normal quantile of a 95 % interval */

typedef struct iso_robust_result {
  size_t samples;   /* scored */
  size_t passed;    /* that met every goal */
  double yield;     /* passed / samples */
  double smoothed;  /* mean of the logistic p (see the top) */
  double lo, hi;    /* Wilson score 95 % interval of the yield */
  size_t unsolved;  /* samples with no solution (they count as failing) */
  size_t fallbacks; /* near solves that fell back to LAPACK (exact = 0) */
} iso_robust_result;

typedef struct iso_robust iso_robust;

/* A set of samples for base with design d (its goals; its variables place
 * the layout at x in iso_robust_eval()).  spec: tolerances and smoothing
 * width (its samples and seed are not read: those given here are).
 * NULL when out of memory or for samples 0. */
ISO_API iso_robust *iso_robust_new(const iso_model *base, const iso_design *d,
                                   const iso_robust_spec *spec, size_t samples,
                                   uint64_t seed, int exact);
ISO_API void iso_robust_free(iso_robust *r);

/* Scores the layout at design point x on every sample.  nominal: the
 * layout's own solution (NULL: solved here); the search set needs it for
 * the basis.  OUT: *out.  Returns ISO_OK (a layout whose samples all fail
 * is ISO_OK with yield 0); ISO_EINVAL for NULL arguments; the status of
 * the nominal solve or design when x cannot be laid out. */
ISO_API iso_status iso_robust_eval(iso_robust *r, const double *x, const iso_modes *nominal,
                                   iso_robust_result *out);

/* The seed of the independent verification set, derived from the search
 * set's seed: mix64(seed ^ 0x524f425553545652) >> 32 (< 2^32, so
 * `isolayout tolerance --seed` takes it). */
ISO_API uint64_t iso_robust_verify_seed(uint64_t seed);

/* The verification: the layout at x scored on spec->verify_samples exact
 * draws from iso_robust_verify_seed(spec->seed).  OUT: *out. */
ISO_API iso_status iso_robust_verify(const iso_model *base, const iso_design *d,
                                     const iso_robust_spec *spec, const double *x,
                                     iso_robust_result *out);

#ifdef __cplusplus
}
#endif
#endif
