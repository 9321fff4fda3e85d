#!/usr/bin/env bash
# The command line as a user runs it: exit codes, messages, and the files it writes.
set -u
bin="$1"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fails=0
check() {  # check NAME EXPECTED_EXIT COMMAND...  (stdout+stderr in $tmp/out)
    local name="$1" want="$2"; shift 2
    "$@" >"$tmp/out" 2>&1
    local got=$?
    # A signal (128+N) or a sanitizer report (exit 86, dev.sh's sanitizer_env) is
    # never the right way to refuse input.
    if [ "$got" -ge 128 ] || [ "$got" = 86 ]; then
        echo "FAIL $name: crashed (exit $got)"; sed 's/^/  | /' "$tmp/out"; fails=$((fails+1))
    elif [ "$want" = "0" ] && [ "$got" != "0" ] || [ "$want" != "0" ] && [ "$got" = "0" ]; then
        echo "FAIL $name: exit $got (wanted $want)"; sed 's/^/  | /' "$tmp/out"; fails=$((fails+1))
    else
        echo "ok   $name"
    fi
}
contains() {  # contains NAME TEXT
    if grep -q -- "$2" "$tmp/out"; then echo "ok   $1"; else echo "FAIL $1: output lacks '$2'"; sed 's/^/  | /' "$tmp/out"; fails=$((fails+1)); fi
}

check "help" 0 "$bin" --help
contains "help names inspect" "inspect"
check "list" 0 "$bin" list
contains "list has sphere first on its line" "^sphere"
contains "list has checker-plane" "^checker-plane"

check "render model" 0 "$bin" render sphere --engine model --size 160x120 --out "$tmp/m.png"
[ -s "$tmp/m.png" ] && echo "ok   model png written" || { echo "FAIL model png missing"; fails=$((fails+1)); }
check "render gl" 0 "$bin" render sphere --engine gl --size 160x120 --out "$tmp/g.png"
[ -s "$tmp/g.png" ] && echo "ok   gl png written" || { echo "FAIL gl png missing"; fails=$((fails+1)); }

check "inspect both" 0 "$bin" inspect sphere --pixel 80,60 --engine both --size 160x120 --json --out "$tmp/i.json"
python3 - "$tmp/i.json" <<'PY' && echo "ok   inspect json has the contract fields" || { echo "FAIL inspect json"; fails=$((fails+1)); }
import json, sys
j = json.load(open(sys.argv[1]))
assert j["pixel"] == [80, 60]
for engine in ("model", "gl"):
    e = j[engine]
    assert len(e["color"]) == 4
    f = e["fragments"][0]
    for k in ("primitive", "window", "depth_test", "barycentric", "vertices", "varyings", "material", "shading"):
        assert k in f, k
    assert len(f["vertices"]) == 3 and all(set(v) >= {"object", "clip", "window"} for v in f["vertices"])
    assert set(f["barycentric"]) >= {"screen", "perspective"}
    assert set(f["varyings"]["uv"]) >= {"qualifier", "value", "vertex_values"}
    assert set(f["material"]) >= {"Cd", "Cs", "rho", "alpha"}
    for k in ("position", "normal", "view", "ambient", "lights", "color"):
        assert k in f["shading"], k
    for k in ("position", "phi", "l", "distance", "beta", "n_dot_l", "h", "diffuse", "specular"):
        assert k in f["shading"]["lights"][0], k
    # pixel 80,60 from the top-left is GL window pixel (80, 119 − 60 = 59): centre +0.5
    assert abs(f["window"][0] - 80.5) < 1e-6 and abs(f["window"][1] - 59.5) < 1e-6, f["window"]
assert "difference" in j and j["max_abs_difference"] < 1e-3
# agree must say exactly whether coverage, verdicts, depth24 and rgba8 are the same
m, g = j["model"], j["gl"]
same = (m["covered"] == g["covered"] and m["color"] == g["color"] and m["depth24"] == g["depth24"]
        and len(m["fragments"]) == len(g["fragments"])
        and all(a[k] == b[k] for a, b in zip(m["fragments"], g["fragments"])
                for k in ("depth_test", "depth24", "depth24_before", "rgba8")))
assert j["agree"] == same, (j["agree"], j["disagreements"])
assert j["agree"] == (len(j["disagreements"]) == 0)
assert j["format_version"] == 2 and j["settings"]["size"] == [160, 120] and j["settings"]["brdf"] == "blinn-phong"
assert set(j["settings"]) >= {"shading", "qualifiers", "cull", "provoking", "method", "precision", "subpixel_bits"}
# every field of both records, integers as integers
d = j["difference"]["fragments"][0]
assert isinstance(d["depth24"], int) and isinstance(d["rgba8"][0], int)
for k in ("window", "barycentric", "varyings", "shading", "depth_test", "primitive"):
    assert k in d, k
open(sys.argv[1] + ".cmd", "w").write(j["command"])
PY
cmd=$(cat "$tmp/i.json.cmd")
check "inspect's command reproduces the record" 0 "$bin" ${cmd#pipelens } --out "$tmp/again.json"
python3 - "$tmp/i.json" "$tmp/again.json" <<'PY' && echo "ok   same records again" || { echo "FAIL reproduced record differs"; fails=$((fails+1)); }
import json, sys
a, b = (json.load(open(f)) for f in sys.argv[1:3])
assert a["model"] == b["model"] and a["gl"] == b["gl"]
PY

check "compare" 0 "$bin" compare sphere --size 160x120 --out "$tmp/d.png"
contains "compare reports coverage" "only model: 0"
contains "compare reports depth24" "depth24 over pixels covered by both: [0-9]* differ, max [0-9]* steps"
contains "compare reports verdict flips" "depth-test verdict flips (a different triangle won the pixel): 0"
check "compare json" 0 "$bin" compare sphere --size 160x120 --json
contains "compare json has depth mismatches" '"depth24_mismatches"'
contains "compare json has flips" '"depth_flips": 0'
check "bad scene" 1 "$bin" render no-such-scene --out "$tmp/x.png"
contains "bad scene names it" "no-such-scene"
check "mistyped lesson" 1 "$bin" render 05-lighting --out "$tmp/x.png"
contains "mistyped lesson lists the lessons" "05-point-lights"
check "bad size" 2 "$bin" render sphere --size 64 --out "$tmp/x.png"
contains "bad size names the option" "\-\-size"
check "absurd size" 1 "$bin" render sphere --size 100000x3 --out "$tmp/x.png"
check "pixel outside" 1 "$bin" inspect sphere --pixel 700,10 --json
contains "pixel outside says the range" "outside"
check "bad gltf" 1 "$bin" render "$tmp/missing.gltf" --out "$tmp/x.png"
contains "missing gltf named" "missing.gltf"
printf '{ not json' > "$tmp/bad.gltf"
check "malformed gltf" 1 "$bin" render "$tmp/bad.gltf" --out "$tmp/x.png"
contains "malformed gltf named" "bad.gltf"
check "unknown option" 2 "$bin" render sphere --frobnicate 1
check "unknown command" 2 "$bin" frobnicate

# Lessons: listed by id beside the scenes, checked one at a time, usable as a SCENE.
check "list lessons" 0 "$bin" list
contains "list has lesson 05 first on its line" "^05-point-lights	lesson	"
contains "list has lesson 01" "^01-vertex-shader	lesson"
check "check lesson" 0 "$bin" check 05-point-lights
contains "check says OK" "^OK 05-point-lights"
check "check unknown lesson" 1 "$bin" check 99-nothing
contains "check unknown names it" "99-nothing"
badlesson="$(dirname "$0")/data/lessons/bad/light_intensity_negative"
check "check bad lesson" 1 "$bin" check "$badlesson"
contains "check bad names file and field" "lesson.json: lights\[1\].intensity: must be a number ≥ 0"
check "lesson as scene" 0 "$bin" inspect 05-point-lights --engine model --json --out "$tmp/l.json"
python3 - "$tmp/l.json" <<'PY' && echo "ok   lesson pick is the default pixel" || { echo "FAIL lesson pick"; fails=$((fails+1)); }
import json, sys
j = json.load(open(sys.argv[1]))
assert j["pixel"] == [380, 200], j["pixel"]
PY
check "lesson with flags on top" 0 "$bin" render 09-perspective-correct --interpolation noperspective --size 160x120 --engine model --out "$tmp/p.png"

# The front end. No display: one line, a pointer to the headless commands, non-zero exit.
check "gui without a display" 1 env -u DISPLAY -u WAYLAND_DISPLAY "$bin" gui sphere
contains "gui says there is no display" "no display"
contains "gui points to the headless commands" "pipelens render"
check "no command without a display runs the tour" 0 env -u DISPLAY -u WAYLAND_DISPLAY "$bin" --out "$tmp/tour" --size 160x120
contains "the tour says there is no display" "no display"
# Headless: the UI through OSMesa to a PNG, and the inspector's contents as JSON,
# whose numbers must be the trace's (as `inspect --json` prints them).
check "gui screenshot" 0 "$bin" gui sphere --pick 380,200 --stage fragment --screenshot "$tmp/gui.png" --dump-inspector "$tmp/gui.json"
check "inspect for the gui pick" 0 "$bin" inspect sphere --pixel 380,200 --engine both --json --out "$tmp/gi.json"
check "inspect noperspective for the gui pick" 0 "$bin" inspect sphere --pixel 380,200 --engine model --interpolation noperspective --json --out "$tmp/gn.json"
python3 - "$tmp/gui.png" "$tmp/gui.json" "$tmp/gi.json" "$tmp/gn.json" <<'PY' && echo "ok   gui inspector dump equals the trace" || { echo "FAIL gui inspector dump"; fails=$((fails+1)); }
import json, re, struct, sys
png = open(sys.argv[1], "rb").read()
assert png[:8] == b"\x89PNG\r\n\x1a\n"
w, h = struct.unpack(">II", png[16:24])
assert (w, h) == (1280, 720), (w, h)
dump, both, linear = (json.load(open(p)) for p in sys.argv[2:5])
assert dump["pixel"] == [380, 200] and dump["step"]["stage"] == "fragment", dump.get("step")
assert dump["model_color"][:3] == both["model"]["color"][:3]
assert dump["gl_color"][:3] == both["gl"]["color"][:3]
def at(obj, path):
    for part in re.findall(r"[^.\[\]]+|\[\d+\]", path):
        obj = obj[int(part[1:-1])] if part.startswith("[") else obj[part]
    return obj if isinstance(obj, list) else [obj]
assert len(dump["fragments"]) == len(both["model"]["fragments"]) > 0
checked = 0
for k, frag in enumerate(dump["fragments"]):
    for row in frag["rows"]:
        key = row.get("key")
        if not key: continue
        if key.startswith("gl."): src, key = both["gl"]["fragments"][k], key[3:]
        elif key.startswith("under.noperspective."): src, key = linear["fragments"][k], key[len("under.noperspective."):]
        elif key.startswith("under."): continue
        else: src = both["model"]["fragments"][k]
        want = at(src, key)
        assert [float(v) for v in want] == [float(v) for v in row["values"]], (key, want, row["values"])
        checked += 1
assert checked > 40, checked
PY

# The chart tab: the study run as if its button were pressed. Its errors must be
# the ones `bench` measures at the same size (errors do not depend on timing), and
# its budget choice the cheapest model point within the budget, worked out here.
check "gui chart screenshot" 0 "$bin" gui sphere --tab chart --run-study --budget 4 --screenshot "$tmp/chart.png" --dump-chart "$tmp/chart.json"
check "bench at the chart's size" 0 "$bin" bench sphere --size 320x240 --runs 1 --csv "$tmp/chart.csv"
python3 - "$tmp/chart.png" "$tmp/chart.json" "$tmp/chart.csv" <<'PY' && echo "ok   gui chart dump equals the study" || { echo "FAIL gui chart dump"; fails=$((fails+1)); }
import csv, json, struct, sys
png = open(sys.argv[1], "rb").read()
assert png[:8] == b"\x89PNG\r\n\x1a\n" and struct.unpack(">II", png[16:24]) == (1280, 720)
dump = json.load(open(sys.argv[2]))
assert dump["ran"] and dump["error"] == "" and dump["size"] == [320, 240], dump.get("error")
assert dump["study"] == "shading" and dump["budget"] == 4
bench = {r["method"]: r for r in csv.DictReader(open(sys.argv[3])) if r["study"] == "shading"}
names = [p["method"] for p in dump["points"]]
assert sorted(names) == sorted(bench), (names, list(bench))
for p in dump["points"]:
    # The CSV has six significant digits (the stream's default precision).
    want = float(bench[p["method"]]["error"])
    assert float("%.6g" % p["error"]) == want, (p["method"], p["error"], want)
within = [p for p in dump["points"] if p["engine"] == "model" and p["error"] <= 4]
best = min(within, key=lambda p: (p["median_ms"], p["segments"]))
assert dump["choice"] == best["method"], (dump["choice"], best["method"])
PY
check "gui chart on a scene without a reference" 0 "$bin" gui cube --tab chart --run-study --dump-chart "$tmp/nochart.json"
python3 -c "import json,sys; j=json.load(open(sys.argv[1])); assert 'exact reference only' in j['error'] and 'points' not in j, j" "$tmp/nochart.json" \
  && echo "ok   chart says why a scene has no study" || { echo "FAIL chart without a reference"; fails=$((fails+1)); }

# bench --perf --scaling: both engines against the triangle count (the sphere at
# s segments has s² − 2s triangles) and the pixel count, with two charts.
check "bench scaling" 0 "$bin" bench --perf --scaling --runs 1 --csv "$tmp/scaling.csv" --chart "$tmp/scaling.svg"
python3 - "$tmp/scaling.csv" "$tmp/scaling-triangles.svg" "$tmp/scaling-pixels.svg" <<'PY' && echo "ok   scaling csv and charts" || { echo "FAIL scaling"; fails=$((fails+1)); }
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
tris = [r for r in rows if r["sweep"] == "triangles"]
assert [int(r["triangles"]) for r in tris] == [s * s - 2 * s for s in (32, 100, 316, 1000)], [r["triangles"] for r in tris]
assert all((r["width"], r["height"]) == ("1280", "720") for r in tris)
pix = [r for r in rows if r["sweep"] == "pixels"]
assert [(int(r["width"]), int(r["height"])) for r in pix] == [(320, 240), (640, 480), (1280, 720), (1920, 1080)]
assert all(int(r["pixels"]) == int(r["width"]) * int(r["height"]) for r in pix)
for r in rows:
    assert float(r["gl_median_ms"]) > 0 and float(r["model_median_ms"]) > 0, r
    assert abs(float(r["model_over_gl"]) - float(r["model_median_ms"]) / float(r["gl_median_ms"])) < 1e-3 * float(r["model_over_gl"]) + 1e-6
    # llvmpipe's draw alone (no stencil count, no read-back) is the second GL peer.
    assert float(r["gl_draw_median_ms"]) > 0, r
    assert abs(float(r["model_over_gl_draw"]) - float(r["model_median_ms"]) / float(r["gl_draw_median_ms"])) < 1e-3 * float(r["model_over_gl_draw"]) + 1e-6
for svg in sys.argv[2:]:
    text = open(svg).read()
    assert text.lstrip().startswith("<") and "<svg" in text and "gl (llvmpipe)" in text and "gl draw alone (llvmpipe)" in text, svg
PY
# bench --perf: both GL peers per scene, the engine as used and llvmpipe's draw alone.
check "bench perf" 0 "$bin" bench triangle --perf --size 160x120 --runs 1 --csv "$tmp/perf.csv"
contains "bench perf counts the scenes within the draw-alone target" "m/draw <= 1.0 on"
python3 - "$tmp/perf.csv" <<'PY' && echo "ok   perf csv has both GL peers" || { echo "FAIL perf csv"; fails=$((fails+1)); }
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
assert [r["scene"] for r in rows] == ["triangle"], rows
for r in rows:
    for peer in ("gl", "gl_draw"):
        assert float(r[peer + "_median_ms"]) > 0, r
        assert float(r[peer + "_min_ms"]) <= float(r[peer + "_median_ms"]) <= float(r[peer + "_max_ms"]), r
    # The CSV rounds to 0.001: the ratio lies within what the rounded times allow.
    m, d, q = float(r["model_median_ms"]), float(r["gl_draw_median_ms"]), float(r["model_over_gl_draw"])
    assert (m - 5e-4) / (d + 5e-4) - 5e-4 <= q <= (m + 5e-4) / max(d - 5e-4, 1e-9) + 5e-4, r
PY
check "scaling needs --perf" 2 "$bin" bench --scaling
contains "scaling says it is a mode of --perf" "a mode of --perf"

# bench --sweeps: only the error-against-parameter sweeps, one chart each (the three
# degradation sweeps among them), the z-fighting onset marked in the CSV.
check "bench sweeps" 0 "$bin" bench all --sweeps --csv "$tmp/sw.csv" --chart "$tmp/sw.svg"
python3 - "$tmp" <<'PY' && echo "ok   sweep csv and charts" || { echo "FAIL sweeps"; fails=$((fails+1)); }
import csv, math, os, sys
t = sys.argv[1]
rows = list(csv.DictReader(open(os.path.join(t, "sw-sweeps.csv"))))
names = {r["sweep"] for r in rows}
assert {"z-fighting", "shininess", "gouraud-highlight", "grazing", "tessellation"} <= names, names
marker = [r for r in rows if r["sweep"] == "z-fighting" and r["error_name"] == "marker"]
assert len(marker) == 1 and abs(float(marker[0]["parameter"]) - 1.4931e-4) < 1e-7, marker
for r in rows:
    if r["error_name"] != "marker":
        assert math.isfinite(float(r["error"])), r
for tag in ("z-fighting-two-squares", "shininess-sphere", "gouraud-highlight-one-triangle"):
    for ext in (".svg", ".png"):
        assert os.path.getsize(os.path.join(t, "sw-sweep-" + tag + ext)) > 0, tag
assert not os.path.exists(os.path.join(t, "sw.csv"))  # no timed studies, no study CSV
PY

# Dropping a file on the window (--drop does the same headless): a bad glTF shows
# the loader's message and the old scene stays; a good one replaces it.
printf '{"asset": {"version": "2.0"}, "meshes": []}' > "$tmp/bad.gltf"
check "gui drop bad gltf" 0 "$bin" gui sphere --drop "$tmp/bad.gltf" --dump-inspector "$tmp/drop.json"
python3 - "$tmp/drop.json" "$tmp/bad.gltf" <<'PY' && echo "ok   bad drop keeps the scene and shows why" || { echo "FAIL bad drop"; fails=$((fails+1)); }
import json, sys
j = json.load(open(sys.argv[1]))
assert j["scene"] == "sphere", j["scene"]
assert sys.argv[2] in j["message"] and "previous scene stays" in j["message"], j["message"]
PY
check "gui drop good gltf" 0 "$bin" gui sphere --drop "$(dirname "$0")/data/gltf/Box.gltf" --dump-inspector "$tmp/drop2.json"
python3 -c "import json,sys; j=json.load(open(sys.argv[1])); assert j['scene'].endswith('Box.gltf'), j['scene']" "$tmp/drop2.json" \
  && echo "ok   good drop loads the file" || { echo "FAIL good drop"; fails=$((fails+1)); }
# A lesson's "try this" task, applied headless as the Lesson tab's apply button
# does: lesson 05's "Twice as far" quarters β of the key light at the pick. The
# expected ratio comes from the two dumps, not from the code.
check "gui lesson as loaded" 0 "$bin" gui 05-point-lights --dump-inspector "$tmp/task0.json"
check "gui --apply-task 1" 0 "$bin" gui 05-point-lights --apply-task 1 --dump-inspector "$tmp/task1.json"
python3 - "$tmp/task0.json" "$tmp/task1.json" <<'PY' && echo "ok   twice as far: beta drops to a quarter" || { echo "FAIL apply-task beta ratio"; fails=$((fails+1)); }
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:3])
assert a["applied_task"] is None and b["applied_task"] == 1, (a["applied_task"], b["applied_task"])
assert a["pixel"] == b["pixel"], "the pick stays"
def shown(j):  # the fragment the pixel shows: the last to pass the depth test
    passed = [f for f in j["fragments"] if f["depth_test"] != "failed"]
    assert passed, "no fragment at the pick"
    return passed[-1]
def beta(f):
    rows = [r for r in f["rows"] if r.get("key") == "shading.lights[0].beta"]
    assert len(rows) == 1, rows
    return rows[0]["values"]
fa, fb = shown(a), shown(b)
assert fa["primitive"] == fb["primitive"], "the same surface point"
for x, y in zip(beta(fa), beta(fb)):
    assert x > 0 and abs(y / x - 0.25) < 0.001, (x, y, y / x)
PY
check "gui --apply-task out of range" 1 "$bin" gui 05-point-lights --apply-task 9 --dump-inspector "$tmp/task9.json"
contains "apply-task says how many tasks" "task(s)"
check "gui --apply-task needs a lesson" 1 "$bin" gui sphere --apply-task 1 --dump-inspector "$tmp/taskx.json"
contains "apply-task on a scene says it needs a lesson" "needs a lesson"
mkdir -p "$tmp/config"
box="$(cd "$(dirname "$0")/../../shared/gltf-samples" 2>/dev/null && pwd)/Box.gltf"
[ -f "$box" ] || box="$(cd "$(dirname "$0")/data/gltf" && pwd)/$(ls "$(dirname "$0")/data/gltf" | grep -m1 '\.gltf$')"
check "gui keeps an opened file in the recent list" 0 env PIPELENS_CONFIG_DIR="$tmp/config" "$bin" gui sphere --drop "$box" --screenshot "$tmp/recent.png"
grep -qxF "$box" "$tmp/config/recent-files" && echo "ok   the recent list names the file" || { echo "FAIL the recent list: $(cat "$tmp/config/recent-files" 2>&1)"; fails=$((fails+1)); }
check "gui --element refuses a negative number" 1 "$bin" gui sphere --stage raster --element -3 --screenshot "$tmp/el.png"
check "gui --speed refuses nan" 1 "$bin" gui sphere --play --speed nan --screenshot "$tmp/sp.png"
# shader-test: piglit's format on both engines (files in tests/data/shader_test).
st="$(dirname "$0")/data/shader_test"
check "shader-test" 0 "$bin" shader-test "$st/pass_solid.shader_test" "$st/fail_probe.shader_test" "$st/skip_geometry.shader_test" --csv "$tmp/st.csv"
contains "shader-test: both engines pass the green window" "pass_solid.shader_test  model=pass  gl=pass"
contains "shader-test: both engines fail the wrong probe, naming it" "fail_probe.shader_test  model=fail  gl=fail"
contains "shader-test: the failing probe is named" "line 19: probe at (125,0)"
contains "shader-test: summary counts per engine" "summary: 3 files in .* s; model: pass 1 fail 1 skip 1 error 0; gl: pass 1 fail 1 skip 1 error 0; agree 3 of 3"
python3 - "$tmp/st.csv" <<'PY' && echo "ok   shader-test csv columns" || { echo "FAIL shader-test csv"; fails=$((fails+1)); }
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
assert [r["gl"] for r in rows] == ["pass", "fail", "skip"], rows
assert list(rows[0].keys()) == ["file", "model", "gl", "reason"], rows[0].keys()
PY
printf '[require]\nGLSL >= 1.10\n[test]\nprobe rgba 1\n' > "$tmp/bad.shader_test"
check "shader-test: a bad file is an error" 1 "$bin" shader-test "$tmp/bad.shader_test"
contains "shader-test: the error names file:line" "bad.shader_test:4: this probe needs"
check "shader-test: no such file" 1 "$bin" shader-test "$tmp/none.shader_test"
check "shader-test: bad engine" 2 "$bin" shader-test --engine both2 "$st/pass_solid.shader_test"
check "shader-test: full disk" 1 "$bin" shader-test --engine gl "$st/pass_solid.shader_test" --csv /dev/full
mkdir -p "$tmp/piglit/tests/spec/glsl-1.10/execution" "$tmp/piglit/generated_tests/spec/glsl-4.20" "$tmp/piglit/tests/spec/glsl-es-3.00" "$tmp/piglit/tests/spec/glsl-1.40-compat"
cp "$st/pass_solid.shader_test" "$st/skip_geometry.shader_test" "$tmp/piglit/tests/spec/glsl-1.10/execution/"
cp "$st/vertex_data_uniforms.shader_test" "$tmp/piglit/generated_tests/spec/glsl-4.20/"
cp "$st/pass_solid.shader_test" "$tmp/piglit/tests/spec/glsl-es-3.00/"
cp "$st/pass_solid.shader_test" "$tmp/piglit/tests/spec/glsl-1.40-compat/"
check "shader-test --list-selected" 0 "$bin" shader-test --list-selected "$tmp/piglit"
contains "selection: glsl-1.10 counts the covered file only" "glsl-1.10: 1 of 2"
contains "selection: generated_tests too" "glsl-4.20: 1 of 1"
contains "selection total (no glsl-es, no suffixed folders)" "selected 2 of 3 .shader_test files"
[ "$(grep -c 'shader_test$' "$tmp/out")" = 2 ] && echo "ok   selection lists two files" || { echo "FAIL selection lists $(grep -c 'shader_test$' "$tmp/out") files"; fails=$((fails+1)); }
# A user's shader pair (issue 11): both engines, errors at FILE:LINE, refusals.
sh="$(cd "$(dirname "$0")/data/shaders" && pwd)"
check "render --vertex/--fragment model" 0 "$bin" render sphere --engine model --size 160x120 --vertex "$sh/toon.vert" --fragment "$sh/toon.frag" --out "$tmp/toon-m.png"
check "render --vertex/--fragment gl" 0 "$bin" render sphere --engine gl --size 160x120 --vertex "$sh/toon.vert" --fragment "$sh/toon.frag" --out "$tmp/toon-g.png"
check "compare a user's pair" 0 "$bin" compare cube --size 160x120 --vertex "$sh/pattern.vert" --fragment "$sh/pattern.frag" --json
python3 - "$tmp/out" <<'PY' && echo "ok   pattern pair: same coverage, colour within 1/255" || { echo "FAIL pattern pair compare"; sed 's/^/  | /' "$tmp/out"; fails=$((fails+1)); }
import json, sys
j = json.load(open(sys.argv[1]))
assert j["covered_both"] > 1000 and j["covered_only_model"] == 0 and j["covered_only_gl"] == 0, j
assert j["max_delta"] <= 1 and j["depth24_mismatches"] == 0, j
PY
check "compile error exits 1" 1 "$bin" render sphere --engine model --size 64x48 --vertex "$sh/toon.vert" --fragment "$sh/broken.frag" --out "$tmp/x.png"
contains "model's compile error names file and line" "broken.frag:9"
check "GL compile error exits 1" 1 "$bin" render sphere --engine gl --size 64x48 --vertex "$sh/toon.vert" --fragment "$sh/broken.frag" --out "$tmp/x.png"
contains "GL's compile error names file and line" "broken.frag:9"
check "a missing shader file exits 1" 1 "$bin" render sphere --size 64x48 --vertex "$sh/toon.vert" --fragment "$sh/none.frag" --out "$tmp/x.png"
contains "the missing file is named" "none.frag"
check "a folder as a shader exits 1" 1 "$bin" render sphere --size 64x48 --vertex "$sh" --fragment "$sh/toon.frag" --out "$tmp/x.png"
check "--vertex without --fragment exits 1" 1 "$bin" render sphere --size 64x48 --vertex "$sh/toon.vert" --out "$tmp/x.png"
contains "the missing half is named" "\-\-fragment"
check "inspect a user's pair" 0 "$bin" inspect sphere --pixel 90,50 --size 160x120 --engine both --json --vertex "$sh/pattern.vert" --fragment "$sh/pattern.frag"
python3 - "$tmp/out" <<'PY' && echo "ok   inspect lists the pattern shader's recorded values" || { echo "FAIL inspect pair json"; sed 's/^/  | /' "$tmp/out" | head -40; fails=$((fails+1)); }
import json, sys
j = json.load(open(sys.argv[1]))
assert j["agree"] is True, j.get("color_max_delta")
f = j["model"]["fragments"][0]
names = {v["name"] for v in f["shader"]}
assert {"height", "slope", "sum", "v", "rgb"} <= names, names
# The octave loop: sum assigned with iterations 0, 1, 2 and 4 (3 is skipped by continue)
sums = [v for v in f["shader"] if v["name"] == "sum" and v["loop_iterations"]]
assert [v["loop_iterations"][-1] for v in sums] == [0, 1, 2, 4], [v["loop_iterations"] for v in sums]
assert all(v["file"].endswith("pattern.frag") and v["line"] > 0 for v in f["shader"])
# The source triangle's vertices, each through pattern.vert recorded
assert len(f["vertices"]) == 3
for vert in f["vertices"]:
    pos = [v for v in vert["shader"] if v["name"] == "posWorld"]
    assert len(pos) == 1 and pos[0]["type"] == "vec4" and pos[0]["file"].endswith("pattern.vert"), vert["shader"]
    assert abs(pos[0]["values"][3] - 1.0) < 1e-6
PY
check "the tour refuses a shader pair" 1 "$bin" tour sphere --size 64x48 --out "$tmp/tour2" --vertex "$sh/toon.vert" --fragment "$sh/toon.frag"
check "inspect --shader-record" 0 "$bin" inspect sphere --pixel 90,50 --size 160x120 --json --shader-record
python3 - "$tmp/out" <<'PY' && echo "ok   lit.frag's values recorded under the model's fragment" || { echo "FAIL --shader-record"; fails=$((fails+1)); }
import json, sys
j = json.load(open(sys.argv[1]))
f = j["fragments"][0]
b = [v for v in f["shader"] if v["name"] == "b"]
assert len(b) == len(f["shading"]["lights"]) and b[0]["file"] == "shaders/shading.glsl", b
for rec, term in zip(b, f["shading"]["lights"]):
    assert all(abs(x - y) <= 1e-6 * abs(y) for x, y in zip(rec["values"], term["beta"])), (rec, term["beta"])
PY
# A lesson where the learner writes the shader (issue 14): the starter is a wrong
# answer (exit 1, the first differing pixel and both fragments' values), a right
# answer passes on both engines, half a pair is a usage error.
student="$(dirname "$0")/data/student"
l12="$(dirname "$0")/../lessons/12-write-lambert"
check "check a starter pair" 1 "$bin" check 12-write-lambert
contains "a wrong answer names its first pixel" "first in reading order at image ("
contains "a wrong answer shows the reference's values" "nDotL = "
check "check a right answer" 0 "$bin" check 12-write-lambert --vertex "$l12/lit-world.vert" --fragment "$student/lambert-right.frag"
contains "a right answer on both engines" "GL (llvmpipe): matches the reference"
check "check a wrong answer" 1 "$bin" check 12-write-lambert --vertex "$l12/lit-world.vert" --fragment "$student/lambert-no-cut.frag"
check "check half a pair" 2 "$bin" check 12-write-lambert --fragment "$student/lambert-right.frag"
check "check a pair on a lesson without shader tasks" 1 "$bin" check 05-point-lights --vertex "$l12/lit-world.vert" --fragment "$student/lambert-right.frag"

# Issue 12 item 4: what a glTF file holds and pipelens does not draw, once per
# feature, on render/inspect/compare (stderr, and inspect's JSON scene_notes).
anim="$(dirname "$0")/data/gltf/AnimatedTriangle.gltf"
check "render says animations are not played" 0 "$bin" render "$anim" --size 64x48 --out "$tmp/anim.png"
contains "the animation note, once" "animations: not supported; 1 animation"
[ "$(grep -c 'animations:' "$tmp/out")" = 1 ] && echo "ok   one animation note" || { echo "FAIL animation note count"; fails=$((fails+1)); }
check "inspect carries the note in its JSON" 0 "$bin" inspect "$anim" --size 64x48 --pixel 32,24
contains "inspect's scene_notes" '"animations: not supported'
check "compare says it too" 0 "$bin" compare "$anim" --size 64x48
contains "compare's note" "animations: not supported"

# sRGB output (issue 12): on for a glTF file by default, --srgb off turns it off; a bad value is refused.
gltf_file="$(dirname "$0")/data/gltf/Triangle.gltf"
check "inspect a glTF file: sRGB output on" 0 "$bin" inspect "$gltf_file" --pixel 80,60 --size 160x120 --engine both --json --out "$tmp/s.json"
python3 -c 'import json,sys; j=json.load(open(sys.argv[1])); assert j["settings"]["srgb_output"] is True and j["agree"]' "$tmp/s.json" \
    && echo "ok   srgb_output true for a glTF file" || { echo "FAIL srgb_output default"; fails=$((fails+1)); }
check "inspect --srgb off" 0 "$bin" inspect "$gltf_file" --pixel 80,60 --size 160x120 --engine both --json --srgb off --out "$tmp/s.json"
python3 -c 'import json,sys; j=json.load(open(sys.argv[1])); assert j["settings"]["srgb_output"] is False' "$tmp/s.json" \
    && echo "ok   --srgb off" || { echo "FAIL --srgb off"; fails=$((fails+1)); }
check "--srgb bad value" 2 "$bin" render sphere --srgb maybe --out "$tmp/x.png"
contains "--srgb named" "--srgb"
if [ "$fails" -ne 0 ]; then echo "$fails CLI check(s) failed"; exit 1; fi
echo "all CLI checks passed"
