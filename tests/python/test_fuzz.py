"""The Python module under a seeded random harness (fuzz_api.py), as the readers, the Model builders
and the export writers are under libFuzzer: hostile arguments, interrupted calls, no crash.

The harness runs in a process of its own, under a 4 GB address-space limit and a time limit, so a
crash, a runaway allocation or a hang fails this test with the case that caused it.
LFRC_PY_FUZZ_CASES sets the number of cases (default 2000; run.sh's CI run uses the default).
"""
import os
import resource
import subprocess
import sys
import unittest

CASES = int(os.environ.get("LFRC_PY_FUZZ_CASES", "2000"))
HERE = os.path.dirname(os.path.abspath(__file__))


def limited():
    resource.setrlimit(resource.RLIMIT_AS, (4 << 30, 4 << 30))


class ApiFuzzTest(unittest.TestCase):
    def test_seeded_random_calls_never_crash_and_every_refusal_says_why(self):
        run = subprocess.run([sys.executable, os.path.join(HERE, "fuzz_api.py"), "1", str(CASES)],
                             capture_output=True, text=True, timeout=900, preexec_fn=limited)
        last = run.stderr.strip().splitlines()[-12:]
        self.assertEqual(run.returncode, 0, "the harness failed (status %d); its last lines:\n%s" %
                         (run.returncode, "\n".join(last)))
        print(run.stdout.strip(), file=sys.stderr)
        counts = run.stdout.split(":")[-1]
        # Not a harness that only meets refusals: some calls return LFRs, some are interrupted.
        returned = int(counts.split("returned")[0].split()[-1])
        interrupted = int(counts.split("interrupted")[0].split()[-1])
        self.assertGreater(returned, CASES // 20)
        self.assertGreater(interrupted, 0)


if __name__ == "__main__":
    unittest.main()
