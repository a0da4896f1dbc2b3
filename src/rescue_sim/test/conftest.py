"""Core tests need only numpy/scipy: put the package source on sys.path when not installed."""
import os
import signal
import sys

# A suite started as a background job of a script inherits SIGINT ignored, and so would every
# run it starts: the tests that stop a run with SIGINT (Ctrl-C) need the default back.
if signal.getsignal(signal.SIGINT) is signal.SIG_IGN:
    signal.signal(signal.SIGINT, signal.default_int_handler)

HERE = os.path.dirname(os.path.abspath(__file__))
PKG = os.path.dirname(HERE)
if PKG not in sys.path:
    sys.path.insert(0, PKG)
