#!/usr/bin/env bash
# The README gallery: every sample's folded preview (export --format svg-3d) rendered to a PNG
# 480 px wide in docs/gallery/. Run it after changing a sample; the pictures are committed.
set -euo pipefail
cd "$(dirname "$0")/.."
cargo build --release --locked
tmp=$(mktemp -d)
for f in samples/*.toml samples/gallery/*.toml; do
    name=$(basename "$f" .toml)
    case "$name" in quad-blank-odd|invalid-overlap|search-rescue) continue ;; esac
    target/release/tuckplot export "$f" --format svg-3d --out "$tmp/$name.svg" >/dev/null
    rsvg-convert -w 480 -b white "$tmp/$name.svg" -o "docs/gallery/$name.png"
done
rm -rf "$tmp"
