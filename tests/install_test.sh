#!/usr/bin/env bash
# The install: `cmake --install BUILD --prefix P` must give a program that finds its
# own shaders and lessons in P (core/data_paths.cpp), run from another folder with
# no PIPELENS_DATA_DIR. To tell the installed lessons from the source tree's, a
# lesson is added to P only: the installed program must list it.
set -u
build="$1"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fails=0
fail() { echo "FAIL $1"; [ -f "$tmp/out" ] && sed 's/^/  | /' "$tmp/out"; fails=$((fails+1)); }

cmake --install "$build" --prefix "$tmp/prefix" >"$tmp/out" 2>&1 || fail "cmake --install"
bin="$tmp/prefix/bin/pipelens"
[ -x "$bin" ] && echo "ok   installed bin/pipelens" || fail "no bin/pipelens in the prefix"
for f in shaders/lit.vert shaders/lit.frag shaders/shading.glsl shaders/probe.glsl lessons/05-point-lights/lesson.json lessons/06-lambert/Box.gltf; do
    [ -s "$tmp/prefix/share/pipelens/$f" ] && echo "ok   installed share/pipelens/$f" || fail "no share/pipelens/$f"
done
cp -r "$tmp/prefix/share/pipelens/lessons/05-point-lights" "$tmp/prefix/share/pipelens/lessons/99-only-installed"

mkdir -p "$tmp/elsewhere"
cd "$tmp/elsewhere" || exit 1
run() { env -u PIPELENS_DATA_DIR -u DISPLAY -u WAYLAND_DISPLAY "$bin" "$@" >"$tmp/out" 2>&1; }
run list && grep -q "^99-only-installed	lesson" "$tmp/out" && echo "ok   installed program lists the installed lessons" \
    || fail "installed 'list' does not show the prefix's lessons"
run render sphere --engine gl --size 160x120 --out "$tmp/elsewhere/gl.png" && [ -s gl.png ] \
    && echo "ok   installed program renders with GL (its shaders)" || fail "installed render --engine gl"
run render 06-lambert --engine model --size 160x120 --out "$tmp/elsewhere/lesson.png" && [ -s lesson.png ] \
    && echo "ok   installed program renders a lesson with its glTF" || fail "installed render of lesson 06"
run check 99-only-installed && echo "ok   installed program checks an installed lesson" || fail "installed check"
# The shaders really come from the prefix: without them the GL engine must fail.
mv "$tmp/prefix/share/pipelens/shaders" "$tmp/prefix/share/pipelens/shaders.away"
if run render sphere --engine gl --size 32x24 --out "$tmp/elsewhere/none.png"; then
    # With shaders/ gone the program falls back to the source tree; the listing
    # then lacks the installed-only lesson.
    run list
    grep -q "^99-only-installed" "$tmp/out" && fail "data found in the prefix without its shaders/" \
        || echo "ok   without the prefix's shaders/ the program does not use the prefix"
else
    echo "ok   without the prefix's shaders/ GL fails"
fi
if [ "$fails" -ne 0 ]; then echo "$fails install check(s) failed"; exit 1; fi
echo "all install checks passed"
