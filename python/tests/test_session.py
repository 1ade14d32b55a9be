"""bioaware.runtime.Session: the session serve and bridge run, from Python. Its devices are the CLI's
(`serve --json` on the same config), its commands the command language's, its samples NumPy columns,
its recording the CLI's format; bad configurations raise ValueError naming the field."""
import csv
import os
import time

import numpy as np
import pytest

import bioaware.runtime as rt
from conftest import run_cli

CONFIG = "device: fyd2-sim\nft_sensor: sim\nvsa: sim\nseed: 3\n"


def test_its_devices_are_the_clis(tmp_path):
    cfg = tmp_path / "s.yaml"
    cfg.write_text(CONFIG)
    cli = run_cli("serve", "--config", cfg, "--bind", "127.0.0.1:0", "--record", "none", "--duration-s", "0.5", "--json")
    s = rt.Session(path=str(cfg))
    assert s.devices == cli["devices"]
    assert [d["kind"] for d in s.devices] == ["fyd2", "vsa", "ft"]


def test_commands_samples_and_recording(tmp_path):
    with rt.Session(CONFIG) as s:
        s.record(str(tmp_path))
        s.start()
        for c in ('{"type":"configure","specimen":"SS3","id":1}', '{"type":"start","id":2}',
                  '{"type":"press","force_N":2.0,"id":3}'):
            s.command(c)
        time.sleep(1.5)
        replies = s.replies()
        assert [(r["id"], r["accepted"]) for r in replies] == [(1, True), (2, True), (3, True)]
        s.command('{"type":"configure","stiffness_N_per_mm":100,"id":4}')
        time.sleep(0.1)
        refused = s.replies()[0]
        assert not refused["accepted"] and "N/mm" in refused["reason"]  # beyond the device's limits, stated
        x = s.samples()
        assert isinstance(x["force_N"], np.ndarray) and x["force_N"].dtype == np.float64
        assert len(x["t_s"]) > 500 and np.all(np.diff(x["tick"]) == 1)
        assert x["force_N"].max() > 1.0  # the press
        assert np.all(x["reference_SI"][-100:] == pytest.approx(118.0))  # SS3: 0.118 N/mm (table 4.1)
        stamps, w = s.wrenches()
        assert w.shape == (len(stamps), 6) and len(stamps) > 300  # the 500 Hz sensor
        imp = s.impedance()
        assert np.all(imp["stiffness_true_Nm_per_rad"] > 0)
        summary = s.stop()
    assert summary["recorded_samples"] == s.ticks
    with open(summary["csv"]) as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == s.ticks
    assert float(rows[-1]["reference_SI"]) == pytest.approx(118.0)


def test_bad_configurations_and_commands_raise_value_error():
    with pytest.raises(ValueError, match="qbmove.port"):
        rt.Session("vsa: qbmove\n")
    with pytest.raises(ValueError, match="colour"):
        rt.Session("colour: red\n")
    with pytest.raises(ValueError, match="serial.port"):
        rt.Session("device: fyd2-board\nserial: {port: /dev/no-such-tty-bioaware}\n")
    s = rt.Session("vsa: none\nft_sensor: none\n")
    with pytest.raises(ValueError, match="type"):
        s.command('{"type":"launch"}')
    with pytest.raises(ValueError, match="closure_percent"):
        s.command('{"type":"hand","closure_percent":50}')  # no hand in this session
    with pytest.raises(ValueError, match="max_mb"):
        s.record("/tmp", max_mb=-1)
