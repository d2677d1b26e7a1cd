#!/usr/bin/env python3
"""Flash and RAM of each ECU image, from arm-none-eabi-size -A.

flash = what the image stores: code and constants (.isr_vector, .text,
        .ARM.exidx, .init_array) and the initial values of .data;
RAM   = .data + .bss + the stack the linker script reserves (.stack).
The goals of issue 7 are printed beside: flash at most 64 KiB per image; RAM
at most 8 KiB for the comfort monitor (none of these images is the monitor).

usage: footprint.py IMAGE.elf ...
"""
import subprocess
import sys

FLASH = (".isr_vector", ".text", ".ARM.exidx", ".init_array", ".rodata", ".data")
RAM = (".data", ".bss", ".stack")


def sections(elf):
    out = subprocess.run(["arm-none-eabi-size", "-A", "-d", elf], check=True, capture_output=True, text=True).stdout
    sizes = {}
    for line in out.splitlines():
        parts = line.split()
        if len(parts) == 3 and parts[0].startswith(".") and parts[1].isdigit():
            sizes[parts[0]] = int(parts[1])
    return sizes


def kib(n):
    return f"{n / 1024:.1f} KiB"


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    print(f"{'image':44} {'flash':>10} {'RAM':>10}  (data, bss, stack)")
    for elf in sys.argv[1:]:
        s = sections(elf)
        flash = sum(s.get(n, 0) for n in FLASH)
        ram = sum(s.get(n, 0) for n in RAM)
        over = " over 64 KiB" if flash > 64 * 1024 else ""
        print(f"{elf:44} {kib(flash):>10} {kib(ram):>10}  ({s.get('.data', 0)} B, {s.get('.bss', 0)} B, "
              f"{s.get('.stack', 0)} B){over}")


if __name__ == "__main__":
    main()
