/*
 * isolayout/frames.h - frames, the torque roll axis, the elastic centre
 * (src/core/frames.c).
 */
#ifndef ISOLAYOUT_FRAMES_H
#define ISOLAYOUT_FRAMES_H

#include "isolayout/export.h"
#include "isolayout/modal.h"
#include "isolayout/model.h"
#include "isolayout/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* A frame has unit axes A (rows: its x, y, z in the model frame,
 * orthonormal, right-handed) and an origin o (model frame).  The body's
 * motion q = (t, theta) (CG translation, rotation; model axes) has the
 * frame coordinates q' = S q:
 *   t'     = A (t + theta x r_o) = A t - A [r_o]x theta,  r_o = o - cg
 *   theta' = A theta
 * so S = [[A, -A [r_o]x], [0, A]] and q = S^-1 q' with
 * S^-1 = [[A^T, [r_o]x A^T], [0, A^T]].  The kinetic energy q^T M q is
 * q'^T M' q' with M' = S^-T M S^-1, so mode j's coordinates are
 * phi' = S phi and its KED shares in the frame are
 *   ked'_jk = (S phi_j)_k (W M phi_j)_k,  W = S^-T,
 * which sum over k to phi_j^T M phi_j = 1 in every frame.  The model frame
 * (A = I, o = cg) gives iso_modes.ked back exactly.
 *
 * Frames by kind:
 *   model      A = I
 *   principal  the eigenvectors of the inertia tensor J, each taken as the
 *              frame axis of the model axis it is nearest to (the
 *              permutation maximizing the sum of squared diagonal cosines),
 *              signed so that its diagonal cosine is >= 0 (the axis with the
 *              smallest one flipped when that set is left-handed)
 *   tra        the model axes turned by the smallest rotation that takes
 *              the model axis nearest the crank axis (signed like it) onto
 *              the torque roll axis: that frame axis is the TRA, and the
 *              rotation about it is DOF roll_dof (rx, ry or rz)
 *   axes       given axes and origin
 * Origins are the CG unless given.
 *
 * The torque roll axis (TRA): a free rigid body under a torque tau about
 * the crank axis c (unit) starts to turn with angular acceleration
 * J^-1 tau c: the TRA is the unit vector along J^-1 c (J about the CG).
 * For a diagonal J with c along a model axis it is c itself; J^-1 is
 * positive definite, so its angle to c is below 90 degrees.
 *
 * The elastic centre: the point e (model frame) at which the stiffness
 * matrix, taken about e, has no coupling between translation and rotation.
 * Taken about offset r_e = e - cg, K's coupling block is
 * K_tr(e) = K_tr + K_tt [r_e]x; r_e is its least-squares zero (3 unknowns,
 * 9 equations) and the residual ||K_tr(e)||_F / max(||K_tr||_F,
 * ||K_tt||_F ||r_e||, sqrt(||K_tt||_F ||K_rr||_F)) says whether it exists
 * (the last term, the coupling a lever of the layout's own size would
 * give, keeps a layout decoupled at the CG from dividing rounding by
 * rounding): 0 (to rounding) when it
 * does, so the caller judges it (ISO_ELASTIC_CENTRE_TOLERANCE is the
 * bound the CLI and reports use). */
#define ISO_ELASTIC_CENTRE_TOLERANCE 1e-9

typedef enum iso_frame_kind {
  ISO_FRAME_MODEL = 0,
  ISO_FRAME_PRINCIPAL,
  ISO_FRAME_TRA,
  ISO_FRAME_AXES
} iso_frame_kind;

/* A frame as a problem file names it. */
typedef struct iso_frame {
  iso_frame_kind kind;
  double axes[3][3]; /* ISO_FRAME_AXES: rows x, y, z in the model frame */
  int has_origin;    /* 0: the CG */
  double origin[3];  /* model frame, length units */
} iso_frame;

/* A frame resolved on a body: what the shares need. */
typedef struct iso_frame_map {
  double axes[3][3]; /* rows: the frame's unit x, y, z in the model frame */
  double origin[3];  /* model frame */
  double S[6][6];    /* q' = S q */
  double W[6][6];    /* S^-T */
  int roll_dof;      /* tra: the DOF (3..5) that is rotation about the TRA; else -1 */
} iso_frame_map;

/* "model", "principal", "tra", "axes". */
ISO_API const char *iso_frame_kind_name(iso_frame_kind k);

/* The torque roll axis of m's body.  OUT: tra[3] (unit), *angle_deg (to the
 * crank axis, may be NULL).  ISO_ENOTFOUND when the model has no crank
 * axis (iso_model_set_crank_axis()). */
ISO_API iso_status iso_model_tra(const iso_model *m, double tra[3], double *angle_deg);

/* Resolves f on m's body.  OUT: *map.  ISO_ENOTFOUND for a tra frame on a
 * model without a crank axis; ISO_EINVAL for a NULL argument, an unknown
 * kind or axes that are not orthonormal and right-handed (to
 * ISO_AXES_TOLERANCE: they are used as given). */
ISO_API iso_status iso_frame_resolve(const iso_model *m, const iso_frame *f,
                                     iso_frame_map *map);

/* The KED shares of every mode in a resolved frame.  OUT: ked[mode][dof]
 * (frame DOFs: translations of the origin and rotations, on the frame's
 * axes); rows sum to 1. */
ISO_API void iso_modes_ked_frame(const iso_modes *md, const iso_frame_map *map,
                                 double ked[6][6]);

/* The derivative of those shares along a change dphi of every mode shape
 * (M fixed): dked_jk = (S dphi_j)_k (W M phi_j)_k + (S phi_j)_k (W M dphi_j)_k. */
ISO_API void iso_modes_ked_frame_derivative(const iso_modes *md, const iso_frame_map *map,
                                            const double dphi[6][6], double dked[6][6]);

/* The elastic centre of stiffness matrix K (consistent units, about the CG
 * cg).  OUT: e[3] (model frame), *residual (see above).  ISO_ENOTFOUND when
 * K_tt is too near singular to locate one (fewer than two independent
 * translational stiffnesses). */
ISO_API iso_status iso_elastic_centre(const double K[6][6], const double cg[3], double e[3],
                                      double *residual);

#ifdef __cplusplus
}
#endif

#endif
