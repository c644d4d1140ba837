#!/usr/bin/env bash
# Run every cargo-fuzz target of fuzz/ for a set time each (libFuzzer; needs
# a nightly toolchain and cargo-fuzz: `rustup toolchain install nightly`,
# `cargo install cargo-fuzz`). New crashes land in fuzz/artifacts/<target>/;
# add the minimized input to fuzz/corpus/<target>/ so that the replay test
# (`cargo test --release --test hardening_fuzz`) keeps it fixed.
#
#   tools/fuzz.sh [SECONDS_PER_TARGET] [TARGET…]     (default 60 s, all targets)
set -euo pipefail
cd "$(dirname "$0")/../fuzz"
secs="${1:-60}"
shift || true
targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
  mapfile -t targets < <(cargo +nightly fuzz list)
fi
status=0
for t in "${targets[@]}"; do
  echo "== $t (${secs} s)"
  # The corpus directory is read and extended; -rss_limit_mb bounds memory
  # so that an allocation blow-up is a finding, not a machine hang.
  if ! cargo +nightly fuzz run "$t" "corpus/$t" -- \
      -max_total_time="$secs" -rss_limit_mb=2048 -timeout=20 -max_len=262144; then
    echo "!! $t found a crash: see fuzz/artifacts/$t/"
    status=1
  fi
done
exit $status
