"""efhc_studies: the thesis's chapter-5 studies on the efhc FMU through fmpy.

Modules
  sea      JONSWAP spectrum, the DNV Tp/Tz relation, random-phase wave components from a seed.
  vessel   motion-RAO tables (data/hull/motion_raos.json), linear superposition into the FMU's 18 vessel
           inputs (pose, velocity, acceleration), and the "scaled spectra" mode that matches given SDAs.
  run      one case: synthesise the vessel motion, run the FMU with fmpy, reduce to a metrics dict.
  sweep    a parameter-study runner on Dask distributed with a results file and resume by case key.
  studies  the ready-made studies (thesis T4-T8, Appendix E) as lists of cases.
  plots    the main job's figures and the studies' performance curves.
  reference  the thesis numbers the tests and tables compare against (with their source).
"""

from pathlib import Path

#: Repository root (examples/efhc_studies/__init__.py -> two levels up).
REPO_ROOT = Path(__file__).resolve().parents[2]
#: The FMU that `cargo run --release -p fmu-build` writes.
DEFAULT_FMU = REPO_ROOT / "target" / "fmu" / "efhc.fmu"
#: The box-hull motion RAOs produced by hydro/ (capytaine).
DEFAULT_RAOS = REPO_ROOT / "data" / "hull" / "motion_raos.json"
