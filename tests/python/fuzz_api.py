"""A seeded random harness of the Python module: `python3 fuzz_api.py SEED CASES`.

Each case builds a Model with calls whose arguments are drawn from hostile vocabularies (wrong
types, NaN and infinities, 10**400, empty and control-character names, ragged matrices, ^1000000),
then calls one of realize, linearize, compare, bound, read_model, evaluate or write (and on some
results the System algebra: series, feedback, lft, connect, minimal, usubs, freqresp, mussv); some cases
send SIGINT to the process during the call (an interrupted call, most of them a try-hard search).
An lfrc error, TypeError, ValueError or OverflowError is a refusal with a message (the message
must not be empty); a KeyboardInterrupt is the answer to the interruption only, within 10 s of it.
Anything else (InternalError, MemoryError, another exception, a crash, a hang, a worker left
behind) is a bug: the harness exits 1 naming the case. Before each case its number is written to
stderr, so a crash names its case too. test_fuzz.py runs this under a memory and a time limit.
"""
import json
import math
import os
import random
import signal
import sys
import subprocess
import tempfile
import time
import warnings

import numpy as np

import lfrc

NAMES = ["m", "x", "y", "u", "m", "", "1x", "a b", "pi", "I", "sqrt", "x\n", "\x00", "\u03b1", "x" * 300, "q", "e"]
NUMBERS = [0, 1, -1, 2.5, 0.1, "0.061601", "1/3", "1e400", "-1e-400", float("nan"), float("inf"), -float("inf"),
           10**400, -10**30, True, None, [], {}, b"1", "x", "", "\x00", "1e99999999999", " 3 ", 1 + 2j, "2^1000"]
TOKENS = ["m", "x", "y", "u", "q", "1", "2", "0", "0.061601", "1e400", "+", "-", "*", "/", "^", "^1000000", "^-3",
          "(", ")", "/0", "sqrt(", ",", " ", "3/7", "x^2", "1/(x-1)", "(m+1)", "\x01", "m^2*x", "nan"]
METHODS = lfrc.methods() + ["", "bogus", "NONE", "best\n"]
REDUCTIONS = ["none", "nd", "1d", "nasa1d", "approx", "approx:0.1", "approx:nan", "approx:-1", "bogus", ""]
EXAMPLES = os.environ.get("LFRC_EXAMPLES", os.path.join(os.path.dirname(__file__), "..", "..", "examples"))
ALLOWED = (lfrc.InputError, lfrc.NumericalError, TypeError, ValueError, OverflowError)


def expression(r):
    if r.random() < 0.1:
        return "".join(chr(r.randint(0, 127)) for _ in range(r.randint(0, 12)))
    return "".join(r.choice(TOKENS) for _ in range(r.randint(1, 6)))


def sane_expression(r, names):
    """A rational expression in the declared names (most cases realize)."""
    terms = []
    for _ in range(r.randint(1, 3)):
        factors = [r.choice(names) + r.choice(["", "", "^2", "^3"]) for _ in range(r.randint(1, 2))]
        terms.append(r.choice(["1", "2", "-3", "0.061601", "1/7"]) + "*" + "*".join(factors))
    text = " + ".join(terms)
    return "(%s)/(3 + %s)" % (text, r.choice(names)) if r.random() < 0.3 else text


def anything(r):
    return r.choice([r.choice(NUMBERS), r.choice(NAMES), expression(r), r.randint(-2**70, 2**70)])


def matrix(r):
    if r.random() < 0.1:
        return anything(r)
    width = r.randint(0, 3)
    return [[expression(r) if r.random() < 0.9 else anything(r) for _ in range(width if r.random() < 0.85 else
             r.randint(0, 3))] for _ in range(r.randint(0, 3))]


def build(r):
    if r.random() < 0.6:
        return sane_model(r)
    model = lfrc.Model(r.choice(NAMES + ["fuzz"]))
    for _ in range(r.randint(0, 8)):
        op = r.randrange(5)
        try:
            if op == 0:
                model.add_parameter(r.choice(NAMES), r.choice(NUMBERS), r.choice(NUMBERS), r.choice(NUMBERS))
            elif op == 1:
                model.add_parameter(r.choice(NAMES[:5]), r.randint(-3, 0), r.randint(1, 4))
            elif op == 2:
                model.add_constant(r.choice(NAMES), r.choice(NUMBERS))
            elif op == 3:
                model.add_definition(r.choice(NAMES), expression(r))
            else:
                model.set_matrix(matrix(r))
        except ALLOWED as e:
            refused(e)
    return model


def sane_model(r):
    """One to three parameters in good ranges and a small matrix of expressions in them, with at most
    one hostile argument among the calls."""
    model = lfrc.Model("fuzz")
    names = ["m", "x", "y"][:r.randint(1, 3)]
    hostile = r.randrange(6) if r.random() < 0.5 else -1
    try:
        for k, name in enumerate(names):
            lo = r.choice([-1, 0, "1/2", 0.1, "0.061601"])
            hi = r.choice([1, 2, "7/3", 1e3])
            model.add_parameter(name, *( (anything(r), hi) if hostile == k else (lo, hi)))
        if hostile == 3:
            model.add_constant(r.choice(NAMES), r.choice(NUMBERS))
        rows, cols = r.randint(1, 3), r.randint(1, 3)
        entries = [[sane_expression(r, names) for _ in range(cols)] for _ in range(rows)]
        if hostile == 4:
            entries[r.randrange(rows)][r.randrange(cols)] = expression(r)
        if hostile == 5:
            entries[r.randrange(rows)].append(anything(r))
        model.set_matrix(entries)
    except ALLOWED as e:
        refused(e)
    return model


NONLINEAR = """{"name": "f", "parameters": [{"name": "p", "min": 1, "max": 2}],
 "states": [{"name": "x", "min": -1, "max": 1, "nominal": 0}, {"name": "z", "min": 0, "max": 1, "nominal": 0.5}],
 "inputs": [{"name": "u", "min": -1, "max": 1, "nominal": 0}],
 "dynamics": {"x": "%s", "z": "%s"}, "outputs": {"y": "%s"}%s}"""


def nonlinear_file(r, path):
    names = ["p", "x", "z", "u"]
    equations = [sane_expression(r, names) if r.random() < 0.9 else expression(r) for _ in range(3)]
    trim = r.choice(["", ', "trim": {"u": "%s"}' % sane_expression(r, ["p", "x", "z"]), ', "trim": {"q": "1"}'])
    with open(path, "w") as f:
        f.write(NONLINEAR % (*equations, trim))


def refused(error):
    if not str(error).strip():
        raise AssertionError("an error without a message: %r" % (error,))


def keywords(r, names):
    return {name: anything(r) if r.random() < 0.15 else value() for name, value in names.items()}


def sane_system(r):
    """A realized mass-spring-damper (matrices or descriptor), the start of the System algebra."""
    model = lfrc.Model("msd")
    model.add_parameter("m", "0.8", "1.2")
    model.add_parameter("c", "0.1", "0.3")
    model.add_parameter("k", 1, 3)
    if r.random() < 0.5:
        model.set_matrix([["0", "1", "0"], ["-k/m", "-c/m", "1/m"], ["1", "0", "0"]])
    else:
        model.set_system(E=[["1", "0"], ["0", "m"]], A=[["0", "1"], ["-k", "-c"]], B=[["0"], ["1"]],
                         C=[["1", "0"]], D=[["0"]])
    return lfrc.realize(model, method=r.choice(["none", "etd"]), normalize=r.random() < 0.5, samples=5).system()


def interconnection_file(r, path):
    """The worked example's interconnection with hostile changes: signal names and counts, kinds,
    sizes, bounds, gains, missing or repeated parts, models inline or by a missing path."""
    with open(os.path.join(EXAMPLES, "systems", "uncertain_loop.json")) as f:
        x = json.load(f)
    plant = os.path.join(EXAMPLES, "systems", "msd_plant.json")
    signals = ["r", "u", "F", "x", "v", "wx", "wv", "xm", "vm", "e", ""]
    for _ in range(r.randint(0, 4)):
        if not x["subsystems"]:
            break
        op = r.randrange(8)
        part = r.choice(x["subsystems"])
        if op == 0:
            part["inputs"] = [r.choice(signals) for _ in range(r.randint(0, 4))]
        elif op == 1:
            part["outputs"] = [r.choice(signals) for _ in range(r.randint(0, 3))]
        elif op == 2:
            u = r.choice(x["uncertainties"])
            u[r.choice(["kind", "size", "bound", "radius", "nominal", "name"])] = r.choice(
                ["full", "complex", "real", 0, -1, 2, 3, 1e300, math.nan, "D", "d", "x y", None, [1, 2], [2, 1, 1]])
        elif op == 3:
            x["subsystems"].append(dict(r.choice(x["subsystems"])))
        elif op == 4:
            x["subsystems"].remove(part)
        elif op == 5:
            part.pop("model", None), part.pop("uncertainty", None)
            part["gain"] = r.choice([[[1, 2]], [["x"]], [[math.inf]], [], [[1], [2, 3]], [["1/0"]]])
        elif op == 6:
            x[r.choice(["inputs", "outputs"])] = [r.choice(signals) for _ in range(r.randint(0, 2))]
        else:
            part.pop("gain", None), part.pop("uncertainty", None)
            part["model"] = r.choice(["missing.json", plant, {"parameters": ["m"], "matrix": [["m"]]}, 3])
    for part in x["subsystems"]:  # the example's plant by its absolute path (the file is written elsewhere)
        if part.get("model") == "msd_plant.json":
            part["model"] = plant
    if r.random() < 0.1:  # the file's structure itself
        x[r.choice(["format", "subsystems", "uncertainties", "extra"])] = r.choice([2, 3, [], {}, "x"])
    with open(path + ".json", "w") as f:
        json.dump(x, f)
    system, report = lfrc.realize_interconnection(path + ".json", normalize=r.random() < 0.5,
                                                  samples=r.choice([5, 20, 0, -1]))
    _ = (system.M, system.blocks, system.order, report["check"][:1])


def one_call(r, model, path):
    op = r.randrange(10)
    if op == 9:
        interconnection_file(r, path)
        return
    if op == 8:
        G = sane_system(r)
        for _ in range(r.randint(1, 3)):
            systems(r, G, r.choice([{}, {"m": 0.9, "k": 2.5}, {"m": math.nan}, {"zz": 1.0}, {"c": 1e300}]))
        return
    if op == 0:
        kw = keywords(r, {"method": lambda: r.choice(METHODS), "normalize": lambda: r.random() < 0.5,
                          "reduce": lambda: r.choice(REDUCTIONS), "tryhard": lambda: r.random() < 0.1,
                          "samples": lambda: r.choice([1, 5, 0, -1, 10**12]), "seed": lambda: r.choice([1, 0, -1]),
                          "workers": lambda: r.choice([0, 1, 2, -1, 10**6]),
                          "max_error": lambda: r.choice([0.0, 0.1, -1.0, math.nan]), "beam": lambda: r.choice([1, 2, 0])})
        result = lfrc.realize(model, **kw)
        use(r, result, path)
    elif op == 1:
        nonlinear_file(r, path)
        model = lfrc.read_model(path) if r.random() < 0.9 else model
        use(r, lfrc.linearize(model, route=r.choice(["symbolic", "lft", "lft", "symbolic", "both", ""]),
                              at=r.choice([{}, {}, {"x": "1/2"}, {"x": 0.5}, {"": ""}, {"z": "nan"}, {"u": "7"}]),
                              method=r.choice(["lht", "etd", "vs_etd", "horner"] + METHODS),
                              normalize=r.random() < 0.5, samples=r.choice([1, 5])), path)
    elif op == 2:
        lfrc.compare(model, quick=True, reduce=r.choice(REDUCTIONS), workers=r.choice([1, 2]))
    elif op == 3:
        lfrc.bound(model)
    elif op == 4:
        with open(path, "wb") as f:
            f.write(bytes(r.randrange(256) for _ in range(r.randint(0, 64))) if r.random() < 0.3 else
                    ('{"parameters": [{"name": "x", "min": 0, "max": 1}], "matrix": [["%s"]]}' % expression(r)).encode())
        lfrc.read_model(path, substitute=r.choice([[], ["x"], [""]]), expand=r.choice([[], ["all"], ["zz"]]))
    elif op == 5:
        lfrc.realize(model, method="none", samples=5)
    else:
        use(r, lfrc.realize(model, method=r.choice(["etd", "lht", "horner"]), samples=5), path)


def long_call(r):
    """A try-hard search with workers on a benchmark model: the call an interruption usually meets."""
    model = lfrc.read_model(os.path.join(EXAMPLES, r.choice(["hecker_rcam_a29", "belcastro_generic"]) + ".json"))
    if r.random() < 0.5:
        lfrc.realize(model, method=r.choice(["best", "horner", "vs_etd", "lht"]), tryhard=True,
                     workers=r.choice([1, 2, 3]), samples=5)
    else:
        lfrc.compare(model, quick=r.random() < 0.5, workers=2)


def use(r, result, path):
    at = r.choice([{}, {"m": 0.5}, {"x": math.nan}, {"zz": 1}, {"m": 1e300}, {"x": math.inf}, {"p": 1.5}])
    result.evaluate(at) if r.random() < 0.5 else result.evaluate(at, s=r.choice([1j, 0, None]))
    _ = (result.M, result.order, result.blocks, result.json(), result.blk)
    if r.random() < 0.3:
        systems(r, result.system(), at)
    result.write(path + r.choice([".json", ".m", ".mat", ".txt", ""]), r.choice(["", "json", "m", "mat", "mat73", "x"]))


def systems(r, G, at):
    """The System algebra on a realization: hostile gains, sizes, signal names, tolerances and points."""
    rows, cols = len(G.outputs), len(G.inputs)
    entry = lambda: r.choice([0.0, 1.0, -2.5, 0.1, math.nan, math.inf, 1e300])
    gain = lambda p, m: lfrc.gain(np.array([[entry() for _ in range(m)] for _ in range(p)]).reshape(p, m))
    shape = lambda p, m: r.choice([(p, m), (p, m), (m, p), (p + 1, m), (0, m)])
    if r.random() < 0.2:  # a complex parameter in the loop, at hostile values and ranges
        d = lfrc.ucomplex(r.choice(["d", "d", "d", "m", ""]),
                          r.choice([2.0, 2.0, 2.0 + 0.3j, 0.0, math.nan, -1e300, complex(1, math.inf)]),
                          r.choice([0.5, 0.5, 0.5, 0.0, -1.0, math.inf, 1e-300]))
        G = lfrc.feedback(G, lfrc.series(lfrc.gain(np.ones((1, rows))), lfrc.series(d, lfrc.gain(np.ones((cols, 1))))))
        at = dict(at, d=r.choice([2.1 - 0.3j, math.nan * 1j, 1e300 + 1e300j, 0]))
    if r.random() < 0.2:  # a full block (ultidyn) on the inputs, evaluated at hostile matrices
        n = r.choice([cols, cols, cols, 1, 0, -1])
        D = lfrc.ultidyn(r.choice(["D", "D", "D", "m", "d"]), n, r.choice([1.0, 1.0, 0.5, 0.0, math.nan, 1e300]))
        G = G * (lfrc.gain(np.eye(cols)) + D) if r.random() < 0.7 else G * D
        value = r.choice([np.eye(cols) * 0.3j, np.full((cols, cols), math.nan), np.eye(cols + 1), 1.0])
        G.evaluate(at, s=r.choice([1j, None]), full={"D": value})
    op = r.randrange(9)
    if op == 0:
        x = lfrc.series(G, gain(*shape(r.choice([1, rows]), rows)))
    elif op == 1:
        x = lfrc.feedback(G, gain(*shape(cols, rows)), sign=r.choice([-1, 1, 0]))
    elif op == 2:
        x = lfrc.lft(G, G, r.choice([0, 1, -1, cols, 5]), r.choice([0, 1, -1, rows, 5]))
    elif op == 3:
        names = ["u1", "y1", "e", "", "u1", "r"]
        x = lfrc.connect([G, lfrc.gain([[1.0, -1.0]], inputs=["r", "y1"], outputs=[r.choice(names)])],
                         inputs=[r.choice(names) for _ in range(r.randint(0, 2))],
                         outputs=[r.choice(names) for _ in range(r.randint(0, 2))])
    elif op == 4:
        x = G.minimal(tolerance=r.choice([1e-10, math.nan, 0.0, 2.0, 1e-300]))
    elif op == 5:
        x = G.substitute(r.choice([at, {"m": 1.0}, {"": 0.0}]))
    elif op == 6:
        x = G + G if r.random() < 0.5 else G * G
    elif op == 7:
        G.freqresp(r.choice([[1j, 2j], [], [0], [math.nan * 1j]]), at)
        x = G
    else:
        G.mussv(s=r.choice([None, 1j, 0, math.inf]))
        x = G.inverse()
    _ = (x.M, x.order, x.blocks, x.parameters, repr(x))
    x.evaluate(at) if r.random() < 0.5 else x.evaluate(at, s=r.choice([1j, None]))


def children():
    try:
        with open("/proc/%d/task/%d/children" % (os.getpid(), os.getpid())) as f:
            return f.read().split()
    except OSError:
        return []


def settle(timer):
    """Waits for the interruption of a case (its KeyboardInterrupt is the caller's to take)."""
    timer.wait()
    time.sleep(0.01)  # a SIGINT sent just now is handled here, not in the next case


def main():
    warnings.simplefilter("ignore", RuntimeWarning)  # evaluate's note on points outside the box
    seed, cases = int(sys.argv[1]), int(sys.argv[2])
    work = tempfile.mkdtemp(prefix="lfrc-fuzz-")
    counts = {"returned": 0, "refused": 0, "interrupted": 0}
    begin = time.monotonic()
    for case in range(cases):
        sys.stderr.write("case %d at %.1f s\n" % (case, time.monotonic() - begin))
        sys.stderr.flush()
        r = random.Random(seed * 1000003 + case)
        timer = None
        interrupt = r.random() < 0.03
        if interrupt:
            # From another process: a thread of this one could not run while a call holds the GIL.
            delay = r.uniform(0.0, 0.4)
            # Blocked while the timer starts: a signal sent before Popen returns is taken inside the try.
            signal.pthread_sigmask(signal.SIG_BLOCK, {signal.SIGINT})
            timer = subprocess.Popen(["/bin/sh", "-c", "sleep %.3f; kill -INT %d" % (delay, os.getpid())])
        started = time.monotonic()
        outcome = "returned"
        try:
            signal.pthread_sigmask(signal.SIG_UNBLOCK, {signal.SIGINT})
            try:
                if interrupt and r.random() < 0.7:
                    long_call(r)
                else:
                    one_call(r, build(r), os.path.join(work, "f"))
            except ALLOWED as e:
                refused(e)
                outcome = "refused"
            finally:
                if timer:
                    settle(timer)
        except KeyboardInterrupt:
            if not interrupt:
                raise AssertionError("case %d: KeyboardInterrupt without an interruption" % case)
            outcome = "interrupted"
            if timer:
                timer.wait()  # the signal may have come before the inner try (at the unblock)
            # Prompt: the searches stop at once, a worker without one is ended after 2 s.
            if time.monotonic() - started > delay + 10:
                raise AssertionError("case %d: KeyboardInterrupt %.1f s after SIGINT" %
                                     (case, time.monotonic() - started - delay))
        counts[outcome] += 1
        if children():
            raise AssertionError("case %d: worker processes left: %s" % (case, children()))
    print("fuzz_api: %d cases (seed %d): %d returned, %d refused with a message, %d interrupted" %
          (cases, seed, counts["returned"], counts["refused"], counts["interrupted"]))


if __name__ == "__main__":
    main()
