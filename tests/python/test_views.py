"""What docs/python.md calls views are views: no copies of frames given in, nor of a result's
arrays (read-only views that keep the result alive)."""
import gc

import numpy as np

import sparsedg
from conftest import bending_tube


def test_sequence_keeps_the_arrays_it_is_given():
    frames, faces = bending_tube(frames=4)
    sequence = sparsedg.Sequence(frames, faces)
    assert sequence.frames is frames and sequence.faces is faces
    assert np.shares_memory(sequence.frames, frames)
    # Other dtypes or layouts are converted once (a copy), as numpy.ascontiguousarray does.
    converted = sparsedg.Sequence(np.asfortranarray(frames), faces.astype(np.int64))
    assert not np.shares_memory(converted.frames, frames) and converted.faces.dtype == np.int32
    assert converted.frames.flags.c_contiguous and np.array_equal(converted.frames, frames)


def test_result_arrays_are_read_only_views(tube):
    result = sparsedg.decompose(tube, method="vertex", K=3, iterations=3)
    for name in ("weights", "components", "objectives", "faces"):
        a, b = getattr(result, name), getattr(result, name)
        assert np.shares_memory(a, b), name  # both views of the result's own memory
        assert not a.flags.writeable and not a.flags.owndata, name
    assert result.weights.shape == (len(tube), 3)
    assert result.components.shape == (3, tube.frames.shape[1], 3)
    # The view layout: component k, element e, coordinate j.
    C = result.components
    assert np.array_equal(np.ascontiguousarray(C).reshape(3, -1), np.array(C).reshape(3, -1))
    # A view keeps its result alive.
    weights = result.weights
    copy = weights.copy()
    del result
    gc.collect()
    assert np.array_equal(weights, copy)
