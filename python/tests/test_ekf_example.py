"""examples/ekf_slam.py, the numpy EKF-SLAM, against the built-in ekf_slam on Bailey's map.

Same algorithm (known association, the scenario's Q and R, sequential updates then
augmentation, Joseph form) on the same frames: only the floating-point order of operations
differs (numpy's dense products and 2×2 inverse against the Rust filter's block loops and
Cholesky), and EKF-SLAM's error dynamics do not amplify round-off. Measured on 3 full trials
(seed 1): built-in 1.0152249308242, 1.5990906456370, 1.5339023503655 m; numpy
1.0152249308245, 1.5990906456371, 1.5339023503656 m, a relative difference below 1e-12. The
tolerance, rtol = 1e-8, leaves four orders of magnitude for another BLAS or CPU rounding
differently, while a modelling slip (a Jacobian term, a noise model, the update order) moves the
RMSE by percents.
"""

from __future__ import annotations

import importlib.util

import numpy as np

import swarmslam
from conftest import PYTHON_DIR, REPO

BAILEY = REPO / "scenarios" / "bailey_example.toml"


def load_example():
    spec = importlib.util.spec_from_file_location("ekf_slam_example",
                                                  PYTHON_DIR / "examples" / "ekf_slam.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_numpy_ekf_slam_matches_the_built_in_on_bailey_example():
    est = load_example().EkfSlam()
    est.id = "ekf_slam_py"  # the default, "ekf_slam", is the built-in's id
    summary = swarmslam.run_scenario(
        BAILEY,
        trials=3,
        overrides={"estimators": [{"kind": "ekf_slam"}]},
        estimators=[est],
        records=True,
    )
    built_in = summary["estimators"]["ekf_slam"]["position_rmse_m"]["per_trial"]
    numpy_ekf = summary["estimators"]["ekf_slam_py"]["position_rmse_m"]["per_trial"]
    print("built-in ekf_slam", built_in.tolist(), "numpy", numpy_ekf.tolist())
    np.testing.assert_allclose(numpy_ekf, built_in, rtol=1e-8)
    assert np.all((built_in > 0.05) & (built_in < 5.0))
    # The map comes back through swarmslam.Estimate: the same landmarks (the built-in lists them
    # in the order first seen, the example by id), at the same places.
    for record in summary["records"]:
        a, b = record["estimators"]["ekf_slam"], record["estimators"]["ekf_slam_py"]
        order = np.argsort(a["landmark_ids"])
        assert len(order) >= 30
        np.testing.assert_array_equal(a["landmark_ids"][order], b["landmark_ids"])
        np.testing.assert_allclose(b["landmark_means"], a["landmark_means"][order], atol=1e-8)
        np.testing.assert_allclose(b["eval_cov"], a["eval_cov"], rtol=1e-6, atol=1e-12)
