"""The compiled filter steps against the textbook matrix forms of the Kalman filter."""
import numpy as np

from spsoipf_ros.core.perception.kalman_filter import correct, innovations, mahalanobis, predict

H = np.eye(2, 4)


def random_tracks(rng, n):
    """n states (n, 4) and symmetric positive definite covariances (n, 4, 4)."""
    A = rng.normal(0, 0.3, (n, 4, 4))
    return rng.normal(0, 3, (n, 4)), A @ A.transpose(0, 2, 1) + 0.01 * np.eye(4)


def test_predict_is_f_p_f_transposed_plus_the_white_acceleration_noise():
    rng = np.random.default_rng(0)
    x, P = random_tracks(rng, 7)
    dt = np.append(rng.uniform(0.01, 0.5, 6), 0.0)
    q = 0.5
    got_x, got_P = predict(x, P, dt, q)
    for i, h in enumerate(dt):
        F = np.block([[np.eye(2), h * np.eye(2)], [np.zeros((2, 2)), np.eye(2)]])
        G = np.array([[h ** 3 / 3, h ** 2 / 2], [h ** 2 / 2, h]])
        Q = q * np.kron(G, np.eye(2))          # per axis: position and its velocity
        np.testing.assert_allclose(got_x[i], F @ x[i], rtol=1e-12, atol=1e-12)
        np.testing.assert_allclose(got_P[i], F @ P[i] @ F.T + Q, rtol=1e-12, atol=1e-12)
    np.testing.assert_array_equal(got_P[-1], P[-1])       # no time, no change
    assert got_x is not x and got_P is not P


def test_innovations_and_mahalanobis_distances():
    rng = np.random.default_rng(1)
    x, P = random_tracks(rng, 5)
    centers, noise = rng.normal(0, 3, (4, 2)), rng.uniform(0.001, 0.1, 4)
    d, dist, m2 = innovations(x, P, centers, noise)
    for i in range(5):
        for j in range(4):
            e = centers[j] - x[i, :2]
            S = H @ P[i] @ H.T + noise[j] * np.eye(2)
            np.testing.assert_allclose(d[i, j], e, rtol=1e-12)
            assert dist[i, j] == np.hypot(*e)
            np.testing.assert_allclose(m2[i, j], e @ np.linalg.solve(S, e), rtol=1e-10)
    np.testing.assert_allclose(mahalanobis(P, noise, d), m2, rtol=1e-12)


def test_correct_is_the_kalman_update_of_the_assigned_tracks_only():
    rng = np.random.default_rng(2)
    x, P = random_tracks(rng, 6)
    centers, noise = rng.normal(0, 3, (3, 2)), rng.uniform(0.001, 0.1, 3)
    d, _, _ = innovations(x, P, centers, noise)
    rows, cols = np.array([4, 0, 2]), np.array([0, 2, 1])
    gx, gP = x.copy(), P.copy()
    logdet = correct(gx, gP, rows, cols, d, noise)
    for k, (i, j) in enumerate(zip(rows, cols)):
        S = H @ P[i] @ H.T + noise[j] * np.eye(2)
        K = P[i] @ H.T @ np.linalg.inv(S)
        np.testing.assert_allclose(gx[i], x[i] + K @ (centers[j] - x[i, :2]), rtol=1e-10)
        np.testing.assert_allclose(gP[i], (np.eye(4) - K @ H) @ P[i], rtol=1e-9, atol=1e-12)
        np.testing.assert_allclose(logdet[k], np.log(np.linalg.det(S)), rtol=1e-10)
    untouched = [1, 3, 5]
    np.testing.assert_array_equal(gx[untouched], x[untouched])
    np.testing.assert_array_equal(gP[untouched], P[untouched])
