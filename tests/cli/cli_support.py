# SPDX-License-Identifier: MIT
"""What the command-line tests share: the 512-byte header of a bagnold checkpoint
(src/io/checkpoint_file.cpp), stamped again after a test changed the file with h5py so that the
reader gets past size and checksum; and the continue command a stopped run prints."""
import re


def fnv1a64(data):
    h = 14695981039346656037
    for byte in data:
        h = ((h ^ byte) * 1099511628211) & 0xFFFFFFFFFFFFFFFF
    return h


def reseal(path):
    """Rewrites the header from the file's body, keeping the format version it names."""
    with open(path, "r+b") as f:
        data = f.read()
        found = re.match(rb"bagnold checkpoint\nformat (\d+)\n", data[:512])
        version = int(found.group(1)) if found else 3
        body = data[512:]
        text = "bagnold checkpoint\nformat %d\nbytes %d\nfnv1a64 %016x\n" % (version, len(data), fnv1a64(body))
        f.seek(0)
        f.write(text.encode().ljust(512, b"\0"))


def continue_command(stdout):
    """The line after "stopped at ..." (step for the chute, collision for the shear box)."""
    lines = stdout.strip().splitlines()
    for k, line in enumerate(lines):
        if line.startswith("stopped at "):
            return lines[k + 1].strip()
    raise AssertionError("no continue command in:\n" + stdout)
