#!/usr/bin/env python3
"""The cgc executable maps its code with huge pages once cgc-prime has read it in.

usage: huge_pages_test.py CGC CGC_PRIME SCRATCH_DIR

1. Layout: the segment that holds cgc's entry point is readable and executable, starts at file
   offset 0 at a 2 MiB-aligned address and also holds .rodata (CMakeLists.txt,
   --no-rosegment): what lets the kernel map it with 2 MiB entries.
2. The kernel: a file read through a MADV_HUGEPAGE mapping and mapped again at a 2 MiB-aligned
   address, done here without cgc-prime, comes in huge pages; where it does not (old kernel,
   file system without large folios, transparent huge pages "never"), the test is skipped.
3. A fresh copy of cgc, primed by cgc-prime, started and held while it reads its source from
   stdin: its code mapping has huge pages (/proc/PID/smaps, FilePmdMapped), and the compile
   still gives GLSL.
Exit status: 0 pass, 1 fail, 77 skipped (ctest's SKIP_RETURN_CODE).
"""
import ctypes
import os
import shutil
import struct
import subprocess
import sys
import time

HUGE = 2 << 20
PROT_NONE, PROT_READ = 0, 1
MAP_PRIVATE, MAP_FIXED, MAP_ANONYMOUS = 0x02, 0x10, 0x20
MADV_HUGEPAGE = 14
failures = 0


def check(ok, what):
    global failures
    print(("ok - " if ok else "not ok - ") + what)
    if not ok:
        failures += 1


def elf_layout(path):
    """(entry, [(p_type, p_flags, p_offset, p_vaddr, p_filesz)], {section: (addr, size)})."""
    with open(path, "rb") as f:
        data = f.read()
    if data[:4] != b"\x7fELF" or data[4] != 2:
        raise ValueError("not a 64-bit ELF file")
    (entry, phoff, shoff) = struct.unpack_from("<QQQ", data, 24)
    (phentsize, phnum, shentsize, shnum, shstrndx) = struct.unpack_from("<HHHHH", data, 54)
    segments = []
    for i in range(phnum):
        p_type, p_flags, p_offset, p_vaddr, _, p_filesz = struct.unpack_from(
            "<IIQQQQ", data, phoff + i * phentsize)
        segments.append((p_type, p_flags, p_offset, p_vaddr, p_filesz))
    headers = [struct.unpack_from("<IIQQQQ", data, shoff + i * shentsize) for i in range(shnum)]
    strtab_offset = headers[shstrndx][4]
    sections = {}
    for name, _, _, addr, _, size in headers:
        end = data.index(b"\0", strtab_offset + name)
        sections[data[strtab_offset + name:end].decode()] = (addr, size)
    return entry, segments, sections


def check_layout(cgc):
    entry, segments, sections = elf_layout(cgc)
    loads = [s for s in segments if s[0] == 1]  # PT_LOAD
    code = [s for s in loads if s[3] <= entry < s[3] + s[4]]
    if not code:
        check(False, "a loadable segment holds the entry point")
        return
    _, flags, offset, vaddr, filesz = code[0]
    check(flags & 5 == 5, "the code segment is readable and executable")
    check(offset == 0 and vaddr % HUGE == 0,
          f"the code segment starts at file offset 0 at a 2 MiB-aligned address "
          f"(offset {offset:#x}, address {vaddr:#x})")
    rodata = sections.get(".rodata")
    check(rodata is not None and vaddr <= rodata[0] and rodata[0] + rodata[1] <= vaddr + filesz,
          ".rodata lies in the code segment (one segment: --no-rosegment)")


def huge_kib_of(pid, wanted):
    """FilePmdMapped (KiB) of the first mapping of process `pid` for which wanted(start,
    permissions, path) holds."""
    inside = False
    with open(f"/proc/{pid}/smaps") as f:
        for line in f:
            head = line.split()
            if head and "-" in head[0] and not head[0].endswith(":"):
                path = head[5] if len(head) > 5 else ""
                inside = wanted(int(head[0].split("-")[0], 16), head[1], path)
                continue
            if inside and line.startswith("FilePmdMapped:"):
                return int(line.split()[1])
    return 0


def kernel_maps_file_huge_pages(scratch):
    """What cgc-prime relies on, done independently: drop a 4 MiB file's cached pages, read it
    through a MADV_HUGEPAGE mapping, and see whether an aligned mapping of it has huge pages."""
    try:
        with open("/sys/kernel/mm/transparent_hugepage/enabled") as f:
            if "[never]" in f.read():
                return False
    except OSError:
        return False
    libc = ctypes.CDLL(None, use_errno=True)
    libc.mmap.restype = ctypes.c_void_p
    libc.mmap.argtypes = [ctypes.c_void_p, ctypes.c_size_t, ctypes.c_int, ctypes.c_int,
                          ctypes.c_int, ctypes.c_long]
    libc.madvise.argtypes = [ctypes.c_void_p, ctypes.c_size_t, ctypes.c_int]
    libc.munmap.argtypes = [ctypes.c_void_p, ctypes.c_size_t]
    path = os.path.join(scratch, "control.bin")
    with open(path, "wb") as f:
        f.write(os.urandom(2 * HUGE))
        f.flush()
        os.fsync(f.fileno())
    fd = os.open(path, os.O_RDONLY)
    try:
        os.posix_fadvise(fd, 0, 0, os.POSIX_FADV_DONTNEED)
        reserved = libc.mmap(None, 4 * HUGE, PROT_NONE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0)
        if reserved in (None, ctypes.c_void_p(-1).value):
            return False
        aligned = (reserved + HUGE - 1) & ~(HUGE - 1)
        p = libc.mmap(aligned, 2 * HUGE, PROT_READ, MAP_PRIVATE | MAP_FIXED, fd, 0)
        libc.madvise(p, 2 * HUGE, MADV_HUGEPAGE)
        for off in range(0, 2 * HUGE, 4096):
            ctypes.string_at(p + off, 1)
        kib = huge_kib_of(os.getpid(), lambda start, perms, path: start == aligned)
        libc.munmap(reserved, 4 * HUGE)
        return kib > 0
    finally:
        os.close(fd)


def run_primed(copy, prime, source):
    """Primes `copy`, runs it on `source` held open on stdin; (prime's result, huge KiB of its
    code mapping, compile's exit status, output, errors)."""
    r = subprocess.run([prime, copy], capture_output=True, text=True, timeout=120)
    proc = subprocess.Popen([copy, "-profile", "glslf", "-entry", "main_f", "-"],
                            stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    kib = 0
    deadline = time.time() + 10
    while time.time() < deadline and not kib:
        try:
            kib = huge_kib_of(proc.pid, lambda start, perms, path: "x" in perms and path == copy)
        except OSError:
            break
        time.sleep(0.05)
    out, err = proc.communicate(source, timeout=60)
    return r, kib, proc.returncode, out, err


def check_primed_process(cgc, prime, scratch, source):
    copy = os.path.abspath(os.path.join(scratch, "cgc"))
    shutil.copy2(cgc, copy)  # a fresh copy: cached in small pieces, as an installed one is
    # The kernel reads ahead into 2 MiB folios only where it finds free 2 MiB blocks without
    # compacting memory; a machine busy with the rest of the suite may have none for a moment,
    # so a miss is tried again. A broken layout or primer misses every time.
    for attempt in range(3):
        r, kib, status, out, err = run_primed(copy, prime, source)
        if kib >= 2048 or r.returncode != 0:
            break
        time.sleep(1)
    check(r.returncode == 0, f"cgc-prime exits 0 ({r.returncode}: {r.stderr.strip()})")
    check(kib >= 2048, f"a primed cgc maps its code with huge pages ({kib} KiB, "
                       f"{attempt + 1} attempt(s))")
    check(status == 0 and b"void main" in out,
          f"the primed cgc still compiles (exit {status}) {err.decode()[:200]}")


def main():
    if len(sys.argv) != 4:
        print(__doc__)
        return 2
    cgc, prime, scratch = sys.argv[1:]
    shutil.rmtree(scratch, ignore_errors=True)
    os.makedirs(scratch)
    check_layout(cgc)
    if failures:
        return 1
    if not kernel_maps_file_huge_pages(scratch):
        print("skipped: this kernel or file system does not map file pages with huge pages")
        return 77
    here = os.path.dirname(os.path.abspath(__file__))
    with open(os.path.join(here, "..", "cg_corpus", "book", "l04_06_phong.cg"), "rb") as f:
        source = f.read()
    check_primed_process(cgc, prime, scratch, source)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
