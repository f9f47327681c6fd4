"""Campaigns: one scenario turned into a study of many cases, run in parallel on Dask.

Modules: :mod:`.spec` (the campaign file, varied keys, sampling, resolved
cases), :mod:`.execute` (validation, output folder, resume, execution on a
``distributed.LocalCluster``, a running Dask scheduler, or in process),
:mod:`.report` (``report.md``, plots, sensitivity ranking, failure maps) and
:mod:`.runners` (the runners: ``simulate``, ``demo``, ``cosim``,
``override-timing``, and the registry).

Public API
----------
Build a spec from a file or in code, then run it::

    from hil.studies.campaign import CampaignSpec, load_campaign, run_campaign

    spec = load_campaign("scenarios/campaigns/dp_current_sweep.yaml")
    spec = CampaignSpec.build(name="dp_current", base="scenarios/dp_hold.yaml", runner="simulate",
                              vary={"current.speed_m_s": [0.0, 0.1, 0.2],
                                    "current.from_deg": {"range": [0, 360, 90]}},
                              set={"duration_s": 90.0},
                              metrics=["dp_position_error_rms_m", "thrust_limit_violations"])
    result = run_campaign(spec, "out/dp_current", workers=2)      # LocalCluster, 2 processes
    result = run_campaign(spec, "out/dp_current", workers=1)      # in this process, no Dask
    result = run_campaign(spec, "out/dp_current", scheduler="tcp://10.0.0.5:8786")
    result.rows       # one dict per case (the columns of cases.csv), in case order
    result.counts     # {"ok": .., "failed": .., "incomplete": ..}

Own runners: a function ``fn(scenario: dict, case_dir: Path | None,
keep_logs: bool, **options) -> dict`` (the summary; its scalars are the
metrics; ``complete: False`` marks a run that did not finish), optionally a
validator ``check(scenario: dict, source: str, **options)`` raising
:class:`~vessel_model.config.ConfigError`. Register it from an importable
module so Dask workers can import it by name::

    from hil.studies.campaign import register_runner
    register_runner("dp_capability", "hil.studies.capability.campaign:run_case",
                    check="hil.studies.capability.campaign:check_case", options=("engine",))

or name it directly in a campaign file: ``runner: hil.studies.capability.campaign:run_case``
(a ``check_<function>`` beside it is used as its validator).

See ``docs/campaign.md`` for the file format, the outputs and the CLI
(``semantic-lookout campaign``).
"""
from hil.studies.campaign.execute import (
           CampaignError,
           CampaignResult,
           execute_case,
           prepare_cases,
           read_case,
           run_campaign,
)
from hil.studies.campaign.runners import (
           Runner,
           get_runner,
           register_runner,
           runner_names,
)
from hil.studies.campaign.spec import Axis, CampaignSpec, Case, load_campaign

__all__ = ["CampaignSpec", "Axis", "Case", "load_campaign", "run_campaign", "prepare_cases", "execute_case",
           "CampaignResult", "CampaignError", "read_case", "Runner", "register_runner", "get_runner",
           "runner_names"]
