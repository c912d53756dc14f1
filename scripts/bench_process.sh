#!/usr/bin/env bash
# The cost of a cgc process, side by side with an empty one, over the book's vertex/fragment
# entries (tests/cg_corpus/book/*.manifest): /bin/true, `cgc --version`, cgc per shader to
# stdout and to -o, and `cgc -batch` (one process for all entries, per shader), in one run,
# the modes interleaved round by round so machine load hits them alike. Prints per-shader wall
# and CPU (user+sys of the children) times, the medians over the rounds, and the ratios the
# goals in docs/performance.md ("Process start") are stated in; then the per-process modes
# again, interleaved process by process (the least noisy of the two on a shared machine).
#
# Usage: scripts/bench_process.sh   (BUILD_DIR=build-release, ROUNDS=15, REPEAT=20;
#        CGC_COMPARE=path/to/another/cgc adds its --version and per-shader rows, e.g. a build
#        before a change, measured in the same rounds; it must know -batch)
# How the binaries came into the page cache decides these figures more than most changes do:
# one that the build linked or cmake installed is primed (tools/cgc-prime: its code maps with
# huge pages), a plain copy or one read back from disk is not (docs/performance.md, "Fifth
# round"). Compare binaries in the same state: copies made one after the other, primed or not.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${BUILD_DIR:-build-release}
cgc=${CGC:-$build/cgc} # CGC=path/to/cgc: measure that binary, build nothing
if [ -z "${CGC:-}" ]; then
    if [ ! -f "$build/build.ninja" ]; then
        cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCGC_BUILD_TESTS=OFF >/dev/null
    fi
    cmake --build "$build" --target cgc_cli >/dev/null
fi
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

python3 - "$cgc" "$tmp" "${ROUNDS:-15}" "${REPEAT:-20}" "${CGC_COMPARE:-}" <<'PY'
import os, resource, statistics, sys, time

cgc, tmp, rounds, repeat = os.path.abspath(sys.argv[1]), sys.argv[2], int(sys.argv[3]), int(sys.argv[4])
other = os.path.abspath(sys.argv[5]) if sys.argv[5] else None
sys.path.insert(0, "scripts/lib")
from book_entries import book_entries
entries = [("glslv" if vertex else "glslf", e, s) for vertex, e, s in book_entries()]  # (profile, entry, file)
n = len(entries)
devnull = os.open(os.devnull, os.O_WRONLY)

def spawn(argv):
    fa = [(os.POSIX_SPAWN_DUP2, devnull, 1), (os.POSIX_SPAWN_DUP2, devnull, 2)]
    pid = os.posix_spawn(argv[0], argv, os.environ, file_actions=fa)
    os.waitpid(pid, 0)

def measure(commands):
    """Runs the commands; returns (wall seconds, child CPU seconds)."""
    r0 = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    for argv in commands:
        spawn(argv)
    t1 = time.perf_counter()
    r1 = resource.getrusage(resource.RUSAGE_CHILDREN)
    return t1 - t0, (r1.ru_utime - r0.ru_utime) + (r1.ru_stime - r0.ru_stime)

def jobs_file(name, times, with_output):
    path = os.path.join(tmp, name)
    with open(path, "w") as f:
        for k in range(times):
            for i, (p, e, s) in enumerate(entries):
                f.write(f"-profile {p} -entry {e} {s}" + (f" -o out/{k}_{i}.glsl" if with_output else "") + "\n")
    return path

os.makedirs(os.path.join(tmp, "out"), exist_ok=True)
one = jobs_file("book.jobs", 1, True)
many = jobs_file("book_x.jobs", repeat, True)
out = os.path.join(tmp, "out.glsl")
modes = {
    "/bin/true": lambda: measure([["/bin/true"]] * n),
    "cgc --version": lambda: measure([[cgc, "--version"]] * n),
    "cgc per shader, stdout": lambda: measure([[cgc, "-profile", p, "-entry", e, s] for p, e, s in entries]),
    "cgc per shader, -o": lambda: measure([[cgc, "-profile", p, "-entry", e, s, "-o", out] for p, e, s in entries]),
    "cgc -batch -j1 (all entries)": lambda: measure([[cgc, "-batch", one, "-j1"]]),
    "cgc -batch (all entries)": lambda: measure([[cgc, "-batch", one]]),
    f"cgc -batch -j1 ({repeat}x entries)": lambda: measure([[cgc, "-batch", many, "-j1"]]),
    f"cgc -batch ({repeat}x entries)": lambda: measure([[cgc, "-batch", many]]),
}
if other:
    modes["compare: --version"] = lambda: measure([[other, "--version"]] * n)
    modes["compare: per shader, stdout"] = lambda: measure(
        [[other, "-profile", p, "-entry", e, s] for p, e, s in entries])
    modes["compare: per shader, -o"] = lambda: measure(
        [[other, "-profile", p, "-entry", e, s, "-o", out] for p, e, s in entries])
    modes[f"compare: -batch -j1 ({repeat}x entries)"] = lambda: measure([[other, "-batch", many, "-j1"]])
    modes[f"compare: -batch ({repeat}x entries)"] = lambda: measure([[other, "-batch", many]])
shaders = {k: (n * repeat if f"({repeat}x" in k else n) for k in modes}
samples = {k: [] for k in modes}
for _ in range(rounds):
    for k, run in modes.items():
        wall, cpu = run()
        samples[k].append((wall / shaders[k], cpu / shaders[k]))
med = {k: (statistics.median(w for w, _ in v), statistics.median(c for _, c in v)) for k, v in samples.items()}
base_w, base_c = med["/bin/true"]
if other:
    print(f"compare: {other}")
print(f"{n} book entries, {rounds} rounds, medians; {os.cpu_count()} CPUs, load {os.getloadavg()[0]:.1f}")
print()
# The ratio to /bin/true of the same round, then the median over the rounds: load that changes
# between rounds cancels out of each ratio.
ratios = {k: (statistics.median(samples[k][r][0] / samples["/bin/true"][r][0] for r in range(rounds)),
              statistics.median(samples[k][r][1] / samples["/bin/true"][r][1] for r in range(rounds)))
          for k in samples}
print("| mode | wall ms / shader | CPU ms / shader | wall vs /bin/true | CPU vs /bin/true | median per-round wall ratio | median per-round CPU ratio |")
print("|---|---|---|---|---|---|---|")
for k, (w, c) in med.items():
    rw, rc = ratios[k]
    print(f"| {k} | {w * 1e3:.3f} | {c * 1e3:.3f} | {w / base_w:.2f}x | {c / base_c:.2f}x | {rw:.2f}x | {rc:.2f}x |")
print()
w, c = med["cgc per shader, -o"]
print(f"cgc per shader (-o) / empty process: wall {w / base_w:.2f}x, CPU {c / base_c:.2f}x (goal <= 1.5x)")
rw, rc = ratios["cgc per shader, stdout"]
print(f"cgc per shader (stdout) / empty process, median of per-round ratios: wall {rw:.2f}x, CPU {rc:.2f}x")

# The same per-process modes once more, interleaved process by process: each book entry runs
# /bin/true and each cgc mode back to back (the order rotating), so that load which changes
# within a round hits them alike too. CPU of each process from wait4; per round the ratio of
# the sums, then the median and quartiles over the rounds.
def cpu_of(argv):
    fa = [(os.POSIX_SPAWN_DUP2, devnull, 1), (os.POSIX_SPAWN_DUP2, devnull, 2)]
    pid = os.posix_spawn(argv[0], argv, os.environ, file_actions=fa)
    ru = os.wait4(pid, 0)[2]
    return ru.ru_utime + ru.ru_stime

kinds = [("cgc, stdout", cgc, False), ("cgc, -o", cgc, True)]
if other:
    kinds += [("compare, stdout", other, False), ("compare, -o", other, True)]
per_round = {k: [] for k, _, _ in kinds}
turn = 0
for _ in range(rounds):
    sums = {k: 0.0 for k, _, _ in kinds}
    empty = 0.0
    for p, e, s in entries:
        order = [None] + kinds
        order = order[turn % len(order):] + order[:turn % len(order)]
        turn += 1
        for kind in order:
            if kind is None:
                empty += cpu_of(["/bin/true"])
                continue
            name, binary, to_file = kind
            sums[name] += cpu_of([binary, "-profile", p, "-entry", e, s] + (["-o", out] if to_file else []))
    for k in sums:
        per_round[k].append(sums[k] / empty)
print()
print("interleaved per process (CPU vs /bin/true, median over rounds, quartiles):")
for k, xs in per_round.items():
    q = statistics.quantiles(xs, n=4) if len(xs) > 1 else [xs[0]] * 3
    print(f"  {k}: {statistics.median(xs):.3f}x ({q[0]:.3f}-{q[2]:.3f})")
w, c = med[f"cgc -batch -j1 ({repeat}x entries)"]
wj, cj = med[f"cgc -batch ({repeat}x entries)"]
print(f"cgc -batch per book shader: -j1 {w * 1e3:.3f} ms wall ({c * 1e3:.3f} ms CPU); "
      f"-j{os.cpu_count()} {wj * 1e3:.3f} ms wall (goal <= 0.1 ms)")
PY
