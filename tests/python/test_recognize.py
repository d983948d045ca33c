"""fba.recognize against `fba recognize --report`: the same labels and numbers per frame; options
and errors."""
import csv
import math

import pytest

import fba
from conftest import run_cli


def report_rows(path, *flags):
    run_cli("recognize", path, "--report", path.with_suffix(".csv"), *flags)
    with open(path.with_suffix(".csv"), newline="") as f:
        return list(csv.DictReader(f))


@pytest.mark.parametrize("flags,options", [
    ([], {}),
    (["--threshold", "0.2", "--no-neutral-hypothesis"], {"threshold": 0.2, "neutral_hypothesis": False}),
    (["--no-wheel-blends", "--lower-lip", "physical"], {"wheel_blends": False, "lower_lip": "physical"}),
])
def test_recognize_gives_the_cli_report(mixed_fap, tmp_path, flags, options):
    path = tmp_path / "mixed.fap"
    path.write_bytes(mixed_fap.read_bytes())
    rows = report_rows(path, *flags)
    r = fba.recognize(fba.read_fap(path), **options)
    assert len(r["label"]) == len(rows) == 200
    assert r["archetypes"] == ("joy", "sadness", "anger", "fear", "disgust", "surprise")
    assert r["beliefs"].shape == (200, 6)
    for i, row in enumerate(rows):
        assert r["label"][i] == row["label"]
        assert (r["top"][i] or "none") == row["top"]
        for k, name in enumerate(r["archetypes"]):
            assert r["beliefs"][i, k] == pytest.approx(float(row["belief_" + name]), abs=5e-5)
        assert (r["profile"][i] or "") == row["profile"]
        assert (r["word"][i] or "") == row["word"]
        assert int(r["measured"][i]) == int(row["faps_measured"])
        if row["activation"]:
            assert r["activation"][i] == pytest.approx(float(row["activation"]), abs=5e-3)
        if row["neutral"]:
            assert r["neutral"][i] == pytest.approx(float(row["neutral"]), abs=5e-5)
        else:
            assert math.isnan(r["neutral"][i])
    assert r["threshold"] == options.get("threshold", 0.5)
    # The segments cover the track, in order.
    segments = r["segments"]
    assert segments[0]["first"] == 0 and segments[-1]["last"] == 199
    for a, b in zip(segments, segments[1:]):
        assert b["first"] == a["last"] + 1


def test_recognize_finds_the_synthesised_emotion():
    r = fba.recognize(fba.synthesize("terror", duration=4))
    assert r["label"][50] == "fear"
    assert r["label"][0] == "none"
    assert 5.3 <= r["activation"][50] <= 7.0
    assert any(s["label"] == "fear" and s["word"] for s in r["segments"])


def test_recognize_refuses_bad_options(tmp_path):
    track = fba.synthesize("joy", duration=1)
    with pytest.raises(ValueError, match="threshold"):
        fba.recognize(track, threshold=1.5)
    with pytest.raises(ValueError, match="lower_lip"):
        fba.recognize(track, lower_lip="upside")
    with pytest.raises(OSError):
        fba.recognize(track, profiles=[tmp_path / "missing.profiles"])
    bad = tmp_path / "bad.profiles"
    bad.write_text("profile joy joy replace\n  raise_l_i_eyebrow 300\n")
    with pytest.raises(ValueError, match="bad.profiles:2"):
        fba.recognize(track, profiles=[bad])
