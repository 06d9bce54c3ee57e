#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""In a binary built for a target without AVX-512 that carries the x86-64-v4 kernel
(BAGNOLD_KERNEL_V4), only that kernel's functions hold AVX-512 instructions, and they do: nothing
the linker shares between the kernels (an inline function, a template) came from the AVX-512 copy,
which would stop the binary with SIGILL on an AVX2 CPU (src/dem/pair_loop.cpp).

An AVX-512 instruction is one with an EVEX prefix (the byte 0x62 first, in 64-bit code) or an
operand in a mask register (the k-register instructions are VEX-encoded).
Usage: kernel_isa.py BINARY"""
import re
import subprocess
import sys
import unittest

BINARY = sys.argv[1]
KERNEL = re.compile(r"^(\S+ )?bagnold::dem::x86_64_v4::")  # a template's name starts with its return type
FUNCTION = re.compile(r"^[0-9a-f]+ <(.*)>:$")
INSTRUCTION = re.compile(r"^\s*[0-9a-f]+:\t([0-9a-f ]+?)\s*\t(.*)$")
PREFIXES = {"26", "2e", "36", "3e", "64", "65", "66", "67", "f2", "f3"}


def avx512_functions(binary):
    """{demangled function name: its first AVX-512 instruction} over the binary's code."""
    found, function = {}, None
    dump = subprocess.run(["objdump", "-d", "-C", "-w", binary],
                          capture_output=True, text=True, check=True).stdout
    for line in dump.splitlines():
        m = FUNCTION.match(line)
        if m:
            function = m.group(1)
            continue
        m = INSTRUCTION.match(line)
        if not m or function in found:
            continue
        code = [b for b in m.group(1).split()]
        while code and code[0] in PREFIXES:
            code.pop(0)
        if (code and code[0] == "62") or re.search(r"%k[0-7]", m.group(2)):
            found[function] = m.group(2).strip()
    return found


class KernelIsa(unittest.TestCase):
    def test_only_the_v4_kernel_holds_avx512(self):
        found = avx512_functions(BINARY)
        outside = {f: i for f, i in found.items() if not KERNEL.match(f)}
        self.assertEqual(outside, {}, "AVX-512 outside the x86-64-v4 kernel")
        self.assertTrue(any(KERNEL.match(f) for f in found), "the x86-64-v4 kernel holds no AVX-512")


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1])
