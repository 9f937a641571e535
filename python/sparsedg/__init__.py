"""SparseDG from Python: sparse localized deformation components of mesh animations.

The core library's pipeline on NumPy arrays (docs/python.md): load_sequence() or Sequence()
make a mesh animation, decompose() turns it into a Result (components, weights, objectives,
settings), whose reconstruct() and fit() give poses; load_result() reads a result file that
`sparsedg decompose` or Result.save() wrote; evaluate() runs the held-out experiment. The
settings are the keywords of the settings table (settings_table()), named as the CLI's options;
check_settings() checks them as decompose() does, without decomposing.
"""
import sys

try:
    import numpy  # noqa: F401  (the compiled part makes and takes NumPy arrays)
except ImportError as error:
    raise ImportError("sparsedg needs NumPy for %s (Debian: python3-numpy; the module is built for the system's "
                      "python3, /usr/bin/python3)" % sys.executable) from error
try:
    from ._sparsedg import (
        Cancelled,
        Result,
        Sequence,
        check_settings,
        decompose,
        evaluate,
        load_result,
        load_sequence,
        settings_table,
    )
except ImportError as error:
    raise ImportError("sparsedg's compiled part (_sparsedg) does not load into Python %d.%d at %s: it is built for the "
                      "system's python3 (/usr/bin/python3, or -DPython3_EXECUTABLE=... at configure time): %s"
                      % (sys.version_info[0], sys.version_info[1], sys.executable, error)) from error

__all__ = [
    "Cancelled",
    "Result",
    "Sequence",
    "check_settings",
    "decompose",
    "evaluate",
    "load_result",
    "load_sequence",
    "settings_table",
    "print_progress",
]


def print_progress(stage, step, objective):
    """A progress callable that prints each iteration's objective as the CLI does."""
    if stage == "iteration":
        print("iteration %03d, E=%f" % (step - 1, objective), flush=True)
    return True
