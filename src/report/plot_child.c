/*
 * plot_child.c - every picture is drawn in a child process.
 *
 * PLplot is a dependency we cannot fix: it has hung on odd data (a
 * histogram of two values) and crashed when memory ran out (lt_dlopenext
 * loading the svg driver, plParseDrvOpts on a NULL string).  So a picture
 * function forks; the child draws with PLplot as before (plot.c) and sends
 * the finished SVG bytes back through a pipe; the parent, which never
 * calls PLplot, waits at most ISO_PICTURE_SECONDS, then writes the file
 * itself (iso__file_replace: a fresh temporary name renamed onto PATH).  A
 * child that crashes, hangs (killed with SIGKILL at the limit) or fails
 * gives ISO_EIO and no file; ISO_ENOMEM and ISO_EINVAL of the child are
 * passed on.  The numbers (CSV, JSON, reports) are written by the caller,
 * outside this, so a picture never takes them down with it.
 *
 * The child leaves with _exit(): no atexit handlers, no stdio flush of the
 * parent's buffers.  Its exit code carries the status: 0 ok, 2 ISO_ENOMEM,
 * 3 ISO_EINVAL, anything else (1, a signal) ISO_EIO.
 */
#include <errno.h>
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "outdir_int.h"
#include "plot_int.h"

/* In a drawing child: the pipe's write end, where iso__pic_deliver() sends
 * the picture.  -1 in every other process (set only after fork). */
static int child_fd = -1;

static double now_seconds(void)
{
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

iso_status iso__pic_deliver(const char *path, const char *buf, size_t len)
{
  if (child_fd < 0)
    return iso__file_replace(path, buf, len);
  while (len > 0) {
    ssize_t w = write(child_fd, buf, len);
    if (w < 0 && errno == EINTR)
      continue;
    if (w <= 0)
      return ISO_EIO;
    buf += w;
    len -= (size_t)w;
  }
  return ISO_OK;
}

/* Waits for pid until the deadline, then kills it.  Its exit status, or
 * -1 when it had to be killed or died of a signal. */
static int reap(pid_t pid, double deadline)
{
  int status = 0;
  for (;;) {
    pid_t r = waitpid(pid, &status, WNOHANG);
    if (r == pid)
      return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    if (r < 0 && errno != EINTR)
      return -1;
    if (now_seconds() >= deadline) {
      kill(pid, SIGKILL);
      while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
      }
      return -1;
    }
    struct timespec pause = {0, 2000000}; /* 2 ms */
    nanosleep(&pause, NULL);
  }
}

iso_status iso__pic_isolated(const char *path, iso_pic_draw_fn draw, const void *args)
{
  return iso__pic_isolated_for(path, draw, args, ISO_PICTURE_SECONDS);
}

iso_status iso__pic_isolated_for(const char *path, iso_pic_draw_fn draw, const void *args,
                                 double seconds)
{
  int fds[2];
  if (pipe(fds) != 0)
    return errno == ENOMEM ? ISO_ENOMEM : ISO_EIO;
  /* Other children (a sweep's, a CLI's) must not hold the pipe open. */
  fcntl(fds[0], F_SETFD, FD_CLOEXEC);
  fcntl(fds[1], F_SETFD, FD_CLOEXEC);
  pid_t pid = fork();
  if (pid < 0) {
    int err = errno;
    close(fds[0]);
    close(fds[1]);
    return err == ENOMEM || err == EAGAIN ? ISO_ENOMEM : ISO_EIO;
  }
  if (pid == 0) { /* the child: draw, send, leave */
    close(fds[0]);
    child_fd = fds[1];
    iso_status st = draw(path, args);
    _exit(st == ISO_OK ? 0 : st == ISO_ENOMEM ? 2 : st == ISO_EINVAL ? 3 : 1);
  }
  close(fds[1]);

  /* Collect the bytes until the child closes the pipe or time runs out. */
  double deadline = now_seconds() + seconds;
  char *buf = NULL;
  size_t len = 0, cap = 0;
  iso_status st = ISO_OK;
  for (;;) {
    double left = deadline - now_seconds();
    if (left <= 0) {
      st = ISO_EIO; /* hung: reap() kills it */
      break;
    }
    struct pollfd pfd = {fds[0], POLLIN, 0};
    int pr = poll(&pfd, 1, (int)(left * 1000.0) + 1);
    if (pr < 0 && errno == EINTR)
      continue;
    if (pr < 0) {
      st = ISO_EIO;
      break;
    }
    if (pr == 0)
      continue; /* the deadline check above ends it */
    if (len == cap) {
      size_t ncap = cap ? 2 * cap : 65536;
      char *nb = realloc(buf, ncap);
      if (!nb) {
        st = ISO_ENOMEM;
        break;
      }
      buf = nb;
      cap = ncap;
    }
    ssize_t r = read(fds[0], buf + len, cap - len);
    if (r < 0 && errno == EINTR)
      continue;
    if (r < 0) {
      st = ISO_EIO;
      break;
    }
    if (r == 0)
      break; /* the child is done */
    len += (size_t)r;
  }
  close(fds[0]);
  /* A failed parent kills the child at once (deadline now). */
  int code = reap(pid, st == ISO_OK ? deadline : 0);
  if (st == ISO_OK)
    st = code == 0 ? ISO_OK : code == 2 ? ISO_ENOMEM : code == 3 ? ISO_EINVAL : ISO_EIO;
  if (st == ISO_OK)
    st = iso__file_replace(path, buf, len);
  free(buf);
  return st;
}
