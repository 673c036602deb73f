"""The README's usage examples run as written (issue 4: "a short fmpy and libcosimpy usage example that the tests
execute").

The python code blocks between `<!-- usage-examples:begin -->` and `<!-- usage-examples:end -->` in README.md are
executed, each in its own interpreter (a crash in a native library then fails the test instead of pytest), from the
repository root, with `target/fmu/efhc.fmu` replaced by the FMU under test. Each example prints the crane tip's and
the payload's heave standard deviation; the test checks that the EFHC compensates (payload well below the crane
tip) and that fmpy and libcosim, given the same heave, report the same numbers.
"""

from __future__ import annotations

import re
import subprocess
import sys

import pytest

BEGIN, END = "<!-- usage-examples:begin -->", "<!-- usage-examples:end -->"
PRINTED = re.compile(r"crane tip heave std ([0-9.]+) m\s+payload heave std ([0-9.]+) m")


def examples(readme: str) -> list[str]:
    assert readme.count(BEGIN) == 1 and readme.count(END) == 1, "the usage-examples markers must appear once each"
    section = readme[readme.index(BEGIN) : readme.index(END)]
    return re.findall(r"```python\n(.*?)```", section, re.S)


@pytest.fixture(scope="module")
def printed(repo_root, fmu_path):
    """{'fmpy' | 'libcosimpy': (crane tip std, payload std)} from running each example."""
    blocks = examples((repo_root / "README.md").read_text())
    assert len(blocks) == 2, f"expected an fmpy and a libcosimpy example, found {len(blocks)} python blocks"
    out = {}
    for code in blocks:
        kind = "libcosimpy" if "libcosimpy" in code else "fmpy"
        assert "target/fmu/efhc.fmu" in code, "the examples load the FMU from its documented path"
        code = code.replace("target/fmu/efhc.fmu", str(fmu_path))
        proc = subprocess.run([sys.executable, "-c", code], cwd=repo_root, capture_output=True, text=True, timeout=120)
        assert proc.returncode == 0, f"the README's {kind} example failed (exit {proc.returncode}):\n{proc.stdout}\n{proc.stderr}"
        assert "Warning" not in proc.stdout, f"the {kind} example prints warnings:\n{proc.stdout}"
        m = PRINTED.search(proc.stdout)
        assert m, f"the {kind} example did not print the heave statistics:\n{proc.stdout}"
        out[kind] = (float(m.group(1)), float(m.group(2)))
    assert set(out) == {"fmpy", "libcosimpy"}
    return out


def test_fmpy_example_shows_compensation(printed):
    tip, payload = printed["fmpy"]
    assert tip > 0.3  # a 0.5 m heave amplitude at the hull gives > 0.35 m std at the crane tip
    assert payload < 0.5 * tip, printed


@pytest.mark.cosim
def test_libcosimpy_example_agrees_with_fmpy(printed):
    # same input at the same communication points, printed to 4 decimals: equal within the last printed digit
    for a, b in zip(printed["fmpy"], printed["libcosimpy"]):
        assert abs(a - b) <= 2e-4, printed
