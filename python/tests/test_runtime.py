"""bioaware.runtime: the device's one tick from Python is the tick of `softness track` (the CLI's
session, recomputed here tick by tick), the fault matrix's and the dashboard's; the finger
profile, the controller factory and bad inputs."""
import math
import os

import numpy as np
import pytest

import bioaware.runtime as rt
import bioaware.softness as soft
from conftest import run_cli


def test_ticking_the_device_is_the_session_of_the_cli():
    m = soft.default_fyd2_model()
    cli = run_cli("softness", "track", "--mode", "stiffness", "--controller", "improved", "--duration-s", 2,
                  "--no-render", "--json")
    dev = rt.Fyd2Device(m, "improved", seed=1)
    dev.configure("stiffness", m.sigma_ref_N_per_m)
    finger = rt.FingerPress(m)
    finger.press(m.finger["max_force_N"], count=-1, delay_s=m.finger["pause_s"])
    r, se, n = None, 0.0, 0
    for _ in range(int(math.ceil(2.0 / dev.dt_s))):
        r = dev.tick(True, finger.step(r.force_N if r else 0.0, dev.dt_s))
        if r.t_s >= 0.5 and r.depth_true_m >= 3e-3:  # the model's settle_s and evaluation depth
            se += ((r.stiffness_true_N_per_m - m.sigma_ref_N_per_m) * 1e-3) ** 2
            n += 1
    assert n == cli["samples"]
    assert math.sqrt(se / n) == pytest.approx(cli["rmse_N_per_mm"], rel=1e-12)
    assert dev.safety == cli["safety"] == "ok"
    assert soft.run_session is rt.run_session


def test_a_fault_plan_stops_the_motors(tmp_path):
    m = soft.default_fyd2_model()
    plan = tmp_path / "plan.yaml"
    plan.write_text("faults:\n  - {kind: nan, channel: force_N, start_s: 0.5}\n")
    dev = rt.Fyd2Device(m, "thesis")
    dev.set_fault_plan(str(plan))
    cmds = [dev.tick(True, 4e-3).stretch_cmd_rad for _ in range(700)]
    assert dev.safety == "load_cell_silent"
    assert len(set(cmds[-100:])) == 1  # held since
    dev.reset_safety()
    assert dev.safety == "ok"


def test_the_fyd_device_refuses_fa_and_follows_its_crown():
    fyd = soft.default_fyd_model()
    dev = rt.FydDevice(fyd, seed=2)
    assert dev.info["kind"] == "fyd" and not math.isfinite(dev.tick().stretch_cmd_rad)
    with pytest.raises(ValueError, match="FYD-2"):
        dev.configure("fa", 5e7)
    ss5 = [s for s in fyd.specimens if s["name"] == "SS5"][0]
    dev.configure("stiffness", ss5["stiffness_N_per_m"])
    for _ in range(12000):  # 12 s at ~3 mm/s over ~15 mm
        r = dev.tick(True)
    assert r.crown_ref_m == pytest.approx(ss5["crown_m"], abs=5e-6)
    assert dev.crown_m == pytest.approx(ss5["crown_m"], abs=3e-4)


def test_finger_and_factory():
    m = soft.default_fyd2_model()
    f = rt.FingerPress(m)
    f.press(1.0, count=1)
    depths = [f.step(0.0, 1e-3) for _ in range(100)]
    assert np.allclose(np.diff(depths[1:]), m.finger["speed_m_per_s"] * 1e-3)  # pressing at its speed
    c = rt.make_controller(m, "improved", "fa", m.xi_specimen1_N_per_m4)
    assert isinstance(c, soft.ImprovedFaController) and c.period_s == pytest.approx(1e-3)
    with pytest.raises(ValueError, match="controller"):
        rt.make_controller(m, "fancy", "fa", 1.0)
    with pytest.raises(ValueError, match="reference"):
        rt.make_controller(m, "thesis", "stiffness", -1.0)
    with pytest.raises(ValueError, match="mode"):
        rt.Fyd2Device(m).configure("pressure", 1.0)
    with pytest.raises(ValueError, match="count"):
        f.press(1.0, count=0)
