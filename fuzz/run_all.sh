#!/usr/bin/env bash
# Runs every fuzz target in turn, one core, SECONDS_PER_TARGET each (default 600), keeping
# going past crashes and timeouts (fork mode); logs to fuzz/logs/<target>.log and artifacts
# to fuzz/artifacts/<target>/.
set -uo pipefail
cd "$(dirname "$0")"
T="${SECONDS_PER_TARGET:-600}"
mkdir -p logs
for target in ${TARGETS:-plan_points mask_contour mesh_silhouette contacts_rotation image_pipeline}; do
    mkdir -p "corpus/$target" "artifacts/$target"
    RUSTC_BOOTSTRAP=1 cargo fuzz run -s none -a "$target" "corpus/$target" -- \
        -max_total_time="$T" -jobs=1 -fork=1 -ignore_crashes=1 -ignore_timeouts=1 \
        -ignore_ooms=1 -timeout=20 -rss_limit_mb=2048 -max_len=4096 \
        -artifact_prefix="artifacts/$target/" -print_final_stats=1 \
        > "logs/$target.log" 2>&1
    echo "$target exit $?" >> logs/summary.txt
done
