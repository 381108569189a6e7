"""The worked example examples/systems/uncertain_loop.json, an interconnection file: the mass-spring-
damper (real m, c, k) under state feedback with an actuator of uncertain complex gain d and
unmodelled sensor dynamics D (a full 2 x 2 block). lfrc realizes, connects and minimizes it and checks
it at 200 points, 100 of them at s = j omega; here its JSON is checked again by SciPy and by Octave
(Fu(M, Delta) built from the blocks at every point, against the connected models' values written
beside them), and the Python API's System gives the same values.
"""
import json
import os
import subprocess
import tempfile
import unittest

import numpy as np

import lfrc
from interop import BINARY, EXAMPLES, SOURCE, octave_or_skip, scipy_or_skip
LOOP = os.path.join(EXAMPLES, "systems", "uncertain_loop.json")


def pairs(rows):
    """A JSON matrix of [re, im] pairs as a complex array."""
    a = np.array(rows, dtype=float)
    return a[..., 0] + 1j * a[..., 1]


def delta(x, point):
    """Delta at a check point: each block's value from its kind (the coordinates by the blocks' maps)."""
    parts = []
    for b in x["blocks"]:
        r = b["size"]
        if b["kind"] == "integrator":
            s = complex(*point["s"])
            parts.append(np.eye(r) / s)
        elif b["kind"] == "constant":
            parts.append(np.eye(r))
        elif b["kind"] == "full":
            parts.append(pairs(point["full"][b["name"]]) / b["alpha"])
        else:
            value = complex(*point["values"][b["name"]])
            if "gamma" in b:
                value = (value - b["gamma"]) / (b["alpha"] - b["beta"] * value)
            parts.append(value * np.eye(r))
    from scipy.linalg import block_diag
    return block_diag(*parts) if parts else np.zeros((0, 0))


def realized(directory, *options):
    path = os.path.join(directory, "loop.json")
    run = subprocess.run([BINARY, "realize", LOOP, *options, "-o", path], capture_output=True, text=True)
    assert run.returncode == 0, run.stdout + run.stderr
    with open(path) as f:
        return path, json.load(f)


class InterconnectionTest(unittest.TestCase):
    def test_scipy_evaluates_the_exported_lfr_at_every_check_point(self):
        scipy = scipy_or_skip(self)
        with tempfile.TemporaryDirectory() as directory:
            for options in ([], ["--normalize"]):
                _, x = realized(directory, *options)
                self.assertEqual(x["order"], 6)
                self.assertEqual([(b["name"], b["kind"], b["size"]) for b in x["blocks"] if b["kind"] != "constant"],
                                 [("1/s", "integrator", 2), ("m", "real", 1), ("c", "real", 1), ("k", "real", 1),
                                  ("d", "complex", 1), ("D", "full", 2)])
                self.assertEqual(x["blk"][-2:], [[1, 0], [2, 2]])  # mussv: complex scalar, full 2 x 2
                M = np.array(x["M"])
                n = M.shape[0] - x["rows"]
                A, B, C, D = M[:n, :n], M[:n, n:], M[n:, :n], M[n:, n:]
                worst, frequencies = 0.0, 0
                for point in x["check"]:
                    Delta = delta(x, point)
                    G = D + C @ Delta @ scipy.linalg.solve(np.eye(n) - A @ Delta, B)
                    expected = pairs(point["G"])
                    worst = max(worst, np.linalg.norm(G - expected, 2) / max(1.0, np.linalg.norm(expected, 2)))
                    frequencies += point["s"] is not None and point["s"][0] == 0
                self.assertEqual(len(x["check"]), 200)
                self.assertGreaterEqual(frequencies, 20)
                self.assertLess(worst, 1e-12, options)

    def test_scipy_reads_the_mat_file_and_evaluates_it_at_every_check_point(self):
        scipy = scipy_or_skip(self)
        with tempfile.TemporaryDirectory() as directory:
            path = os.path.join(directory, "loop.mat")
            run = subprocess.run([BINARY, "realize", LOOP, "--normalize", "-o", path], capture_output=True, text=True)
            self.assertEqual(run.returncode, 0, run.stdout + run.stderr)
            x = scipy.io.loadmat(path)
            blocks = [{f: b[f].squeeze() for f in x["blocks"].dtype.names} for b in x["blocks"][0]]
            names = [str(p["name"][0]) for p in x["parameters"][0]]
            full = {str(f["name"][0]): f["value"] for f in x["check_full"][0]}
            M, n = x["M"], int(sum(b["size"] for b in blocks))
            A, B, C, D = M[:n, :n], M[:n, n:], M[n:, :n], M[n:, n:]
            np.testing.assert_array_equal(x["blk"], [[-1, 0], [-1, 0], [-1, 0], [1, 0], [2, 2]])
            worst = 0.0
            for q in range(x["check_G"].shape[2]):
                parts = []
                for b in blocks:
                    r, kind = int(b["size"]), str(b["kind"])
                    if kind == "integrator":
                        parts.append(np.eye(r) / x["check_s"][q, 0])
                    elif kind == "constant":
                        parts.append(np.eye(r))
                    elif kind == "full":
                        parts.append(full[str(b["name"])][:, :, q] / b["alpha"])
                    else:
                        value = x["check_values"][q, names.index(str(b["name"]))]
                        parts.append((value - b["gamma"]) / (b["alpha"] - b["beta"] * value) * np.eye(r))
                Delta = scipy.linalg.block_diag(*parts)
                G = D + C @ Delta @ scipy.linalg.solve(np.eye(n) - A @ Delta, B)
                expected = x["check_G"][:, :, q]
                worst = max(worst, np.linalg.norm(G - expected, 2) / max(1.0, np.linalg.norm(expected, 2)))
            self.assertEqual(x["check_G"].shape[2], 200)
            self.assertLess(worst, 1e-12)

    def test_octave_evaluates_the_exported_lfr_at_every_check_point(self):
        octave = octave_or_skip(self)
        with tempfile.TemporaryDirectory() as directory:
            path, _ = realized(directory, "--normalize")
            mat, function = os.path.join(directory, "loop.mat"), os.path.join(directory, "uncertain_loop.m")
            subprocess.run([BINARY, "realize", LOOP, "--normalize", "-o", mat, "-o", function], check=True,
                           capture_output=True)
            out = subprocess.run([octave, "--no-gui", "--quiet", "--no-window-system",
                                  os.path.join(SOURCE, "tests", "octave", "check_interconnection.m"), path, mat,
                                  function], capture_output=True, text=True)
            print(out.stdout)
            self.assertEqual(out.returncode, 0, out.stdout + out.stderr)
            self.assertEqual(out.stdout.count("at 200 points (100 at s = j omega)"), 3, out.stdout)

    def test_the_python_system_gives_the_same_values(self):
        system, report = lfrc.realize_interconnection(LOOP, normalize=True)
        self.assertTrue(report["verified"])
        self.assertEqual(system.order, 6)
        self.assertEqual(report["connected_order"], 6)
        for point in report["check"][:40]:
            values = {name: complex(*v) for name, v in point["values"].items()}
            full = {name: pairs(v) for name, v in point["full"].items()}
            G = system.evaluate(values, s=complex(*point["s"]), full=full)
            np.testing.assert_allclose(G, pairs(point["G"]), rtol=1e-12, atol=1e-12)
        N, blk, names = system.mussv(s=1j)
        self.assertEqual(names, ["m", "c", "k", "d", "D"])
        np.testing.assert_array_equal(blk, [[-1, 0], [-1, 0], [-1, 0], [1, 0], [2, 2]])
        # N is centred: the actuator's t = (d - nominal) / radius is 0 at its nominal (1 - 0.1i), so that at
        # the nominal parameters, D = 0, Fu(N, 0) = N's D block is G there.
        d = next(p for p in system.parameters if p["name"] == "d")
        self.assertEqual(d["nominal"], 1 - 0.1j)
        self.assertEqual(d["radius"], 0.2)
        nominal = system.evaluate({}, s=1j, full={"D": np.zeros((2, 2))})
        np.testing.assert_allclose(N[-1:, -1:], nominal, rtol=1e-12, atol=1e-14)


if __name__ == "__main__":
    unittest.main()
