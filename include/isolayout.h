/*
 * isolayout.h - the whole public API.  Anything not declared under
 * include/isolayout/ is internal and may change without notice.
 */
#ifndef ISOLAYOUT_H
#define ISOLAYOUT_H

#include "isolayout/version.h" /* generated from project(VERSION) */
#include "isolayout/status.h"
#include "isolayout/outdir.h"
#include "isolayout/model.h"
#include "isolayout/modal.h"
#include "isolayout/frames.h"
#include "isolayout/sanity.h"
#include "isolayout/response.h"
#include "isolayout/problem.h"
#include "isolayout/design.h"
#include "isolayout/objective.h"
#include "isolayout/optimize.h"
#include "isolayout/pareto.h"
#include "isolayout/wilson.h"
#include "isolayout/robust.h"
#include "isolayout/environment.h"
#include "isolayout/report.h"
#include "isolayout/sweep.h"
#include "isolayout/sweep_run.h"
/* isolayout/sweep_mpi.h: only in a build with ISOLAYOUT_MPI=ON. */

#endif
