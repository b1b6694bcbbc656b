#!/usr/bin/env bash
# Prove README.md's two set-up commands on a fresh, minimal Debian 12 root (debootstrap + chroot). Run as root.
#
#   bash scripts/verify_fresh_debian.sh [--root DIR] [--git] [--reuse-base] [--remove]
#     --root DIR     where to make the root (default /tmp/fresh-bookworm; it is deleted and made anew)
#     --git          copy `git archive HEAD` (what CI clones) instead of the working tree
#     --reuse-base   untar DIR.base.tar from an earlier run instead of running debootstrap again
#                    (the base is saved right after debootstrap, before anything is installed)
#     --remove       delete the root at the end (default: keep it for inspection, unmounted)
#
# The mirror is the one this machine's apt uses (/etc/apt/sources.list*). Inside the chroot, as root with a
# clean environment and no stdin, it runs, from the copied tree in /root/rotorsim:
#   bash scripts/setup.sh run      and then      bash scripts/setup.sh test
# and prints the time of each step. Log: DIR.log.
set -euo pipefail

root=/tmp/fresh-bookworm
from_git=0
reuse_base=0
remove=0
while (($#)); do
  case $1 in
    --root) root=$2; shift ;;
    --git) from_git=1 ;;
    --reuse-base) reuse_base=1 ;;
    --remove) remove=1 ;;
    *) awk 'NR > 1 && /^#/ { sub(/^# ?/, ""); print; next } NR > 1 { exit }' "${BASH_SOURCE[0]}" >&2; exit 2 ;;
  esac
  shift
done
root=$(realpath -m "$root")
[[ $root != / && $root == /*/* ]] || { echo "refusing root $root" >&2; exit 2; }
((EUID == 0)) || { echo "run as root" >&2; exit 2; }
command -v debootstrap >/dev/null || { echo "needs debootstrap (apt-get install -y debootstrap)" >&2; exit 2; }
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
log=$root.log
base_tar=$root.base.tar
exec > >(tee "$log") 2>&1

mounts_under() { awk -v r="$root" '$2 == r || index($2, r "/") == 1 {print $2}' /proc/mounts | sort -r; }
unmount_all() {
  local m
  for m in $(mounts_under); do umount "$m" || umount -l "$m"; done
}
trap unmount_all EXIT

# The Debian mirror this machine's apt uses (deb822 "URIs:" or one-line "deb URL bookworm ...").
apt_sources() { cat /etc/apt/sources.list /etc/apt/sources.list.d/*.sources /etc/apt/sources.list.d/*.list 2>/dev/null |
  grep -v '^[[:space:]]*#' || true; }
mirror=$(apt_sources | grep -oE 'https?://[^ ]+/debian/?( |$)' | head -n1 | tr -d ' ' || true)
mirror=${mirror%/}
mirror=${mirror:-http://deb.debian.org/debian}
echo "== root $root, mirror $mirror, from $([[ $from_git == 1 ]] && echo 'git HEAD' || echo 'working tree') of $repo"

t_all=$SECONDS
unmount_all
[[ -z $(mounts_under) ]] || { echo "still mounted under $root; not deleting" >&2; exit 1; }
rm -rf "$root"
mkdir -p "$root"
t=$SECONDS
if ((reuse_base)) && [[ -f $base_tar ]]; then
  tar -C "$root" -xf "$base_tar"
  echo "== base root from $base_tar: $((SECONDS - t)) s"
else
  debootstrap --variant=minbase bookworm "$root" "$mirror"
  tar -C "$root" -cf "$base_tar" .
  echo "== debootstrap --variant=minbase bookworm: $((SECONDS - t)) s"
fi
t_debootstrap=$((SECONDS - t))

# apt sources as on a standard install (main, updates, security), through this machine's mirrors.
security=$(apt_sources | grep -oE 'https?://[^ ]+/debian-security' | head -n1 || true)
security=${security:-http://deb.debian.org/debian-security}
cat >"$root/etc/apt/sources.list" <<EOF
deb $mirror bookworm main
deb $mirror bookworm-updates main
deb $security bookworm-security main
EOF
# This machine's apt settings about its mirror (e.g. Acquire::Check-Valid-Until for a snapshot), nothing else.
grep -rhE '^Acquire::Check-(Valid-Until|Date)' /etc/apt/apt.conf /etc/apt/apt.conf.d/ 2>/dev/null \
  >"$root/etc/apt/apt.conf.d/99mirror" || rm -f "$root/etc/apt/apt.conf.d/99mirror"
cp -L /etc/resolv.conf "$root/etc/resolv.conf" 2>/dev/null || true
# This machine's local CA certificates and pip settings (e.g. the CA of a registry proxy): the root's
# ca-certificates package adds them to its bundle when setup.sh installs it, and pip in the project's venv
# reads /etc/pip.conf. Nothing else of this machine's set-up is copied.
if compgen -G '/usr/local/share/ca-certificates/*.crt' >/dev/null; then
  mkdir -p "$root/usr/local/share/ca-certificates"
  cp -L /usr/local/share/ca-certificates/*.crt "$root/usr/local/share/ca-certificates/"
fi
[[ -f /etc/pip.conf ]] && cp -L /etc/pip.conf "$root/etc/pip.conf"
mount -t proc proc "$root/proc"
mount --bind /dev "$root/dev"
mount --bind /dev/pts "$root/dev/pts"  # pseudo-terminals, as a machine has them (tests run programs on one)

# The project, without build output.
mkdir -p "$root/root/rotorsim"
if ((from_git)); then
  git -C "$repo" archive HEAD | tar -C "$root/root/rotorsim" -xf -
else
  tar -C "$repo" --exclude=./.git --exclude=./build --exclude='./build-*' --exclude=./out -cf - . |
    tar -C "$root/root/rotorsim" -xf -
fi

in_root() {
  chroot "$root" /usr/bin/env -i HOME=/root LANG=C.UTF-8 TERM=dumb \
    PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin \
    bash -c "cd /root/rotorsim && $1" </dev/null
}
t=$SECONDS
run_status=0
echo "== chroot: bash scripts/setup.sh run"
in_root 'bash scripts/setup.sh run' || run_status=$?
t_run=$((SECONDS - t))
echo "== setup.sh run: exit $run_status, $t_run s"
t=$SECONDS
test_status=0
echo "== chroot: bash scripts/setup.sh test"
in_root 'bash scripts/setup.sh test' || test_status=$?
t_test=$((SECONDS - t))
echo "== setup.sh test: exit $test_status, $t_test s"

unmount_all
if ((remove)); then
  [[ -z $(mounts_under) ]] && rm -rf "$root" || echo "still mounted under $root; not deleting it" >&2
fi
verdict() { [[ $1 == 0 ]] && echo ok || echo "FAILED (exit $1)"; }
echo
echo "== fresh Debian 12: setup.sh run $(verdict $run_status) in $t_run s; setup.sh test $(verdict $test_status)" \
  "in $t_test s; debootstrap $t_debootstrap s; total $((SECONDS - t_all)) s. Log: $log"
((run_status == 0 && test_status == 0))
