#!/usr/bin/env python3
# Where the ISR's instructions go on the Cortex-M4F: runs the PIL replay image under QEMU one
# instruction per translation block (-singlestep, -d exec,nochain), counts the executions of every
# program counter, and attributes them through the image's debug information (addr2line -i: the
# chain of inlined functions) to functions (inclusive and self) and to source lines.
#
#   tools/bench/pil_profile.py IMAGE.elf RECORDING.bin ISR_COUNT [--top N]
#
# RECORDING.bin: a recording kept by afo-pil-bench (AFO_PIL_KEEP=1 afo-pil-bench [--fixed]
# SCENARIO SECONDS; it prints the folder, the file is in.bin). ISR_COUNT divides the totals (the
# figures are per ISR of the recording, every state). About 30 s of QEMU per 1000 ISRs.
# Standard library only (python3, arm-none-eabi-addr2line, qemu-system-arm).
import collections
import os
import re
import subprocess
import sys
import tempfile


def count_pcs(elf, recording):
    counts = collections.Counter()
    pattern = re.compile(r"\[[0-9a-f]+/([0-9a-f]+)/")
    with tempfile.TemporaryDirectory() as tmp:
        fifo = os.path.join(tmp, "exec.log")
        os.mkfifo(fifo)
        cmd = ["qemu-system-arm", "-M", "mps2-an386", "-nographic", "-monitor", "none", "-singlestep",
               "-d", "exec,nochain", "-D", fifo, "-semihosting-config",
               f"enable=on,target=native,arg={elf},arg={recording},arg={os.path.join(tmp, 'out.bin')}", "-kernel", elf]
        qemu = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        with open(fifo, "r", errors="replace") as log:
            for line in log:
                m = pattern.search(line)
                if m:
                    counts[int(m.group(1), 16)] += 1
        qemu.wait()
    return counts


def main():
    if len(sys.argv) < 4:
        sys.exit(__doc__ if __doc__ else "usage: pil_profile.py IMAGE.elf RECORDING.bin ISR_COUNT [--top N]")
    elf, recording, n_isr = sys.argv[1], sys.argv[2], float(sys.argv[3])
    top = int(sys.argv[sys.argv.index("--top") + 1]) if "--top" in sys.argv else 40
    pcs = count_pcs(elf, recording)
    out = subprocess.run(["arm-none-eabi-addr2line", "-a", "-i", "-f", "-C", "-e", elf] + [hex(a) for a in sorted(pcs)],
                         capture_output=True, text=True, check=True).stdout.splitlines()
    chains, current = {}, None
    for line in out:
        if line.startswith("0x"):
            current = int(line, 16)
            chains[current] = []
        else:
            chains[current].append(line)
    inclusive, self_fn, by_line = collections.Counter(), collections.Counter(), collections.Counter()
    root = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
    def short_fn(f):
        return f.split("(")[0][-80:]
    def short_loc(l):
        return os.path.relpath(os.path.normpath(l.split(" ")[0]), root) if l.startswith("/") else l
    for pc, c in pcs.items():
        lines = chains.get(pc, [])
        pairs = [(lines[i], lines[i + 1]) for i in range(0, len(lines) - 1, 2)]
        if not pairs:
            continue
        self_fn[short_fn(pairs[0][0])] += c
        by_line[short_loc(pairs[0][1])] += c
        for name in {short_fn(f) for f, _ in pairs}:
            inclusive[name] += c
    total = sum(pcs.values())
    print(f"{total} instructions in all, {total / n_isr:.1f} per ISR of the recording")
    for title, table in (("inclusive, by function", inclusive), ("self, by innermost function", self_fn),
                         ("self, by source line", by_line)):
        print(f"\n{title} (instructions per ISR, share of all)")
        for name, c in table.most_common(top):
            print(f"{c / n_isr:9.1f} {100.0 * c / total:5.1f} %  {name}")


if __name__ == "__main__":
    main()
