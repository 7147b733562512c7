"""One Reconstructor serves several threads, and releases the GIL while it works."""

import threading
import time

import numpy as np

import kinediff


def test_two_threads_with_one_reconstructor_give_the_sequential_results(reconstructor, view_paths):
    clouds = [kinediff.data.load_view(p)["points"] for p in view_paths[:2]]
    t = time.perf_counter()
    alone = [reconstructor.reconstruct(c) for c in clouds]
    one = (time.perf_counter() - t) / len(clouds)
    results = [None, None]
    errors = []

    def work(i):
        try:
            results[i] = reconstructor.reconstruct(clouds[i])
        except Exception as e:  # reported below: a thread's exception would otherwise vanish
            errors.append(e)

    threads = [threading.Thread(target=work, args=(i,)) for i in range(2)]
    for t in threads:
        t.start()
    # The main thread keeps running Python while both reconstruct. Were the GIL held during a
    # reconstruction, the main thread would stall for at least one reconstruction's time.
    last = time.perf_counter()
    longest = 0.0
    while any(t.is_alive() for t in threads):
        now = time.perf_counter()
        longest, last = max(longest, now - last), now
    for t in threads:
        t.join()
    assert not errors, errors
    assert longest < 0.5 * one, f"the main thread stalled {longest:.3f} s; one reconstruction takes {one:.3f} s"
    for got, want in zip(results, alone):
        np.testing.assert_array_equal(got.base_pose, want.base_pose)
        np.testing.assert_array_equal(got.joint_states, want.joint_states)
        np.testing.assert_array_equal(got.latent, want.latent)
