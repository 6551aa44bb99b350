#!/usr/bin/env bash
# Runs the README's two commands on a minimal Debian 12 made from nothing.
usage() {
  cat <<'EOF'
Usage: scripts/fresh-machine-test.sh [--keep] [--dir DIR]

Makes a minimal Debian 12 root (mmdebstrap --variant=apt bookworm) from the
Debian bookworm mirrors this machine's apt sources name, clones this checkout's
HEAD into it and runs, inside chroot, first ./scripts/test.sh and then
./scripts/run.sh --version. Exits non-zero when either fails and says which.

It tests the last commit, not the working tree: commit first.

  --keep      keep the root afterwards (its path is printed); default: remove it
  --dir DIR   make the root under DIR (default: $TMPDIR, else /var/tmp); it needs
              about 6 GB free

Needs root; installs mmdebstrap with apt-get when it is missing. Takes about
20-30 minutes on 2 cores (package downloads, the build, the whole suite).
EOF
}
set -euo pipefail

keep=0
parent=${TMPDIR:-/var/tmp}
while (($#)); do
  case "$1" in
    --keep) keep=1 ;;
    --dir) parent=${2:?--dir needs a directory}; shift ;;
    -h|--help) usage; exit 0 ;;
    *) usage >&2; exit 2 ;;
  esac
  shift
done

repo=$(cd "$(dirname "$0")/.." && pwd)
[[ $(id -u) -eq 0 ]] || { echo "fresh-machine-test: needs root (mmdebstrap, mount, chroot)" >&2; exit 2; }

t_all=$SECONDS
phase_start=$SECONDS
phases=()
phase_begin() { phase=$1; phase_start=$SECONDS; echo "=== $phase"; }
phase_end() {
  local line
  line=$(printf '%-28s %4d s  %s' "$phase" $((SECONDS - phase_start)) "$1")
  phases+=("$line")
  echo "=== $line"
}

# The Debian bookworm mirrors of this machine's apt sources, as one-line
# entries "deb URI SUITE COMPONENTS...", read from both formats. Other
# repositories (and deb-src, and disabled deb822 stanzas) are left out.
debian_suite='^bookworm(-updates|-security|-backports)?$'
mirror_lines() {
  local f
  for f in /etc/apt/sources.list /etc/apt/sources.list.d/*.list; do
    [[ -f $f ]] || continue
    sed -e 's/#.*//' -e 's/\[[^]]*\]//' "$f" | awk -v re="$debian_suite" '
      $1 == "deb" && NF >= 4 && $3 ~ re { line = "deb " $2 " " $3; for (i = 4; i <= NF; i++) line = line " " $i; print line }'
  done
  for f in /etc/apt/sources.list.d/*.sources; do
    [[ -f $f ]] || continue
    awk -v re="$debian_suite" '
      function flush(   n, u, s, i, j, us, ss) {
        if (types ~ /(^| )deb( |$)/ && enabled !~ /^(no|false)$/ && uris != "" && comps != "") {
          n = split(uris, us, " "); m = split(suites, ss, " ")
          for (i = 1; i <= n; i++) for (j = 1; j <= m; j++) if (ss[j] ~ re) print "deb " us[i] " " ss[j] " " comps
        }
        types = uris = suites = comps = enabled = ""; key = ""
      }
      /^[ \t]*#/ { next }
      /^[ \t]*$/ { flush(); next }
      /^[^ \t]/ { key = tolower($1); sub(/:.*/, "", key); v = $0; sub(/^[^:]*:[ \t]*/, "", v) }
      /^[ \t]/ { v = $0 }          # continuation line: more values for the same field
      { gsub(/^[ \t]+|[ \t]+$/, "", v)
        if (key == "types") types = types " " v
        else if (key == "uris") uris = uris " " v
        else if (key == "suites") suites = suites " " v
        else if (key == "components") comps = (comps == "" ? v : comps " " v)
        else if (key == "enabled") enabled = tolower(v) }
      END { flush() }' "$f"
  done
}
mapfile -t mirrors < <(mirror_lines | awk '!seen[$0]++')
if ((${#mirrors[@]} == 0)); then
  echo "fresh-machine-test: no Debian bookworm source in /etc/apt/sources.list{,.d/}" >&2
  exit 2
fi

mkdir -p "$parent"
avail_kb=$(df -Pk "$parent" | awk 'NR == 2 { print $4 }')
if ((avail_kb < 6 * 1024 * 1024)); then
  echo "fresh-machine-test: $parent has $((avail_kb / 1024)) MB free; needs about 6 GB (use --dir)" >&2
  exit 2
fi
root=$(mktemp -d "$parent/slidingarm-fresh.XXXXXX")
mounted=()
child=

# Runs a command in the background and waits for it, so that a signal reaches
# the traps below at once instead of after the command.
run() {
  local rc=0
  "$@" &
  child=$!
  wait "$child" || rc=$?
  child=
  return "$rc"
}

# Every exit path: end what still runs inside the root, unmount in reverse
# order (lazily when busy), then remove the root unless --keep.
cleanup() {
  local rc=$? pid i m n sig inside left
  trap - EXIT INT TERM
  set +e
  if [[ -n $child ]] && kill -0 "$child" 2>/dev/null; then
    kill -TERM "$child"
    for ((n = 0; n < 30; n++)); do kill -0 "$child" 2>/dev/null || break; sleep 1; done
    kill -KILL "$child" 2>/dev/null
    wait "$child" 2>/dev/null
  fi
  for sig in TERM KILL; do
    inside=()
    for pid in /proc/[0-9]*; do
      [[ $(readlink "$pid/root" 2>/dev/null) == "$root" ]] && inside+=("${pid#/proc/}")
    done
    ((${#inside[@]})) || break
    echo "fresh-machine-test: ending ${#inside[@]} processes still running in the root (SIG$sig)" >&2
    kill -"$sig" "${inside[@]}" 2>/dev/null
    sleep 2
  done
  for ((i = ${#mounted[@]} - 1; i >= 0; i--)); do
    m=${mounted[i]}
    umount "$m" 2>/dev/null || umount -l "$m" || echo "fresh-machine-test: could not unmount $m" >&2
  done
  mounted=()
  # Whatever else is still mounted below the root (mmdebstrap's own, when it
  # was stopped), innermost first.
  mapfile -t left < <(awk -v r="$root/" 'index($2, r) == 1 { print $2 }' /proc/self/mounts | tac)
  for m in "${left[@]}"; do
    umount "$m" 2>/dev/null || umount -l "$m" || echo "fresh-machine-test: could not unmount $m" >&2
  done
  left=$(awk -v r="$root/" 'index($2, r) == 1 { print $2 }' /proc/self/mounts)
  if [[ -n $left ]]; then
    echo "fresh-machine-test: still mounted, $root left in place: $left" >&2
  elif ((keep)); then
    echo "fresh-machine-test: root kept at $root"
  else
    local t=$SECONDS
    rm -rf --one-file-system "$root"
    echo "fresh-machine-test: root removed ($((SECONDS - t)) s)"
  fi
  exit "$rc"
}
trap cleanup EXIT
trap 'exit 130' INT
trap 'exit 143' TERM

echo "fresh-machine-test: root $root ($((avail_kb / 1024 / 1024)) GB free under $parent)"
echo "fresh-machine-test: testing $(git -C "$repo" log -1 --format='%h %s')"
if [[ -n $(git -C "$repo" status --porcelain --untracked-files=no) ]]; then
  echo "fresh-machine-test: warning: uncommitted changes are not tested (only HEAD is cloned)"
fi
printf 'fresh-machine-test: source %s\n' "${mirrors[@]}"

phase_begin "mmdebstrap"
if ! command -v mmdebstrap >/dev/null; then
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends mmdebstrap
fi
include=()
printf '%s\n' "${mirrors[@]}" | grep -q ' https://' && include=(--include=ca-certificates)
run mmdebstrap --variant=apt --quiet "${include[@]}" bookworm "$root" "${mirrors[@]}"
phase_end "ok ($(du -sm "$root" | cut -f1) MB)"

phase_begin "clone"
git -c safe.directory='*' clone --quiet --no-checkout "$repo" "$root/src/slidingarm"
git -c safe.directory='*' -C "$root/src/slidingarm" checkout --quiet --detach "$(git -C "$repo" rev-parse HEAD)"
cp -L /etc/resolv.conf "$root/etc/resolv.conf"
for m in proc dev dev/pts dev/shm; do
  case "$m" in
    proc) mount -t proc proc "$root/proc" ;;
    dev/shm) mount -t tmpfs -o mode=1777,nosuid,nodev shm "$root/dev/shm" ;;
    *) mount --bind "/$m" "$root/$m" ;;
  esac
  mounted+=("$root/$m")
done
phase_end "ok"

# A login's environment on a fresh machine: nothing of this host's.
in_root() {
  run chroot "$root" /usr/bin/env -i HOME=/root TERM=dumb \
    PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin \
    bash -c "cd /src/slidingarm && $1"
}

failed=()
phase_begin "./scripts/test.sh"
if in_root ./scripts/test.sh; then phase_end "passed"; else phase_end "FAILED"; failed+=("./scripts/test.sh"); fi

phase_begin "./scripts/run.sh --version"
if in_root "./scripts/run.sh --version"; then phase_end "passed"; else phase_end "FAILED"; failed+=("./scripts/run.sh --version"); fi

echo "=== wall time per phase"
printf '  %s\n' "${phases[@]}"
printf '  %-28s %4d s\n' "total" $((SECONDS - t_all))
if ((${#failed[@]})); then
  printf 'fresh-machine-test: FAILED: %s\n' "${failed[@]}"
  exit 1
fi
echo "fresh-machine-test: both commands passed on a fresh Debian 12"
