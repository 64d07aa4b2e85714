#!/usr/bin/env python3
"""Sort the findings of `make fuzz-h5` into "inside libhdf5" and "in snapdisk".

    python3 tests/fuzz/triage.py [--bin build/fuzz/fuzz_h5] [-v] ARTIFACT_OR_DIR...

Every crash-*, leak-*, timeout-* and oom-* file (or every file of a directory given) is replayed
through the fuzz target with symbolised reports and full malloc stacks (the run itself has neither,
for speed), and its AddressSanitizer / LeakSanitizer report is read:

- a crash is "inside libhdf5" when every frame above the first frame of our code (src/, tests/) is
  the sanitizer runtime, libc or libhdf5, and at least one is libhdf5: our call into H5* is where
  it dies. A crash with our code on top (or only libc and the runtime above it) is "in snapdisk".
- a leak is "in snapdisk" when the block was allocated by our code, or by one of the HDF5 calls
  that hand the caller memory to free (H5Aread or H5Dread of variable-length data, H5Tget_member_name,
  ...); a block that libhdf5 allocated for itself and lost is "inside libhdf5".
- a timeout or an out-of-memory input is replayed with a time limit; if it finishes it is "not
  reproduced" (a nice'd run on a busy machine can be starved past the fuzzer's timeout).
- an input that no longer fails is "not reproduced".

Findings are grouped by their class, kind and top library frames (the frames above our code, or the
allocation stack of a leak, up to six), so one library bug reached through many inputs is one row.
The exit status is 1 if any finding is "in snapdisk", else 0.
"""
import argparse
import os
import re
import subprocess
import sys
from collections import OrderedDict

# HDF5 calls that return memory the caller owns (a leak below them is ours)
CALLER_OWNED = {"H5Aread", "H5Dread", "H5Tget_member_name", "H5Tget_tag", "H5Pget_class_name",
                "H5Dvlen_reclaim", "H5Treclaim", "H5Eget_major", "H5Eget_minor"}
RUNTIME = re.compile(r"^(__asan|__lsan|__ubsan|__sanitizer|__interceptor|___interceptor|asan_|lsan_|"
                     r"malloc|calloc|realloc|free|memcpy|memmove|memset|strlen|strdup|__libc_|_start)")
FRAME = re.compile(r"^\s*#(\d+) 0x[0-9a-f]+ in (\S+)(?: (\S+))?|^\s*#(\d+) 0x[0-9a-f]+ +\((\S+)\)")


def parse_frames(lines):
    """Frames of one stack: dicts with func, where (file:line or module+offset), kind."""
    out = []
    for ln in lines:
        m = FRAME.match(ln)
        if not m:
            if out:
                break
            continue
        if m.group(1) is not None:
            func, where = m.group(2), m.group(3) or ""
        else:
            func, where = "", m.group(5)
        out.append({"func": func, "where": where.strip("()"), "kind": frame_kind(func, where)})
    return out


def frame_kind(func, where):
    w = where or ""
    if "libhdf5" in w:
        return "hdf5"
    if re.search(r"/(src|tests)/[^ ]+\.c:\d+", w) and not RUNTIME.match(func):
        return "ours"
    if re.search(r"libc\.so|libm\.so|ld-linux|csu/|sysdeps/|string/|libio/|stdlib/|malloc/", w):
        return "libc"
    if RUNTIME.match(func) or "fuzzer::" in func or "compiler-rt" in w or "sanitizer_common" in w:
        return "runtime"
    if w.startswith("/") and ".c:" not in w:
        return "runtime"  # the fuzz binary itself, unsymbolised: sanitizer or libFuzzer code
    return "other"


def label(f):
    if f["func"] and f["kind"] != "ours":
        return f["func"]
    if f["kind"] == "ours":
        return "%s (%s)" % (f["func"], re.sub(r"^.*/((src|tests)/)", r"\1", f["where"]).rsplit(":", 1)[0])
    return os.path.basename(f["where"])  # an unnamed libhdf5 function: module+offset


def classify_crash(frames):
    above = []
    for f in frames:
        if f["kind"] == "ours":
            if any(a["kind"] == "hdf5" for a in above):
                return "inside libhdf5", above, f
            return "in snapdisk", above, f
        above.append(f)
    if any(a["kind"] == "hdf5" for a in above):
        return "inside libhdf5", above, None
    return "in snapdisk", above, None


def classify_leak(frames):
    lib = []
    for i, f in enumerate(frames):
        if f["kind"] in ("runtime", "libc"):
            continue
        if f["kind"] == "ours":
            if not lib:
                return "in snapdisk", [f], f
            entry = lib[-1]["func"]
            cls = "in snapdisk" if entry in CALLER_OWNED else "inside libhdf5"
            return cls, lib, f
        lib.append(f)
    return ("inside libhdf5" if lib else "in snapdisk"), lib, None


def replay(binary, path, limit, full_malloc_stacks=False):
    env = dict(os.environ)
    # full malloc stacks (the slow unwinder at every malloc, through libhdf5, which has no frame
    # pointers) only for leaks: a crash's own stack is whole without them
    env["ASAN_OPTIONS"] = "symbolize=1:detect_leaks=1" + (":fast_unwind_on_malloc=0" if full_malloc_stacks else "")
    supp = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "lsan.supp")
    env["LSAN_OPTIONS"] = "suppressions=%s:print_suppressions=0" % os.path.abspath(supp)
    env.setdefault("UBSAN_OPTIONS", "print_stacktrace=1")
    try:
        p = subprocess.run([binary, "-timeout=%d" % limit, "-rss_limit_mb=2048", path], env=env,
                           stdout=subprocess.PIPE, stderr=subprocess.STDOUT, timeout=limit + 30)
        return p.returncode, p.stdout.decode("utf-8", "replace").splitlines()
    except subprocess.TimeoutExpired:
        return None, []


def triage(binary, path, limit):
    """[(class, kind, key frames, our entry)] for one artifact."""
    base = os.path.basename(path)
    rc, lines = replay(binary, path, limit)
    if rc is not None and any(re.match(r"^(Direct|Indirect) leak of", ln) for ln in lines):
        rc, lines = replay(binary, path, limit, True)
    if rc is None:
        return [("hang", "timeout", ["(no report: killed after %d s)" % (limit + 30)], None)]
    text = "\n".join(lines)
    if "ERROR: libFuzzer: timeout" in text:
        return [("hang", "timeout", ["(reproduced: longer than %d s)" % limit], None)]
    if "out-of-memory" in text or "ERROR: libFuzzer: out-of-memory" in text:
        return [("out of memory", "oom", ["(reproduced)"], None)]
    found = []
    for i, ln in enumerate(lines):
        m = re.search(r"ERROR: AddressSanitizer: (\S+)|runtime error: (.*)", ln)
        if m:
            kind = m.group(1) or ("UBSan: " + m.group(2)[:60])
            frames = parse_frames(lines[i + 1:])
            cls, above, ours = classify_crash(frames)
            found.append((cls, kind, [label(f) for f in above if f["kind"] == "hdf5"][:6] or [label(f) for f in above][:6],
                          label(ours) if ours else None))
            break
    for i, ln in enumerate(lines):
        if re.match(r"^(Direct|Indirect) leak of", ln):
            frames = parse_frames(lines[i + 1:])
            cls, lib, ours = classify_leak(frames)
            found.append((cls, "leak", [label(f) for f in lib][:6], label(ours) if ours else None))
    if not found:
        if base.startswith(("timeout-", "oom-")):
            return [("not reproduced", base.split("-")[0], ["(finished within %d s)" % limit], None)]
        return [("not reproduced", base.split("-")[0] if "-" in base else "?", ["(exit %d, no report)" % rc], None)]
    return found


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--bin", default="build/fuzz/fuzz_h5")
    ap.add_argument("--timeout", type=int, default=30)
    ap.add_argument("-v", action="store_true", help="one line per artifact as well")
    ap.add_argument("paths", nargs="+")
    a = ap.parse_args()
    files = []
    for p in a.paths:
        if os.path.isdir(p):
            files += sorted(os.path.join(p, f) for f in os.listdir(p) if not f.startswith("."))
        else:
            files.append(p)
    groups = OrderedDict()
    for f in files:
        for cls, kind, key, ours in triage(a.bin, f, a.timeout):
            if a.v:
                print("%s\t%s\t%s\t%s\t%s" % (os.path.basename(f), cls, kind, " < ".join(key), ours or "-"))
            g = groups.setdefault((cls, kind, tuple(key)), {"n": 0, "files": [], "entries": OrderedDict()})
            g["n"] += 1
            if f not in g["files"]:
                g["files"].append(f)
            if ours:
                g["entries"][ours] = 1
    print("class\tkind\tcount\ttop library frames (innermost first)\tour call site\texample")
    for (cls, kind, key), g in sorted(groups.items(), key=lambda kv: (kv[0][0], -kv[1]["n"])):
        print("%s\t%s\t%d\t%s\t%s\t%s" % (cls, kind, g["n"], " < ".join(key), ", ".join(g["entries"]) or "-",
                                          os.path.basename(g["files"][0])))
    ours = sum(g["n"] for (cls, _, _), g in groups.items() if cls == "in snapdisk")
    print("triage: %d artifacts, %d findings in %d groups; %d in snapdisk" % (len(files), sum(g["n"] for g in groups.values()),
                                                                           len(groups), ours))
    return 1 if ours else 0


if __name__ == "__main__":
    sys.exit(main())
