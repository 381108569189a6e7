"""What the interop tests share: the paths ctest gives them, and the tools they check exports with
(SciPy, Octave), required with LFRC_REQUIRE_INTEROP=1 (run.sh test) and skipped without."""
import os
import shutil

BINARY = os.environ.get("LFRC_BINARY", "build/lfrc")
EXAMPLES = os.environ.get("LFRC_EXAMPLES", "examples")
SOURCE = os.environ.get("LFRC_SOURCE_DIR", ".")
REQUIRED = os.environ.get("LFRC_REQUIRE_INTEROP") == "1"


def octave_or_skip(test):
    """The Octave program, or the test skipped (failed where interop is required)."""
    octave = shutil.which("octave") or shutil.which("octave-cli")
    if octave is None:
        if REQUIRED:
            test.fail("Octave is not installed (run.sh test installs it)")
        test.skipTest("Octave is not installed")
    return octave


def scipy_or_skip(test):
    """SciPy's io and linalg, or the test skipped (failed where interop is required)."""
    try:
        import scipy.io
        import scipy.linalg
    except ImportError:
        if REQUIRED:
            test.fail("SciPy is not installed (run.sh test installs it)")
        test.skipTest("SciPy is not installed")
    return scipy
