#!/usr/bin/env bash
# Prove the README Quick start on a truly fresh Debian 12 (bookworm):
#   debootstrap --variant=minbase a new root, copy this checkout into it and run
#     ./scripts/quickstart.sh && ./scripts/test.sh
#   inside `chroot`, with a clean environment.
#
# Exit status: 0 on success, or when the mirror cannot be reached at all (prints
# "SKIP: ..."); non-zero when any of the project's own commands fail in the root.
#
# Needs root (debootstrap, mount, chroot); re-runs itself with sudo if possible.
#
# Environment (all optional):
#   ISOLAYOUT_FRESH_CMD      command run in the root, from /isolayout
#                            (default: ./scripts/quickstart.sh && ./scripts/test.sh)
#   ISOLAYOUT_FRESH_ROOT     where to build the root (default: ${TMPDIR:-/tmp}/isolayout-fresh-root);
#                            it is deleted and created anew on every run
#   ISOLAYOUT_FRESH_MIRROR   Debian mirror (default: the host's apt source for bookworm,
#                            else http://deb.debian.org/debian)
#   ISOLAYOUT_FRESH_CACHE    download cache for .deb files, kept between runs so a
#                            rerun does not download again (default:
#                            ${TMPDIR:-/tmp}/isolayout-fresh-cache; "off" disables).
#                            Only downloads are cached: the root is always new.
#   ISOLAYOUT_FRESH_KEEP     1 = keep the root after the run (default: kept only on failure)
#   ISOLAYOUT_FRESH_TIMEOUT  seconds allowed for the command in the root (default 3000)
#   ISOLAYOUT_FRESH_MIN_FREE_MB  free disk needed to try at all (default 4000; else SKIP)
set -euo pipefail

SUITE=bookworm
DEFAULT_MIRROR=http://deb.debian.org/debian
REPO_DIR="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
FRESH_CMD="${ISOLAYOUT_FRESH_CMD:-./scripts/quickstart.sh && ./scripts/test.sh}"
TMPBASE="${TMPDIR:-/tmp}"
ROOT="${ISOLAYOUT_FRESH_ROOT:-$TMPBASE/isolayout-fresh-root}"
CACHE="${ISOLAYOUT_FRESH_CACHE:-$TMPBASE/isolayout-fresh-cache}"
KEEP="${ISOLAYOUT_FRESH_KEEP:-0}"
CMD_TIMEOUT="${ISOLAYOUT_FRESH_TIMEOUT:-3000}"
MIN_FREE_MB="${ISOLAYOUT_FRESH_MIN_FREE_MB:-4000}"

log()  { printf '[fresh-debian-check] %s\n' "$*"; }
skip() { printf 'SKIP: %s\n' "$*"; exit 0; }
die()  { printf '[fresh-debian-check] ERROR: %s\n' "$*" >&2; exit 1; }

# --- root -------------------------------------------------------------------
if [[ $(id -u) -ne 0 ]]; then
  if command -v sudo >/dev/null 2>&1; then
    log "not root: re-running with sudo"
    exec sudo --preserve-env=ISOLAYOUT_FRESH_CMD,ISOLAYOUT_FRESH_ROOT,ISOLAYOUT_FRESH_MIRROR,ISOLAYOUT_FRESH_CACHE,ISOLAYOUT_FRESH_KEEP,ISOLAYOUT_FRESH_TIMEOUT,ISOLAYOUT_FRESH_MIN_FREE_MB,TMPDIR,CI \
      bash "$0" "$@"
  fi
  die "must run as root (debootstrap, mount and chroot need it), and sudo is not available"
fi

case "$ROOT" in
  /|/tmp|/tmp/|/var/tmp|"$REPO_DIR"|"$REPO_DIR"/*|"") die "refusing to use '$ROOT' as the fresh root";;
esac
[[ "$ROOT" == /* ]] || die "ISOLAYOUT_FRESH_ROOT must be an absolute path"

# --- one run at a time --------------------------------------------------------
mkdir -p "$(dirname "$ROOT")"
exec 9>"$ROOT.lock"
flock -w 3600 9 || die "another fresh-debian-check holds $ROOT.lock"

# --- host tools ---------------------------------------------------------------
need=()
command -v debootstrap >/dev/null 2>&1 || need+=(debootstrap)
[[ -s /usr/share/keyrings/debian-archive-keyring.gpg ]] || need+=(debian-archive-keyring)
if [[ ${#need[@]} -ne 0 ]]; then
  log "installing on the host: ${need[*]}"
  if ! { DEBIAN_FRONTEND=noninteractive apt-get -o Acquire::Retries=3 update &&
         DEBIAN_FRONTEND=noninteractive apt-get -o Acquire::Retries=3 -o DPkg::Lock::Timeout=600 \
           install -y --no-install-recommends "${need[@]}"; }; then
    skip "could not install ${need[*]} on the host (Debian mirror unreachable?)"
  fi
fi

# --- apt sources of the host ------------------------------------------------------
# Prints "URI SUITE COMPONENT..." for every enabled binary ("deb") source.
host_sources() {
  local f
  for f in /etc/apt/sources.list.d/*.sources; do
    [[ -r "$f" ]] || continue
    awk '
      function flush(   nu, ns, i, j, u, s) {
        if (types ~ /(^|[ \t])deb([ \t]|$)/ && tolower(enabled) != "no" && uris != "" && suites != "") {
          nu = split(uris, u, /[ \t]+/); ns = split(suites, s, /[ \t]+/)
          for (i = 1; i <= nu; i++) for (j = 1; j <= ns; j++)
            if (u[i] != "" && s[j] != "") print u[i], s[j], comps
        }
        types = uris = suites = comps = enabled = ""; last = ""
      }
      /^[ \t]*#/ { next }
      /^[ \t]*$/ { flush(); next }
      /^[ \t]/   { v = $0; sub(/^[ \t]+/, "", v)
                   if (last == "uris") uris = uris " " v; else if (last == "suites") suites = suites " " v
                   else if (last == "components") comps = comps " " v
                   next }
      { key = tolower($0); sub(/:.*/, "", key); v = $0; sub(/^[^:]*:[ \t]*/, "", v); last = key
        if (key == "types") types = v; else if (key == "uris") uris = v
        else if (key == "suites") suites = v; else if (key == "components") comps = v
        else if (key == "enabled") enabled = v }
      END { flush() }' "$f"
  done
  for f in /etc/apt/sources.list /etc/apt/sources.list.d/*.list; do
    [[ -r "$f" ]] || continue
    awk '$1 == "deb" { i = 2; if ($2 ~ /^\[/) { while (i <= NF && $i !~ /\]$/) i++; i++ }
                       line = $(i) " " $(i+1); for (k = i+2; k <= NF; k++) line = line " " $k; print line }' "$f"
  done
}

SOURCES="$(host_sources | awk -v s="$SUITE" '($2 == s || $2 == s "-updates" || $2 == s "-security") && $1 ~ /^https?:\/\// && !seen[$1 " " $2]++' || true)"
MIRROR="${ISOLAYOUT_FRESH_MIRROR:-$(awk -v s="$SUITE" '$2 == s { print $1; exit }' <<<"$SOURCES")}"
MIRROR="${MIRROR:-$DEFAULT_MIRROR}"
log "mirror: $MIRROR"
if [[ -z "${ISOLAYOUT_FRESH_MIRROR:-}" && -n "$SOURCES" ]]; then
  log "apt sources for the root (same as the host's bookworm sources):"
  sed 's/^/    deb /' <<<"$SOURCES"
else
  SOURCES="$MIRROR $SUITE main"
fi

# --- disk space -------------------------------------------------------------------
free_mb=$(df -Pm "$(dirname "$ROOT")" | awk 'NR == 2 { print $4 }')
if [[ -n "$free_mb" && "$free_mb" -lt "$MIN_FREE_MB" ]]; then
  skip "only ${free_mb} MB free under $(dirname "$ROOT"); need ${MIN_FREE_MB} MB for a fresh root"
fi

# --- mounts and cleanup -----------------------------------------------------------
MOUNTS=()
mnt() { # mnt TARGET MOUNT-ARGS...
  local target="$1"; shift
  mkdir -p "$target"
  mount "$@" "$target"
  MOUNTS+=("$target")
}

mounts_under_root() {
  # every mount point at or below $ROOT, deepest first
  awk -v r="$ROOT" '{ m = $2; gsub(/\\040/, " ", m); if (m == r || index(m, r "/") == 1) print m }' /proc/mounts | sort -r
}

kill_root_procs() {
  local p r
  for p in /proc/[0-9]*; do
    r=$(readlink "$p/root" 2>/dev/null) || continue
    if [[ "$r" == "$ROOT" || "$r" == "$ROOT"/* ]]; then
      kill -9 "${p#/proc/}" 2>/dev/null || true
    fi
  done
}

unmount_all() {
  local m
  kill_root_procs
  while read -r m; do
    [[ -n "$m" ]] || continue
    umount "$m" 2>/dev/null || umount -l "$m" 2>/dev/null || log "warning: could not unmount $m"
  done < <(mounts_under_root)
  MOUNTS=()
}

remove_root() {
  unmount_all
  if [[ -n "$(mounts_under_root)" ]]; then
    die "something is still mounted under $ROOT; not deleting it"
  fi
  rm -rf --one-file-system "$ROOT"
}

# Run a long command in the background and wait for it, so that a TERM/INT sent
# to this script runs the cleanup trap at once (bash defers traps while a
# foreground child runs).  Sets RUN_RC.
CHILD=""
run_waited() {
  set +e
  "$@" &
  CHILD=$!
  wait "$CHILD"
  RUN_RC=$?
  CHILD=""
  set -e
}

STATUS=1
cleanup() {
  local rc=$?
  set +e
  if [[ -n "$CHILD" ]]; then
    # timeout(1) runs in its own process group: end it and everything under it
    kill -TERM -- "-$CHILD" 2>/dev/null || kill -TERM "$CHILD" 2>/dev/null
    sleep 2
    kill -KILL -- "-$CHILD" 2>/dev/null
  fi
  unmount_all
  if [[ "$KEEP" == 1 || ( $STATUS -ne 0 && -d "$ROOT/isolayout" ) ]]; then
    log "fresh root kept for inspection: $ROOT (chroot $ROOT /bin/bash)"
  elif [[ -d "$ROOT" ]]; then
    if [[ -n "$(mounts_under_root)" ]]; then
      log "warning: something is still mounted under $ROOT; not deleting it"
    else
      rm -rf --one-file-system "$ROOT"
    fi
  fi
  exit "$rc"
}
trap cleanup EXIT
trap 'exit 130' INT
trap 'exit 143' TERM

# --- debootstrap -------------------------------------------------------------------
if [[ -e "$ROOT" ]]; then
  log "removing previous root $ROOT"
  remove_root
fi
mkdir -p "$ROOT"

DB_ARGS=(--variant=minbase)
if [[ "$CACHE" != off ]]; then
  mkdir -p "$CACHE/debootstrap" "$CACHE/apt-archives/partial"
  DB_ARGS+=("--cache-dir=$CACHE/debootstrap")
fi
[[ "$MIRROR" == https://* ]] && DB_ARGS+=(--include=ca-certificates)

DB_LOG="$(mktemp "$TMPBASE/isolayout-debootstrap.XXXXXX.log")"
log "debootstrap ${DB_ARGS[*]} $SUITE $ROOT $MIRROR"
t0=$(date +%s)
run_waited timeout 1800 debootstrap "${DB_ARGS[@]}" "$SUITE" "$ROOT" "$MIRROR" >"$DB_LOG" 2>&1
db_rc=$RUN_RC
t_db=$(( $(date +%s) - t0 ))
if [[ $db_rc -ne 0 ]]; then
  tail -n 30 "$DB_LOG"
  [[ -f "$ROOT/debootstrap/debootstrap.log" ]] && tail -n 30 "$ROOT/debootstrap/debootstrap.log"
  net_re="Failed getting release file|Failed getting release signature file|Couldn't download|Couldn't retrieve|unable to resolve|Temporary failure in name resolution|Name or service not known|Connection refused|Connection timed out|Network is unreachable|No route to host|Could not resolve|failed: "
  if [[ $db_rc -eq 124 ]] || grep -Eq "$net_re" "$DB_LOG" "$ROOT/debootstrap/debootstrap.log" 2>/dev/null; then
    rm -f "$DB_LOG"
    STATUS=0
    remove_root
    skip "debootstrap could not reach $MIRROR"
  fi
  rm -f "$DB_LOG"
  die "debootstrap failed (exit $db_rc) after ${t_db}s"
fi
rm -f "$DB_LOG"
log "debootstrap done in ${t_db}s ($(du -sm --one-file-system "$ROOT" | cut -f1) MB)"

# --- configure the root like a freshly installed Debian 12 on this network ---------
# apt sources: the host's bookworm, bookworm-updates and bookworm-security entries.
rm -f "$ROOT/etc/apt/sources.list"
while read -r uri suite comps; do
  [[ -n "$uri" ]] || continue
  printf 'deb %s %s %s\n' "$uri" "$suite" "${comps:-main}"
done <<<"$SOURCES" >"$ROOT/etc/apt/sources.list"
# Acquire settings of the host that a fresh install on this network needs too
# (e.g. Check-Valid-Until=false for a snapshot mirror, or a proxy).
apt-config dump 2>/dev/null \
  | grep -E '^Acquire::(Check-Valid-Until|Check-Date|Retries|(http|https|ftp)::Proxy|(http|https)::Timeout) ' \
  >"$ROOT/etc/apt/apt.conf.d/99host-acquire" || true
[[ -s "$ROOT/etc/apt/apt.conf.d/99host-acquire" ]] || rm -f "$ROOT/etc/apt/apt.conf.d/99host-acquire"
cp -L /etc/resolv.conf "$ROOT/etc/resolv.conf" 2>/dev/null || true
[[ -f "$ROOT/etc/hosts" ]] || cp /etc/hosts "$ROOT/etc/hosts"

# --- copy the checkout ---------------------------------------------------------------
# Tracked files plus untracked, non-ignored ones (the working tree as a clone plus
# local edits would have it); never build trees or results.
log "copying the checkout into $ROOT/isolayout"
mkdir -p "$ROOT/isolayout"
if git -C "$REPO_DIR" rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  git -C "$REPO_DIR" ls-files -z -co --exclude-standard \
    | while IFS= read -r -d '' f; do
        case "$f" in build/*|build-*/*) continue;; esac
        [[ -e "$REPO_DIR/$f" || -L "$REPO_DIR/$f" ]] && printf '%s\0' "$f"
      done \
    | tar -C "$REPO_DIR" --null -T - -cf - \
    | tar -C "$ROOT/isolayout" -xf -
else
  tar -C "$REPO_DIR" --exclude=./.git --exclude='./build' --exclude='./build-*' -cf - . \
    | tar -C "$ROOT/isolayout" -xf -
fi
log "copied $(find "$ROOT/isolayout" -type f | wc -l) files"

# --- mounts ----------------------------------------------------------------------------
mnt "$ROOT/proc" -t proc proc
mnt "$ROOT/sys" -t sysfs -o ro sysfs || log "warning: could not mount sysfs in the root (continuing)"
if [[ ! -c "$ROOT/dev/null" ]]; then
  # debootstrap could not create device nodes (e.g. in a container): bind the host's.
  mnt "$ROOT/dev" --bind /dev
else
  mnt "$ROOT/dev/pts" -t devpts -o newinstance,ptmxmode=0666,mode=620 devpts
  mnt "$ROOT/dev/shm" -t tmpfs -o mode=1777,size=1g tmpfs
fi
if [[ "$CACHE" != off ]]; then
  mnt "$ROOT/var/cache/apt/archives" --bind "$CACHE/apt-archives"
fi

# --- run the Quick start in the root ------------------------------------------------------
ENV_ARGS=(-i
  PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin
  HOME=/root LANG=C.UTF-8 TERM=dumb USER=root LOGNAME=root SHELL=/bin/bash)
[[ -n "${CI:-}" ]] && ENV_ARGS+=("CI=$CI")
for v in http_proxy https_proxy no_proxy HTTP_PROXY HTTPS_PROXY NO_PROXY; do
  [[ -n "${!v:-}" ]] && ENV_ARGS+=("$v=${!v}")
done
log "running in the fresh root: $FRESH_CMD"
t1=$(date +%s)
run_waited timeout --kill-after=30 "$CMD_TIMEOUT" \
  chroot "$ROOT" /usr/bin/env "${ENV_ARGS[@]}" /bin/bash -c "cd /isolayout || exit 97; $FRESH_CMD" </dev/null
rc=$RUN_RC
t_cmd=$(( $(date +%s) - t1 ))

log "timings: debootstrap ${t_db}s, command in root ${t_cmd}s; root size $(du -sm --one-file-system --exclude="$ROOT/var/cache/apt/archives" "$ROOT" | cut -f1) MB"
if [[ $rc -eq 124 ]]; then
  die "the command in the fresh root timed out after ${CMD_TIMEOUT}s"
elif [[ $rc -ne 0 ]]; then
  die "the command in the fresh root failed with exit status $rc"
fi
STATUS=0
log "OK: the Quick start works on a fresh Debian 12 (${SUITE})"
