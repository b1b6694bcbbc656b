#!/usr/bin/env bash
# Regenerate the regression reference data tests/data/reference/<case>/ from a rotorsim executable: runs every
# cases/*.yaml, stores its CSV outputs (the large ones decimated, see KEEP_EVERY below) and the selected
# run.yaml scalars (run_scalars.csv), then checks the new reference against the outputs it came from.
#   bash scripts/update_reference_outputs.sh ROTORSIM [COMPARATOR]
#     ROTORSIM     the rotorsim executable whose outputs become the reference (e.g. build/rotorsim)
#     COMPARATOR   rotorsim_compare_outputs (default build/tests/regression/rotorsim_compare_outputs;
#                  cmake --build build --target rotorsim_compare_outputs)
# Do this only when results change on purpose, and review the change: git diff --stat tests/data/reference,
# or compare the old reference with the new one (both subsets compare row by row):
#   git stash; cp -r tests/data/reference /tmp/old_reference; git stash pop
#   build/tests/regression/rotorsim_compare_outputs --tolerances tests/data/reference/tolerances.yaml \
#     /tmp/old_reference/CASE tests/data/reference/CASE
# tolerances.yaml and README.md in tests/data/reference are kept; case folders are replaced; folders of
# cases no longer in cases/ are removed.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

if (($# < 1 || $# > 2)); then
  echo "usage: bash scripts/update_reference_outputs.sh ROTORSIM [COMPARATOR]" >&2
  exit 2
fi
rotorsim=$(realpath "$1")
compare=$(realpath "${2:-build/tests/regression/rotorsim_compare_outputs}")
for exe in "$rotorsim" "$compare"; do
  [[ -x $exe ]] || { echo "update_reference_outputs.sh: $exe is not an executable" >&2; exit 2; }
done
ref=tests/data/reference
tolerances=$ref/tolerances.yaml

# Decimated files: CASE/FILE -> K keeps the rows of every K-th distinct time_s (the 1st, the (K+1)-th, ...)
# and of the last time; the comparator matches them with the same rows of the full output and checks the
# full output's row count (written into the subset's first line). Every other file is kept whole.
declare -A KEEP_EVERY=(
  [seed_rotating_beam/span.csv]=20                   # 2001 times (dt 1 ms) -> 101, every 20 ms
  [seed_rotating_beam_ida/span.csv]=20               # the same
  [seed_rotating_beam_default/span.csv]=20           # the same (12 Gauss points per time)
  [seed_articulated_rotor_vacuum/span.csv]=5         # 145 times (every 5 deg) -> 29, every 25 deg
  [seed_rotor_forward_flight_peters_he/span.csv]=5   # 145 times (every 10 deg) -> 29, every 50 deg
  [seed_rotor_forward_flight_peters_he/airloads.csv]=5
  [seed_rotor_hover_uniform_1p3deg/span.csv]=4       # 73 times (every 10 deg) -> 19, every 40 deg
  [seed_rotor_hover_uniform_1p3deg/airloads.csv]=4
  [seed_rotor_hover_uniform_2deg/span.csv]=4
  [seed_rotor_hover_uniform_2deg/airloads.csv]=4
  [seed_rotor_forward_flight_trim/airloads.csv]=3    # 36 times (the trimmed revolution) -> 12, every 30 deg
  [seed_rotor_hover_trim/airloads.csv]=3
  [seed_rotor_hover_collective/airloads.csv]=3       # as the hover trim (the periodic revolution)
  [seed_rotor_servo_swashplate/span.csv]=5           # as the forward-flight case it is built on
  [seed_rotor_servo_swashplate/airloads.csv]=5
  [seed_rotor_hover_trim_prescribed_wake/airloads.csv]=3             # as the hover trim
  [seed_rotor_forward_flight_trim_prescribed_wake/airloads.csv]=3    # as the forward-flight trim
  [seed_rotor_hover_trim_free_wake/airloads.csv]=3                  # as the hover trim
  [seed_rotor_hover_trim_free_wake/span.csv]=3
)
large_bytes=$((1024 * 1024))  # a whole file above this size is reported (add it to KEEP_EVERY?)

# decimate FILE K: the subset on stdout, with its first line saying what was kept
decimate() {
  awk -F, -v k="$2" '
    function data(line) { return line !~ /^[ \t]*(#|$)/ }
    NR == FNR {  # first pass: count data rows and distinct times
      if (!data($0)) next
      if (!header1) { for (i = 1; i <= NF; ++i) if ($i == "time_s") tcol = i; header1 = 1; next }
      ++rows; if (rows == 1 || $tcol != prev1) ++times; prev1 = $tcol; next
    }
    FNR == 1 {
      if (!tcol) { print "decimate: no time_s column" > "/dev/stderr"; exit 3 }
      printf "# reference subset: the rows of one in every %d times (time_s; the first and the last included) of %d;", k, times
      printf " full file: %d data rows (scripts/update_reference_outputs.sh)\n", rows
    }
    !data($0) { print; next }
    !header2 { header2 = 1; print; next }
    { ++n; if (n == 1 || $tcol != prev2) ++t; prev2 = $tcol; if ((t - 1) % k == 0 || t == times) print }
  ' "$1" "$1"
}

scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
used=()
for case_file in cases/*.yaml; do
  name=$(basename "$case_file" .yaml)
  t0=$SECONDS
  if ! "$rotorsim" run "$case_file" -o "$scratch/$name" >"$scratch/$name.log" 2>&1; then
    echo "update_reference_outputs.sh: $case_file failed:" >&2
    tail -n 20 "$scratch/$name.log" >&2
    exit 1
  fi
  rm -rf "${ref:?}/$name"
  mkdir -p "$ref/$name"
  for f in "$scratch/$name"/*.csv; do
    base=$(basename "$f")
    # wake.csv (one time, every marker: 0.6 MB) is checked by the wake's own tests, not stored
    [[ $base == wake.csv ]] && continue
    k=${KEEP_EVERY[$name/$base]:-1}
    if ((k > 1)); then
      decimate "$f" "$k" >"$ref/$name/$base"
      used+=("$name/$base")
    else
      cp "$f" "$ref/$name/$base"
      # harmonics.csv (no time axis, 1.3 MB for the trim cases) is kept whole on purpose
      if [[ $base != harmonics.csv ]] && (($(stat -c %s "$f") > large_bytes)); then
        echo "note: $name/$base is kept whole: $(du -h "$f" | cut -f1)"
      fi
    fi
  done
  "$compare" --tolerances "$tolerances" --extract-scalars "$scratch/$name/run.yaml" >"$ref/$name/run_scalars.csv"
  # the new reference must pass against the outputs it was made from (keys, decimation, row counts)
  if ! "$compare" --quiet --tolerances "$tolerances" --case "$name" "$ref/$name" "$scratch/$name" \
    >"$scratch/$name.compare" 2>&1; then
    echo "update_reference_outputs.sh: the new reference of $name does not pass against its own outputs:" >&2
    cat "$scratch/$name.compare" >&2
    exit 1
  fi
  echo "$name: $(du -sh "$ref/$name" | cut -f1) ($((SECONDS - t0)) s)"
done

for key in "${!KEEP_EVERY[@]}"; do
  [[ " ${used[*]} " == *" $key "* ]] || echo "note: KEEP_EVERY entry $key matched no output file"
done
for d in "$ref"/*/; do
  [[ -f cases/$(basename "$d").yaml ]] || { echo "removing $d (no such case in cases/)"; rm -rf "$d"; }
done
echo "tests/data/reference: $(du -sh "$ref" | cut -f1) (keep it below 20 MB)"
echo "review: git status --short $ref; git diff --stat $ref"
