#!/usr/bin/env python3
"""Bench: batch contact detection over 10^5 wrenches from Python.

bioaware.ftsense.detect_contact (one call, the loop in C++) against a pure-NumPy vectorised
implementation of the same closed form, (6.14)-(6.16) on the ellipsoid patch of the sensorized
object (fig. 6.2, face 1; ref. [81]'s closed form as src/ftsense/contact.cpp writes it).
Both results are checked equal first; then the best of several runs of each is timed.

    PYTHONPATH=build/python /usr/bin/python3 bench/python_contact.py [--n 100000] [--json]
"""
import argparse
import json
import time

import numpy as np


def ellipsoid_of(surface):
    """(A, R, R_SF, p_SF) of an ellipsoid or sphere Surface, from its SPEC."""
    spec = surface.spec()
    if spec["type"] == "sphere":
        A, R = np.eye(3), spec["radius_m"]
    elif spec["type"] == "ellipsoid":
        A, R = np.array(spec["A"], dtype=float), float(spec["R"])
    else:
        raise ValueError("surface: the NumPy peer handles ellipsoids and spheres only")
    return A, R, np.array(spec["rotation"], dtype=float), np.array(spec["center_m"], dtype=float)


def numpy_contact(A, R, R_SF, p_SF, wrenches, min_force_N=1e-2):
    """Vectorised (6.14)-(6.16): contact points (n x 3, NaN without contact), normals, K, mask.

    With c' = A c the ellipsoid r^T A^T A r = R^2 becomes the sphere |c'| = R; f' = A f,
    m' = det(A) A^-T m, and s = sigma'^2 solves R^2 s^2 + (R^2 |f'|^2 - |m'|^2) s - (f'.m')^2 = 0;
    c' = (f' x m' + sigma' m' + t f') / (|f'|^2 + sigma'^2), t = (f'.m') / sigma' < 0 (pressing)."""
    W = np.asarray(wrenches, dtype=float)
    f, m = W[:, :3], W[:, 3:]
    fF = f @ R_SF                                   # R_SF^T f, row-wise
    mF = (m - np.cross(p_SF, f)) @ R_SF
    detA = np.linalg.det(A)
    Ainv = np.linalg.inv(A)
    fp = fF @ A.T
    mp = detA * (mF @ Ainv)                         # det(A) A^-T m
    R2 = R * R
    F = np.einsum("ij,ij->i", fp, fp)
    M = np.einsum("ij,ij->i", mp, mp)
    D = np.einsum("ij,ij->i", fp, mp)
    b = M - R2 * F
    disc = np.sqrt(b * b + 4.0 * R2 * D * D)
    with np.errstate(divide="ignore", invalid="ignore"):
        denom = disc + b
        t2 = np.where(b < 0.0, 0.5 * (disc - b), np.where(denom > 0.0, 2.0 * R2 * D * D / denom, 0.0))
        ok = (np.linalg.norm(f, axis=1) >= min_force_N) & (t2 > 1e-24 * R2 * F)
        t = -np.sqrt(t2)
        sigma = D / t
        cp = (np.cross(fp, mp) + sigma[:, None] * mp + t[:, None] * fp) / (F + sigma * sigma)[:, None]
    c = cp @ Ainv.T
    g = c @ (A.T @ A)                               # gradient of (6.16), up to the factor 2
    n = g / np.linalg.norm(g, axis=1)[:, None]
    q = mF - np.cross(c, fF)                        # (6.14) with m = c x f + q
    K = np.einsum("ij,ij->i", q, n)                 # (6.15) q = K n
    point = c @ R_SF.T + p_SF
    normal = n @ R_SF.T
    point[~ok] = np.nan
    normal[~ok] = 0.0
    K[~ok] = 0.0
    return point, normal, K, ok


def random_wrenches(surface, n, rng):
    """Wrenches of n contacts spread on the surface, pressing in, with normal torques."""
    import bioaware.ftsense as ft
    A, R, R_SF, p_SF = ellipsoid_of(surface)
    u = rng.normal(size=(n, 3))
    u /= np.linalg.norm(u, axis=1)[:, None]
    c_F = R * u @ np.linalg.inv(A).T                # |A c| = R
    c = c_F @ R_SF.T + p_SF
    normal = np.array([ft.surface_normal(surface, ci) for ci in c[:64]])  # spot check below
    g = c_F @ (A.T @ A)
    n_S = (g / np.linalg.norm(g, axis=1)[:, None]) @ R_SF.T
    assert np.allclose(normal, n_S[:64], atol=1e-12)
    tangential = rng.normal(size=(n, 3)) * 0.3
    tangential -= np.einsum("ij,ij->i", tangential, n_S)[:, None] * n_S   # in the tangent plane: f.n < 0
    f = -(1.0 + 4.0 * rng.random(n))[:, None] * n_S + tangential
    K = 1e-3 * rng.normal(size=n)
    m = np.cross(c, f) + K[:, None] * n_S
    return np.hstack([f, m]), c, K


def best_time(fn, repeats):
    best = float("inf")
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t0)
    return best


def main():
    import bioaware.ftsense as ft
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--n", type=int, default=100_000)
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args()

    surface = ft.patch_surface(ft.load_sensor_model(), 1, "ellipsoid")
    rng = np.random.default_rng(621)
    W, c_true, K_true = random_wrenches(surface, args.n, rng)
    peer = ellipsoid_of(surface)

    ours = ft.detect_contact(surface, W)
    point, normal, K, ok = numpy_contact(*peer, W)
    assert np.array_equal(ours["contact"], ok), "contact masks differ"
    assert ok.all(), "every generated wrench is a contact"
    err = max(np.abs(ours["point_m"] - point).max(), np.abs(ours["normal"] - normal).max(),
              np.abs(ours["normal_torque_Nm"] - K).max() / 1e-3)
    assert err < 1e-9, f"bioaware and NumPy differ by {err}"
    assert np.abs(ours["point_m"] - c_true).max() < 1e-9, "the contacts were not recovered"

    t_ours = best_time(lambda: ft.detect_contact(surface, W), args.repeats)
    t_numpy = best_time(lambda: numpy_contact(*peer, W), args.repeats)
    result = {"bench": "python_contact_batch", "wrenches": args.n, "surface": "sensorized object face 1 ellipsoid",
              "bioaware_s": t_ours, "numpy_s": t_numpy, "ratio_numpy_over_bioaware": t_numpy / t_ours,
              "max_difference": err}
    if args.json:
        print(json.dumps(result))
    else:
        print(f"contact detection, {args.n} wrenches (results equal to {err:.1e}):")
        print(f"  bioaware.ftsense.detect_contact (C++ loop): {t_ours * 1e3:8.2f} ms")
        print(f"  pure NumPy vectorised closed form          : {t_numpy * 1e3:8.2f} ms")
        print(f"  ratio NumPy / bioaware                     : {t_numpy / t_ours:8.2f}")


if __name__ == "__main__":
    main()
