"""Bad input to the Python tools' command lines (tissue, plot, wrinkle, voids): one line on
stderr, ``plantcell.<tool>: <argument>: <what is wrong>[, got <value>]``, exit status 2, never
a traceback; a few good inputs still exit 0. Each case runs the tool as a subprocess with the
current environment. The files the cases read are written once per module (tmp dir ``{d}``).
The table of the cases by tool and class is in tests/README.md."""

import math
import pathlib

import numpy as np
import pytest

from plantcell import cli, dump, tissue
from plantcell import testing as pt

RUN_HEADER = ("state,X_nominal,time,P_T,P_mean,moisture,A,A_sd,D,D_sd,P,P_sd,R,R_sd,EL,EL_sd,C,"
              "C_sd,area_change_last10pct,leaks,intrusions,density_deviation,density_rms")
CELLS_HEADER = "state,X_nominal,cell,internal,radial,cx,cy,A,D,P,R,EL,C,fluid_mass,X,P_mean"


def write_dump(path, t, steps=(0, 400), columns=("id", "mol", "type", "x", "y", "z")):
    """A LAMMPS custom text dump of the built tissue ``t``, one frame per step."""
    data = {"id": np.arange(1, len(t.positions) + 1), "mol": t.molecules, "type": t.types,
            "x": t.positions[:, 0], "y": t.positions[:, 1], "z": np.zeros(len(t.positions))}
    lines = []
    for step in steps:
        lines += ["ITEM: TIMESTEP", str(step), "ITEM: NUMBER OF ATOMS", str(len(t.positions)),
                  "ITEM: BOX BOUNDS ff ff pp", "-1e-3 1e-3", "-1e-3 1e-3", "-1e-6 1e-6",
                  "ITEM: ATOMS " + " ".join(columns)]
        lines += [" ".join(f"{data[c][i]:g}" for c in columns) for i in range(len(t.positions))]
    path.write_text("\n".join(lines) + "\n")
    return lines


def cells_rows(t, states=((1, 1.0, 200e3), (2, 0.8, 160e3)), internal=(1,)):
    """.cells rows for the tissue ``t``: the cells ``internal`` internal (the others outer), the
    perimeter 2 % above the builder's."""
    p0 = 6 * tissue.hexagon_side(150e-6)
    rows = []
    for state, x, pm in states:
        for c, (cx, cy) in enumerate(t.centres, start=1):
            s = 1.0 - 0.1 * (state - 1)
            rows.append(f"{state},{x},{c},{int(c in internal)},{0 if c == 1 else 1},{cx},{cy},"
                        f"{1.7e-8 * s},{1.5e-4 * s},{1.02 * p0 * s},1,1,1,2e-9,{x},{pm}")
    return rows


@pytest.fixture(scope="module")
def d(tmp_path_factory):
    """The input files of the cases, in one directory."""
    base = tmp_path_factory.mktemp("tools_cli")
    t = tissue.build(rings=1, n_wall=12)
    lines = write_dump(base / "good.dump", t)
    n = len(t.positions)
    (base / "empty.dump").write_text("")
    (base / "text.dump").write_text("hello\nthis is not a dump\n")
    (base / "binary.dump").write_bytes(bytes(range(256)) * 8)
    (base / "cut.dump").write_text("\n".join(lines[:9 + 12]) + "\n")          # 12 of n atoms
    (base / "cuthead.dump").write_text("\n".join(lines[:5]) + "\n")
    write_dump(base / "nomol.dump", t, columns=("id", "type", "x", "y", "z"))
    bad = list(lines)
    bad[9 + 3] = "4 1 1 abc 2e-5 0"
    (base / "nan.dump").write_text("\n".join(bad) + "\n")
    bad = list(lines)
    bad[9 + 5] = "6 1 1"
    (base / "short.dump").write_text("\n".join(bad) + "\n")
    # the second frame starts before the first one's atoms are all there
    (base / "spliced.dump").write_text("\n".join(lines[:9 + 20] + lines[9 + n:]) + "\n")

    run = [RUN_HEADER, "1,1,7.5e-05,200000,200000,1,1,0,1,0,1,0,1,0,1,0,1,0,0,0,0,0,0",
           "2,0.8,1.5e-4,160000,160000,0.9,0.9,0.01,0.95,0.01,0.96,0.01,1,0,1,0,1,0,0,0,0,0,0"]
    (base / "run.csv").write_text("\n".join(run) + "\n")
    (base / "run.csv.cells").write_text("\n".join([CELLS_HEADER] + cells_rows(t)) + "\n")
    (base / "nocells.csv").write_text("\n".join(run) + "\n")
    (base / "wrong.csv").write_text("a,b,c\n1,2,3\n")
    (base / "empty.csv").write_text("")
    (base / "header.csv").write_text(RUN_HEADER + "\n")
    (base / "trunc.csv").write_text("\n".join(run[:2] + [run[2][:30]]) + "\n")
    (base / "nan.csv").write_text("\n".join(run[:2] + [run[2].replace("0.8,", "x0.8,", 1)]) + "\n")
    (base / "badcells.csv").write_text("\n".join(run) + "\n")
    (base / "badcells.csv.cells").write_text("\n".join([CELLS_HEADER] + cells_rows(t)[:3]
                                                      + ["2,0.8,3"]) + "\n")
    (base / "out.csv").write_text("\n".join(run) + "\n")

    # a void at the origin with six neighbours around it
    six = [f"{s},{x},{c},1,1,{1.6e-4 * math.cos(c * math.pi / 3)},{1.6e-4 * math.sin(c * math.pi / 3)},"
           f"{1.5e-8 * x},1,1,1,1,1,1,{x},0" for s, x in ((1, 1.0), (2, 0.8)) for c in range(1, 7)]
    (base / "void.cells").write_text("\n".join([CELLS_HEADER] + six) + "\n")
    (base / "few.cells").write_text("\n".join([CELLS_HEADER] + six[:4]) + "\n")
    (base / "trunc.cells").write_text("\n".join([CELLS_HEADER] + six[:5] + [six[5][:20]]) + "\n")
    (base / "noint.cells").write_text("\n".join([CELLS_HEADER] + cells_rows(t, internal=())) + "\n")
    (base / "afile").write_text("a file, not a directory\n")
    return base


def run_tool(tool, args, cwd):
    return pt.run_tool(tool, args, cwd, timeout=60)


# (id, class, tool, arguments, argument named in the error, value named in the error)
# classes: range (a value outside its bounds), type (not a value of the type), file (missing,
# unreadable or unwritable), garbled (empty, truncated or garbled input), size (size limit)
BAD = [
    ("tissue-n_wall-0", "range", "tissue", "--n-wall 0", "--n-wall", "0"),
    ("tissue-n_wall-50", "range", "tissue", "--n-wall 50", "--n-wall", "50"),
    ("tissue-n_wall-huge", "range", "tissue", "--n-wall 6006", "--n-wall", "6006"),
    ("tissue-rings-negative", "range", "tissue", "--rings -1", "--rings", "-1"),
    ("tissue-rings-above-max", "range", "tissue", "--rings 100000", "--rings", "100000"),
    ("tissue-rings-1e6", "type", "tissue", "--rings 1e6", "--rings", "1e6"),
    ("tissue-rings-float", "type", "tissue", "--rings 2.5", "--rings", "2.5"),
    ("tissue-rings-no-value", "type", "tissue", "--rings", "--rings", "none"),
    ("tissue-unknown-option", "type", "tissue", "--colour red", "--colour", "--colour red"),
    ("tissue-diameter-inf", "range", "tissue", "--diameter inf", "--diameter", "inf"),
    ("tissue-diameter-nan", "range", "tissue", "--diameter nan", "--diameter", "nan"),
    ("tissue-diameter-zero", "range", "tissue", "--diameter 0", "--diameter", "0"),
    ("tissue-diameter-underflow", "range", "tissue", "--diameter 1e-320", "--diameter", "1e-320"),
    ("tissue-diameter-text", "type", "tissue", "--diameter abc", "--diameter", "abc"),
    ("tissue-pectin_gap-minus-1", "range", "tissue", "--pectin-gap -1", "--pectin-gap", "-1"),
    ("tissue-pectin_gap-minus-8e-6", "range", "tissue", "--pectin-gap -8e-6", "--pectin-gap", "-8e-6"),
    ("tissue-clearance-negative", "range", "tissue", "--clearance -1", "--clearance", "-1"),
    ("tissue-clearance-zero", "range", "tissue", "--clearance 0", "--clearance", "0"),
    ("tissue-clearance-too-large", "range", "tissue", "--clearance 2.5", "--clearance", "2.5"),
    ("tissue-void-outside", "range", "tissue", "--rings 1 --voids 7", "--voids", "7"),
    ("tissue-slab-with-rings", "range", "tissue", "--slab 3x3 --rings 2", "--slab", "2"),
    ("tissue-slab-zero", "type", "tissue", "--slab 0x3", "--slab", "0x3"),
    ("tissue-sph-cell-outside", "range", "tissue", "--rings 1 --fluid coarse --sph-cells 8",
     "--sph-cells", "8"),
    ("tissue-sph-cells-without-coarse", "range", "tissue", "--rings 1 --sph-cells 1",
     "--sph-cells", "1"),
    ("tissue-void-negative", "range", "tissue", "--rings 1 --voids -1", "--voids", "-1"),
    ("tissue-every-cell-void", "range", "tissue", "--rings 1 --voids 0 1 2 3 4 5 6", "--voids",
     "0 1 2 3 4 5 6"),
    ("tissue-single-cell-void", "range", "tissue", "--voids 0", "--voids", "0"),
    ("tissue-size-limit", "size", "tissue", "--rings 1000", "--rings", "1000"),
    ("tissue-size-limit-fine-wall", "size", "tissue", "--rings 60 --n-wall 600", "--rings", "60"),
    ("tissue-out-missing-dir", "file", "tissue", "--out /nonexistent-dir/x.data", "--out",
     "/nonexistent-dir/x.data"),
    ("tissue-out-is-dir", "file", "tissue", "--out {d}", "--out", "{d}"),
    ("tissue-out-parent-is-file", "file", "tissue", "--out {d}/afile/x.data", "--out",
     "{d}/afile/x.data"),
    ("tissue-out-unwritable", "file", "tissue", "--out /proc/x.data", "--out", "/proc/x.data"),
    ("tissue-out-missing", "file", "tissue", "--rings 1", "--out", "missing"),

    ("plot-csv-missing", "file", "plot", "{d}/missing.csv --out {d}/p.png", "csv", "{d}/missing.csv"),
    ("plot-csv-is-dir", "file", "plot", "{d} --out {d}/p.png", "csv", "{d}"),
    ("plot-wrong-columns", "garbled", "plot", "{d}/wrong.csv --out {d}/p.png", "csv", "{d}/wrong.csv"),
    ("plot-empty-csv", "garbled", "plot", "{d}/empty.csv --out {d}/p.png", "csv", "{d}/empty.csv"),
    ("plot-header-only", "garbled", "plot", "{d}/header.csv --out {d}/p.png", "csv", "{d}/header.csv"),
    ("plot-truncated-csv", "garbled", "plot", "{d}/trunc.csv --out {d}/p.png", "csv", "{d}/trunc.csv"),
    ("plot-non-numeric", "garbled", "plot", "{d}/nan.csv --out {d}/p.png", "csv", "{d}/nan.csv"),
    ("plot-truncated-cells", "garbled", "plot", "{d}/badcells.csv --out {d}/p.png", "csv",
     "{d}/badcells.csv.cells"),
    ("plot-out-missing-dir", "file", "plot", "{d}/run.csv --out /nonexistent-dir/p.png", "--out",
     "/nonexistent-dir/p.png"),
    ("plot-out-unwritable", "file", "plot", "{d}/run.csv --out /proc/p.png", "--out", "/proc/p.png"),
    ("plot-out-suffix", "type", "plot", "{d}/run.csv --out {d}/p.txt", "--out", "{d}/p.txt"),
    ("plot-out-overwrites-input", "file", "plot", "{d}/out.csv --out {d}/out.png", "--out",
     "{d}/out.png"),
    ("plot-rings-unwritable", "file", "plot", "{d}/run.csv --out {d}/p.png --rings /nonexistent-dir/r.png",
     "--rings", "/nonexistent-dir/r.png"),
    ("plot-rings-without-cells", "file", "plot", "{d}/nocells.csv --out {d}/p.png --rings {d}/r.png",
     "--rings", "{d}/r.png"),
    ("plot-map-without-cells", "file", "plot", "{d}/nocells.csv --out {d}/p.png --map {d}/m.png",
     "--map", "{d}/m.png"),
    ("plot-n_wall", "range", "plot", "{d}/run.csv --out {d}/p.png --n-wall 7", "--n-wall", "7"),
    ("plot-same-run-twice", "file", "plot", "{d}/run.csv {d}/run.csv --out {d}/p.png", "csv",
     "{d}/run.csv"),

    ("wrinkle-dump-missing", "file", "wrinkle", "{d}/missing.dump", "dump", "{d}/missing.dump"),
    ("wrinkle-dump-empty", "garbled", "wrinkle", "{d}/empty.dump", "dump", "{d}/empty.dump"),
    ("wrinkle-dump-text", "garbled", "wrinkle", "{d}/text.dump", "dump", "{d}/text.dump"),
    ("wrinkle-dump-binary", "garbled", "wrinkle", "{d}/binary.dump", "dump", "{d}/binary.dump"),
    ("wrinkle-dump-cut-mid-frame", "garbled", "wrinkle", "{d}/cut.dump", "dump", "{d}/cut.dump"),
    ("wrinkle-dump-cut-in-header", "garbled", "wrinkle", "{d}/cuthead.dump", "dump", "{d}/cuthead.dump"),
    ("wrinkle-dump-spliced", "garbled", "wrinkle", "{d}/spliced.dump", "dump", "{d}/spliced.dump"),
    ("wrinkle-dump-no-mol", "garbled", "wrinkle", "{d}/nomol.dump", "dump", "{d}/nomol.dump"),
    ("wrinkle-dump-non-numeric", "garbled", "wrinkle", "{d}/nan.dump", "dump", "{d}/nan.dump"),
    ("wrinkle-dump-short-row", "garbled", "wrinkle", "{d}/short.dump", "dump", "{d}/short.dump"),
    ("wrinkle-wall-type-0", "range", "wrinkle", "{d}/good.dump --wall-type 0", "--wall-type", "0"),
    ("wrinkle-wall-type-absent", "range", "wrinkle", "{d}/good.dump --wall-type 5", "dump", "5"),
    ("wrinkle-fold-deg-negative", "range", "wrinkle", "{d}/good.dump --fold-deg -1", "--fold-deg", "-1"),
    ("wrinkle-fold-deg-text", "type", "wrinkle", "{d}/good.dump --fold-deg ten", "--fold-deg", "ten"),
    ("wrinkle-csv-unwritable", "file", "wrinkle", "{d}/good.dump --csv /nonexistent-dir/w.csv",
     "--csv", "/nonexistent-dir/w.csv"),
    ("wrinkle-png-suffix", "type", "wrinkle", "{d}/good.dump --png {d}/w.dat", "--png", "{d}/w.dat"),
    ("wrinkle-moisture-png-without-cells", "file", "wrinkle", "{d}/good.dump --moisture-png {d}/m.png",
     "--moisture-png", "{d}/m.png"),
    ("wrinkle-cells-missing", "file", "wrinkle", "{d}/good.dump --cells {d}/missing.cells", "--cells",
     "{d}/missing.cells"),
    ("wrinkle-cells-wrong-columns", "garbled", "wrinkle", "{d}/good.dump --cells {d}/run.csv",
     "--cells", "{d}/run.csv"),
    ("wrinkle-cells-none-internal", "garbled", "wrinkle", "{d}/good.dump --cells {d}/noint.cells",
     "--cells", "{d}/noint.cells"),

    ("voids-missing", "file", "voids", "{d}/missing.cells", "cells_csv", "{d}/missing.cells"),
    ("voids-empty", "garbled", "voids", "{d}/empty.csv", "cells_csv", "{d}/empty.csv"),
    ("voids-wrong-columns", "garbled", "voids", "{d}/wrong.csv", "cells_csv", "{d}/wrong.csv"),
    ("voids-truncated", "garbled", "voids", "{d}/trunc.cells", "cells_csv", "{d}/trunc.cells"),
    ("voids-too-few-cells", "garbled", "voids", "{d}/few.cells", "cells_csv", "{d}/few.cells"),
    ("voids-centre-text", "type", "voids", "{d}/void.cells --centre 1 abc", "--centre", "abc"),
    ("voids-centre-inf", "range", "voids", "{d}/void.cells --centre 0 inf", "--centre", "inf"),
    ("voids-centre-one-value", "type", "voids", "{d}/void.cells --centre 1", "--centre", "fewer"),
    ("voids-centre-no-void", "range", "voids", "{d}/void.cells --centre 1e-2 -1e-2", "--centre",
     "0.01 -0.01"),
]


def case_args(d, case):
    """The command line of a BAD case, and the data file a refused tissue must not write."""
    name, _, tool, args, argument, _ = case
    args = [a.replace("{d}", str(d)) for a in args.split()]
    never = d / f"never-{name}.data"
    if tool == "tissue" and "--out" not in args and argument != "--out":
        args += ["--out", str(never)]
    return args, never


@pytest.fixture(scope="module")
def bad_runs(request, d):
    """The runs of the selected BAD cases, two or more at a time (each a subprocess)."""
    wanted = {item.callspec.id for item in request.session.items
              if getattr(item, "originalname", None) == "test_bad_input_exits_2_with_one_line"}
    cases = [c for c in BAD if c[0] in wanted]
    runs = pt.run_tools([(c[2], case_args(d, c)[0]) for c in cases], d)
    return dict(zip((c[0] for c in cases), runs))


@pytest.mark.parametrize("case", BAD, ids=[c[0] for c in BAD])
def test_bad_input_exits_2_with_one_line(d, bad_runs, case):
    name, cls, tool, args, argument, value = case
    pt.assert_one_line_failure(bad_runs[name], tool, argument, value.replace("{d}", str(d)),
                               case_args(d, case)[1])


def test_the_cases_cover_every_class_and_tool():
    """At least 40 cases, of every class and tool, counted as the table in tests/README.md
    ("Bad-input tests of the Python tools") says."""
    classes, tools = ("range", "type", "file", "garbled", "size"), ("tissue", "plot", "wrinkle", "voids")
    assert len(BAD) >= 40 and len({c[0] for c in BAD}) == len(BAD)
    assert {c[1] for c in BAD} == set(classes) and {c[2] for c in BAD} == set(tools)
    readme = (pathlib.Path(__file__).resolve().parents[1] / "README.md").read_text()
    for tool in tools:
        counts = [sum(1 for c in BAD if c[1] == k and c[2] == tool) for k in classes]
        row = f"| `plantcell.{tool}` | " + " | ".join(map(str, counts)) + f" | {sum(counts)} |"
        assert row in readme, row


# ------------------------------------------------------------------ good input -----------------

def test_builder_good_input(d):
    out = d / "ok.data"
    proc = run_tool("tissue", ["--rings", "1", "--n-wall", "12", "--pectin-gap", "1e-5",
                               "--out", str(out)], d)
    assert proc.returncode == 0 and proc.stderr == "", proc.stderr
    assert out.exists() and (d / "ok.data.coeffs").exists()
    assert "7 cells" in proc.stdout and "about" not in proc.stdout     # small: no estimate


def test_builder_estimate_before_a_large_build(d):
    """Above 100,000 particles the size comes first; --estimate stops there. The counts are
    the builder's (169 cells of 96 + 631 particles)."""
    proc = run_tool("tissue", ["--rings", "7", "--estimate", "--out", str(d / "big.data")], d)
    assert proc.returncode == 0, proc.stderr
    assert "about 122,863 particles (169 cells" in proc.stdout and "MiB" in proc.stdout
    assert not (d / "big.data").exists()


def test_estimate_equals_the_build():
    for kw in ({"rings": 2, "n_wall": 24, "voids": (0, 4, 18)}, {"rings": 1, "clearance": 1.2}):
        s, t = tissue.estimate(**kw), tissue.build(**kw)
        assert (s.cells, s.wall, s.fluid, s.bonds, s.angles) == (
            t.ncell, t.count(1), t.count(2), len(t.bonds), len(t.angles))


def test_wrinkle_good_input(d):
    proc = run_tool("wrinkle", [str(d / "good.dump"), "--cells", str(d / "run.csv.cells"),
                                "--csv", str(d / "w.csv")], d)
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.splitlines() == ["step, cells, mean solidity, min solidity, folds, cells with folds",
                                        "0, 1, 1.0000, 1.0000, 0, 0", "400, 1, 1.0000, 1.0000, 0, 0"]


def test_voids_good_input(d):
    proc = run_tool("voids", [str(d / "void.cells"), "--centre", "0", "-0e0"], d)
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.splitlines()[1].endswith(", 1.0000")


def test_plot_good_input(d):
    proc = run_tool("plot", [str(d / "run.csv"), "--out", str(d / "fig.png")], d)
    assert proc.returncode == 0, proc.stderr
    assert (d / "fig.png").stat().st_size > 0 and (d / "fig.csv").exists()
    assert "wall law" in proc.stdout


def test_plot_map_of_the_cells(d):
    """--map: one marker per cell and a histogram per state; the A/A0 it prints are the
    .cells file's (0.9 of the fresh area at state 2, every cell)."""
    proc = run_tool("plot", [str(d / "run.csv"), "--out", str(d / "fig2.png"), "--map",
                             str(d / "map.png")], d)
    assert proc.returncode == 0, proc.stderr
    assert (d / "map.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert "state 2: A/A0 over 7 cells: mean 0.9000, min 0.9000, max 0.9000" in proc.stdout


def test_map_draws_the_voronoi_regions_of_the_centroids():
    """--map's cell polygons for a hexagonal tissue (2 rings): the internal cells get the
    Voronoi regions of a hexagonal lattice of spacing d, hexagons of area sqrt(3)/2 d^2; the
    border cells the cut of their region by the disc of 1.25 x their radius."""
    from plantcell.plot import cell_polygons
    t = tissue.build(rings=2, n_wall=48)
    area = 3 * math.sqrt(3) / 2 * t.side ** 2            # the cells' hexagon area
    polys = cell_polygons(t.centres, np.full(t.ncell, area))
    d = np.linalg.norm(t.centres[1] - t.centres[0])      # the lattice spacing
    shoelace = [0.5 * abs(np.sum(p[:, 0] * np.roll(p[:, 1], -1) - np.roll(p[:, 0], -1) * p[:, 1]))
                for p in polys]
    for c in t.internal_cells():
        assert shoelace[c - 1] == pytest.approx(math.sqrt(3) / 2 * d ** 2, rel=1e-9)
        assert len(polys[c - 1]) == 6
    outer = [c for c in range(1, t.ncell + 1) if c not in t.internal_cells()]
    for c in outer:
        assert shoelace[c - 1] < math.pi * (1.25 ** 2) * area / math.pi


@pytest.mark.parametrize("tool", ["tissue", "plot", "wrinkle", "voids"])
def test_help(d, tool):
    proc = run_tool(tool, ["--help"], d)
    assert proc.returncode == 0 and "usage:" in proc.stdout


# ------------------------------------------------------------------ the library layer ----------

def test_readers_raise_value_error_naming_file_and_frame(d):
    with pytest.raises(ValueError, match=r"cut\.dump: frame at timestep 0 \(line 1\) ends after "
                                         r"12 of \d+ atoms"):
        list(dump.frames(d / "cut.dump"))
    with pytest.raises(ValueError, match="no frame"):
        dump.last_frame(d / "empty.dump")
    with pytest.raises(ValueError, match=r"trunc\.csv, line 3: "):
        cli.read_csv(d / "trunc.csv")
    with pytest.raises(tissue.BuildError, match="every cell is a void"):
        tissue.build(rings=0, voids=[0])
    with pytest.raises(ValueError, match="clearance must be > 0"):
        tissue.build(clearance=-1)


def test_argparse_types():
    import argparse
    assert cli.probability()("0.25") == 0.25
    for bad in ("1.5", "-0.1", "nan"):
        with pytest.raises(argparse.ArgumentTypeError, match=f"got {bad}"):
            cli.probability()(bad)
    assert cli.integer(0, 10)("+7") == 7
    with pytest.raises(argparse.ArgumentTypeError, match="write 1000000 in digits"):
        cli.integer(0, 10)("1e6")
    assert cli.real(finite=False)("inf") == math.inf
