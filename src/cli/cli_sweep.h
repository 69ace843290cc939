/*
 * cli_sweep.h - the checks `isolayout sweep` and `isolayout tolerance`
 * make before a run (cli_sweep.c), threaded or under MPI: the size of what
 * the run will write, and the --baseline directory.  Both print (the
 * estimate, the warnings, the refusals) and return an exit status, CLI_OK
 * when the run may go.  The rest of the sweep commands' shared pieces are
 * in cli.h.
 */
#ifndef ISOLAYOUT_CLI_SWEEP_H
#define ISOLAYOUT_CLI_SWEEP_H

#include <stdint.h>

#include "cli.h"

/* --max-bytes SIZE: a number of bytes, with an optional decimal suffix k,
 * M, G, T, P (and an optional B): "500M", "20GB", "1.5T".  0 on success
 * (*out > 0), -1 for anything else. */
int cli_sweep_parse_bytes(const char *s, uint64_t *out);

/* The number of cases of s and the bytes its run would write
 * (iso_sweep_estimate()).  check (--check): the line "LABEL: ok (N cases;
 * journal and results about X)" on stdout; else the same with the three
 * files' shares, on stderr, as the run starts.  Above max_bytes (0:
 * ISO_SWEEP_MAX_BYTES) without yes (--yes): instead, an error on stderr
 * saying the estimate, the limit and how to go on (--yes, --max-bytes, or
 * shrink: smaller, the advice for this command), and CLI_BAD_INPUT. */
/* The advice on shrinking a sweep, and a tolerance study, for smaller. */
#define CLI_SWEEP_SMALLER                                                                \
  "fewer samples or grid points, or an outputs: list without the outputs you do not need"
#define CLI_TOLERANCE_SMALLER "fewer --samples"
int cli_sweep_check_size(const char *cmd, const char *label, const iso_sweep *s, int yes,
                         uint64_t max_bytes, int check, const char *smaller);

/* --baseline DIR2 (NULL: none), before a run: a missing, unreadable or
 * malformed DIR2/results.csv is an error on stderr and CLI_BAD_INPUT (out
 * of memory: CLI_FAILED); a baseline of another sweep (its sweep.id, or its
 * number of cases) is compared all the same, with a warning on stderr
 * (summary.md says so too). */
int cli_sweep_check_baseline_of(const char *cmd, const iso_sweep *s, const char *baseline);

#endif
