#!/bin/bash
# Do two tuckplot binaries write the same bytes? For refactors that must change no output:
#   cargo build --release && cp target/release/tuckplot /tmp/tuckplot-before
#   ... change the code ...
#   cargo build --release && .ci/same_outputs.sh /tmp/tuckplot-before target/release/tuckplot
# Runs, from the repository root, every sample's plot (with --guide), guide, five exports and
# inspect (table, and JSON with --segments), the stool tiled on 300 x 300 mm sheets, the
# testcut and `profiles`, with both binaries, and compares the folders byte for byte.
set -u
old=$(realpath "$1")
new=$(realpath "$2")
work=$(mktemp -d)
cd "$(dirname "$0")/.."
outputs() {
    local bin=$1 dir=$2
    mkdir -p "$dir"
    for s in samples/*.toml; do
        n=$(basename "$s" .toml)
        "$bin" plot "$s" --out "$dir/plot-$n" --guide > /dev/null 2>&1
        "$bin" guide "$s" --out "$dir/$n-guide.pdf" > /dev/null 2>&1
        for f in fold svg cp obj stl; do
            "$bin" export "$s" --format $f --out "$dir/$n.$f" > /dev/null 2>&1
        done
        "$bin" inspect "$s" --json --segments > "$dir/$n.json" 2> /dev/null
        "$bin" inspect "$s" > "$dir/$n.txt" 2> /dev/null
    done
    "$bin" plot samples/stool.toml --sheet 300x300 --out "$dir/tiled" > /dev/null 2>&1
    "$bin" testcut --out "$dir/testcut" > /dev/null 2>&1
    "$bin" profiles > "$dir/profiles.txt"
}
outputs "$old" "$work/old"
outputs "$new" "$work/new"
if diff -r "$work/old" "$work/new"; then
    echo "same bytes: $(find "$work/old" -type f | wc -l) files"
else
    echo "the outputs differ (folders: $work/old, $work/new)"
    exit 1
fi
