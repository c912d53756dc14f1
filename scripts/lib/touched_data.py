"""The data symbols one cgc process touches, for the link order (scripts/hot_functions.sh).

    touched_data.py CGC [ARGS...]

Runs `CGC ARGS` under valgrind's lackey, which reports every load and store, and prints the
symbols of .rodata, .data.rel.ro, .data and .bss (and their kin) that it touched, one per line,
in the order it first touched them. Accesses to bytes no symbol covers (merged string literals,
padding) are not attributable and are left out."""
import bisect
import os
import re
import subprocess
import sys

DATA_SECTIONS = (".rodata", ".data.rel.ro", ".data", ".bss")


def sections(binary):
    found = []
    out = subprocess.run(["readelf", "-SW", binary], capture_output=True, text=True).stdout
    for line in out.splitlines():
        m = re.match(r"\s*\[\s*\d+\]\s+(\S+)\s+\S+\s+([0-9a-f]+)\s+[0-9a-f]+\s+([0-9a-f]+)", line)
        if m and m.group(1) in DATA_SECTIONS:
            found.append((int(m.group(2), 16), int(m.group(2), 16) + int(m.group(3), 16)))
    return found


def data_symbols(binary):
    symbols = []
    out = subprocess.run(["nm", "-S", binary], capture_output=True, text=True).stdout
    for line in out.splitlines():
        parts = line.split()  # address size type name
        if len(parts) == 4 and parts[2] in "dDbBrRuvV":  # u: GNU unique (template statics)
            symbols.append((int(parts[0], 16), max(int(parts[1], 16), 1), parts[3]))
    symbols.sort()
    return symbols


def main(argv):
    binary = argv[0]
    ranges = sections(binary)
    symbols = data_symbols(binary)
    starts = [s[0] for s in symbols]
    low = min(r[0] for r in ranges)
    high = max(r[1] for r in ranges)
    read_end, write_end = os.pipe()
    process = subprocess.Popen(
        ["valgrind", "--tool=lackey", "--trace-mem=yes", f"--log-fd={write_end}"] + argv,
        pass_fds=(write_end,), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    os.close(write_end)
    seen = {}
    with os.fdopen(read_end) as log:
        for line in log:
            # " L 0401a2b8,8": a load, store (S) or modify (M) of a data address
            if len(line) < 4 or line[1] not in "LSM":
                continue
            address = int(line[3:line.index(",")], 16)
            if not low <= address < high or not any(a <= address < b for a, b in ranges):
                continue
            i = bisect.bisect_right(starts, address) - 1
            if i >= 0 and address < symbols[i][0] + symbols[i][1]:
                seen.setdefault(symbols[i][2], None)
    process.wait()
    print("\n".join(seen))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
