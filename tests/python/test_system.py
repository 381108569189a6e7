"""lfrc.System: uncertain systems with names, their interconnections and minimal() from Python.

Run by ctest with PYTHONPATH at the built module:
    python3 -m unittest -v test_system
"""
import unittest

import numpy as np

import lfrc

POINT = {"m": 0.9, "c": 0.25, "k": 2.5}


def msd(kind):
    """The mass-spring-damper: its descriptor system, or the matrices A and B, realized."""
    model = lfrc.Model("msd_" + kind)
    model.add_parameter("m", "0.8", "1.2")
    model.add_parameter("c", "0.1", "0.3")
    model.add_parameter("k", 1, 3)
    if kind == "A":
        model.set_matrix([["0", "1"], ["-k/m", "-c/m"]])
    else:
        model.set_matrix([["0"], ["1/m"]])
    return lfrc.realize(model, method="none").system()


def plant(s, m=0.9, c=0.25, k=2.5):
    return 1 / (m * s * s + c * s + k)


class SystemTest(unittest.TestCase):
    def test_closed_loop_matrix_is_order_3_after_one_call(self):
        A, B = msd("A"), msd("B")
        K, C = lfrc.gain([[2.0]]), lfrc.gain([[1.0, 0.0]])
        closed = A - B * K * C
        self.assertEqual(closed.order, 5)
        reduced = closed.minimal()
        self.assertEqual(reduced.order, 3)
        self.assertEqual([b["name"] for b in reduced.blocks if b["name"] not in ("1",)], ["m", "c", "k"])
        expected = np.array([[0, 1], [-(2.5 + 2) / 0.9, -0.25 / 0.9]])
        value = reduced.evaluate(POINT)
        self.assertEqual(value.dtype, np.float64)  # a static system is real
        np.testing.assert_allclose(value, expected, atol=1e-12)

    def test_feedback_of_the_descriptor_plant_at_20_frequencies(self):
        G = lfrc.realize(self.descriptor_model()).system(inputs=["u"], outputs=["y"])
        self.assertTrue(G.dynamic)
        loop = lfrc.feedback(G, lfrc.gain([[2.0]])).minimal()
        self.assertEqual(loop.order, 3)
        self.assertEqual(loop.inputs, ["u"])
        s = 1j * np.linspace(0.1, 2.0, 20)
        response = loop.freqresp(s, POINT)
        self.assertEqual(response.shape, (20, 1, 1))
        np.testing.assert_allclose(response[:, 0, 0], plant(s, k=4.5), rtol=1e-12)
        # over several parameter points at once: one response each
        points = [POINT, dict(POINT, m=1.1), dict(POINT, c=0.15)]
        grid = loop.freqresp(s, points)
        self.assertEqual(grid.shape, (3, 20, 1, 1))
        for q, point in enumerate(points):
            np.testing.assert_allclose(grid[q], loop.freqresp(s, point), rtol=1e-14)
        self.assertFalse(np.allclose(grid[0], grid[1]))
        # connect by names: r -> e = r - y -> controller -> u -> plant -> y
        junction = lfrc.gain([[1.0, -1.0]], inputs=["r", "y"], outputs=["e"])
        controller = lfrc.gain([[2.0]], inputs=["e"], outputs=["u"])
        tracking = lfrc.connect([G, junction, controller], inputs=["r"], outputs=["y"]).minimal()
        self.assertEqual(tracking.order, 3)
        np.testing.assert_allclose(tracking.evaluate(POINT, s=1.3j)[0, 0], 2 * plant(1.3j, k=4.5), rtol=1e-12)

    def test_usubs_and_refusals(self):
        G = lfrc.realize(self.descriptor_model(), normalize=True).system()
        fixed = G.substitute({"m": 0.9})
        self.assertEqual([p["name"] for p in fixed.parameters], ["c", "k"])
        self.assertAlmostEqual(fixed.evaluate({"c": 0.25, "k": 2.5}, s=0.5j)[0, 0], plant(0.5j), places=12)
        with self.assertRaisesRegex(lfrc.InputError, "needs a 1 x 1 feedback|feedback"):
            lfrc.feedback(G, lfrc.gain(np.eye(2)))
        with self.assertRaisesRegex(lfrc.InputError, "did you mean 'k'"):
            G.evaluate({"kk": 1.0}, s=1j)
        with self.assertRaisesRegex(lfrc.InputError, "frequency s"):
            G.evaluate(POINT)
        with self.assertRaises(lfrc.NumericalError):
            lfrc.feedback(lfrc.gain([[1.0]]), lfrc.gain([[1.0]]), sign=1)

    def test_complex_parameter_feedback_and_mussv(self):
        d = lfrc.ucomplex("d", nominal=2.0, radius=0.5)
        self.assertEqual(d.blocks, [{"name": "d", "kind": "complex", "size": 1}])
        self.assertEqual(d.parameters[0]["kind"], "complex")
        self.assertEqual(d.parameters[0]["radius"], 0.5)
        loop = lfrc.feedback(lfrc.gain([[3.0]]), d)
        at = 2.1 - 0.3j
        value = loop.evaluate({"d": at})
        self.assertEqual(value.dtype, np.complex128)  # a complex parameter: complex values
        self.assertAlmostEqual(value[0, 0], 3 / (1 + 3 * at), places=12)
        square = (d * d).minimal()
        self.assertEqual(square.order, 2)
        N, blk, names = square.mussv()
        np.testing.assert_array_equal(blk, [[2, 0]])  # mussv's repeated complex scalar
        self.assertEqual(names, ["d"])
        t = (at - 2.0) / 0.5
        Dt = t * np.eye(2)
        fu = N[2:, 2:] + N[2:, :2] @ Dt @ np.linalg.solve(np.eye(2) - N[:2, :2] @ Dt, N[:2, 2:])
        self.assertAlmostEqual(fu[0, 0], at * at, places=12)
        with self.assertRaisesRegex(lfrc.InputError, "is a real parameter"):
            msd("B").evaluate({"m": 1 + 0.1j})
        with self.assertRaisesRegex(lfrc.InputError, "radius must be a positive number"):
            lfrc.ucomplex("e", 1.0, -1.0)

    def test_complex_nominal_centred_for_mussv(self):
        c = 2.0 + 0.3j
        d = lfrc.ucomplex("d", nominal=c, radius=0.5)
        self.assertEqual(d.parameters[0]["nominal"], c)
        np.testing.assert_allclose(d.evaluate({}), [[c]], atol=1e-15)  # at its nominal
        square = (d * d).minimal()
        at = c + 0.4 * np.exp(2j)
        self.assertAlmostEqual(square.evaluate({"d": at})[0, 0], at * at, places=12)
        N, blk, names = square.mussv()
        self.assertEqual(N.dtype, np.complex128)  # centred at a complex nominal: N complex
        n = blk[0, 0]
        Dt = (at - c) / 0.5 * np.eye(n)  # |t| <= 1 about 0
        fu = N[n:, n:] + N[n:, :n] @ Dt @ np.linalg.solve(np.eye(n) - N[:n, :n] @ Dt, N[:n, n:])
        self.assertAlmostEqual(fu[0, 0], at * at, places=12)
        with self.assertRaisesRegex(lfrc.InputError, "about 2 \\+ 0.3i"):
            d + lfrc.ucomplex("d", 2.0, 0.5)
        # usubs at a real value closes the block; at a complex one it is refused (M stays real)
        self.assertAlmostEqual(d.substitute({"d": 2.2}).evaluate({})[0, 0], 2.2, places=14)
        with self.assertRaisesRegex(lfrc.InputError, "not a real number"):
            d.substitute({"d": 2 + 0.1j})

    def test_full_block_in_the_loop_and_mussv(self):
        D = lfrc.ultidyn("D", size=2, bound=0.5)
        self.assertEqual(D.blocks, [{"name": "D", "kind": "full", "size": 2}])
        K = np.array([[1.0, 0.3], [-0.2, 0.8]])
        loop = lfrc.feedback(lfrc.gain(K) * (lfrc.gain(np.eye(2)) + D), lfrc.gain(np.eye(2))).minimal()
        self.assertEqual(loop.order, 2)
        delta = np.array([[0.3 + 0.1j, -0.2], [0.25j, 0.1]])
        open_loop = K @ (np.eye(2) + delta)
        np.testing.assert_allclose(loop.evaluate(full={"D": delta}), np.linalg.solve(np.eye(2) + open_loop, open_loop),
                                   atol=1e-12)
        N, blk, names = loop.mussv()
        np.testing.assert_array_equal(blk, [[2, 2]])  # mussv's full block
        with self.assertRaisesRegex(lfrc.InputError, "must be 2 x 2"):
            loop.evaluate(full={"D": np.eye(3)})
        with self.assertRaisesRegex(lfrc.InputError, "not a full block"):
            loop.evaluate(full={"E": np.eye(2)})
        # A 1 x 2 block in a square one: y = 1.5 u + W (K2 u).
        W = lfrc.ultidyn("W", size=(1, 2), bound=0.3)
        self.assertEqual(W.parameters[0]["size"], (1, 2))
        G = (lfrc.gain([[1.5]]) + W * lfrc.gain([[1.0], [-2.0]])).minimal()
        w = np.array([[0.1 + 0.2j, -0.15]])
        self.assertAlmostEqual(G.evaluate(full={"W": w})[0, 0], 1.5 + (w @ [[1.0], [-2.0]])[0, 0], places=12)
        np.testing.assert_array_equal(G.mussv()[1], [[2, 2]])

    @staticmethod
    def descriptor_model():
        model = lfrc.Model("msd_system")
        model.add_parameter("m", "0.8", "1.2")
        model.add_parameter("c", "0.1", "0.3")
        model.add_parameter("k", 1, 3)
        model.set_system(E=[["1", "0"], ["0", "m"]], A=[["0", "1"], ["-k", "-c"]], B=[["0"], ["1"]], C=[["1", "0"]],
                         D=[["0"]])
        return model


if __name__ == "__main__":
    unittest.main()
