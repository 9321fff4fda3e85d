#!/usr/bin/env python3
"""ctest label `piglit`: a fixed sample of piglit's shader tests on both engines.

The sample is every Nth file of the sorted selection (`pipelens shader-test
--list-selected ROOT --every N`), so it is the same on every machine with the
same piglit package. Asserted:
  - GL (llvmpipe): pass, or skip for a requirement the context does not meet,
    or skip for a uniform-block member (found only once the program is linked;
    the runner does not cover blocks, and says "(not covered)").
    That is piglit's expectation for llvmpipe: Mesa's CI list of llvmpipe
    failures (src/gallium/drivers/llvmpipe/ci/llvmpipe-fails.txt) names no
    .shader_test under spec/glsl-1.10 … glsl-4.50, so a fail here is this
    runner's fault until shown otherwise; the files in EXCEPTIONS (one per
    line, "path-suffix  reason") are the ones shown otherwise.
  - the model (the GLSL interpreter, core/shader, through drawWithShaders): the
    same verdict as GL on at least 95% of the sample (issue 11's target); the
    tests where they differ are listed.
Exit 77 (ctest: skipped) when piglit's files are absent.
usage: piglit_sample_test.py PIPELENS PIGLIT_ROOT EXCEPTIONS EVERY OUT_DIR
"""
import csv, os, subprocess, sys



def main():
    pipelens, root, exceptions_path, every, out = sys.argv[1:6]
    if not root or not os.path.isdir(os.path.join(root, "tests", "spec")):
        print(f"piglit's .shader_test files are not at '{root}': run ./dev.sh piglit-fetch "
              "(or configure with -DPIPELENS_PIGLIT_ROOT=<folder holding tests/spec>)")
        return 77
    os.makedirs(out, exist_ok=True)
    listing = subprocess.run([pipelens, "shader-test", "--list-selected", root, "--every", every],
                             check=True, capture_output=True, text=True)
    files = listing.stdout.split()
    list_path = os.path.join(out, "piglit-sample.txt")
    with open(list_path, "w") as f:
        f.write("\n".join(files) + "\n")
    csv_path = os.path.join(out, "piglit-sample.csv")
    run = subprocess.run([pipelens, "shader-test", "--files-from", list_path, "--csv", csv_path],
                         capture_output=True, text=True)
    print(run.stdout.splitlines()[-1] if run.stdout else run.stderr)
    exceptions = {}
    with open(exceptions_path) as f:
        for line in f:
            line = line.strip()
            if line and not line.startswith("#"):
                suffix, _, reason = line.partition(" ")
                exceptions[suffix] = reason.strip()
    rows = list(csv.DictReader(open(csv_path)))
    if len(rows) != len(files) or len(rows) < 100:
        print(f"expected a row per sampled file ({len(files)}, at least 100), got {len(rows)}")
        return 1
    bad = []
    for r in rows:
        gl_ok = r["gl"] == "pass" or (r["gl"] == "skip" and ("needs " in r["reason"] or "(not covered)" in r["reason"]))
        if not gl_ok and not any(r["file"].endswith(s) for s in exceptions):
            bad.append(f"  gl={r['gl']}  {r['file']}  {r['reason']}")
    if bad:
        print(f"{len(bad)} of {len(rows)} sampled tests are not pass (or a requirement skip) on llvmpipe:")
        print("\n".join(bad[:50]))
        return 1
    agree = sum(1 for r in rows if r["model"] == r["gl"])
    for r in rows:
        if r["model"] != r["gl"]:
            print(f"  model={r['model']} gl={r['gl']}  {r['file']}  {r['reason'][:200]}")
    share = agree / len(rows)
    print(f"model agrees with gl on {agree} of {len(rows)} ({100 * share:.1f}%)")
    return 0 if share >= 0.95 else 1


if __name__ == "__main__":
    sys.exit(main())
