"""The Python module `lfrc` against the command line: the same LFRs, the same JSON schema.

Run by ctest with PYTHONPATH at the built module and LFRC_BINARY, LFRC_EXAMPLES set:
    python3 -m unittest discover -s tests/python -v
"""
import json
import os
import re
import signal
import subprocess
import sys
import tempfile
import time
import unittest

import numpy as np

import lfrc

BINARY = os.environ.get("LFRC_BINARY", "build/lfrc")
EXAMPLES = os.environ.get("LFRC_EXAMPLES", "examples")


def example(name):
    return os.path.join(EXAMPLES, name + ".json")


def command_line(*args):
    # eval prints no times (and refuses --no-timing); the others' JSON then has the same bytes every run.
    timing = [] if args[0] == "eval" else ["--no-timing"]
    out = subprocess.run([BINARY, *args, "--json", *timing], check=True, capture_output=True, text=True)
    return json.loads(out.stdout)


class RealizeTest(unittest.TestCase):
    def test_same_lfr_as_the_command_line(self):
        model = lfrc.read_model(example("hecker_rcam_a29"))
        r = lfrc.realize(model, method="vs_etd", normalize=True, reduce="nd")
        cli = command_line("realize", example("hecker_rcam_a29"), "-m", "vs_etd", "--normalize", "--minimize", "nd")
        self.assertEqual(r.order, cli["order"])
        self.assertEqual(r.order, 11)
        self.assertEqual(r.blocks, cli["blocks"])
        np.testing.assert_array_equal(r.M, np.array(cli["M"]))
        self.assertTrue(r.verified)
        self.assertLess(r.max_error, 1e-12)
        n = r.A.shape[0]
        np.testing.assert_array_equal(np.block([[r.A, r.B], [r.C, r.D]]), r.M)
        self.assertEqual(n, sum(b["size"] for b in r.blocks))
        self.assertEqual(r.json()["max_error"], cli["max_error"])

    def test_exact_rationals_and_the_proof_as_the_command_line(self):
        from fractions import Fraction
        model = lfrc.read_model(example("hecker_rcam_a29"))
        r = lfrc.realize(model, method="vs_etd", normalize=True, reduce="nd", exact=True)
        cli = command_line("realize", example("hecker_rcam_a29"), "-m", "vs_etd", "--normalize", "--minimize", "nd",
                           "--exact")
        self.assertEqual(r.order, 11)
        self.assertTrue(r.proved)
        self.assertEqual(r.json()["exact"]["points"], 1125)
        self.assertEqual([[str(x) for x in row] for row in r.M_exact], cli["exact"]["M"])
        self.assertTrue(all(isinstance(x, Fraction) for row in r.M_exact for x in row))
        np.testing.assert_array_equal(r.M, np.array([[float(x) for x in row] for row in r.M_exact]))
        plain = lfrc.realize(model, method="vs_etd", normalize=True, reduce="nd")
        self.assertIsNone(plain.M_exact)
        self.assertFalse(plain.proved)
        with self.assertRaisesRegex(lfrc.InputError, "nasa is a numerical method"):
            lfrc.realize(model, method="nasa", exact=True)

    def test_linearize_as_the_command_line(self):
        model = lfrc.read_model(example("marcos_cstr"))
        for route in ("symbolic", "lft"):
            r = lfrc.linearize(model, route=route, method="lht", normalize=True)
            cli = command_line("linearize", example("marcos_cstr"), "--route", route, "-m", "lht", "--normalize")
            self.assertEqual(r.order, 4)
            self.assertEqual(r.blocks, cli["blocks"])
            np.testing.assert_array_equal(r.M, np.array(cli["M"]))
            # The Jacobian of the CSTR at cA_eq = 4, cB_eq = 1.5, q_eq = 0.5 (k1 = 5/6, k2 = 5/3, cAf = 10, V = 1).
            J = r.evaluate({"cA_eq": 4, "cB_eq": 1.5, "q_eq": 0.5}).real
            np.testing.assert_allclose(J, [[-(5 / 6 + 0.5), 0, 10 - 4], [5 / 6, -(5 / 3 + 0.5), -1.5]], rtol=1e-12)
        with self.assertRaises(lfrc.InputError):
            lfrc.linearize(lfrc.read_model(example("hecker_rcam_a29")))
        # Fixed values as numbers or exact strings: 0.5 is "1/2"; a bool or a list is refused.
        by_number = lfrc.linearize(model, route="lft", method="lht", at={"q": 0.5})
        by_text = lfrc.linearize(model, route="lft", method="lht", at={"q": "1/2"})
        np.testing.assert_array_equal(by_number.M, by_text.M)
        self.assertEqual(lfrc.linearize(model, route="lft", method="lht", at={"q": 1}).order, by_text.order)
        for bad in (True, [0.5]):
            with self.assertRaisesRegex(lfrc.InputError, "not a number or a string"):
                lfrc.linearize(model, at={"q": bad})
        table = lfrc.compare(model, quick=True, linearize=True, workers=1)
        self.assertEqual(table["model"], "marcos_cstr_linearized")
        self.assertEqual({row.get("route") for row in table["rows"]}, {"symbolic", "lft"})
        self.assertEqual(table["gap"], 0)
        substituted = lfrc.read_model(example("hecker_rcam_a29"), substitute=["Cw"])
        self.assertIn("Cw", substituted.parameters)

    def test_model_from_strings_and_evaluation(self):
        model = lfrc.Model("demo")
        model.add_parameter("m", 100000, 150000)
        model.add_parameter("beta")
        model.add_constant("g", "9.81")
        model.set_matrix([["g*m/(beta + 2)", "0"], ["1", "m^2"]])
        self.assertEqual(model.parameters, ["m", "beta"])
        for normalize in (False, True):
            r = lfrc.realize(model, method="etd", normalize=normalize)
            G = r.evaluate({"m": 110000, "beta": 0.5})
            self.assertEqual(G.dtype, np.float64)  # a static model's G is real
            expected = np.array([[9.81 * 110000 / 2.5, 0], [1, 110000.0**2]])
            np.testing.assert_allclose(G.real, expected, rtol=1e-12)
            # Parameters not given take their nominal values.
            np.testing.assert_allclose(r.evaluate({}).real[0, 0], 9.81 * 125000 / 2, rtol=1e-12)

    def test_descriptor_model_at_complex_s(self):
        model = lfrc.read_model(example("hecker_roll_descriptor"))
        r = lfrc.realize(model, method="etd", normalize=True)
        G = r.evaluate({"v": 50}, s=0.5j)
        self.assertEqual(G.dtype, np.complex128)
        cli = command_line("eval", example("hecker_roll_descriptor"), "-m", "etd", "--normalize", "--at", "v=50",
                           "--s", "0.5j")
        model_value = complex(*cli["model_value"][0][0])
        self.assertAlmostEqual(G[0, 0], model_value, delta=1e-12 * abs(model_value))
        with self.assertRaises(lfrc.InputError):
            r.evaluate({"v": 50})

    def test_tryhard_uses_worker_processes(self):
        model = lfrc.read_model(example("hecker_rcam_a29"))
        r = lfrc.realize(model, method="horner", tryhard=True, normalize=True, workers=2)
        cli = command_line("realize", example("hecker_rcam_a29"), "-m", "horner", "--tryhard", "--normalize",
                           "--workers", "2")
        self.assertEqual(r.order, cli["order"])
        self.assertEqual(r.json()["tryhard"]["evaluated"], cli["tryhard"]["evaluated"])

    def test_best_and_the_approximation_within_a_budget(self):
        model = lfrc.read_model(example("hecker_rcam_a29"))
        best = lfrc.realize(model, method="best", normalize=True, reduce="nd")
        cli = command_line("realize", example("hecker_rcam_a29"), "-m", "best", "--normalize", "--minimize", "nd")
        self.assertEqual(best.order, cli["order"])
        self.assertEqual(best.json()["start"], cli["start"])
        approx = lfrc.realize(model, method="vs_etd", normalize=True, reduce="approx", max_error=1e-3)
        self.assertEqual(approx.order, 4)
        self.assertLessEqual(approx.max_error, 1e-3)
        self.assertIn("worst_error_estimate", approx.json())
        with self.assertRaises(lfrc.InputError):
            lfrc.realize(model, reduce="approx")  # no budget

    def test_the_etd_search_and_the_reduction_at_every_node(self):
        model = lfrc.read_model(example("hecker_rcam_a29"))
        exhaustive = lfrc.realize(model, method="etd", exhaustive=True, reduce="nd")
        cli = command_line("realize", example("hecker_rcam_a29"), "-m", "etd", "--exhaustive", "--minimize", "nd")
        self.assertEqual(exhaustive.order, 11)
        self.assertEqual(exhaustive.json()["exhaustive"], cli["exhaustive"])
        self.assertEqual(lfrc.realize(model, method="etd", beam=2).order, 21)
        nodes = lfrc.realize(model, method="horner", normalize=True, reduce_nodes=True)
        self.assertEqual(nodes.order, 15)
        self.assertGreater(nodes.json()["reduce_nodes"]["reduced"], 0)
        with self.assertRaises(lfrc.InputError):
            lfrc.realize(model, method="horner", exhaustive=True)

    def test_errors_are_typed(self):
        model = lfrc.Model("bad")
        model.add_parameter("d", 1, 2)
        with self.assertRaises(lfrc.InputError) as caught:
            model.set_matrix([["d*(d+"]])
        self.assertIn("column", str(caught.exception))
        with self.assertRaises(ValueError):  # InputError is a ValueError
            model.set_matrix([["q"]])
        model.set_matrix([["d"]])
        with self.assertRaises(lfrc.InputError):
            lfrc.realize(model, method="no such method")
        with self.assertRaises(lfrc.InputError):
            lfrc.read_model("/nonexistent/model.json")

    def test_a_model_without_a_matrix_is_refused(self):
        # It grew to 24 GB and died by SIGSEGV: the descriptor system it does not have was read.
        empty = lfrc.Model("empty")
        empty.add_parameter("a", 0, 1)
        for call in (lfrc.realize, lfrc.compare, lfrc.bound):
            with self.assertRaises(lfrc.InputError) as caught:
                call(empty)
            self.assertIn("has no matrix", str(caught.exception))

    def test_ctrl_c_raises_keyboard_interrupt_and_leaves_no_worker(self):
        # A try-hard search in a child Python, sent SIGINT after a second: KeyboardInterrupt, promptly,
        # with the best so far (lfrc.Interrupted's .result, a verified Realization), and no process of
        # its tree left (the search's workers end with it).
        script = (
            "import lfrc, sys\n"
            "m = lfrc.read_model(sys.argv[1])\n"
            "print('started', flush=True)\n"
            "try:\n"
            "    lfrc.realize(m, method='best', tryhard=True)\n"
            "    print('returned')\n"
            "except KeyboardInterrupt as e:\n"
            "    r = e.result\n"
            "    print('KeyboardInterrupt', type(e).__name__, r.order if r is not None and r.verified else None)\n")
        child = subprocess.Popen([sys.executable, "-c", script, example("belcastro_generic")],
                                 stdout=subprocess.PIPE, text=True, start_new_session=True)
        self.assertEqual(child.stdout.readline().strip(), "started")
        time.sleep(1.5)
        os.killpg(child.pid, signal.SIGINT)  # as a terminal's Ctrl-C: the whole process group
        started = time.time()
        out, _ = child.communicate(timeout=60)
        words = out.split()
        self.assertEqual(words[:2], ["KeyboardInterrupt", "Interrupted"])
        self.assertGreaterEqual(int(words[2]), 21)  # an order of belcastro_generic (lower bound 21)
        self.assertLess(time.time() - started, 10)
        time.sleep(0.5)
        left = subprocess.run(["pgrep", "-g", str(child.pid)], capture_output=True, text=True).stdout.split()
        self.assertEqual(left, [])


class CompareTest(unittest.TestCase):
    def test_same_rows_as_the_command_line(self):
        model = lfrc.read_model(example("hecker_ex3_4"))
        rows = lfrc.compare(model, quick=True)
        cli = command_line("compare", example("hecker_ex3_4"), "--quick")
        strip = lambda table: [{k: v for k, v in row.items() if k != "seconds"} for row in table["rows"]]
        self.assertEqual(strip(rows), strip(cli))
        self.assertEqual(rows["lower_bound"], cli["lower_bound"])
        self.assertEqual(lfrc.methods(), [row["method"] for row in cli["rows"]])

    def test_typed_rows_and_the_best_row_as_the_command_line_writes_it(self):
        model = lfrc.read_model(example("hecker_rcam_a29"))
        table = lfrc.compare(model)
        self.assertIsInstance(table, lfrc.Comparison)
        self.assertEqual([row.method for row in table.rows], lfrc.methods())
        self.assertEqual([row["method"] for row in table["rows"] if row.get("best")], [table.best.method])
        self.assertEqual(table.lower_bound, table["lower_bound"]["lower_bound"])
        best = table.best.realization
        self.assertTrue(best.verified and best.normalized)
        self.assertEqual(best.order, 11)
        # The row came back from its worker whole: its M is the one `compare -o` writes.
        with tempfile.TemporaryDirectory() as directory:
            path = os.path.join(directory, "best.json")
            subprocess.run([BINARY, "compare", example("hecker_rcam_a29"), "-o", path], check=True,
                           capture_output=True)
            with open(path) as f:
                written = json.load(f)
        np.testing.assert_array_equal(best.M, np.array(written["M"]))
        self.assertEqual(best.json()["blocks"], written["blocks"])
        with self.assertRaises(KeyError):
            table["no such key"]

    def test_budget_as_the_command_line(self):
        # The default budget (16 per search), a smaller one, and the default method.
        model = lfrc.read_model(example("hecker_rcam_a29"))
        strip = lambda table: [{k: v for k, v in row.items() if k != "seconds"} for row in table["rows"]]
        self.assertEqual(strip(lfrc.compare(model, budget=2)),
                         strip(command_line("compare", example("hecker_rcam_a29"), "--budget", "2")))
        lht = [row for row in lfrc.compare(model, budget=2)["rows"] if row["method"] == "lht"][0]
        self.assertEqual(lht["search"]["evaluated"], 3)
        self.assertEqual(lht["search"]["stopped_by"], "budget")
        self.assertEqual(lfrc.realize(model).method, "vs_etd")
        self.assertEqual(lfrc.realize(model).order, 11)

    def test_bound(self):
        bound = lfrc.bound(lfrc.read_model(example("hecker_rcam_a29")))
        self.assertEqual(bound["lower_bound"], 9)
        self.assertEqual([b["size"] for b in bound["blocks"]], [2, 4, 2, 1])
        self.assertIsInstance(bound, lfrc.Bound)
        self.assertEqual((bound.lower_bound, bound.blocks), (9, {"m": 2, "V": 4, "Xcg": 2, "Zcg": 1}))
        self.assertEqual(bound.simple_bound, bound["simple_bound"])


class OptionsTest(unittest.TestCase):
    def test_every_realize_option_is_a_keyword_and_refusals_name_the_keyword(self):
        a29 = lfrc.read_model(example("hecker_rcam_a29"))
        self.assertEqual(lfrc.realize(a29, method="vs_etd", split="m,V/Xcg,Zcg").order,
                         command_line("realize", example("hecker_rcam_a29"), "-m", "vs_etd", "--split",
                                      "m,V/Xcg,Zcg")["order"])
        self.assertEqual(lfrc.realize(a29, method="horner", order=["V", "m", "Xcg", "Zcg"]).order,
                         command_line("realize", example("hecker_rcam_a29"), "-m", "horner", "--order",
                                      "V,m,Xcg,Zcg")["order"])
        self.assertTrue(lfrc.realize(a29, normalize_first=True, tolerance=1e-6).verified)
        self.assertEqual(lfrc.realize(a29, method="none", max_order=100, rank_tol=1e-9, svd_tol=1e-11,
                                      time_limit=10).order, 69)
        self.assertGreater(len(lfrc.realize(a29, descriptor="general").blocks), 0)
        self.assertTrue(lfrc.realize(lfrc.read_model(example("hecker_ex3_7")), method="morton",
                                     coefficients=[]).verified)
        for kwargs, words in [({"time_limit": -1}, "time_limit must be"),
                              ({"method": "horner", "split": "m/V"}, "split applies to the methods"),
                              ({"reduce": "bogus"}, "reduce takes none"),
                              ({"normalize": True, "normalize_first": True}, "choose one of normalize and normalize_first"),
                              ({"rank_tol": 2.0}, "rank_tol must be"),
                              ({"descriptor": "x"}, "descriptor takes general or invertible")]:
            with self.assertRaises(lfrc.InputError) as caught:
                lfrc.realize(a29, **kwargs)
            self.assertIn(words, str(caught.exception))
            self.assertNotIn("--", str(caught.exception))
        # The command line keeps its own spelling of the same refusal.
        out = subprocess.run([BINARY, "realize", example("hecker_rcam_a29"), "--time-limit", "-1"],
                             capture_output=True, text=True)
        self.assertIn("--time-limit must be", out.stderr)


    def test_every_option_of_the_table_is_a_keyword_of_its_calls_and_no_other(self):
        a29 = lfrc.read_model(example("hecker_rcam_a29"))
        ex3 = lfrc.read_model(example("marcos_lht_ex3"))
        table = lfrc.options()
        self.assertIn("time_limit", [o["keyword"] for o in table])
        self.assertEqual([o["default"] for o in table if o["keyword"] == "method"], ["vs_etd"])
        plain = lfrc.realize(a29).order
        for option in table:
            keyword, default = option["keyword"], option["default"]
            self.assertIn(keyword, lfrc.realize.__doc__ if "realize" in option["commands"] else lfrc.compare.__doc__)
            if "realize" in option["commands"]:
                # Its default given by name changes nothing; compare does not take it.
                self.assertEqual(lfrc.realize(a29, **{keyword: default}).order, plain, keyword)
                if "compare" not in option["commands"]:
                    with self.assertRaises(TypeError):
                        lfrc.compare(ex3, **{keyword: default})
            else:
                self.assertGreater(len(lfrc.compare(ex3, budget=1, **{keyword: default})["rows"]), 0)
                with self.assertRaises(TypeError):
                    lfrc.realize(a29, **{keyword: default})
        with self.assertRaises(TypeError) as caught:
            lfrc.realize(a29, time_limt=3)
        self.assertIn("did you mean 'time_limit'", str(caught.exception))
        for kwargs, words in [({"samples": 0}, "samples must be 1 to 1000000"), ({"samples": True}, "whole number"),
                              ({"seed": -1}, "seed must be"), ({"time_limit": "3"}, "must be a number"),
                              ({"order": [1]}, "list of strings"), ({"normalize": 1}, "True or False")]:
            with self.assertRaises(lfrc.InputError) as caught:
                lfrc.realize(a29, **kwargs)
            self.assertIn(words, str(caught.exception))
        self.assertEqual(lfrc.realize(a29, method="horner", order="V,m").order,
                         lfrc.realize(a29, method="horner", order=["V", "m"]).order)


class ReadmeTest(unittest.TestCase):
    def test_the_readme_python_examples_run(self):
        # Every python block of the README, in order, in one namespace, beside the README's model files.
        source = os.environ.get("LFRC_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
        with open(os.path.join(source, "README.md")) as f:
            readme = f.read()
        blocks = re.findall(r"```python\n(.*?)```", readme, re.S)
        files = re.findall(r"```json ([\w.]+)\n(.*?)```", readme, re.S)
        self.assertEqual(len(blocks), 2)
        self.assertIn("msd_system.json", [name for name, _ in files])
        with tempfile.TemporaryDirectory() as directory:
            here = os.getcwd()
            os.chdir(directory)
            try:
                for name, text in files:
                    with open(name, "w") as f:
                        f.write(text)
                namespace = {}
                for code in blocks:
                    code = code.replace('"examples/', '"' + os.path.abspath(EXAMPLES) + "/")
                    exec(compile(code, "README.md", "exec"), namespace)
                self.assertTrue(os.path.exists("demo.m"))
                self.assertEqual(namespace["loop"].order, 3)
            finally:
                os.chdir(here)

if __name__ == "__main__":
    unittest.main()
