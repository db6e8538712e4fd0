#!/usr/bin/python3
"""Stands in for mesh-skeleton in the batch driver's tests, to give it faults on demand: a mesh
whose file name holds 'hang' never finishes, 'crash' dies by SIGSEGV, 'slow' waits
MESHSKELETON_SLOW_SECONDS (default 5) first. Every run hands over to the real tool,
MESHSKELETON_TOOL, with the same arguments."""
import os
import signal
import sys
import time

name = os.path.basename(sys.argv[1]) if len(sys.argv) > 1 else ""
if "hang" in name:
    time.sleep(3600)
if "crash" in name:
    # The default action, whatever handler a preloaded runtime installed (scripts/sanitize.sh's
    # AddressSanitizer would report the signal and exit 1 instead).
    signal.signal(signal.SIGSEGV, signal.SIG_DFL)
    os.kill(os.getpid(), signal.SIGSEGV)
if "slow" in name:
    time.sleep(float(os.environ.get("MESHSKELETON_SLOW_SECONDS", "5")))
tool = os.environ["MESHSKELETON_TOOL"]
os.execv(tool, [tool] + sys.argv[1:])
