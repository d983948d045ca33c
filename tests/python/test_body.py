"""fba.BodyTrack, read_bap / write_bap, encode_body / decode_body and face + body encode, against the CLI."""
import warnings

import numpy as np
import pytest

import fba
from conftest import SHARED_DIR, SOURCE_DIR, run_cli

VECTORS = SOURCE_DIR / "conformance" / "vectors"
BODY_VECTORS = ["body_quant_4.fba", "body_extension_baps.fba", "body_mixed_masks.fba", "body_standard_table.fba"]


def vector_bqp_table(name):
    return "standard" if "standard_table" in name else "reference"


def cli_body_text(stream, tmp_path, *flags):
    """The .bap text `fba decode - -o OUT.bap` writes for a stream (from stdin the track is named fba)."""
    out = tmp_path / "cli-decoded.bap"
    run_cli("decode", "-", "-o", out, *flags, stdin=stream)
    return out.read_bytes()


@pytest.mark.parametrize("name", BODY_VECTORS)
def test_decode_body_gives_the_cli_track_byte_for_byte(tmp_path, name):
    stream = (VECTORS / name).read_bytes()
    table = vector_bqp_table(name)
    body = fba.decode_body(stream, bqp_table=table)
    assert isinstance(body, fba.BodyTrack) and len(body) > 0
    mine = tmp_path / "mine.bap"
    fba.write_bap(body, mine)
    assert mine.read_bytes() == cli_body_text(stream, tmp_path, "--bqp-table", table)


@pytest.mark.parametrize(
    "flags,options",
    [
        ([], {}),
        (["--bap-quant", "4", "--intra-period", "10", "--start-codes"], {"quant": 4, "intra_period": 10, "start_codes": True}),
        (["--bap-quant", "0", "--ranges", "full"], {"quant": 0, "ranges": "full"}),
        (["--bap-quant", "2", "--bqp-table", "standard", "--no-skip-static"],
         {"quant": 2, "bqp_table": "standard", "skip_static": False}),
    ],
)
def test_encode_body_gives_the_cli_bytes(tmp_path, flags, options):
    bap = tmp_path / "in.bap"
    fba.write_bap(fba.decode_body((VECTORS / "body_quant_0.fba").read_bytes()), bap)
    out = tmp_path / "cli.fba"
    run_cli("encode", bap, "-o", out, *flags)
    assert fba.encode_body(fba.read_bap(bap), **options) == out.read_bytes()


def test_encode_body_at_quant_0_round_trips_exactly(tmp_path):
    track = fba.decode_body((VECTORS / "body_quant_0.fba").read_bytes())
    back = fba.decode_body(fba.encode_body(track, quant=0))
    assert np.array_equal(back.mask, track.mask)
    assert np.array_equal(back.values, track.values)  # bap_quant 0: unquantised


def test_face_and_body_in_one_stream_match_the_cli(mixed_fap, tmp_path):
    bap = tmp_path / "body.bap"
    fba.write_bap(fba.decode_body((VECTORS / "body_quant_0.fba").read_bytes()), bap)
    out = tmp_path / "cli.fba"
    with pytest.warns(fba.FbaWarning):  # the shorter track is held: the CLI warns the same
        mine = fba.encode(fba.read_fap(mixed_fap), quant=2, body=fba.read_bap(bap), bap_quant=3)
    run_cli("encode", mixed_fap, "--bap", bap, "--quant", "2", "--bap-quant", "3", "-o", out)
    assert mine == out.read_bytes()
    assert len(fba.decode(mine)) == len(fba.decode_body(mine)) == 200


def test_body_track_defaults_and_conversions():
    track = fba.BodyTrack(values=np.zeros((3, 296)), fps=30)
    assert len(track) == 3 and track.duration == pytest.approx(0.1)
    assert track.mask[:, :186].all() and not track.mask[:, 186:].any()
    assert list(track.frame_numbers) == [0, 1, 2] and track.angle_unit == "rad1e5"
    track.values = np.full((3, 296), 2.6)
    assert track.values[0, 0] == 3  # rounded
    track.angle_unit = "halfturn"
    assert "halfturn" in repr(track)
    copy = track.copy()
    copy.values[0, 0] = 7
    assert track.values[0, 0] == 3
    # Values outside the mask are not kept.
    track.mask = np.zeros((3, 296), dtype=bool)
    assert not track.copy().values.any()


def test_bad_arguments_raise_value_error(tmp_path):
    with pytest.raises(ValueError, match="values: expected shape"):
        fba.BodyTrack(values=np.zeros((2, 68)))
    with pytest.raises(ValueError, match="angle_unit"):
        fba.BodyTrack(angle_unit="degrees")
    with pytest.raises(ValueError, match="bqp_table"):
        fba.decode_body(b"", bqp_table="mine")
    track = fba.BodyTrack(values=np.zeros((2, 296)))
    with pytest.raises(ValueError, match="dialect"):
        fba.write_bap(track, tmp_path / "x.bap", dialect="maya")
    with pytest.raises(ValueError):
        fba.encode_body(track, ranges="defaults")  # a decoder has no default BAP ranges
    with pytest.raises(ValueError, match="no frames"):
        fba.encode_body(fba.BodyTrack())
    with pytest.raises(ValueError, match="bit"):
        fba.decode_body((VECTORS / "fail_body_truncated.fba").read_bytes())
    bad = tmp_path / "bad.bap"
    bad.write_text("3.1 x 25 1\n1 1\n")
    with pytest.raises(ValueError, match="bad.bap:2"):
        fba.read_bap(bad)
    with pytest.raises(OSError):
        fba.read_bap(tmp_path / "missing.bap")
    assert not (tmp_path / "x.bap").exists()


def corpus_baps():
    """Every corpus .bap as a test parameter (none without ../shared: the test is then skipped)."""
    folder = SHARED_DIR / "corpus" / "bap"
    paths = sorted(folder.glob("*/*.bap")) if folder.is_dir() else []
    return [pytest.param(p, id=f"{p.parent.name}/{p.name}") for p in paths]


@pytest.mark.parametrize("path", corpus_baps())
def test_corpus_files_read_write_and_code_as_the_cli_does(tmp_path, path):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # the files' quirks, reported by both alike
        track = fba.read_bap(path)
        # Canonical .bap: read -> write -> read is the identity.
        canonical = tmp_path / "canonical.bap"
        fba.write_bap(track, canonical)
        back = fba.read_bap(canonical)
        assert np.array_equal(back.values, track.values) and np.array_equal(back.mask, track.mask)
        assert back.angle_unit == track.angle_unit and back.fps == track.fps
        # The stream and each dialect written from it: the CLI's bytes.
        stream = fba.encode_body(track)
        cli_stream = tmp_path / "cli.fba"
        run_cli("encode", path, "-o", cli_stream)
        assert stream == cli_stream.read_bytes()
        unit = track.angle_unit
        for dialect in ["canonical", "vreng", "greta"]:
            mine = tmp_path / f"mine-{dialect}.bap"
            fba.write_bap(fba.decode_body(stream, angle_unit=unit), mine, dialect=dialect, drop_unwritable=True)
            cli = cli_body_text(stream, tmp_path, "--bap-dialect", dialect, "--bap-angle-unit", unit)
            assert mine.read_bytes() == cli, dialect
