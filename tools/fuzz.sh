#!/usr/bin/env bash
# Run every cargo-fuzz target of fuzz/ for a set time each (libFuzzer,
# instrumented with SanitizerCoverage). Needs cargo-fuzz
# (`cargo install cargo-fuzz`). By default it runs on the stable toolchain:
# RUSTC_BOOTSTRAP=1 lets stable take cargo-fuzz's -Z flags, and `-s none`
# builds without a sanitizer (AddressSanitizer needs nightly's runtime;
# panics, aborts, allocation blow-ups and hangs are found without it).
# FUZZ_TOOLCHAIN=nightly FUZZ_SANITIZER=address runs with AddressSanitizer.
#
# The fuzzer works in fuzz/work/<target>/ (seeded from fuzz/corpus/<target>/,
# not committed), so the committed corpus only grows by hand. New crashes
# land in fuzz/artifacts/<target>/: add the minimized input to
# fuzz/corpus/<target>/ so that the replay test
# (`cargo test --release --test hardening_fuzz`) keeps it fixed.
#
#   tools/fuzz.sh [SECONDS_PER_TARGET] [TARGET…]     (default 60 s, all targets)
set -euo pipefail
cd "$(dirname "$0")/../fuzz"
secs="${1:-60}"
shift || true
targets=("$@")
toolchain="${FUZZ_TOOLCHAIN:-}"
sanitizer="${FUZZ_SANITIZER:-none}"
fuzz() {
  if [ -n "$toolchain" ]; then
    cargo "+$toolchain" fuzz "$@"
  else
    RUSTC_BOOTSTRAP=1 cargo fuzz "$@"
  fi
}
if [ ${#targets[@]} -eq 0 ]; then
  mapfile -t targets < <(fuzz list)
fi
status=0
for t in "${targets[@]}"; do
  echo "== $t (${secs} s)"
  mkdir -p "work/$t"
  cp -n "corpus/$t"/* "work/$t"/ 2>/dev/null || true
  # -rss_limit_mb bounds memory so that an allocation blow-up is a finding,
  # not a machine hang; -timeout makes a hang one too.
  if ! fuzz run -s "$sanitizer" "$t" "work/$t" -- \
      -max_total_time="$secs" -rss_limit_mb=2048 -timeout=20 -max_len=262144; then
    echo "!! $t found a crash: see fuzz/artifacts/$t/"
    status=1
  fi
done
exit $status
