/*
 * fuzz_common.h - shared by the libFuzzer targets that read files (the
 * sweep loader and the time-history CSV reader take paths): a private
 * directory made once per process, a file written there per input, and
 * the diagnostic contract every loader keeps (tests/fuzz/README.md).
 */
#ifndef ISOLAYOUT_FUZZ_COMMON_H
#define ISOLAYOUT_FUZZ_COMMON_H

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "isolayout/problem.h"

static char fuzz_dir[] = "/tmp/isolayout-fuzz-XXXXXX";

static void fuzz_cleanup(void)
{
  char cmd[64];
  snprintf(cmd, sizeof cmd, "rm -rf '%s'", fuzz_dir);
  if (system(cmd) != 0)
    fprintf(stderr, "cannot remove %s\n", fuzz_dir);
}

/* The directory, made on first use and removed at exit. */
static const char *fuzz_tmpdir(void)
{
  if (strstr(fuzz_dir, "XXXXXX")) {
    if (!mkdtemp(fuzz_dir))
      abort();
    atexit(fuzz_cleanup);
  }
  return fuzz_dir;
}

/* Writes data to fuzz_tmpdir()/name; its path in path[size]. */
static void fuzz_write(const char *name, const void *data, size_t len, char *path, size_t size)
{
  snprintf(path, size, "%s/%s", fuzz_tmpdir(), name);
  FILE *f = fopen(path, "wb");
  if (!f || (len && fwrite(data, 1, len, f) != len) || fclose(f) != 0)
    abort();
}

/* A failure's diagnostic: a failure status, line and column >= 1, one
 * non-empty line without control characters. */
static void fuzz_check_diag(iso_status st, const iso_diag *d)
{
  if (st != ISO_EPARSE && st != ISO_EIO && st != ISO_ENOMEM) {
    fprintf(stderr, "unexpected status %s\n", iso_status_name(st));
    abort();
  }
  size_t n = strnlen(d->message, sizeof d->message);
  if (d->line < 1 || d->column < 1 || n == 0 || n == sizeof d->message) {
    fprintf(stderr, "bad diagnostic %d:%d: [%s]\n", d->line, d->column, d->message);
    abort();
  }
  for (size_t i = 0; i < n; i++)
    if ((unsigned char)d->message[i] < 0x20 || d->message[i] == 0x7f) {
      fprintf(stderr, "control character in the diagnostic [%s]\n", d->message);
      abort();
    }
}

#endif
