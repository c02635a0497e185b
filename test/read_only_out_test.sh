#!/bin/sh
# A read-only --out folder is refused before the work (issue 25, a round-1
# defect): sweep, tune, suite and merge exit 1 naming the folder itself, not
# a file they would have written after minutes of runs, and write nothing.
# And the other way round: a writable folder in a parent the user cannot
# write (their home in /home, a report into /tmp) is accepted.
# As root access() grants everything, so the commands run as nobody
# (setpriv), on copies of elbench and the test data in a fresh /tmp folder
# (the checkout may sit where nobody cannot read).
#   read_only_out_test.sh ELBENCH DATA_DIR
set -eu
work=$(mktemp -d /tmp/elbench-read-only.XXXXXX)
trap 'chmod -R u+w "$work"; rm -rf "$work"' EXIT
cp "$1" "$work/elbench"
cp -r "$2" "$work/data"
elbench=$work/elbench data=$work/data
mkdir "$work/ro"
chmod -R a+rX "$work"
chmod 1777 "$work"  # nobody may write beside ro: only the folder itself is read-only
chmod 555 "$work/ro"
as_nobody=""
[ "$(id -u)" = 0 ] && as_nobody="setpriv --reuid=65534 --regid=65534 --clear-groups"
for cmd in "sweep $data/sweep_small.yaml --out $work/ro" "tune $data/tune_small.yaml --budget 8 --out $work/ro" \
           "suite $data/suite_small.yaml --out $work/ro" "merge $work --out $work/ro"; do
  if $as_nobody "$elbench" $cmd --quiet > "$work/out" 2> "$work/err"; then
    echo "FAIL: elbench $cmd accepted a read-only --out"
    exit 1
  fi
  message=$(cat "$work/err")
  case "$message" in
    "elbench: cannot write $work/ro: Permission denied") echo "ok   elbench $cmd: $message" ;;
    *) echo "FAIL: elbench $cmd: expected the folder named before the work, got: $message"; exit 1 ;;
  esac
  if [ -n "$(ls -A "$work/ro")" ]; then
    echo "FAIL: elbench $cmd wrote into the read-only folder: $(ls -A "$work/ro")"
    exit 1
  fi
done
mkdir -p "$work/locked/rw"
chmod 755 "$work/locked"
chmod 777 "$work/locked/rw"
for cmd in "tune $data/tune_small.yaml --budget 8 --out $work/locked/rw/tune" "sweep $data/sweep_small.yaml --out $work/locked/rw"; do
  if ! $as_nobody "$elbench" $cmd --quiet > "$work/out" 2> "$work/err"; then
    echo "FAIL: elbench $cmd refused a writable folder: $(cat "$work/err")"
    exit 1
  fi
  echo "ok   elbench $cmd: a writable folder in a parent nobody may write is accepted"
done
