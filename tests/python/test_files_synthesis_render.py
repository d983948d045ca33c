"""read_fap / write_fap, synthesize and render, against the CLI's files; errors and warnings."""
import struct
import zlib

import numpy as np
import pytest

import fba
from conftest import SOURCE_DIR, run_cli


def test_synthesize_writes_the_cli_bytes(tmp_path):
    cli = tmp_path / "cli.fap"
    run_cli("synth", "--emotion", "terror", "--activation", "5", "--duration", "2", "--fps", "30", "--seed", "9",
            "--blinks", "-o", cli)
    mine = tmp_path / "mine.fap"
    fba.write_fap(fba.synthesize("terror", activation=5, duration=2, fps=30, seed=9, blinks=True), mine)
    assert mine.read_bytes() == cli.read_bytes()


@pytest.mark.parametrize("flags,options", [
    (["--emotion", "surprise", "--lower-lip", "physical"], {"emotion": "surprise", "lower_lip": "physical"}),
    (["--angle", "100", "--activation", "4.5", "--angles", "grid"], {"angle": 100, "activation": 4.5, "angles": "grid"}),
])
def test_synthesize_options_as_the_cli_reads_them(tmp_path, flags, options):
    cli = tmp_path / "cli.fap"
    run_cli("synth", *flags, "--duration", "1.2", "-o", cli)
    mine = tmp_path / "mine.fap"
    fba.write_fap(fba.synthesize(duration=1.2, **options), mine)
    assert mine.read_bytes() == cli.read_bytes()
    # ... and the option changes the track.
    plain = {k: v for k, v in options.items() if k in ("emotion", "angle", "activation")}
    default = tmp_path / "default.fap"
    fba.write_fap(fba.synthesize(duration=1.2, **plain), default)
    assert default.read_bytes() != cli.read_bytes()


def test_synthesize_a_timeline_as_the_cli_does(tmp_path):
    timeline = SOURCE_DIR / "synthesis" / "examples" / "mixed.timeline"
    cli = tmp_path / "cli.fap"
    run_cli("synth", timeline, "--seed", "4", "--fap2", "also", "-o", cli)
    track = fba.synthesize(timeline=timeline.read_text(), seed=4, fap2="also")
    mine = tmp_path / "mine.fap"
    fba.write_fap(track, mine)
    assert mine.read_bytes() == cli.read_bytes()
    assert track.mask[:, 1].all()  # FAP 2 in every frame


def test_synthesize_errors():
    with pytest.raises(ValueError, match="exactly one of"):
        fba.synthesize()
    with pytest.raises(ValueError, match="exactly one of"):
        fba.synthesize("joy", angle=30)
    with pytest.raises(ValueError, match="glee|unknown|emotion"):
        fba.synthesize("gleeful-ish")
    with pytest.raises(ValueError, match="frame rate"):
        fba.synthesize("joy", fps=500)


def test_read_write_read_is_the_identity(tmp_path):
    track = fba.synthesize("surprise", duration=1, seed=2)
    path = tmp_path / "s.fap"
    fba.write_fap(track, path)
    back = fba.read_fap(path)
    for field in ("values", "mask", "viseme", "expression", "frame_numbers"):
        assert np.array_equal(getattr(back, field), getattr(track, field)), field
    assert back.fps == track.fps and back.name == track.name


def test_file_errors_and_warnings(tmp_path):
    with pytest.raises(OSError, match="cannot open"):
        fba.read_fap(tmp_path / "missing.fap")
    bad = tmp_path / "bad.fap"
    bad.write_text("2.1 bad 25 1\n" + " ".join(["0", "0", "1", "1"] + ["0"] * 64) + "\n0 1 2 3\n")
    with pytest.raises(ValueError, match=r"bad.fap:3: expected 2 values after frame number 0 .*, found 3$"):
        fba.read_fap(bad)
    odd = tmp_path / "odd.fap"
    odd.write_text("3.7 odd 25 1\n" + " ".join(["0"] * 2 + ["1"] + ["0"] * 65) + "\n0 5\n")
    with pytest.warns(fba.FbaWarning, match="unknown .fap version '3.7'"):
        track = fba.read_fap(odd)
    assert track.values[0, 2] == 5
    with pytest.raises(OSError, match="cannot create"):
        fba.write_fap(track, tmp_path / "no" / "such" / "folder" / "x.fap")


def read_png(path):
    """RGB8 PNG as fba writes it (non-interlaced; filters None or Sub) -> (h, w, 3) uint8."""
    data = path.read_bytes()
    pos, idat, width, height = 8, b"", 0, 0
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            width, height = struct.unpack(">II", body[:8])
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    raw = np.frombuffer(zlib.decompress(idat), dtype=np.uint8).reshape(height, 1 + 3 * width)
    rows = raw[:, 1:].reshape(height, width, 3).astype(np.int64)
    sub = raw[:, 0] == 1
    rows[sub] = np.cumsum(rows[sub], axis=1) % 256
    assert set(np.unique(raw[:, 0])) <= {0, 1}
    return rows.astype(np.uint8)


def test_render_gives_the_cli_pixels(mixed_fap, tmp_path):
    track = fba.read_fap(mixed_fap)
    track.values, track.mask = track.values[:6], track.mask[:6]
    track.viseme, track.expression, track.frame_numbers = track.viseme[:6], track.expression[:6], track.frame_numbers[:6]
    frames = fba.render(track, size=(40, 30))
    assert frames.shape == (6, 30, 40, 3) and frames.dtype == np.uint8
    run_cli("render", mixed_fap, "-o", str(tmp_path / "png") + "/", "--size", "40x30", "--frames", "6")
    for i in range(6):
        assert np.array_equal(frames[i], read_png(tmp_path / "png" / f"frame_{i:06d}.png")), i


def test_picture_metrics():
    track = fba.synthesize("anger", duration=0.4, seed=1)
    frames = fba.render(track, size=(32, 32))
    assert fba.psnr(frames[0], frames[0]) == float("inf")
    assert fba.ssim(frames[0], frames[0]) == 1.0
    per_frame = fba.psnr(frames, frames[::-1])
    assert per_frame.shape == (len(frames),) and np.isfinite(per_frame[0])
    with pytest.raises(ValueError, match=r"same non-empty size \(32x32 vs 32x16\)"):
        fba.psnr(frames[0], frames[0][:16])


def test_help_reads_well():
    # Each function says what it takes, what it gives, and what the CLI equivalent is.
    expected = {
        "read_fap": ["headerless_fps", "ValueError", "OSError"],
        "write_fap": ["2.1", "atomically", "OSError"],
        "encode": ["the same bytes as", "fba encode", "quant", "intra_period", "max_error", "start_codes"],
        "decode": ["fba decode", "resync", "lr_copy", "ValueError"],
        "synthesize": ["fba synth", "emotion", "activation", "timeline", "seed"],
        "render": ["(frames, height, width, 3)", "size=(width, height)", "model"],
        "psnr": ["dB", "(frames, height, width, 3)"],
        "ssim": ["SSIM", "(frames, height, width, 3)"],
    }
    for name, phrases in expected.items():
        doc = getattr(fba, name).__doc__
        for phrase in phrases:
            assert phrase in doc, (name, phrase)
    assert "dec.push(chunk)" in fba.Decoder.__doc__ and "int32 (frames, 68)" in fba.Track.__doc__
    assert "fba.synthesize" in fba.__doc__
