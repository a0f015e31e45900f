#!/usr/bin/python3
"""tests/fuzz/triage.py on fixed reports: LeakSanitizer's thread-stack false positive (a leak that
only glibc's pthread_getattr_np allocated, for the sanitizer runtime, google/sanitizers#1836) is
not a finding; the same stack with a frame of ours is one, and stays a reader bug. A timeout whose
stack libFuzzer could not print ("<empty stack>") counts as ours; with the SIGABRT stack that
scripts/fuzz.sh then appends (a hang inside libhdf5's H5HL_protect, modes_h5 campaign of
2026-12-24) it is libhdf5's. When those reruns run into the memory limit instead (stress_h5 campaign of
2026-12-25: libFuzzer's malloc hook stops a 4 GiB malloc in H5C_protect, under H5Dopen2), the
allocation's stack decides: libhdf5's too, where the first stack after the timeout (libFuzzer's
own buffers in the live-heap list) had left it counted as ours.

    triage_test.py SOURCE_ROOT
"""
import os
import subprocess
import sys

root = sys.argv[1] if len(sys.argv) > 1 else "/work/main/"
here = os.path.join(os.path.dirname(os.path.abspath(__file__)), "triage_cases")
expected = {
    "lsan_thread_stack_false_positive.txt": "not-reproduced",
    "leak_in_our_code.txt": "reader",
    "timeout_empty_stack.txt": "reader",
    "timeout_with_abort_stack.txt": "libhdf5",
    "timeout_rerun_out_of_memory.txt": "libhdf5",
}
fail = 0
for name, cls in expected.items():
    # The reports name /work/main/ as the source root; the classifier is told the same.
    out = subprocess.run(["/usr/bin/python3", os.path.join(os.path.dirname(here), "triage.py"),
                          os.path.join(here, name), "/work/main/"], capture_output=True, text=True, check=True).stdout
    got = out.split("\t")[0]
    print("%s: %s (expected %s)" % (name, out.strip(), cls))
    if got != cls:
        fail = 1
sys.exit(fail)
