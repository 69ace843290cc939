/*
 * modal_update_int.h - the builds of iso_modal_solve_near() (modal_update.c)
 * for the tests that compare them.
 */
#ifndef ISOLAYOUT_MODAL_UPDATE_INT_H
#define ISOLAYOUT_MODAL_UPDATE_INT_H

#include "isolayout/modal.h"

/* iso_modal_solve_near() for the baseline instruction set. */
iso_status iso__modal_solve_near_generic(iso_modal_work *w, const iso_modal_basis *b,
                                         const double M[6][6], const double K[6][6],
                                         double gravity, iso_modes *out,
                                         iso_modal_near_info *info);

/* The same compiled for AVX2; call it only when
 * iso__modal_near_avx2_available() (without an AVX2 build it is the
 * baseline one). */
iso_status iso__modal_solve_near_avx2(iso_modal_work *w, const iso_modal_basis *b,
                                      const double M[6][6], const double K[6][6],
                                      double gravity, iso_modes *out, iso_modal_near_info *info);

/* 1 when this CPU and OS run the AVX2 build (and there is one). */
int iso__modal_near_avx2_available(void);

#endif
