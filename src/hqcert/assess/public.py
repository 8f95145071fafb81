"""The public verb ``hqcert.assess``: run a plan given as objects or paths."""

from __future__ import annotations

import os
from collections.abc import Sequence
from pathlib import Path

from hqcert.assess.log import RunLog
from hqcert.assess.plan import Plan
from hqcert.assess.results import AssessmentResults
from hqcert.assess.run import run_assessment
from hqcert.assess.uncertainty import RunOptions
from hqcert.criteria.library import CriteriaLibrary
from hqcert.model.load import Aircraft, as_aircraft
from hqcert.resources import example_plan

PathLike = str | os.PathLike


def assess(
    plan: Plan | PathLike | None = None,
    aircraft: Aircraft | PathLike | None = None,
    criteria: CriteriaLibrary | PathLike | Sequence[PathLike] | None = None,
    *,
    samples: int | None = None,
    seed: int | None = None,
    executor: str = "serial",
    workers: int | None = None,
    progress: bool = False,
) -> AssessmentResults:
    """Run an assessment plan: every check, its Monte Carlo, failure cases, MHQRM, fidelity.

    Parameters
    ----------
    plan : Plan or path-like, optional
        The plan (from :func:`load_plan`, or built in Python: its relative paths then start
        from the working directory) or its file; default the bundled example.
    aircraft : Aircraft or path-like, optional
        The model to assess instead of the plan's ``model``.
    criteria : CriteriaLibrary, path-like or sequence of path-like, optional
        The whole criteria set (from :func:`~hqcert.criteria.library.load_criteria`), or own
        criteria files read after the bundled ones and the plan's ``criteria:`` (a known id is
        replaced, a new one added, as ``hqcert assess --criteria``); default the bundled set
        and the plan's files.
    samples : int, optional
        Monte Carlo sample count, overriding the plan.
    seed : int, optional
        Monte Carlo random seed, overriding the plan.
    executor : {"serial", "process", "dask"}
        Where the Monte Carlo batches run (the numbers do not depend on it).
    workers : int, optional
        Local worker processes of the process and Dask executors.
    progress : bool
        Say what the run does: a line per stage and each result on stderr, progress bars on a
        terminal.

    Returns
    -------
    AssessmentResults
        Every check with its values, Level and verdict; ``to_dict()`` is ``results.json``;
        :func:`hqcert.report.write.write_outputs` writes the reports.
    """
    if plan is None:
        plan = example_plan()
    if aircraft is not None:
        aircraft = as_aircraft(aircraft)
    library = criteria if isinstance(criteria, CriteriaLibrary) else None
    if criteria is None or library is not None:
        files = ()
    elif isinstance(criteria, str | os.PathLike):
        files = (Path(criteria),)
    else:
        files = tuple(Path(f) for f in criteria)
    options = RunOptions(executor=executor, workers=workers, log=RunLog(enabled=progress))
    return run_assessment(
        plan if isinstance(plan, Plan) else Path(plan),
        samples=samples,
        seed=seed,
        options=options,
        criteria=files,
        aircraft=aircraft,
        library=library,
    )
