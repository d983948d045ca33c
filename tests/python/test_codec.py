"""fba.encode / decode / Decoder against the CLI: the same bytes for the same input and options."""
import numpy as np
import pytest

import fba
from conftest import corpus_faps, run_cli

# (CLI flags, the same options for fba.encode)
OPTION_SETS = [
    ([], {}),
    (["--quant", "4"], {"quant": 4}),
    (["--quant", "2", "--intra-period", "25", "--start-codes"], {"quant": 2, "intra_period": 25, "start_codes": True}),
    (["--quant", "1", "--max-error", "16"], {"max_error": 16}),
    (["--quant", "0", "--ranges", "full"], {"quant": 0, "ranges": "full"}),
    (["--mirror-pairs", "--ranges", "defaults"], {"mirror_pairs": True, "ranges": "defaults"}),
]


@pytest.mark.parametrize("flags,options", OPTION_SETS)
def test_encode_gives_the_cli_bytes(mixed_fap, tmp_path, flags, options):
    out = tmp_path / "cli.fba"
    run_cli("encode", mixed_fap, "-o", out, *flags)
    assert fba.encode(fba.read_fap(mixed_fap), **options) == out.read_bytes()


@pytest.mark.parametrize("path", corpus_faps(), ids=lambda p: p.name)
def test_encode_gives_the_cli_bytes_on_corpus_files(tmp_path, path):
    out = tmp_path / "cli.fba"
    run_cli("encode", path, "-o", out, "--quant", "2")
    assert fba.encode(fba.read_fap(path), quant=2) == out.read_bytes()


def test_decode_gives_the_cli_track_byte_for_byte(mixed_fap, tmp_path):
    stream = fba.encode(fba.read_fap(mixed_fap), quant=4, start_codes=True, intra_period=50)
    cli_text = run_cli("decode", "-", "-o", "-", stdin=stream)  # from stdin the track is named "fba"
    mine = tmp_path / "mine.fap"
    fba.write_fap(fba.decode(stream), mine)
    assert mine.read_bytes() == cli_text


def test_round_trip_stays_within_the_quantiser_bound(mixed_fap):
    track = fba.read_fap(mixed_fap)
    lossless = fba.decode(fba.encode(track, quant=0))
    assert np.array_equal(lossless.values[track.mask], track.values[track.mask])
    assert np.array_equal(lossless.mask, track.mask)
    assert lossless.fps == track.fps


def test_streaming_decoder_gives_the_same_frames_in_any_chunks(mixed_fap):
    stream = fba.encode(fba.read_fap(mixed_fap), quant=2)
    whole = fba.decode(stream)
    for size in (1, 5, 64, len(stream)):
        decoder = fba.Decoder()
        parts = [decoder.push(stream[i:i + size]) for i in range(0, len(stream), size)]
        parts.append(decoder.finish())
        assert decoder.done and decoder.fps == whole.fps
        assert np.array_equal(np.concatenate([p.values for p in parts]), whole.values)
        assert np.array_equal(np.concatenate([p.mask for p in parts]), whole.mask)


def test_streaming_decoder_gives_frames_before_the_stream_ends(mixed_fap):
    stream = fba.encode(fba.read_fap(mixed_fap))
    decoder = fba.Decoder()
    first = decoder.push(stream[: len(stream) // 2])
    assert len(first) > 0 and not decoder.done


def test_damage_raises_value_error_naming_the_bit():
    with pytest.raises(ValueError, match=r"^<bytes>: bit 0: bad start code"):
        fba.decode(b"\x00\x00\x01\xbb" + b"\x00" * 8)
    decoder = fba.Decoder()
    with pytest.raises(ValueError, match="bad start code"):
        decoder.push(b"\x00\x00\x01\xbb")


def test_damage_after_good_frames_returns_them_then_raises(mixed_fap):
    stream = bytearray(fba.encode(fba.read_fap(mixed_fap), quant=1))
    cut = len(stream) // 2
    stream[cut:] = b"\xff" * (len(stream) - cut)  # the second half is garbage
    decoder = fba.Decoder()
    good = decoder.push(bytes(stream))
    assert len(good) > 0
    with pytest.raises(ValueError, match="<bytes>: "):
        decoder.finish()


def test_bad_options_raise_value_error(mixed_fap):
    track = fba.read_fap(mixed_fap)
    with pytest.raises(ValueError, match="fap_quant"):
        fba.encode(track, quant=40)
    with pytest.raises(ValueError, match="ranges"):
        fba.encode(track, ranges="wide")
    with pytest.raises(ValueError, match="no frames"):
        fba.encode(fba.Track())
