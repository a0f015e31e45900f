#!/usr/bin/python3
"""Classifies the report of one fuzz finding (a replay of its input, scripts/fuzz.sh) and prints
one tab-separated line: CLASS, KIND, SIGNATURE, WHERE.

CLASS
  reader          the fault is in flexstress code (or in the Eigen, toml11 or standard-library
                  code compiled into it): a bug to fix, the run fails.
  libhdf5         the fault is inside the system HDF5 library (not instrumented, not ours): its
                  first frame is in libhdf5 and the memory involved is not flexstress's (no frame of
                  ours owns the stack slot or allocated the block). Recorded, reported, not failing.
  not-reproduced  the replay ran clean (a timeout under load, say), or reported only a known
                  false positive of the sanitizer runtime (LeakSanitizer's thread-stack query).
KIND       what went wrong (ASan error type, leak, UBSan, timeout, out-of-memory, an exception other
           than InputError / NumericalError, an abort).
SIGNATURE  KIND and the first three frames that are not sanitizer, libFuzzer or libc runtime:
           findings with one signature are one bug.
WHERE      the first such frame as function and file:line (or module).

Usage: triage.py REPORT [SOURCE_ROOT]
"""
import re
import sys

FRAME = re.compile(r"^\s+#(\d+) 0x[0-9a-f]+\s+(.*)$")
LOCATION = re.compile(r"^(.*) (\([^()]*\)|\S+:\d+(?::\d+)?)$")
RUNTIME = re.compile(
    r"^(__interceptor_|__asan|__sanitizer|__lsan|__ubsan|__interceptor|fuzzer::|__libc_|__GI_|__memcpy|__memmove"
    r"|__memset|__strlen|_start$|abort$|raise$|gsignal$|__assert_fail|__pthread_kill|malloc$|calloc$|realloc$|free$"
    r"|posix_memalign|operator new|operator delete|std::__throw|__cxa_|_Unwind|std::terminate|__gnu_cxx::__verbose)")
OWNERSHIP = ("is located in stack of thread", "allocated by thread", "previously allocated by thread")


def parse(line):
    """(function, location) of a stack frame line, or None."""
    m = FRAME.match(line)
    if not m:
        return None
    rest = re.sub(r"\s*\(BuildId: [0-9a-f]+\)\s*$", "", m.group(2))
    if not rest.startswith("in "):
        return "", rest
    rest = rest[3:]
    m = LOCATION.match(rest)
    return (m.group(1), m.group(2)) if m else (rest, "")


def frames(lines, start):
    """The frames of the stack that begins at or after lines[start]: (function, location)."""
    out, i = [], start
    while i < len(lines) and not parse(lines[i]):
        i += 1
    while i < len(lines):
        f = parse(lines[i])
        if not f:
            break
        out.append(f)
        i += 1
    return out


def relevant(stack, root):
    """Frames that are neither runtime nor header-only code inlined into ours."""
    out = []
    for fn, loc in stack:
        if RUNTIME.match(fn) or "libc.so" in loc or "libstdc++" in loc or "/sysdeps/" in loc or "libgcc" in loc:
            continue
        if loc.startswith("(") and "libhdf5" not in loc:
            continue  # the fuzz binary's own runtime (libFuzzer, sanitizers): no source lines
        if loc.startswith("/usr/include/") or loc.startswith("/usr/lib/gcc/") or loc.startswith("/usr/bin/../"):
            continue  # Eigen, toml11, libstdc++ templates: compiled into the caller, judged there
        out.append((fn, loc))
    return out


def owner(frame, root):
    fn, loc = frame
    if "libhdf5" in loc:
        return "libhdf5"
    return "reader" if root in loc or fn.startswith("flexstress::") or fn.startswith("LLVMFuzzerTestOneInput") else "other"


def kind_of(text):
    for pattern, name in ((r"FINDING: (exception of type \S+)", None),
                          (r"ERROR: AddressSanitizer: requested allocation size", "allocation-size-too-big"),
                          (r"ERROR: AddressSanitizer: out of memory", "out-of-memory"),
                          (r"ERROR: AddressSanitizer: ([\w-]+)", None),
                          (r"ERROR: LeakSanitizer: detected memory leaks", "leak"),
                          (r"runtime error: (.*)", "ubsan"), (r"ERROR: libFuzzer: timeout", "timeout"),
                          (r"ERROR: libFuzzer: out-of-memory", "out-of-memory"),
                          (r"Assertion .* failed", "assertion"), (r"ERROR: libFuzzer: deadly signal", "deadly-signal")):
        m = re.search(pattern, text)
        if m:
            return name or m.group(1)
    return None


def main():
    text = open(sys.argv[1], errors="replace").read()
    root = sys.argv[2] if len(sys.argv) > 2 else "/work/main/"
    lines = text.splitlines()
    kind = kind_of(text)
    if kind is None:
        print("not-reproduced\t-\t-\t-")
        return
    # The first stack after the error line (for a timeout: after libFuzzer's alarm line).
    start = 0
    for i, line in enumerate(lines):
        if re.search(r"ERROR: |FINDING: |runtime error: |Assertion .* failed", line):
            start = i
            break
    raw = frames(lines, start)
    stack = relevant(raw, root)
    if kind == "timeout" and not stack:
        # "<empty stack>": scripts/fuzz.sh appended reruns stopped by SIGABRT. A rerun that ran
        # into the memory limit instead shows the allocation that did it (libFuzzer's malloc
        # hook); otherwise the first rerun stack with a frame of ours or of HDF5 says whose it is.
        hooks = [i for i, line in enumerate(lines) if re.search(r"ERROR: libFuzzer: out-of-memory \(malloc\(", line)]
        block_starts = [i for i in range(start + 1, len(lines)) if parse(lines[i]) and not parse(lines[i - 1])]
        for i in hooks + block_starts:
            candidate = relevant(frames(lines, i), root)
            if candidate:
                stack = candidate
                break
    if kind == "leak" and any("pthread_getattr_np" in fn for fn, _ in raw) and \
            not any(owner(f, root) == "reader" for f in stack):
        # LeakSanitizer's own thread-stack query (__sanitizer::GetThreadStackTopAndBottom calls
        # pthread_getattr_np) racing a thread's start with the process exit, under
        # fast_unwind_on_malloc=0: a false positive of the runtime (google/sanitizers#1836), seen
        # once when a replay ran next to two fuzzers; no frame of ours allocated anything.
        print("not-reproduced\tleak\tleak | LeakSanitizer thread-stack false positive\t-")
        return
    if kind == "out-of-memory":
        # libFuzzer lists the largest live allocations, its own buffers first when the rest of
        # the memory sits in ASan's quarantine: the first allocation made by code of ours or of
        # HDF5 says whose it is.
        for i, line in enumerate(lines):
            if re.match(r"^\d+ byte\(s\) \(\d+%\) in \d+ allocation", line):
                candidate = relevant(frames(lines, i + 1), root)
                if candidate:
                    stack = candidate
                    break
    ub = re.search(r"^(\S+:\d+:\d+): runtime error: (.*)$", text, re.M)
    if not stack:
        where = ub.group(1).replace(root, "") if ub else "-"
        print("reader\t%s\t%s\t%s" % (kind, kind + (" | " + where if ub else ""), where))
        return
    cls = owner(stack[0], root)
    if cls == "libhdf5" and kind == "leak" and any(fn == "H5T__conv_vlen" for fn, _ in stack):
        # Variable-length data that H5Dread / H5Aread allocated is the caller's to free
        # (H5Dvlen_reclaim, H5free_memory), also when the read fails after allocating some.
        cls = "reader"
    elif cls == "libhdf5":
        # Memory of ours (a stack slot of our frame, a block we allocated) written by HDF5 is our bug.
        for i, line in enumerate(lines):
            if any(o in line for o in OWNERSHIP):
                own = relevant(frames(lines, i + 1), root)[:1]
                if own and owner(own[0], root) == "reader":
                    cls = "reader"
    elif cls == "other":
        cls = "reader"
    names = [re.sub(r"\(.*", "", fn) or loc for fn, loc in stack[:3]]
    finding = re.search(r"FINDING: (.*)", text)
    if finding:  # an exception: its type and message (the file name taken out) say which bug
        names = [re.sub(r"\S*/in\d+\.\w+", "FILE", finding.group(1))[:160]]
    ours = [f for f in stack if owner(f, root) == "reader"] if cls == "reader" else []
    first = ours[0] if ours else stack[0]  # a reader bug reached through HDF5: where our code called it
    where = "%s %s" % (re.sub(r"\(.*", "", first[0]), first[1].replace(root, ""))
    print("%s\t%s\t%s\t%s" % (cls, kind, kind + " | " + " < ".join(names), where))


if __name__ == "__main__":
    main()
