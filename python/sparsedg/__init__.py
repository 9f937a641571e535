"""SparseDG from Python: sparse localized deformation components of mesh animations.

The core library's pipeline on NumPy arrays (docs/python.md): load_sequence() or Sequence()
make a mesh animation, decompose() turns it into a Result (components, weights, objectives,
settings), whose reconstruct() and fit() give poses; load_result() reads a result file that
`sparsedg decompose` or Result.save() wrote; evaluate() runs the held-out experiment. The
settings are the keywords of the settings table (settings_table()), named as the CLI's options.
"""
from ._sparsedg import (
    Cancelled,
    Result,
    Sequence,
    decompose,
    evaluate,
    load_result,
    load_sequence,
    settings_table,
)

__all__ = [
    "Cancelled",
    "Result",
    "Sequence",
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
