"""sphinxsys_dam_break: SPHinXsys's VTP and energy outputs read, and the observables measured."""
import os
import sys

import numpy as np
import pytest

sys.path.insert(0, os.path.join(os.path.dirname(__file__), ".."))
import sphinxsys_dam_break as sdam  # noqa: E402

D = 0.025


def write_vtp(path, t, x, y, rho=None):
    """A VTP as SPHinXsys's BodyStatesRecordingToVtp writes it (ASCII, time as field data)."""
    n = len(x)
    pos = " ".join(f"{a} {b} 0" for a, b in zip(x, y))
    data = ""
    if rho is not None:
        data = ('    <DataArray Name="Density" type="Float32" format="ascii">\n    '
                + " ".join(str(r) for r in rho) + "\n    </DataArray>\n")
    data += ('    <DataArray Name="Velocity" type="Float32" NumberOfComponents="3" format="ascii">\n    '
             + " ".join("0 0 0" for _ in range(n)) + "\n    </DataArray>\n")
    with open(path, "w") as fh:
        fh.write('<?xml version="1.0"?>\n<VTKFile type="PolyData" version="1.0" byte_order="LittleEndian">\n <PolyData>\n'
                 '<FieldData>\n<DataArray type="Float64"  Name="TimeValue" NumberOfTuples="1" format="ascii">\n'
                 f"{t:.9f}\n </DataArray>\n</FieldData>\n"
                 f'  <Piece Name ="WaterBody" NumberOfPoints="{n}" NumberOfVerts="{n}">\n'
                 '   <Points>\n    <DataArray Name="Position" type="Float32"  NumberOfComponents="3" format="ascii">\n'
                 f"    {pos}\n    </DataArray>\n   </Points>\n"
                 f'   <PointData  Vectors="vector">\n{data}   </PointData>\n'
                 "  </Piece>\n </PolyData>\n</VTKFile>\n")


def column(width, height):
    x, y = np.meshgrid(D * (np.arange(round(width / D)) + 0.5), D * (np.arange(round(height / D)) + 0.5))
    return x.ravel(), y.ravel()


def test_the_initial_column_and_a_moved_one_are_read_in_time_order_and_interpolated(tmp_path):
    x, y = column(2.0, 1.0)
    # written out of order, the later one with its front moved by 10 spacings
    write_vtp(tmp_path / "WaterBody_0000000000.1.vtp", 0.1, np.where(x > 1.9, x + 10 * D, x), y, np.full(len(x), 1.0))
    write_vtp(tmp_path / "WaterBody_0000000000.vtp", 0.0, x, y)
    outs = sdam.load_outputs(str(tmp_path))
    assert [t for t, _ in outs] == [0.0, 0.1]
    assert outs[0][1]["position"].shape == (len(x), 3)
    assert outs[1][1]["Velocity"].shape == (len(x), 3)
    o = sdam.observables(outs[0][1], D, 1.3 * D)
    # the column is 2 wide and 1 high from the wall surfaces x = 0, y = 0
    assert o["front_x"] == pytest.approx(2.0, abs=1e-6)
    assert o["left_height"] == pytest.approx(1.0, abs=1e-6)
    assert o["left_depth"] == pytest.approx(1.0, rel=1e-6)
    rows = sdam.at_times(outs, [0.0, 0.05, 0.1], D, 1.3 * D, 0.065, 0.2)
    assert [r["front_x"] for r in rows] == pytest.approx([2.0, 2.0 + 5 * D, 2.0 + 10 * D], abs=1e-6)
    with pytest.raises(SystemExit):
        sdam.at_times(outs, [0.2], D, 1.3 * D, 0.065, 0.2)


def test_the_mechanical_energy_file_is_read_past_its_quoted_header(tmp_path):
    (tmp_path / "WaterBody_TotalMechanicalEnergy.dat").write_text(
        '"run_time"   "TotalMechanicalEnergy"   \n0   1.0000   \n0.25   0.9990   \n')
    e = sdam.read_energy(str(tmp_path))
    assert e["t"].tolist() == [0.0, 0.25]
    assert e["mechanical_energy"].tolist() == [1.0, 0.999]


def test_the_command_prints_peer_rows(tmp_path, capsys):
    x, y = column(2.0, 1.0)
    write_vtp(tmp_path / "WaterBody_0.vtp", 0.0, x, y)
    write_vtp(tmp_path / "WaterBody_1.vtp", 1.0, x + 1.0, y)
    assert sdam.main([str(tmp_path), "--dx", str(D), "--h", str(1.3 * D), "--times", "0.5"]) == 0
    out = capsys.readouterr().out.splitlines()
    assert out[0] == "scheme,t,front_x,left_height,left_depth"
    s, t, front, _, _ = out[1].split(",")
    assert (s, float(t), float(front)) == ("sphinxsys", 0.5, pytest.approx(2.5, abs=1e-5))
