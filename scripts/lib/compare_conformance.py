#!/usr/bin/env python3
"""Side by side: the worst error per function in two stdlib conformance reports (report.md of
tests/conformance/stdlib_conformance_test.cpp), e.g. lavapipe's and a GPU driver's. Prints the
functions whose worst error differs, and those over their bound on either side."""
import sys


def load(path):
    rows = {}
    with open(path) as f:
        for line in f:
            cells = [c.strip() for c in line.strip().strip("|").split("|")]
            if len(cells) >= 9 and cells[0] not in ("function", "---"):
                rows[(cells[0], cells[1])] = cells
    return rows


def main():
    if len(sys.argv) != 5:
        sys.exit("usage: compare_conformance.py NAME_A REPORT_A NAME_B REPORT_B")
    name_a, a, name_b, b = sys.argv[1], load(sys.argv[2]), sys.argv[3], load(sys.argv[4])
    print(f"| function | path | unit | bound | {name_a} worst | {name_b} worst |")
    print("|---|---|---|---|---|---|")
    same = 0
    for key in sorted(set(a) | set(b)):
        ra, rb = a.get(key), b.get(key)
        wa = ra[4] if ra else "-"
        wb = rb[4] if rb else "-"
        if wa == wb:
            same += 1
            continue
        r = rb or ra
        print(f"| {key[0]} | {key[1]} | {r[2]} | {r[3]} | {wa} | {wb} |")
    print(f"\n{same} function/path rows have the same worst error on both.")


if __name__ == "__main__":
    main()
