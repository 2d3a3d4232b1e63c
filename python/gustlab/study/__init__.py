"""Studies: sweeps × seeds → batches in the core → one row per run in results.parquet.

    from gustlab.study import load_study, run_study
    study = load_study("studies/thesis-tilt.toml")
    run_study(study, "runs/tilt")               # all cores; resumes if runs/tilt has parts

See :mod:`gustlab.study.spec` for the TOML schema, :mod:`.store` for the output folder.
"""

from .cells import Cell, ResolvedAxis, Study, load_study, study_from_dict
from .chunks import Chunk, plan_chunks, results_schema, run_chunk
from .runner import StudyOutcome, run_study
from .store import StudyMismatch, StudyStore

__all__ = ["Cell", "ResolvedAxis", "Study", "load_study", "study_from_dict", "Chunk", "plan_chunks",
           "results_schema", "run_chunk", "StudyOutcome", "run_study", "StudyMismatch", "StudyStore"]
