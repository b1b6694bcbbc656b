#!/usr/bin/env bash
# Builds the libFuzzer targets of fuzz/ (clang, ASan + UBSan) in build-fuzz/ and runs each for
# SECONDS_PER_TARGET (default 60) on one core, one after another, from a corpus seeded with cases/,
# tests/data and tests/data/fuzz. Exit 1 if a target finds a crash, a leak or a timeout; its input is in
# build-fuzz/artifacts/<target>/ (replay: build-fuzz/fuzz/<target> FILE). docs/fuzzing.md has the long run.
#   bash scripts/fuzz.sh [SECONDS_PER_TARGET] [TARGET ...]
set -euo pipefail
cd "$(dirname "$0")/.."
secs=${1:-60}
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(fuzz_case_reader fuzz_set_override fuzz_c81 fuzz_csv)
build=${ROTORSIM_FUZZ_BUILD:-build-fuzz}

# clang and its sanitizer/libFuzzer runtimes (Debian 12: libclang-rt-14-dev is not pulled in by clang)
need=()
for p in clang libclang-rt-14-dev; do
  dpkg-query -W -f='${db:Status-Status}\n' "$p" 2>/dev/null | grep -qx installed || need+=("$p")
done
if ((${#need[@]})); then
  ((EUID == 0)) || { echo "fuzz.sh: need root to install ${need[*]}" >&2; exit 2; }
  export DEBIAN_FRONTEND=noninteractive
  apt-get install -y --no-install-recommends "${need[@]}" || { apt-get update && apt-get install -y --no-install-recommends "${need[@]}"; }
fi
if [ ! -f "$build/CMakeCache.txt" ]; then
  CC=clang CXX=clang++ cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DROTORSIM_FUZZ=ON \
    -DROTORSIM_BUILD_TESTS=OFF -DROTORSIM_BUILD_BENCH=OFF >/dev/null
fi
start=$(date +%s)
cmake --build "$build" -j"${ROTORSIM_FUZZ_JOBS:-1}" --target "${targets[@]}"
echo "fuzz.sh: build $(( $(date +%s) - start )) s"

# Seed corpora (copies: libFuzzer adds to them; build-fuzz/ is not committed).
corpus=$build/corpus
seed() {  # seed DIR FILES...
  local d=$corpus/$1; shift
  mkdir -p "$d"
  for f in "$@"; do [ -f "$f" ] && cp -n "$f" "$d/" 2>/dev/null || true; done
}
seed fuzz_case_reader cases/*.yaml tests/data/inputs/*.yaml tests/data/fuzz/case/*
seed fuzz_c81 tests/data/airfoils/*.c81 tests/data/fuzz/c81/*
seed fuzz_csv tests/data/airfoils/*.csv tests/data/inputs/*.csv tests/data/fuzz/csv/*
seed fuzz_set_override tests/data/fuzz/set/*
i=0
while IFS= read -r line; do
  printf '%s' "$line" >"$corpus/fuzz_set_override/seed_$i"
  i=$((i + 1))
done <fuzz/set_seeds.txt

status=0
for t in "${targets[@]}"; do
  mkdir -p "$build/artifacts/$t"
  dict=()
  case $t in fuzz_case_reader | fuzz_set_override) dict=(-dict=fuzz/yaml.dict) ;; esac
  log=$build/artifacts/$t/last_run.log
  echo "fuzz.sh: $t for $secs s"
  if ! "$build/fuzz/$t" "$corpus/$t" "${dict[@]}" -max_total_time="$secs" -timeout=30 -rss_limit_mb=2048 \
    -print_final_stats=1 -artifact_prefix="$build/artifacts/$t/" >"$log" 2>&1; then
    echo "fuzz.sh: $t FAILED (see $log and $build/artifacts/$t/)" >&2
    tail -n 30 "$log" >&2
    status=1
  fi
  grep -E '^stat::number_of_executed_units|^stat::peak_rss_mb' "$log" | tr '\n' ' ' || true
  echo "corpus: $(find "$corpus/$t" -type f | wc -l) files"
done
exit $status
