"""The lab ctests' assertions: each is printed as it is made, so a failing run shows every
check, and the test fails at the end if any did."""
FAILED = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        FAILED.append(what)


def outcome():
    """The exit status: 1 if a check failed (saying how many), 0 if all passed."""
    print(f"{len(FAILED)} check(s) failed" if FAILED else "all checks passed")
    return 1 if FAILED else 0
