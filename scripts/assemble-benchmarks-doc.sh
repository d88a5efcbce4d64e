#!/usr/bin/env bash
# Rebuilds docs/benchmarks.md from the per-topic records in docs/bench/*.md, each written by the run that measured
# it (command, machine, date inside), so that one file holds every result and no figure is copied by hand.
set -euo pipefail
cd "$(dirname "$0")/.."
out=docs/benchmarks.md
tmp=$(mktemp "docs/.benchmarks.md.XXXXXX")
{
    echo "# Benchmarks"
    echo
    echo "Every benchmark reports a ratio against a baseline measured in the same run. Each section below gives its"
    echo "command, the machine and the date. Sections are assembled from \`docs/bench/*.md\` by"
    echo "\`scripts/assemble-benchmarks-doc.sh\`."
    echo
    for f in docs/bench/*.md; do
        echo "<!-- from $f -->"
        sed 's/^# /## /' "$f"
        echo
    done
} > "$tmp"
mv "$tmp" "$out"
echo "wrote $out"
