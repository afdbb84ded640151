"""EKF-SLAM in numpy as a swarmslam Python estimator (known association, range-bearing).

The joint Gaussian over the pose and every landmark seen, with the scenario's own noise models
as Q and R: the algorithm of the built-in ``ekf_slam`` (docs/estimators.md#ekf-slam), here for
the bicycle model and a sensor at the robot's reference point. Run it beside the built-in::

    python examples/ekf_slam.py scenarios/bailey_example.toml
"""

import sys

import numpy as np

import swarmslam


def wrap(a):
    return (a + np.pi) % (2 * np.pi) - np.pi


class EkfSlam(swarmslam.Estimator):
    def reset(self, ctx):
        assert ctx.motion_model == "bicycle" and ctx.sensor_offset == (0.0, 0.0, 0.0)
        self.wb, self.n, s = ctx.wheelbase, ctx.control_noise, ctx.landmark_sensor
        self.R = np.diag([s["sigma_r"] ** 2, s["sigma_b"] ** 2])
        self.mu, self.P, self.slot = np.array(ctx.initial_pose), np.zeros((3, 3)), {}

    def predict(self, u, dt):
        (v, g), th, n, P = u, self.mu[2], self.n, self.P
        s, c, k = np.sin(g + th), np.cos(g + th), dt / self.wb
        gx = np.array([[1, 0, -v * dt * s], [0, 1, v * dt * c], [0, 0, 1]])
        gu = np.array([[dt * c, -v * dt * s], [dt * s, v * dt * c],
                       [k * np.sin(g), v * k * np.cos(g)]])
        q = np.diag([n["sigma_v"] + n["k_v"] * abs(v),
                     n["sigma_w"] + n["k_w"] * abs(g) + n["k_wv"] * abs(v)]) ** 2
        P[:3, :] = gx @ P[:3, :]
        P[:, :3] = P[:, :3] @ gx.T
        P[:3, :3] = 0.5 * (P[:3, :3] + P[:3, :3].T) + gu @ q @ gu.T
        self.mu[:3] += [v * dt * c, v * dt * s, v * k * np.sin(g)]
        self.mu[2] = wrap(self.mu[2])

    def update(self, frame):
        if frame.landmark_ids is None:
            return
        z = list(zip(frame.landmark_ranges, frame.landmark_bearings, frame.landmark_ids))
        for r, b, i in z:  # known landmarks first, in observation order ...
            if i in self.slot:
                j, (x, y, th) = self.slot[i], self.mu[:3]
                dx, dy = self.mu[j] - x, self.mu[j + 1] - y
                d2 = dx * dx + dy * dy
                d = np.sqrt(d2)
                H = np.zeros((2, len(self.mu)))
                H[:, :3] = [[-dx / d, -dy / d, 0], [dy / d2, -dx / d2, -1]]
                H[:, j:j + 2] = [[dx / d, dy / d], [-dy / d2, dx / d2]]
                nu = [r - d, wrap(b - wrap(np.arctan2(dy, dx) - th))]
                A = self.P @ H.T
                S = H @ A + self.R
                K = A @ np.linalg.inv(S)
                self.mu += K @ nu
                self.mu[2] = wrap(self.mu[2])
                P = self.P - K @ A.T - A @ K.T + K @ S @ K.T  # Joseph form
                self.P = 0.5 * (P + P.T)
        for r, b, i in z:  # ... then the new ones (clutter, id -1, is ignored)
            if i >= 0 and i not in self.slot:
                (x, y, th), s, c = self.mu[:3], np.sin(b + self.mu[2]), np.cos(b + self.mu[2])
                gx = np.array([[1, 0, -r * s], [0, 1, r * c]])
                gz = np.array([[c, -r * s], [s, r * c]])
                pm = gx @ self.P[:3, :]
                pmm = gx @ self.P[:3, :3] @ gx.T + gz @ self.R @ gz.T
                self.P = np.block([[self.P, pm.T], [pm, pmm]])
                self.mu = np.append(self.mu, [x + r * c, y + r * s])
                self.slot[i] = len(self.mu) - 2

    def estimate(self):
        lm = [(i, *self.mu[j:j + 2]) for i, j in sorted(self.slot.items())]
        return swarmslam.Estimate(self.mu[:3].copy(), self.P[:3, :3].copy(), np.array(lm))


if __name__ == "__main__":
    path = sys.argv[1] if len(sys.argv) > 1 else "scenarios/bailey_example.toml"
    est = EkfSlam()
    est.id = "ekf_slam_numpy"  # the default, "ekf_slam", is the built-in's id
    summary = swarmslam.run_scenario(path, trials=2, estimators=[est])
    for name, metrics in summary["estimators"].items():
        print(f"{name:>16}: position RMSE {metrics['position_rmse_m']['mean']:.3f} m")
