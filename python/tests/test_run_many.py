"""fdyn.run_many: parallel runs equal serial runs; failures are kept in place."""
import numpy as np
import pytest

import fdyn
from conftest import CASE5, SPHERE, stable


def test_run_many_equals_serial(tmp_path):
    jobs = [(SPHERE, {"duration": 4}), (CASE5, {"duration": 0.3, "metrics": None}), (SPHERE, {"duration": 2, "initial.position_g": [0, 500, 0]}),
            {"scenario": SPHERE, "overrides": {"duration": 1}}]
    par = fdyn.run_many(jobs, threads=2)
    for job, r in zip(jobs, par):
        path, ov = (job["scenario"], job["overrides"]) if isinstance(job, dict) else job
        s = fdyn.run(path, overrides=ov)
        assert np.array_equal(s.data, r.data)
        assert stable(s.summary) == stable(r.summary)
    assert len(par[0].t) == 4 * 20 + 1


def test_run_many_failures_in_place(tmp_path):
    jobs = [(SPHERE, {"duration": 1}), tmp_path / "missing.yaml", (SPHERE, {"duration": -1})]
    res = fdyn.run_many(jobs, threads=2, return_exceptions=True)
    assert isinstance(res[0], fdyn.Result)
    assert isinstance(res[1], fdyn.InputError) and "missing.yaml" in str(res[1])
    assert isinstance(res[2], fdyn.InputError) and "duration" in str(res[2])
    with pytest.raises(fdyn.InputError, match="missing.yaml"):
        fdyn.run_many(jobs, threads=2)
