#!/usr/bin/env bash
# The command line against careless input (issue 15): every write checked, integer
# options range-checked before narrowing, one frame-size cap for both engines, the
# tour's files kept under --out; and --version, --help, bench --chart FILE.
set -u
bin="$1"
here="$(cd "$(dirname "$0")" && pwd)"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fails=0
check() {  # check NAME EXPECTED_EXIT COMMAND...  (stdout+stderr in $tmp/out)
    local name="$1" want="$2"; shift 2
    "$@" >"$tmp/out" 2>&1
    local got=$?
    if [ "$got" != "$want" ]; then
        echo "FAIL $name: exit $got (wanted $want)"; sed 's/^/  | /' "$tmp/out"; fails=$((fails+1))
    else
        echo "ok   $name"
    fi
}
contains() {  # contains NAME TEXT
    if grep -q -- "$2" "$tmp/out"; then echo "ok   $1"; else echo "FAIL $1: output lacks '$2'"; sed 's/^/  | /' "$tmp/out"; fails=$((fails+1)); fi
}
lacks() {  # lacks NAME TEXT
    if grep -q -- "$2" "$tmp/out"; then echo "FAIL $1: output has '$2'"; sed 's/^/  | /' "$tmp/out"; fails=$((fails+1)); else echo "ok   $1"; fi
}

# A full disk is an error: /dev/full accepts the open and fails every write
# with ENOSPC ("No space left on device").
if [ -w /dev/full ]; then
    check "render to a full disk" 1 "$bin" render sphere --size 64x48 --out /dev/full
    contains "render names the file and the reason" "/dev/full: could not .* No space left on device"
    lacks "render does not say wrote" "^wrote"
    check "render gl to a full disk" 1 "$bin" render sphere --engine gl --size 64x48 --out /dev/full
    lacks "render gl does not say wrote" "^wrote"
    check "inspect JSON to a full disk" 1 "$bin" inspect sphere --pixel 32,24 --size 64x48 --json --out /dev/full
    contains "inspect names the file" "/dev/full: could not"
    check "inspect JSON on a full stdout" 1 sh -c "\"$bin\" inspect sphere --pixel 32,24 --size 64x48 --json > /dev/full"
    check "compare image to a full disk" 1 "$bin" compare sphere --size 64x48 --out /dev/full
    lacks "compare does not say wrote" "^wrote"
    # (FILE-<study> siblings are not attempted after FILE fails: nothing lands in /dev.)
    check "bench CSV to a full disk" 1 "$bin" bench sphere --size 64x48 --runs 1 --csv /dev/full
    contains "bench names the CSV" "/dev/full: could not"
    check "bench chart to a full disk" 1 "$bin" bench all --sweeps --chart /dev/full
    contains "bench names the chart" "/dev/full: could not"
    lacks "bench writes no chart beside /dev/full" "^wrote"
    check "tour to a full disk" 1 "$bin" tour --out /dev/full --size 64x48
else
    echo "skip /dev/full checks (not writable here)"
fi
check "render into a missing folder" 1 "$bin" render sphere --size 64x48 --out "$tmp/no/such/folder/x.png"
contains "missing folder names the file" "$tmp/no/such/folder/x.png"

# Integer options: parsed in full and range-checked before they become an int.
# 4294967300 = 2^32 + 4 and 4294967297 = 2^32 + 1 wrapped to 4 and 1 before.
check "subpixel bits past 32 bits" 2 "$bin" render sphere --subpixel-bits 4294967300 --out "$tmp/x.png"
contains "subpixel bits says the range" "\-\-subpixel-bits: '4294967300' is out of range (use 4..16)"
check "span past 32 bits" 2 "$bin" render sphere --method span --span 4294967297 --out "$tmp/x.png"
contains "span says the range" "\-\-span: '4294967297' is out of range (use 1..4096)"
check "span past 64 bits" 2 "$bin" render sphere --method span --span 99999999999999999999999 --out "$tmp/x.png"
check "gui scale NaN refused" 1 "$bin" gui sphere --scale nan --screenshot "$tmp/ui.png"
contains "gui scale NaN named" "\-\-scale: 'nan' is not a finite number"
check "gui task past 32 bits refused" 1 "$bin" gui lessons/05-point-lights --apply-task 4294967297 --screenshot "$tmp/ui.png"
contains "gui task range named" "\-\-apply-task: '4294967297' is out of range"
check "threads past 32 bits" 2 "$bin" render sphere --threads 4294967296 --out "$tmp/x.png"
check "runs past 32 bits" 2 "$bin" bench sphere --runs 4294967297
check "span not a number" 2 "$bin" render sphere --span 12abc --out "$tmp/x.png"
check "budget nan" 2 "$bin" bench sphere --budget nan
check "budget inf" 2 "$bin" bench sphere --budget inf
check "subpixel bits at the top of the range" 0 "$bin" render sphere --subpixel-bits 16 --size 64x48 --out "$tmp/s16.png"
check "exposure zero refused" 2 "$bin" render sphere --exposure 0 --out "$tmp/x.png"
contains "exposure range named" "\-\-exposure: '0' is out of range"
check "exposure nan refused" 2 "$bin" render sphere --exposure nan --out "$tmp/x.png"
contains "exposure nan named" "\-\-exposure: 'nan' is not a finite number"
check "exposure in range" 0 "$bin" render sphere --exposure 0.5 --size 64x48 --out "$tmp/e.png"

# One frame-size cap (8192 a side) for both engines, refused before drawing.
check "gl size past the cap" 1 timeout 20 "$bin" render sphere --engine gl --size 16384x16384 --out "$tmp/big.png"
contains "gl size names the cap" "1..8192"
check "model size past the cap" 1 timeout 20 "$bin" render sphere --engine model --size 16384x16384 --out "$tmp/big.png"
[ ! -e "$tmp/big.png" ] && echo "ok   nothing written past the cap" || { echo "FAIL a capped render wrote a file"; fails=$((fails+1)); }

# The headless tour writes under --out only, whatever path the scene has.
mkdir -p "$tmp/work/scenes" "$tmp/work/run"
cp "$here/data/gltf/Box.gltf" "$tmp/work/scenes/Box.gltf"
( cd "$tmp/work/run" && "$bin" tour ../scenes/Box.gltf --out "$tmp/work/run/tourout" --size 160x120 >"$tmp/out" 2>&1 )
[ $? = 0 ] && echo "ok   tour of a ../ scene" || { echo "FAIL tour of a ../ scene"; sed 's/^/  | /' "$tmp/out"; fails=$((fails+1)); }
outside=$(find "$tmp/work" -type f ! -path "$tmp/work/run/tourout/*" ! -path "$tmp/work/scenes/Box.gltf")
[ -z "$outside" ] && echo "ok   tour wrote nothing outside --out" || { echo "FAIL tour wrote outside --out: $outside"; fails=$((fails+1)); }
for f in Box.gltf-model.png Box.gltf-gl.png Box.gltf-pixel.json; do
    [ -s "$tmp/work/run/tourout/$f" ] && echo "ok   tour wrote $f" || { echo "FAIL tour lacks $f"; ls "$tmp/work/run/tourout"; fails=$((fails+1)); }
done

# A scene path that is not valid UTF-8 (a byte 0xFF) reaches the JSON as the scene
# id: it must print with U+FFFD in its place, not abort in the JSON writer.
bad_name="$tmp/bad$(printf '\377')name.gltf"
cp "$here/data/gltf/Box.gltf" "$bad_name"
check "inspect a scene whose path is not UTF-8" 0 "$bin" inspect "$bad_name" --pixel 320,240 --engine model --json --out "$tmp/utf.json"
python3 -c "import json,sys; j=json.load(open(sys.argv[1])); assert j['scene'].endswith('bad\ufffdname.gltf'), j['scene']" "$tmp/utf.json" \
  && echo "ok   the invalid byte is U+FFFD in the JSON" || { echo "FAIL invalid UTF-8 in the JSON"; fails=$((fails+1)); }

# --version: the version and the renderer GL draws with; --help: every command.
check "version" 0 "$bin" --version
contains "version names the program" "^pipelens [0-9][0-9.]*$"
contains "version names the GL renderer" "^GL: .*llvmpipe"
check "help" 0 "$bin" --help
for c in gui tour list render inspect compare check bench help --version; do contains "help lists $c" "pipelens $c"; done
check "bench help" 0 "$bin" bench --help
contains "bench help names --chart" "\-\-chart FILE"

# bench --chart FILE writes FILE itself (the first chart), and the rest beside it.
check "bench sweeps with a chart file" 0 "$bin" bench all --sweeps --chart "$tmp/c.svg"
grep -q "<svg" "$tmp/c.svg" 2>/dev/null && echo "ok   --chart FILE.svg is an SVG" || { echo "FAIL --chart did not write FILE"; ls "$tmp"; fails=$((fails+1)); }
check "bench sweeps with a PNG chart file" 0 "$bin" bench all --sweeps --chart "$tmp/c.png"
head -c 8 "$tmp/c.png" 2>/dev/null | od -An -tx1 | grep -q "89 50 4e 47 0d 0a 1a 0a" && echo "ok   --chart FILE.png is a PNG" \
  || { echo "FAIL --chart FILE.png"; fails=$((fails+1)); }

if [ "$fails" -ne 0 ]; then echo "$fails check(s) failed"; exit 1; fi
echo "all limit checks passed"
