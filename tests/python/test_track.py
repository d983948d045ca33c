"""fba.Track: the numpy layout, conversions on assignment, and the errors of a bad track."""
import numpy as np
import pytest

import fba


def test_default_track_layout():
    track = fba.Track(np.zeros((5, 68), dtype=np.int32), fps=30)
    assert len(track) == 5 and track.fps == 30 and track.name == "fba"
    assert track.values.dtype == np.int32 and track.values.shape == (5, 68)
    assert track.mask.dtype == np.bool_ and track.mask.shape == (5, 68)
    assert track.viseme.shape == (5, 4) and track.expression.shape == (5, 6)
    # Every low-level FAP is in the mask, FAP 1 and 2 are not; frames are numbered 0..4.
    assert not track.mask[:, :2].any() and track.mask[:, 2:].all()
    assert track.frame_numbers.tolist() == [0, 1, 2, 3, 4]
    assert track.duration == pytest.approx(5 / 30)
    assert "5 frames, 30 fps" in repr(track)


def test_arrays_are_the_tracks_own_and_edit_in_place():
    track = fba.Track(np.zeros((3, 68)))
    track.values[1, 2] = 250  # FAP 3, open_jaw
    assert track.values[1, 2] == 250
    copy = track.copy()
    copy.values[1, 2] = 7
    assert track.values[1, 2] == 250


def test_assignment_converts_floats_by_rounding_and_refuses_beyond_int32():
    track = fba.Track(np.zeros((2, 68)))
    track.values = np.full((2, 68), 2.6)
    assert track.values.dtype == np.int32 and track.values[0, 5] == 3
    with pytest.raises(ValueError, match="values: value .* is outside"):
        track.values = np.full((2, 68), 3e9)
    with pytest.raises(ValueError, match=r"values: expected shape \(frames, 68\), got \(2, 67\)"):
        track.values = np.zeros((2, 67))
    with pytest.raises(ValueError, match="mask: value 2"):
        track.mask = np.full((2, 68), 2)
    with pytest.raises(ValueError, match=r"fps: expected a frame rate in \(0, 1000\]"):
        track.fps = 0


def test_arrays_of_different_lengths_are_refused_when_used(tmp_path):
    track = fba.Track(np.zeros((3, 68)))
    track.mask = np.ones((2, 68), dtype=bool)
    with pytest.raises(ValueError, match="same number of frames"):
        fba.encode(track)
    with pytest.raises(ValueError, match="same number of frames"):
        fba.write_fap(track, tmp_path / "x.fap")
