"""Finds the Python module `sparsedg` for the add-on: inside the add-on's folder (the zip the
build makes bundles it there), next to that folder, or on Blender's sys.path (Debian's Blender
runs the system python3, so the module that `cmake --install` or the .deb puts into
/usr/lib/python3/dist-packages is found)."""
import importlib
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))


def candidate_folders():
    """Folders that may hold a sparsedg/ package, in the order they are tried."""
    return [HERE, os.path.dirname(HERE)]


def import_sparsedg():
    """The module, or ImportError saying where it was looked for."""
    for folder in candidate_folders():
        if os.path.isfile(os.path.join(folder, "sparsedg", "__init__.py")) and folder not in sys.path:
            sys.path.insert(0, folder)
            break
    try:
        return importlib.import_module("sparsedg")
    except ImportError as error:
        raise ImportError(
            "the SparseDG add-on needs the Python module 'sparsedg' (built with SparseDG for Python %d.%d): "
            "not in %s nor on sys.path (%s)" % (sys.version_info[0], sys.version_info[1], " or ".join(candidate_folders()), error)
        ) from error
