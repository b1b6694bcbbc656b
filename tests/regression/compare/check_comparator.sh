#!/usr/bin/env bash
# The regression net can fail: runs rotorsim_compare_outputs on altered copies of one reference folder and
# checks each verdict (exit status) and that the report names what changed (ctest regression.compare.*).
#   bash check_comparator.sh COMPARATOR TOLERANCES_YAML REFERENCE_CASE_DIR SCRATCH_DIR
# The reference folder needs tip.csv (u3_m), span.csv (rot2), hinges.csv, pitch_link.csv and run_scalars.csv
# (status, trim.controls.collective_deg): a trimmed rotor case.
set -euo pipefail
if (($# != 4)); then
  echo "usage: bash check_comparator.sh COMPARATOR TOLERANCES_YAML REFERENCE_CASE_DIR SCRATCH_DIR" >&2
  exit 2
fi
compare=$1 tolerances=$2 source=$3 scratch=$4
name=$(basename "$source")
failures=0

# The reference: the files of the case these checks use (not its 1.3 MB harmonics.csv: quicker), in a folder
# named like the case (the comparator takes the case's tolerances from it).
rm -rf "$scratch"
ref=$scratch/reference/$name
mkdir -p "$ref"
for f in tip.csv span.csv hinges.csv pitch_link.csv airloads.csv run_scalars.csv; do cp "$source/$f" "$ref/"; done

fresh() {  # a fresh copy of the reference folder, the "output" that each check alters
  rm -rf "$scratch/$name"
  cp -r "$ref" "$scratch/$name"
}

# scale FILE COLUMN ROW FACTOR: multiply the value in data row ROW (1-based) of COLUMN by FACTOR
scale() {
  local file=$1 column=$2 row=$3 factor=$4
  awk -F, -v OFS=, -v column="$column" -v row="$row" -v factor="$factor" '
    /^#/ || NF == 0 { print; next }
    !header { for (i = 1; i <= NF; ++i) if ($i == column) c = i; header = 1; print; next }
    { ++n; if (n == row) { if (!c) exit 3; $c = sprintf("%.17g", $c * factor) } print }
  ' "$file" >"$file.new"
  mv "$file.new" "$file"
}

# edit FILE SED_EXPRESSION
edit() { sed -i -e "$2" "$1"; }

# expect pass|fail DESCRIPTION [PATTERN]: run the comparison of the copy against the reference
expect() {
  local want=$1 what=$2 pattern=${3:-} rc=0
  "$compare" --quiet --tolerances "$tolerances" "$ref" "$scratch/$name" >"$scratch/report.txt" 2>&1 || rc=$?
  local got=pass
  ((rc == 0)) || got=fail
  if ((rc > 1)); then got="error (exit $rc)"; fi
  if [[ $got != "$want" ]]; then
    echo "WRONG: $what: expected $want, got $got"
    sed 's/^/    /' "$scratch/report.txt"
    failures=$((failures + 1))
  elif [[ -n $pattern ]] && ! grep -q -- "$pattern" "$scratch/report.txt"; then
    echo "WRONG: $what: $want as expected, but the report does not say '$pattern':"
    sed 's/^/    /' "$scratch/report.txt"
    failures=$((failures + 1))
  else
    echo "ok: $what: $want${pattern:+ (report: '$pattern')}"
    if [[ $want == fail ]]; then grep '^FAIL' "$scratch/report.txt" | sed 's/^/    /'; fi
  fi
}

fresh
expect pass "an unchanged copy"

fresh
scale "$scratch/$name/tip.csv" u3_m 7 1.000001
expect fail "tip.csv u3_m of one row changed by 1e-6 relative" "FAIL tip.csv column u3_m: 1 of"

fresh
scale "$scratch/$name/airloads.csv" lift_N_m 100 1.0001
expect fail "airloads.csv (a reference subset) lift_N_m of one row changed by 1e-4 relative" \
  "FAIL airloads.csv column lift_N_m: 1 of"

fresh
scale "$scratch/$name/tip.csv" u3_m 7 1.00000000001
expect pass "tip.csv u3_m of one row changed by 1e-11 relative (within 1e-9 of the column scale)"

fresh
edit "$scratch/$name/run_scalars.csv" 's/^status,complete$/status,failed/'
expect fail "run.yaml status complete -> failed" "FAIL run_scalars.csv column value"

fresh
awk -F, -v OFS=, '$1 == "trim.controls.collective_deg" { $2 = sprintf("%.17g", $2 + 1e-6) } { print }' \
  "$ref/run_scalars.csv" >"$scratch/$name/run_scalars.csv"
expect fail "trim collective changed by 1e-6 deg" "trim.controls.collective_deg"

fresh
awk -F, -v OFS=, '{ out = ""; for (i = 1; i <= NF; ++i) if (i != 10) out = out (out == "" ? "" : ",") $i; print out }' \
  "$ref/span.csv" >"$scratch/$name/span.csv"
expect fail "span.csv without its column rot2" "FAIL span.csv: column rot2 missing"

fresh
sed -i '$d' "$scratch/$name/hinges.csv"
rows=$(($(grep -cv '^#' "$ref/hinges.csv") - 2))  # data rows left: less the header and the removed row
expect fail "hinges.csv without its last row" "FAIL hinges.csv: $rows data rows"

fresh
rm "$scratch/$name/pitch_link.csv"
expect fail "pitch_link.csv missing" "FAIL pitch_link.csv: missing from the output folder"

fresh
awk -F, -v OFS=, 'NR == 1 { print $0, "extra_column" } NR > 1 { print $0, 1 }' "$ref/tip.csv" >"$scratch/$name/tip.csv"
echo "a,b" >"$scratch/$name/extra_file.csv"
expect pass "an extra column and an extra file (additions are allowed)"

fresh
# the rows of one time in reverse order (rows are matched by their keys, not by position)
{ head -n 1 "$ref/tip.csv"; sed -n '2,5p' "$ref/tip.csv" | tac; tail -n +6 "$ref/tip.csv"; } >"$scratch/$name/tip.csv"
expect pass "tip.csv rows reordered"

rm -rf "$scratch"
if ((failures)); then
  echo "check_comparator.sh: $failures wrong verdicts"
  exit 1
fi
echo "check_comparator.sh: every verdict right"
