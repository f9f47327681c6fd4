"""One closed-loop scenario run and its outputs: the core of ``semantic-lookout simulate`` and of campaign cases."""
from __future__ import annotations

from pathlib import Path

from hil.loop.closed_loop import ClosedLoop, ClosedLoopError
from hil.loop.log import write_results
from hil.views.plots import write_plots

__all__ = ["simulate"]


def simulate(scenario, out=None, *, plots: bool = True, progress: bool = True) -> dict:
    """Run ``scenario`` in the closed loop; the core of this command (and of campaign cases).

    Parameters
    ----------
    scenario : hil.loop.scenario.Scenario
    out : path, optional
        Output directory for ``log.csv``, ``summary.json`` and (``plots``) the PNGs; None writes nothing.
    plots : bool
        Write the PNG plots (complete runs only).
    progress : bool
        tqdm bar over the steps.

    Returns
    -------
    dict
        :func:`hil.loop.log.summarize` of the run; ``complete`` is False (with ``error``) when a step failed.
    """
    loop = ClosedLoop(scenario)
    try:
        loop.run(progress=progress)
    except ClosedLoopError as exc:
        summary = loop.summary(complete=False, error=str(exc))
        if out is not None:
            write_results(out, loop.log, summary)
        return summary
    summary = loop.summary(complete=True)
    if out is not None:
        Path(out).mkdir(parents=True, exist_ok=True)
        if plots:
            write_plots(out, loop.log, scenario, loop.params)
        write_results(out, loop.log, summary)
    return summary
