"""Runs every derivation of tests/models/derivations/ and its assertions (a CTest test):
the expectations that tests/models/new_geometries.test.cpp asserts of harmonid."""
import sys
import time

import accel_triad
import beta_input_axis
import dividing_head
import seed_check
import small_cases
import tilted_stand
import triad_mountings

if __name__ == '__main__':
    failed = 0
    for mod in (seed_check, small_cases, dividing_head, tilted_stand, beta_input_axis,
                accel_triad, triad_mountings):
        t0 = time.time()
        try:
            mod.check()
            print('ok  %s (%.1f s)' % (mod.__name__, time.time() - t0))
        except AssertionError as e:
            failed += 1
            print('FAILED %s: %s' % (mod.__name__, e))
    sys.exit(1 if failed else 0)
