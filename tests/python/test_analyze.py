"""fba.analyze against `fba analyze IN.csv -o OUT.fap`: the same track for the same options;
neutral choices, warnings and errors."""
import pytest

import fba
from conftest import run_cli


@pytest.fixture(scope="module")
def points_csv(tmp_path_factory):
    """Feature points of a synthesised surprise with blinks, as `fba render --points-out` writes them."""
    folder = tmp_path_factory.mktemp("points")
    fap = folder / "surprise.fap"
    run_cli("synth", "--emotion", "surprise", "--duration", "1.2", "--blinks", "--seed", "4", "-o", fap)
    points = folder / "points.csv"
    run_cli("render", fap, "-o", folder / "v.y4m", "--size", "96x96", "--points-out", points)
    return points


@pytest.mark.parametrize("flags,options", [
    (["--neutral", "0"], {"neutral": 0}),
    (["--neutral", "0-2"], {"neutral": (0, 2)}),
    (["--neutral", "0", "--method", "table2"], {"neutral": 0, "method": "table2"}),
    (["--neutral", "3", "--no-clamp", "--symmetry", "0"], {"neutral": 3, "clamp": False, "symmetry": 0}),
    (["--neutral", "0", "--2d", "--smooth", "0.1"], {"neutral": 0, "two_d": True, "smooth": 0.1}),
])
def test_analyze_gives_the_cli_track(points_csv, tmp_path, flags, options):
    cli = tmp_path / "cli.fap"
    run_cli("analyze", points_csv, "-o", cli, *flags)
    mine = tmp_path / "mine.fap"
    fba.write_fap(fba.analyze(points_csv, **options), mine)
    assert mine.read_bytes() == cli.read_bytes()


def test_analyze_warns_where_the_cli_warns(points_csv, tmp_path):
    # The points CSV carries no neutral evidence: the first frame is taken, with a warning.
    with pytest.warns(fba.FbaWarning, match="no evidence of a neutral face"):
        track = fba.analyze(points_csv)
    cli = tmp_path / "cli.fap"
    run_cli("analyze", points_csv, "-o", cli)
    mine = tmp_path / "mine.fap"
    fba.write_fap(track, mine)
    assert mine.read_bytes() == cli.read_bytes()


def test_analyze_refuses_bad_input(points_csv, tmp_path):
    with pytest.raises(ValueError, match="the last frame is before the first"):
        fba.analyze(points_csv, neutral=(5, 2))
    with pytest.raises(ValueError, match="no frame numbered 500"):
        fba.analyze(points_csv, neutral=500)
    with pytest.raises(ValueError, match="neutral"):
        fba.analyze(points_csv, neutral="mine")
    with pytest.raises(ValueError, match="method"):
        fba.analyze(points_csv, method="magic")
    with pytest.raises(OSError):
        fba.analyze(tmp_path / "absent.csv")
    bad = tmp_path / "bad.csv"
    bad.write_text("frame,point,x,y\n0,3.5,1,2\n0,3.6,x,2\n")
    with pytest.raises(ValueError, match="bad.csv:3"):
        fba.analyze(bad)


def test_recognize_of_an_analysed_track_gives_the_cli_report(points_csv, tmp_path):
    import csv
    report = tmp_path / "report.csv"
    run_cli("recognize", points_csv, "--neutral", "0-2", "--report", report)
    with open(report, newline="") as f:
        rows = list(csv.DictReader(f))
    r = fba.recognize(fba.analyze(points_csv, neutral=(0, 2)), reference_frames=3)
    assert [row["label"] for row in rows] == r["label"]
    for i, row in enumerate(rows):
        if row["neutral"]:
            assert r["neutral"][i] == pytest.approx(float(row["neutral"]), abs=5e-5)
    with pytest.raises(ValueError, match="reference_frames"):
        fba.recognize(fba.analyze(points_csv, neutral=0), reference_frames=-1)
