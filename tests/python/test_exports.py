"""The exports checked where they are used: the MAT-file read by SciPy, the .m script run by Octave.

Each test has lfrc write its files, then evaluates Fu(M, Delta) at the check points lfrc wrote beside
the LFR and compares with the model's values there. With LFRC_REQUIRE_INTEROP=1 (run.sh test) a
missing SciPy or Octave is a failure, not a skip.
"""
import os
import shutil
import subprocess
import tempfile
import unittest

import numpy as np

from interop import BINARY, EXAMPLES, REQUIRED, SOURCE, octave_or_skip, scipy_or_skip

# (model, method, extra options): static and descriptor, normalized or not, with a constant block;
# the last a Jacobian's LFR by the lft route of linearize (its parameters include alpha_eq).
CASES = [
    ("hecker_rcam_a29", "vs_etd", ["--normalize", "--minimize", "nd"]),
    ("hecker_rcam_a29", "none", []),
    ("hecker_roll_descriptor", "etd", ["--normalize", "--minimize", "nd"]),
    ("belcastro_missile", "nasa", ["--minimize", "nasa1d"]),
    ("hecker_ex3_6", "confrac", []),
    ("short_period_missile", "lht", ["--normalize", "--minimize", "nd", "--route", "lft"]),
]


def write(directory, extension):
    paths = []
    for model, method, options in CASES:
        path = os.path.join(directory, f"{model}_{method}.{extension}")
        command = "linearize" if "--route" in options else "realize"
        subprocess.run([BINARY, command, os.path.join(EXAMPLES, model + ".json"), "-m", method, *options, "-o",
                        path], check=True, capture_output=True)
        paths.append(path)
    return paths


def fu(M, blocks, values, s, normalized, parameters):
    """G = D + C Delta (I - A Delta)^-1 B, Delta from the blocks at physical values (and s)."""
    diagonal = []
    for b in blocks:
        if b["name"] == "1":
            value = 1.0
        elif b["name"] == "1/s":
            value = 1.0 / s
        else:
            p = values[int(b["parameter"]) - 1]
            value = (p - b["gamma"]) / (b["alpha"] - b["beta"] * p) if normalized else p
        diagonal += [value] * int(b["size"])
    n = len(diagonal)
    Delta = np.diag(np.array(diagonal, dtype=complex))
    A, B, C, D = M[:n, :n], M[:n, n:], M[n:, :n], M[n:, n:]
    return D + C @ Delta @ np.linalg.solve(np.eye(n) - A @ Delta, B)


class MatFileTest(unittest.TestCase):
    def test_scipy_reads_and_fu_matches_the_model(self):
        loadmat = scipy_or_skip(self).io.loadmat
        with tempfile.TemporaryDirectory() as directory:
            for path in write(directory, "mat"):
                data = loadmat(path, squeeze_me=True, struct_as_record=False)
                M = np.atleast_2d(data["M"])
                blocks = [{f: getattr(b, f) for f in b._fieldnames} for b in np.atleast_1d(data["blocks"])]
                n = sum(int(b["size"]) for b in blocks)
                np.testing.assert_array_equal(np.atleast_2d(data["A"]), M[:n, :n])
                values = np.atleast_2d(data["check_values"])
                G = data["check_G"]
                G = G.reshape(M.shape[0] - n, M.shape[1] - n, -1)
                s = np.atleast_1d(data["check_s"]) if "check_s" in data else [None] * values.shape[0]
                worst = 0.0
                for k in range(values.shape[0]):
                    F = fu(M, blocks, values[k], s[k], bool(data["normalized"]), None)
                    worst = max(worst, np.linalg.norm(F - G[:, :, k], 2) / max(1.0, np.linalg.norm(G[:, :, k], 2)))
                print(f"{os.path.basename(path)}: Delta of size {n}, {values.shape[0]} points, relative error {worst:.2e}")
                self.assertLess(worst, 1e-8, path)


class OctaveTest(unittest.TestCase):
    def test_octave_calls_the_function_and_fu_n_and_lft_match_the_model(self):
        octave = octave_or_skip(self)
        with tempfile.TemporaryDirectory() as directory:
            paths = write(directory, "m")
            out = subprocess.run([octave, "--no-gui", "--quiet", "--no-window-system",
                                  os.path.join(SOURCE, "tests", "octave", "check_export.m"), *paths],
                                 capture_output=True, text=True)
            print(out.stdout)
            self.assertEqual(out.returncode, 0, out.stdout + out.stderr)
            self.assertEqual(out.stdout.count("largest relative error"), len(paths))
            if REQUIRED:  # the interop run has octave-control: lft/ss of the exported parts is checked
                self.assertEqual(out.stdout.count("via lft/ss none"), 0, out.stdout)


class HostileNamesTest(unittest.TestCase):
    """A model whose name holds quotes, newlines, %, ;, <, & and a control character: every export
    is written, the script runs in Octave without running the name, the SVGs and the JSON parse and
    keep the name."""
    NAME = 'demo\'"\ndisp("INJECTED CODE RAN")\n% ; < & > \\N \x01 end'

    def test_every_export_keeps_the_name_as_text(self):
        import json
        import xml.etree.ElementTree as ET
        with tempfile.TemporaryDirectory() as directory:
            model = os.path.join(directory, "hostile.json")
            with open(model, "w") as f:
                json.dump({"name": self.NAME, "source": "x'\n;disp(1)",
                           "parameters": [{"name": "x", "min": 1, "max": 2}, "y"],
                           "matrix": [["x + 1/(y + 3)", "x*y"]]}, f)
            out = {ext: os.path.join(directory, "h." + ext) for ext in ("m", "json", "mat")}
            tree = os.path.join(directory, "tree.svg")
            plot = os.path.join(directory, "plot.svg")
            run = subprocess.run([BINARY, "realize", model, "-m", "etd", "-o", out["m"], "-o", out["json"], "-o",
                                  out["mat"], "--tree", tree], capture_output=True, text=True)
            self.assertEqual(run.returncode, 0, run.stdout + run.stderr)
            self.assertNotIn("\x01", run.stdout)  # the terminal gets no control characters either
            subprocess.run([BINARY, "compare", model, "--plot", plot], check=True, capture_output=True)
            with open(out["json"]) as f:
                self.assertEqual(json.load(f)["model"], self.NAME)
            label = "".join(ET.parse(tree).getroot().itertext())
            self.assertIn('disp("INJECTED CODE RAN")', label)
            ET.parse(plot)
            with open(out["m"]) as f:
                script = f.read()
            self.assertEqual(script.count("INJECTED"), 1)
            self.assertEqual(script.splitlines()[0], "function result = h()")
            self.assertTrue(script.splitlines()[1].startswith("% LFR of the model 'demo'\"\\ndisp("))
            try:
                from scipy.io import loadmat
                self.assertIn("M", loadmat(out["mat"]))
            except ImportError:
                if REQUIRED:
                    raise
            octave = shutil.which("octave") or shutil.which("octave-cli")
            if octave is None:
                if REQUIRED:
                    self.fail("Octave is not installed (run.sh test installs it)")
                return
            ran = subprocess.run([octave, "--no-gui", "--quiet", "--no-window-system", "--eval",
                                  f"addpath('{directory}'); lfr = h(); disp(size(lfr.M))"], capture_output=True,
                                 text=True)
            self.assertEqual(ran.returncode, 0, ran.stdout + ran.stderr)
            self.assertNotIn("INJECTED CODE RAN", ran.stdout + ran.stderr)
            self.assertIn("6   7", ran.stdout)


if __name__ == "__main__":
    unittest.main()
